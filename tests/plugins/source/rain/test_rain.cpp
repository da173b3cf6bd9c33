// rain puts its particles in layers across the band, `per_layer` every `period`.
#include <gtest/gtest.h>

#include "support/case_run.hpp"

namespace polydem {
namespace {

TEST(Rain, LayersAcrossTheBand) {
  auto run = test::run_case(R"(timestep 1e-4
gravity 0 -9.81
source rain xlo 0 xhi 1 y 2 count 50 per_layer 10 period 0.1 radii 0.01 seed 2
run 2500
)");
  const ParticleStore& b = run->world().bodies;
  EXPECT_EQ(b.mobile_count(), 30u);  // layers at 0, 0.1, 0.2 by t = 0.25 s
  double lo = 1, hi = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double layer = std::floor(b.pour_time[i] / 0.1 + 1e-9);
    EXPECT_EQ(static_cast<long long>(layer), b.id[i] / 10);
    lo = std::min(lo, b.position[i].x());
    hi = std::max(hi, b.position[i].x());
  }
  EXPECT_LT(lo, 0.2);  // spread over the band, not bunched
  EXPECT_GT(hi, 0.8);
}

// taper triangle: layer k of K falls within half the band's width times sqrt(1 - k/K) of its
// centre, at the same times as an untapered rain.
TEST(Rain, TriangleTaperNarrowsTheBandAsTheSquareRootOfWhatIsLeft) {
  auto run = test::run_case(R"(timestep 1e-4
gravity 0 -9.81
source rain xlo -0.5 xhi 0.5 y 2 count 100 per_layer 10 period 0.1 radii 0.005 seed 2 taper triangle
run 11000
)");
  const ParticleStore& b = run->world().bodies;
  ASSERT_EQ(b.mobile_count(), 100u);
  std::vector<double> widest(10, 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const long long layer = b.id[i] / 10;
    EXPECT_EQ(static_cast<long long>(std::floor(b.pour_time[i] / 0.1 + 1e-9)), layer);
    const double half = std::max(0.5 * std::sqrt(1 - layer / 10.0), 0.005);
    EXPECT_LE(std::abs(b.position[i].x()), half - 0.005 + 1e-12) << "particle " << b.id[i] << " of layer " << layer;
    widest[layer] = std::max(widest[layer], std::abs(b.position[i].x()));
  }
  EXPECT_GT(widest[0], 0.3);  // the first layer spreads over the band, the last stays near the centre
  EXPECT_LT(widest[9], 0.5 * std::sqrt(0.1));
}

}  // namespace
}  // namespace polydem
