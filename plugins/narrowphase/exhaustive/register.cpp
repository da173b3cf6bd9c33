#include "core/registry.hpp"
#include "exhaustive.hpp"

namespace polydem {

void register_exhaustive(Registry& registry) {
  registry.add({StageKind::Narrowphase, "exhaustive",
                "contact geometry by checking every feature (all edge normals, every corner against every edge): the reference",
                {},
                [](const ParamSet&) { return std::make_unique<ExhaustiveNarrowphase>(); }});
}

}  // namespace polydem
