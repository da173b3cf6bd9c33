// `run N until settled` stops a pour once the heap is at rest, judged on the particles that
// touch other particles: a stray rolling away on the floor does not keep it going. Heptagons,
// as in the paper: discs without rolling resistance roll apart and never make a heap.
#include <gtest/gtest.h>

#include "support/case_run.hpp"
#include "support/sample_cases.hpp"

namespace polydem {
namespace {

const std::string kHeap = test::kPointPourHeap + "run 400000 until settled tolerance 1e-5 hold 0.1\n";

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
