// Results must not depend on the thread count (ARCHITECTURE.md section 3): the same case with
// 1, 2 and 4 threads ends in bit-identical states.
#include <gtest/gtest.h>

#include "io/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

// Enough discs that every parallel loop is cut into several blocks (bodies: 256 per block,
// pairs: 64 rows, contacts: 256), colliding and settling with friction in a box.
const char* const kCase = R"(
timestep 5e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.3 ylo 0 yhi 0.5
source fill_region xlo 0 xhi 0.3 ylo 0 yhi 0.3 count 900 radii 0.003,0.0045 fractions 0.6,0.4 seed 11
force hooke kn 1e6 restitution 0.4 friction 0.5
run 2500
)";

TEST(Determinism, SameStateHashForOneTwoAndFourThreads) {
  std::uint64_t reference = 0;
  for (unsigned threads : {1u, 2u, 4u}) {
    auto run = test::run_case(kCase, threads);
    std::size_t touching = 0;
    for (const Contact& c : run->world().contacts.records()) touching += c.touching;
    ASSERT_GT(touching, 300u) << "the case must have many contacts to mean anything";
    const std::uint64_t h = state_hash(run->world().bodies);
    if (threads == 1) reference = h;
    else EXPECT_EQ(h, reference) << threads << " threads";
  }
}

TEST(Determinism, StepsRunAloneOrSharedGiveTheSameState) {
  // `--share-passes auto`: 2 threads, each step shared or alone as the policy chooses; its
  // first windows time both ways, so both ran here. Same bits as one thread.
  auto serial = test::run_case(kCase, 1);
  auto adaptive = test::prepare_case(kCase, 2);
  adaptive->sim->adaptive_sharing = true;
  adaptive->sim->execute(adaptive->script, nullptr);
  EXPECT_GE(adaptive->sim->sharing().median(true), 0) << "some steps ran alone";
  EXPECT_GE(adaptive->sim->sharing().median(false), 0) << "some steps ran shared";
  EXPECT_EQ(state_hash(adaptive->world().bodies), state_hash(serial->world().bodies));
}

TEST(Determinism, DifferentSeedsGiveDifferentStates) {
  // Guards the test above against a hash that ignores the state.
  auto a = test::run_case(kCase, 2);
  std::string other = kCase;
  other.replace(other.find("seed 11"), 7, "seed 12");
  auto b = test::run_case(other, 2);
  EXPECT_NE(state_hash(a->world().bodies), state_hash(b->world().bodies));
}

}  // namespace
}  // namespace polydem
