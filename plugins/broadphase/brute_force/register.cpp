#include "brute_force.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_brute_force(Registry& registry) {
  registry.add({StageKind::Broadphase, "brute_force",
                "all pairs whose bounding boxes overlap, O(n^2): the reference for fast broadphases",
                {},
                [](const ParamSet&) { return std::make_unique<BruteForceBroadphase>(); }});
}

}  // namespace polydem
