#include "core/registry.hpp"
#include "exhaustive.hpp"

namespace polydem {

void register_exhaustive(Registry& registry) {
  registry.add({StageKind::Narrowphase, "exhaustive",
                "exact contact geometry by checking every feature of both bodies (discs, disc-polygon)",
                {},
                [](const ParamSet&) { return std::make_unique<ExhaustiveNarrowphase>(); }});
}

}  // namespace polydem
