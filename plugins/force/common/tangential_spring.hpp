#pragma once
// Cundall-Strack friction, shared by the force laws: a tangential spring xi stretched by the
// tangential slip, kept in the tangent line as the contact turns, its force capped by Coulomb.
//
//   xi  <- xi rotated into the tangent line (length kept),  xi += v_t dt
//   F_t  = -kt xi - ct v_t;   if |F_t| > mu F_n:  F_t scaled to mu F_n, xi = -(F_t + ct v_t) / kt
#include <cmath>

#include "core/types.hpp"

namespace polydem {

// Returns the tangential force on body j; updates `xi` when `update` (not during setup).
// Square roots only where they change something: the spring is turned only when it has left
// the tangent line (one root for the length ratio), and the cap is compared squared, so a
// sticking contact takes no root at all (three roots a contact were a quarter of a disc step).
inline Vec2 tangential_spring_force(Vec2& xi, const Vec2& normal, const Vec2& vt, double dt, double kt, double ct,
                                    double cap, bool update) {
  Vec2 spring = xi;
  const double along = spring.dot(normal);
  if (along != 0) {
    const double length2 = spring.squaredNorm();
    spring -= along * normal;
    const double projected2 = spring.squaredNorm();
    spring = projected2 > 0 ? Vec2(spring * std::sqrt(length2 / projected2)) : Vec2(0, 0);
  }
  if (update) spring += vt * dt;
  Vec2 ft = -kt * spring - ct * vt;
  const double magnitude2 = ft.squaredNorm();
  if (magnitude2 > cap * cap) {
    // Sliding: the force sits on the cap, and the spring is what would produce it.
    ft *= cap / std::sqrt(magnitude2);
    spring = kt > 0 ? Vec2(-(ft + ct * vt) / kt) : Vec2(0, 0);
  }
  if (update) xi = spring;
  return ft;
}

}  // namespace polydem
