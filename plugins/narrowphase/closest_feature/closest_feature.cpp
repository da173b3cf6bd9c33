#include "closest_feature.hpp"

#include "narrowphase/common/contact_detection.hpp"

namespace polydem {

void ClosestFeatureNarrowphase::detect(World& world, TaskSystem& tasks) {
  detect_contacts(world, tasks, [](const PolygonView& a, const PolygonView& b, const Contact& c) {
    return closest_feature_distance(a, b, c.feature_i, c.feature_j);
  });
}

}  // namespace polydem
