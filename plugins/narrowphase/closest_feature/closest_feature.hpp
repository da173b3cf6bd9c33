#pragma once
// narrowphase closest_feature: the distance of two convex polygons by following their closest
// corners from the last step (paper section 3.3): a few steps per pair for small motions,
// whatever the corner count. See geom/polygon_distance.hpp for the method.
#include "core/stages.hpp"

namespace polydem {

class ClosestFeatureNarrowphase final : public Narrowphase {
 public:
  void detect(World& world, TaskSystem& tasks) override;
};

}  // namespace polydem
