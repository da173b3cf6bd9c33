#pragma once
// The bounding box of one body in any pose, from its shape: tight for polygons (rotated
// corners). The boxes of the current step are made with the posed corners instead, in one pass
// (world.corners.boxes(), core/posed_corners.hpp); this is their independent reference.
#include "../core/box.hpp"
#include "../core/shape_library.hpp"

namespace polydem {

Box bounding_box(const Shape& shape, const Vec2& position, double angle);

}  // namespace polydem
