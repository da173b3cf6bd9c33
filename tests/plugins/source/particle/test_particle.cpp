// source particle: one body exactly as given, or a clear refusal where it would overlap.
#include <gtest/gtest.h>

#include <cmath>

#include "support/case_run.hpp"

namespace polydem {
namespace {

TEST(ParticleSource, PlacesOneBodyWithTheGivenState) {
  auto run = test::run_case(R"(source particle x 0.1 y 0.2 angle 0.3 vx 1 vy -2 omega 5 radius 0.01 density 1000 shape regular corners 5
source particle x 0.5 y 0.2 radius 0.02
)");
  const ParticleStore& b = run->world().bodies;
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.position[0], Vec2(0.1, 0.2));
  EXPECT_EQ(b.angle[0], 0.3);
  EXPECT_EQ(b.velocity[0], Vec2(1, -2));
  EXPECT_EQ(b.omega[0], 5);
  // A regular pentagon of circumradius R has area 5/2 R^2 sin(72 deg).
  EXPECT_NEAR(b.mass[0], 1000 * 2.5 * 1e-4 * std::sin(2 * M_PI / 5), 1e-15);
  EXPECT_NEAR(b.mass[1], 2500 * M_PI * 4e-4, 1e-14);  // a disc, the default density
}

TEST(ParticleSource, RefusesAnOverlap) {
  EXPECT_THROW(test::run_case("source particle x 0 y 0 radius 0.01\nsource particle x 0.015 y 0 radius 0.01\n"),
               std::exception);
}

}  // namespace
}  // namespace polydem
