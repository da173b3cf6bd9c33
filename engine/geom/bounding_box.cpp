#include "bounding_box.hpp"

#include <cmath>

#include "../sched/task_system.hpp"

namespace polydem {

Box bounding_box(const Shape& shape, const Vec2& position, double angle) {
  if (shape.kind == ShapeKind::Disc) {
    const Vec2 r(shape.radius, shape.radius);
    return {position - r, position + r};
  }
  const double c = std::cos(angle), s = std::sin(angle);
  Box box{position + rotate(shape.vertices[0], c, s), position + rotate(shape.vertices[0], c, s)};
  for (const Vec2& v : shape.vertices) {
    const Vec2 p = position + rotate(v, c, s);
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

void compute_boxes(const World& world, TaskSystem& tasks, std::vector<Box>& boxes) {
  const ParticleStore& b = world.bodies;
  boxes.resize(b.size());
  tasks.parallel_for(b.size(), 512, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t i = begin; i < end; ++i) {
      const int n = world.corners.count(i);
      if (n == 0) {
        boxes[i] = bounding_box(world.shapes[b.shape[i]], b.position[i], b.angle[i]);
        continue;
      }
      const Vec2* c = world.corners.of(i);
      Box box{c[0], c[0]};
      for (int k = 1; k < n; ++k) {
        box.lo = box.lo.cwiseMin(c[k]);
        box.hi = box.hi.cwiseMax(c[k]);
      }
      boxes[i] = box;
    }
  });
}

}  // namespace polydem
