#pragma once
// Cundall-Strack friction, shared by the force laws: a tangential spring xi stretched by the
// tangential slip, its force capped by Coulomb. In the plane the tangent line is one direction,
// t = perp(n), so the spring is one signed length along it:
//
//   xi  += v_t dt                                        v_t = v_rel . t
//   F_t  = -kt xi - ct v_t;   if |F_t| > mu F_n:  F_t = sign(F_t) mu F_n,  xi = -(F_t + ct v_t) / kt
//
// Why a number and not a vector: a vector spring has to be turned into each step's tangent line,
// which cost a root and a division on every touching contact (discs ran markedly faster
// without them: bench/HISTORY.md, "plugins/force/common/tangential_spring.hpp: the spring as
// one number"). The number turns with t for free, and keeps its length exactly, which the
// turned vector kept only up to rounding. It is the vector model turned by the angle the normal
// turned: the two differ only when the normal turns by more than a quarter turn in one step,
// where the vector's projection flipped the spring and the number keeps it.
#include <cmath>

#include "core/types.hpp"

namespace polydem {

// The tangent that goes with a contact normal: the spring and the tangential force are along it.
inline Vec2 contact_tangent(const Vec2& normal) { return perp(normal); }

// Returns the tangential force on body j along contact_tangent(normal), given the relative
// velocity's component `vt` along it; updates `xi` when `update` (not during setup).
inline double tangential_spring_force(double& xi, double vt, double dt, double kt, double ct, double cap,
                                      bool update) {
  double spring = xi;
  if (update) spring += vt * dt;
  double ft = -kt * spring - ct * vt;
  if (std::abs(ft) > cap) {
    // Sliding: the force sits on the cap, and the spring is what would produce it.
    ft = std::copysign(cap, ft);
    spring = kt > 0 ? -(ft + ct * vt) / kt : 0.0;
  }
  if (update) xi = spring;
  return ft;
}

}  // namespace polydem
