#include "core/registry.hpp"
#include "sweep_and_prune.hpp"

namespace polydem {

void register_sweep_and_prune(Registry& registry) {
  registry.add({StageKind::Broadphase, "sweep_and_prune",
                "box bounds kept sorted along x and y by insertion sort from the last step, O(n) per step",
                {},
                [](const ParamSet&) { return std::make_unique<SweepAndPrune>(); }});
}

}  // namespace polydem
