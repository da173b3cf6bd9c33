#pragma once
// Small vocabulary shared by every part of the engine: 2D vectors and their products.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace polydem {

using Vec2 = Eigen::Vector2d;

// The z component of the 3D cross product of two in-plane vectors (a torque, an oriented area).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// omega (about z) cross r, the velocity of a point at arm r on a body spinning at omega.
inline Vec2 cross(double omega, const Vec2& r) { return Vec2(-omega * r.y(), omega * r.x()); }

// The vector turned a quarter turn counter-clockwise.
inline Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }

// Where the boundaries of two overlapping convex polygons a and b cross, as edge indices (edge k
// runs from corner k to corner k + 1): a's boundary enters b where a's edge a_in crosses b's edge
// b_in, and leaves where a_out crosses b_out. kUnknown when not known. Kept in a contact record
// as the overlap's warm start (geom/crossing_overlap.hpp), as closest features are the distance's.
struct CrossingEdges {
  static constexpr std::uint8_t kUnknown = 0xFF;
  std::uint8_t a_in = kUnknown, b_in = kUnknown, a_out = kUnknown, b_out = kUnknown;
};

// v turned by the angle whose cosine and sine are given: v.x times the first column of the
// rotation plus v.y times the second, which is two packed products and a packed sum (the rows
// written out took shuffles and a blend besides). The same bits as the rows: c x + (-s) y is
// c x - s y, since a negation and adding a negated number are exact.
inline Vec2 rotate(const Vec2& v, double cos_a, double sin_a) {
  return v.x() * Vec2(cos_a, sin_a) + v.y() * Vec2(-sin_a, cos_a);
}

}  // namespace polydem
