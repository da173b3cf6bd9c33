#include "shape_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "permutation.hpp"

namespace polydem {

Shape make_disc(double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw ShapeError("a disc needs a positive finite radius, got " + std::to_string(radius));
  Shape s;
  s.kind = ShapeKind::Disc;
  s.radius = radius;
  s.area = M_PI * radius * radius;
  s.second_moment = 0.5 * s.area * radius * radius;
  return s;
}

Shape make_polygon(std::vector<Vec2> corners, Vec2* centroid_out) {
  const std::size_t n = corners.size();
  if (n < 3 || n > static_cast<std::size_t>(kMaxPolygonCorners))
    throw ShapeError("a polygon needs 3 to " + std::to_string(kMaxPolygonCorners) +
                     " corners, got " + std::to_string(n));
  // Work relative to the corners' mean: the shoelace sums cancel badly for a small polygon given
  // far from the origin (a 1 mm heptagon at 10 m loses eight digits of its area otherwise).
  Vec2 reference(0, 0);
  for (const auto& p : corners) reference += p;
  reference /= static_cast<double>(n);
  for (auto& p : corners) p -= reference;
  // Signed area, centroid and second moment by the shoelace decomposition into triangles
  // (origin, p_k, p_k+1); exact up to rounding for any simple polygon.
  double twice_area = 0;
  Vec2 moment1(0, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = corners[k];
    const Vec2& b = corners[(k + 1) % n];
    const double c = cross(a, b);
    twice_area += c;
    moment1 += c * (a + b);
  }
  if (!(std::abs(twice_area) > 0) || !std::isfinite(twice_area))
    throw ShapeError("a polygon's corners enclose no area");
  if (twice_area < 0) {
    std::reverse(corners.begin(), corners.end());
    twice_area = -twice_area;
    moment1 = -moment1;
  }
  const Vec2 centroid = moment1 / (3.0 * twice_area);
  for (auto& p : corners) p -= centroid;
  if (centroid_out) *centroid_out = reference + centroid;

  Shape s;
  s.kind = ShapeKind::Polygon;
  s.area = 0.5 * twice_area;
  double j = 0;
  double turning = 0;  // total exterior angle: one full turn for a simple convex outline
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = corners[k];
    const Vec2& b = corners[(k + 1) % n];
    // Convex and counter-clockwise: every turn is to the left.
    const Vec2& c = corners[(k + 2) % n];
    if (!(cross(b - a, c - b) > 0))
      throw ShapeError("a polygon must be strictly convex (corner " + std::to_string((k + 1) % n) +
                       " turns the wrong way or repeats its neighbour)");
    turning += std::atan2(cross(b - a, c - b), (b - a).dot(c - b));
    j += cross(a, b) * (a.squaredNorm() + a.dot(b) + b.squaredNorm());
    s.radius = std::max(s.radius, a.norm());
    const Vec2 edge = b - a;
    s.edge_normals.push_back(Vec2(edge.y(), -edge.x()).normalized());
  }
  // Every turn to the left is not enough: a star (a pentagram) also turns left at every corner,
  // but winds twice around its centre.
  if (std::abs(turning - 2 * M_PI) > 1e-6)
    throw ShapeError("a polygon's outline must go once around (this one crosses itself)");
  s.second_moment = j / 12.0;
  s.vertices = std::move(corners);
  return s;
}

std::uint64_t ShapeLibrary::key_of(const Shape& shape) {
  std::uint64_t key;
  std::memcpy(&key, &shape.radius, sizeof key);
  return key ^ (static_cast<std::uint64_t>(shape.vertices.size()) << 56) ^ static_cast<std::uint64_t>(shape.kind);
}

std::uint32_t ShapeLibrary::add(Shape shape) {
  const std::uint64_t key = key_of(shape);
  auto [first, last] = index_.equal_range(key);
  for (auto it = first; it != last; ++it) {
    const Shape& s = shapes_[it->second];
    if (s.kind == shape.kind && s.radius == shape.radius && s.vertices == shape.vertices) return it->second;
  }
  shapes_.push_back(std::move(shape));
  const auto index = static_cast<std::uint32_t>(shapes_.size() - 1);
  index_.emplace(key, index);
  return index;
}

std::vector<std::uint32_t> ShapeLibrary::reorder(const std::vector<std::uint32_t>& order) {
  const std::vector<std::uint32_t> map = inverse_permutation(order, shapes_.size(), "ShapeLibrary::reorder");
  std::vector<Shape> moved;
  moved.reserve(shapes_.size());
  for (std::uint32_t old : order) moved.push_back(std::move(shapes_[old]));
  shapes_.swap(moved);
  // A shape's key is its own, wherever it goes: renumber the entries in place. Building the
  // index again allocated a node for every shape, a large part of a sort's time
  // (bench/HISTORY.md, "engine/core/shape_library.cpp: the index renumbered in place").
  for (auto& entry : index_) entry.second = map[entry.second];
  return map;
}

}  // namespace polydem
