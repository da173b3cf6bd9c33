// The posing sin_cos against libm: within one unit in the last place on the angles grains turn
// through, exact where the answer is exact, and libm itself beyond its range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/rng.hpp"
#include "core/sin_cos.hpp"

namespace polydem {
namespace {

// Units in the last place between two doubles of the same sign (the count of doubles between).
std::int64_t ulps(double x, double y) {
  if ((x < 0) != (y < 0)) return x == y ? 0 : INT64_MAX;
  std::int64_t a, b;
  std::memcpy(&a, &x, sizeof a);
  std::memcpy(&b, &y, sizeof b);
  return a > b ? a - b : b - a;
}

TEST(SinCos, WithinOneUlpOfLibm) {
  Rng rng(5);
  std::int64_t worst = 0;
  int differ = 0;
  const int samples = 1000000;
  for (int k = 0; k < samples; ++k) {
    // Most angles of a run are a few turns; some grains spin for a long time.
    const double range = k % 4 == 0 ? 1e4 : (k % 4 == 1 ? 100 : 7);
    const double x = rng.uniform(-range, range);
    double s, c;
    sin_cos(x, s, c);
    const std::int64_t e = std::max(ulps(s, std::sin(x)), ulps(c, std::cos(x)));
    ASSERT_LE(e, 1) << "x = " << x;
    worst = std::max(worst, e);
    differ += e > 0;
  }
  RecordProperty("differ_from_libm", std::to_string(differ) + " of " + std::to_string(samples));
}

TEST(SinCos, ExactAndSpecialAngles) {
  double s, c;
  sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sin_cos(-0.0, s, c);
  EXPECT_EQ(c, 1.0);
  // The doubles nearest the quarter turns: libm's answers to within 1e-25 (absolute; near a
  // zero the value is the tiny remainder of the reduction itself).
  for (int k = -8; k <= 8; ++k) {
    const double x = k * M_PI_2;
    sin_cos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 1e-25) << k;
    EXPECT_NEAR(c, std::cos(x), 1e-25) << k;
  }
  // Beyond the reduction's range: libm's own values.
  sin_cos(3e7, s, c);
  EXPECT_EQ(s, std::sin(3e7));
  EXPECT_EQ(c, std::cos(3e7));
  sin_cos(NAN, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace polydem
