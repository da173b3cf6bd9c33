#pragma once
// Axis-aligned bounding boxes of bodies in their current pose: what every broadphase sorts or
// bins. Tight for polygons (rotated corners), so a long floor slab does not get a box as tall
// as it is wide.
#include <vector>

#include "../core/world.hpp"

namespace polydem {

class TaskSystem;

struct Box {
  Vec2 lo, hi;
};

inline bool overlap(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() && b.lo.y() <= a.hi.y();
}

Box bounding_box(const Shape& shape, const Vec2& position, double angle);

// One box per body, in store order; polygons from world.corners, which must be current.
void compute_boxes(const World& world, TaskSystem& tasks, std::vector<Box>& boxes);

}  // namespace polydem
