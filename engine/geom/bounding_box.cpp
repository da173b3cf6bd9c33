#include "bounding_box.hpp"

#include <cmath>

#include "../core/sin_cos.hpp"

namespace polydem {

Box bounding_box(const Shape& shape, const Vec2& position, double angle) {
  if (shape.kind == ShapeKind::Disc) {
    const Vec2 r(shape.radius, shape.radius);
    return {position - r, position + r};
  }
  double s, c;
  sin_cos(angle, s, c);  // as the corners are posed (posed_corners.cpp)
  Box box{position + rotate(shape.vertices[0], c, s), position + rotate(shape.vertices[0], c, s)};
  for (const Vec2& v : shape.vertices) {
    const Vec2 p = position + rotate(v, c, s);
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

}  // namespace polydem
