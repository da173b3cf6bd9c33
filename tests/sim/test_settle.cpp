// `run N until settled` stops a pour once the heap is at rest, judged on the particles that
// touch other particles: a stray rolling away on the floor does not keep it going. Heptagons,
// as in the paper: discs without rolling resistance roll apart and never make a heap.
#include <gtest/gtest.h>

#include "support/case_run.hpp"

namespace polydem {
namespace {

// The time step is below the force law's stable estimate (4.07e-5 s for the lightest particle):
// at 5e-5 s one realization of this pour (reached by sorting the bodies at other steps) kept a
// particle rocking on the floor, its stiff contact pumping energy, and never settled.
const char* const kHeap = R"(timestep 4e-5
gravity 0 -9.81
boundary box xlo -0.5 xhi 0.5 ylo 0 yhi 1 side_walls no
boundary drain below -0.1
source point_source x 0 y 0.15 spread 0.005 rate 50 count 60 radii 0.005,0.007 shape roundish seed 1
force overlap_area modulus 1e7 damping 0.3 friction 0.5
run 400000 until settled tolerance 1e-5 hold 0.1
)";

TEST(Settle, APouredHeapStopsEarlyOnceAtRest) {
  auto run = test::run_case(kHeap);
  const Simulation& sim = *run->sim;
  ASSERT_TRUE(sim.settled_time().has_value()) << "no settle in 16 s of simulated time";
  EXPECT_LT(sim.steps_run(), 400000);
  EXPECT_GT(*sim.settled_time(), 1.2) << "cannot settle before the last particle is poured (1.18 s at the earliest)";
  EXPECT_LT(sim.heap_agitation(), 1e-5);
}

TEST(Settle, WithoutTheRuleTheRunGoesOn) {
  std::string text = kHeap;
  text.replace(text.find(" until settled tolerance 1e-5 hold 0.1"), std::string(" until settled tolerance 1e-5 hold 0.1").size(), "");
  text.replace(text.find("400000"), 6, "2000");
  auto run = test::run_case(text);
  EXPECT_EQ(run->sim->steps_run(), 2000);
  EXPECT_FALSE(run->sim->settled_time().has_value());
}

}  // namespace
}  // namespace polydem
