#include "shape_generator.hpp"

#include <cmath>

namespace polydem {

std::vector<Vec2> regular_polygon_corners(int n, double radius, double phase) {
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return out;
}

std::vector<Vec2> roundish_polygon_corners(int n, double radius, double aspect, double jitter, Rng& rng) {
  const double sector = 2 * M_PI / n;
  const double turn = rng.uniform(0, 2 * M_PI);
  const double c = std::cos(turn), s = std::sin(turn);
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = sector * (k + 0.5 * jitter * rng.uniform(-1, 1));
    out.push_back(rotate(Vec2(radius * std::cos(a), aspect * radius * std::sin(a)), c, s));
  }
  return out;
}

}  // namespace polydem
