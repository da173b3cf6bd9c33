#include "bounding_box.hpp"

#include <cmath>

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

}  // namespace polydem
