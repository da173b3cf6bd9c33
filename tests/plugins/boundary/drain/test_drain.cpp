// drain removes what falls off the floor, counts it, and leaves the rest of the state whole
// (contacts renumbered, the broadphase rebuilt).
#include <gtest/gtest.h>

#include <set>

#include "support/case_run.hpp"

namespace polydem {
namespace {

TEST(Drain, RemovesWhatFallsOffTheFloorAndCountsIt) {
  // A short floor under a wide fill: the particles beyond its ends fall past the drain.
  auto run = test::run_case(R"(timestep 5e-5
gravity 0 -9.81
boundary box xlo 0.4 xhi 0.6 ylo 0 yhi 1 side_walls no
boundary drain below -0.1
source fill_region xlo 0 xhi 1 ylo 0.05 yhi 0.15 count 60 radii 0.008 seed 9
source point_source x 0.5 y 0.3 rate 50 count 10 start 0.25 vy -1 radii 0.008 seed 10
broadphase sweep_and_prune
run 10000
)");
  const World& w = run->world();
  EXPECT_GT(w.removed_particles, 30u);
  EXPECT_EQ(w.bodies.mobile_count() + w.removed_particles, 70u);  // 60 placed, 10 poured after removals began
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    if (w.bodies.fixed(i)) continue;
    EXPECT_GE(w.bodies.position[i].y(), -0.1);
    EXPECT_GT(w.bodies.position[i].x(), 0.35) << "only particles over the floor remain";
    EXPECT_LT(w.bodies.position[i].x(), 0.65);
  }
  // Ids stay unique: removed particles' ids are not handed out again.
  std::set<std::int64_t> ids(w.bodies.id.begin(), w.bodies.id.end());
  EXPECT_EQ(ids.size(), w.bodies.size());
  for (const Contact& c : w.contacts.records()) {
    ASSERT_LT(c.i, w.bodies.size());
    ASSERT_LT(c.j, w.bodies.size());
  }
}

}  // namespace
}  // namespace polydem
