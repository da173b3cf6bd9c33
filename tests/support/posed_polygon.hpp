#pragma once
// A convex polygon placed in the world frame, for geometry tests that call the kernels directly.
#include <cmath>
#include <vector>

#include "geom/polygon_distance.hpp"

namespace polydem::test {

struct Posed {
  std::vector<Vec2> corners;
  PolygonView view() const { return {corners.data(), static_cast<int>(corners.size())}; }
};

// The n corners of a regular polygon on a circle of `circumradius` about `centre`, the first at
// angle `phase`, counter-clockwise.
inline std::vector<Vec2> regular_polygon(int n, double circumradius, Vec2 centre = {0, 0}, double phase = 0) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    p.push_back(centre + circumradius * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

// Body-frame corners turned by `angle` and moved to `at`.
inline Posed place(const std::vector<Vec2>& local, const Vec2& at, double angle) {
  Posed p;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Vec2& v : local) p.corners.push_back(at + rotate(v, c, s));
  return p;
}

}  // namespace polydem::test
