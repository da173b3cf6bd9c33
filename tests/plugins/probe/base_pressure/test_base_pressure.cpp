// base_pressure against states whose answer is known: a single row of discs resting on the
// floor puts each disc's weight, m g, into the bin under it; a settled heap of heptagons puts
// its whole weight on the floor.
#include "probe/base_pressure/base_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/resting_row.hpp"

namespace polydem {
namespace {

TEST(BasePressure, ARowOfRestingDiscsGivesTheirWeightsBinByBin) {
  const std::string dir = test::temp_dir("pressure-row");
  auto run = test::resting_row("probe base_pressure bin 0.05 every 100 window 10", dir);
  const World& w = run->world();
  // Recompute the expectation from the bodies: each disc's weight in the bin under its centre.
  const double bin = 0.05;
  std::vector<double> expected(22, 0.0);  // the floor spans -0.05 .. 1.05
  double weight = 0;
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    if (w.bodies.fixed(i)) continue;
    const double m_g = w.bodies.mass[i] * 9.81;
    weight += m_g;
    // The floor's left end is at -0.05 (box thickness: 5% of the width).
    expected[static_cast<std::size_t>(std::floor((w.bodies.position[i].x() + 0.05) / bin))] += m_g / bin;
    ASSERT_LT(w.bodies.velocity[i].norm(), 1e-6) << "the row must be at rest";
  }
  run->sim->finish();
  std::ifstream in(dir + "/base_pressure.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,p,contacts");
  std::size_t k = 0;
  double total = 0;
  while (std::getline(in, line)) {
    const double x = std::stod(line.substr(0, line.find(',')));
    const double p = std::stod(line.substr(line.find(',') + 1));
    EXPECT_NEAR(x, -0.05 + (k + 0.5) * bin, 1e-12);
    ASSERT_LT(k, expected.size());
    EXPECT_NEAR(p, expected[k], 1e-6 * weight / bin) << "bin " << k;
    total += p * bin;
    ++k;
  }
  EXPECT_EQ(k, 22u);  // the floor spans -0.05 .. 1.05
  EXPECT_NEAR(total, weight, 1e-6 * weight);
}

}  // namespace
}  // namespace polydem
