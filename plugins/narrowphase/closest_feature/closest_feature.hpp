#pragma once
// narrowphase closest_feature: the distance of two convex polygons by following their closest
// corners from the last step (paper section 3.3): a few steps per pair for small motions,
// whatever the corner count. See geom/polygon_distance.hpp for the method.
#include "core/stages.hpp"

namespace polydem {

class ClosestFeatureNarrowphase final : public Narrowphase {
 public:
  void detect_range(World& world, std::size_t begin, std::size_t end) override;
};

}  // namespace polydem
