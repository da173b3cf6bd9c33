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

inline Vec2 rotate(const Vec2& v, double cos_a, double sin_a) {
  return Vec2(cos_a * v.x() - sin_a * v.y(), sin_a * v.x() + cos_a * v.y());
}

}  // namespace polydem
