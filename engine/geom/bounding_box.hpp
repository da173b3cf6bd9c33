#pragma once
// Axis-aligned bounding boxes of bodies in their current pose: what every broadphase sorts or
// bins. Tight for polygons (rotated corners), so a long floor slab does not get a box as tall
// as it is wide.
// The boxes of the current step are computed with the corners, in one pass, and kept in
// world.corners (core/posed_corners.hpp); this is the box of one body in any pose.
#include "../core/box.hpp"
#include "../core/shape_library.hpp"

namespace polydem {

Box bounding_box(const Shape& shape, const Vec2& position, double angle);

}  // namespace polydem
