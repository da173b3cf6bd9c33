#include "closest_feature.hpp"

#include "narrowphase/common/contact_detection.hpp"

namespace polydem {

void ClosestFeatureNarrowphase::detect_range(World& world, std::size_t begin, std::size_t end) {
  detect_contacts(world, begin, end, [](const PolygonView& a, const PolygonView& b, const Contact& c) {
    return closest_feature_distance(a, b, c.feature_i, c.feature_j);
  }, /*bound_gaps=*/true, /*pass_on_touching=*/true);
}

}  // namespace polydem
