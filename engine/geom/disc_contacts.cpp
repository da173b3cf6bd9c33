#include "disc_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../core/sin_cos.hpp"

namespace polydem {

ContactGeometry disc_polygon(const Vec2& center, double radius, const Shape& poly, const Vec2& position,
                             double angle) {
  double s, c;
  sin_cos(angle, s, c);  // as the corners are posed (posed_corners.cpp)
  // The disc centre in the polygon's body frame.
  const Vec2 q = rotate(center - position, c, -s);
  const std::size_t m = poly.vertices.size();
  double deepest = -std::numeric_limits<double>::infinity();
  std::size_t face = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double side = poly.edge_normals[k].dot(q - poly.vertices[k]);
    if (side > deepest) {
      deepest = side;
      face = k;
    }
  }
  double h;         // signed distance from the centre to the boundary, positive outside
  Vec2 to_surface;  // unit, from the centre towards the polygon, body frame
  if (deepest <= 0) {
    // Inside: the nearest boundary point lies on the face whose line is nearest.
    h = deepest;
    to_surface = -poly.edge_normals[face];
  } else {
    double best = std::numeric_limits<double>::infinity();
    Vec2 nearest = poly.vertices[0];
    for (std::size_t k = 0; k < m; ++k) {
      const Vec2& a = poly.vertices[k];
      const Vec2 e = poly.vertices[(k + 1) % m] - a;
      const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const Vec2 p = a + t * e;
      const double dist2 = (q - p).squaredNorm();
      if (dist2 < best) {
        best = dist2;
        nearest = p;
      }
    }
    h = std::sqrt(best);
    to_surface = h > 0 ? Vec2((nearest - q) / h) : Vec2(-poly.edge_normals[face]);
  }
  const Vec2 n = rotate(to_surface, c, s);
  const double gap = h - radius;
  return {gap, n, center + 0.5 * (h + radius) * n};
}

}  // namespace polydem
