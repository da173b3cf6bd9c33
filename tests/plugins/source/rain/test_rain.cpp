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

}  // namespace
}  // namespace polydem
