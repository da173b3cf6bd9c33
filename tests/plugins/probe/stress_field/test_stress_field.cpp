// stress_field against a state whose stress is known: a row of discs resting on the floor
// carries, in each disc, s = l m g in the vertical-vertical component and nothing else, l the
// branch from the centre to the contact point (the middle of the overlap, R - delta / 2), so
// the cells' sigma_yy times their area add up to the sum of l m g and sigma_xx, sigma_xy vanish.
#include "probe/stress_field/stress_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/resting_row.hpp"

namespace polydem {
namespace {

TEST(StressField, RestingRowCarriesItsWeightAsVerticalStress) {
  const std::string dir = test::temp_dir("stress-row");
  auto run = test::resting_row("probe stress_field cell 0.1 every 100 window 10", dir);
  run->sim->finish();
  const World& w = run->world();
  double expected = 0;
  for (std::size_t i = 0; i < w.bodies.size(); ++i)
    // The floor's top is y = 0, the disc's bottom y - R, the contact point halfway: (y - R) / 2.
    if (!w.bodies.fixed(i)) expected += (w.bodies.position[i].y() - 0.5 * (w.bodies.position[i].y() - 0.01)) *
                                        w.bodies.mass[i] * 9.81;
  std::ifstream in(dir + "/stress.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,sxx,sxy,syy,s1,s2,angle,particles");
  double total = 0, particles = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> v;
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 9u);
    total += v[4] * 0.1 * 0.1;
    particles += v[8];
    EXPECT_NEAR(v[2], 0.0, 1e-6 * expected);  // no horizontal stress in a resting row
    EXPECT_NEAR(v[3], 0.0, 1e-6 * expected);
    if (v[8] > 0) {
      EXPECT_NEAR(v[5], v[4], 1e-6 * expected);   // s1 = syy
      EXPECT_NEAR(std::abs(v[7]), 90.0, 1e-3);    // the major axis is vertical
    }
  }
  EXPECT_NEAR(particles, 30.0, 1e-12);
  EXPECT_NEAR(total, expected, 1e-6 * expected);
}

}  // namespace
}  // namespace polydem
