#include "closest_feature.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_closest_feature(Registry& registry) {
  registry.add({StageKind::Narrowphase, "closest_feature",
                "polygon distance from the last step's closest corners (warm-started GJK), O(1) per pair",
                {},
                [](const ParamSet&) { return std::make_unique<ClosestFeatureNarrowphase>(); }});
}

}  // namespace polydem
