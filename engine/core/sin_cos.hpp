#pragma once
// sin and cos of one angle at once, for posing every polygon's corners every step: libm's
// sincos, a call with the general argument reduction, was a sizeable part of a heptagon step
// (bench/HISTORY.md, "engine/geom/sin_cos.hpp: an inline sin_cos", its place then). This one
// is inline: it reduces by pi/2 in three 33-bit parts (exact products for |k| < 2^20, the
// remainder kept in two doubles), evaluates the classical minimax polynomials of fdlibm's
// kernels on [-pi/4, pi/4] and picks the quadrant by selects. Within one unit in the last place
// of libm (tests/core/test_sin_cos.cpp); angles beyond 1e5 rad, which no grain turns through,
// go to libm.
#include <cmath>

namespace polydem {

inline void sin_cos(double x, double& sine, double& cosine) {
  if (!(std::abs(x) < 1e5)) {
    sine = std::sin(x);
    cosine = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kHalfPi1 = 0x1.921fb544p+0, kHalfPi2 = 0x1.0b4611a6p-34, kHalfPi3 = 0x1.3198a2ep-69;
  const double k = std::nearbyint(x * kTwoOverPi);
  // x - k pi/2 = r + tail, |r| <= pi/4: the first product and difference are exact, the
  // rounding of the second is carried in the tail, as fdlibm's reduction does.
  const double r0 = x - k * kHalfPi1, p2 = k * kHalfPi2;
  const double y = r0 - p2;
  const double y_tail = ((r0 - y) - p2) - k * kHalfPi3;
  const double r = y + y_tail, tail = (y - r) + y_tail;
  const double z = r * r, w = z * z;
  // sin and cos of r + tail by the minimax polynomials, written as fdlibm's kernels write them.
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double ps = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double v = z * r;
  const double s = r - ((z * (0.5 * tail - v * ps) - tail) - v * S1);
  const double pc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double half = 0.5 * z, one_less = 1.0 - half;
  const double c = one_less + (((1.0 - one_less) - half) + (z * pc - r * tail));
  // Quadrant q = k mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s).
  const long q = static_cast<long>(k) & 3;
  const double sin_abs = (q & 1) ? c : s, cos_abs = (q & 1) ? s : c;
  sine = (q & 2) ? -sin_abs : sin_abs;
  cosine = ((q + 1) & 2) ? -cos_abs : cos_abs;
}

}  // namespace polydem
