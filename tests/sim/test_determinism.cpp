// Results must not depend on the thread count (ARCHITECTURE.md section 3): the same case with
// 1, 2 and 4 threads ends in bit-identical states.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "sim/run_report.hpp"
#include "support/case_run.hpp"
#include "support/sample_cases.hpp"
#include "support/shell.hpp"

namespace polydem {
namespace {

const std::string kCase = test::kDiscBox + "run 2500\n";

TEST(Determinism, SameStateHashForOneTwoAndFourThreads) {
  std::uint64_t reference = 0;
  for (unsigned threads : {1u, 2u, 4u}) {
    auto run = test::run_case(kCase, threads);
    std::size_t touching = 0;
    for (const Contact& c : run->world().contacts.records()) touching += c.touching;
    ASSERT_GT(touching, 300u) << "the case must have many contacts to mean anything";
    EXPECT_EQ(run->sim->sorts(), 3) << "sorted at steps 0, 1000 and 2000 (sort every 1000, the default)";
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
  EXPECT_GE(adaptive->sim->sharing().step_time(true), 0) << "some steps ran alone";
  EXPECT_GE(adaptive->sim->sharing().step_time(false), 0) << "some steps ran shared";
  EXPECT_EQ(state_hash(adaptive->world().bodies), state_hash(serial->world().bodies));
}

// A step's last pass fused with the next step's first (Simulation::fuse_steps) runs the same
// kernels on the same bodies: the same bits as steps run pass by pass, and the same files from
// the observers, whose frames fall between unfused steps. Polygons poured into a box exercise
// the Gear corrector, the sweep told of poses, the source inserting between steps (which
// re-poses the new layout) and a thermo output every 37 steps.
const std::string kPolygonPour = test::kHeptagonPour + "output thermo every 37\nrun 3000\n";

TEST(Determinism, StepsFusedOrPassByPassGiveTheSameState) {
  for (const std::string& text : {kCase, kPolygonPour}) {
    const std::string plain_dir = test::temp_dir("unfused");
    auto plain = test::prepare_case(text, 1, plain_dir);
    plain->sim->fuse_steps = false;
    plain->sim->execute(plain->script, nullptr);
    ASSERT_EQ(plain->sim->fused_steps(), 0);
    for (unsigned threads : {1u, 2u}) {
      const std::string fused_dir = test::temp_dir("fused");
      auto fused = test::prepare_case(text, threads, fused_dir);
      fused->sim->execute(fused->script, nullptr);
      const long long steps = fused->sim->steps_run();
      // Every step but the run's last, each hundredth (the state check) and the thermo's.
      EXPECT_GT(fused->sim->fused_steps(), steps * 9 / 10) << threads << " threads";
      EXPECT_LT(fused->sim->fused_steps(), steps);
      EXPECT_GT(fused->world().bodies.mobile_count(), 41u);  // the point source poured too
      EXPECT_EQ(state_hash(fused->world().bodies), state_hash(plain->world().bodies)) << threads << " threads";
      EXPECT_EQ(fused->world().contacts.size(), plain->world().contacts.size());
      if (text == kPolygonPour) {
        const std::string a = test::slurp(plain_dir + "/thermo.csv"), b = test::slurp(fused_dir + "/thermo.csv");
        EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 3000 / 37);
        EXPECT_EQ(a, b) << threads << " threads";
      }
    }
  }
}

// A thread pool whose first block of a job of one block per worker (the one-pass step's
// segments) starts 200 microseconds late, so that a helper gets to its segment before the first
// segment's records are done and must set blocks aside. Without the head start, a helper that
// found no core (another test beside it, another tenant of the host) left the caller to walk
// every segment itself for a whole run: none set aside. Timing only: the blocks are the pool's.
class HeadStartTasks final : public TaskSystem {
 public:
  explicit HeadStartTasks(unsigned threads) : pool_(threads) {}
  unsigned workers() const override { return pool_.workers(); }
  void set_alone(bool alone) override { pool_.set_alone(alone); }
  void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) override {
    if (grain != 1 || n > pool_.workers()) return pool_.parallel_for(n, grain, fn);
    pool_.parallel_for(n, 1, [&](std::size_t begin, std::size_t end, unsigned worker) {
      if (begin == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
      fn(begin, end, worker);
    });
  }

 private:
  ThreadPoolTaskSystem pool_;
};

// A step whose pair set did not change runs in one pass (Simulation::one_pass_per_step): each
// thread walks its segment of the bodies, block by block, measuring, loading, summing and
// correcting, and sets aside the blocks whose contacts an earlier segment holds. Same kernels,
// same order per body: the same bits as two passes a step, on 1, 2 and 3 threads (3 segments
// of the 904 discs and walls: a block may need records of two earlier segments), with the steps
// fused and not. Unsorted: the discs are stored in the random order they were placed in, so a
// block's contacts lie anywhere in earlier segments and blocks are set aside on every run. In
// rows (`sort every`), they lie in the earlier segment's last row, which it measures first: on
// some runs no block had to wait.
TEST(Determinism, StepsInOnePassOrTwoGiveTheSameState) {
  const std::string unsorted_pour = test::kHeptagonPour + "sort every 0\noutput thermo every 37\nrun 3000\n";
  for (const std::string& text : {test::kDiscBox + "sort every 0\nrun 2500\n", unsorted_pour}) {
    const std::string plain_dir = test::temp_dir("two_passes");
    auto plain = test::prepare_case(text, 1, plain_dir);
    plain->sim->one_pass_per_step = false;
    plain->sim->fuse_steps = false;
    plain->sim->execute(plain->script, nullptr);
    ASSERT_EQ(plain->sim->one_pass_steps(), 0);
    // Fused on 1, 2 and 3 threads; not fused on 2 (a run under ThreadSanitizer takes minutes).
    for (const auto& [fuse, threads] : {std::pair{true, 1u}, {true, 2u}, {true, 3u}, {false, 2u}}) {
      const std::string dir = test::temp_dir("one_pass");
      auto one = threads > 1 ? test::prepare_case_on(std::make_unique<HeadStartTasks>(threads), text, dir)
                             : test::prepare_case(text, threads, dir);
      one->sim->fuse_steps = fuse;
      one->sim->execute(one->script, nullptr);
      const long long steps = one->sim->steps_run();
      const std::string what = std::to_string(threads) + " threads" + (fuse ? ", fused" : "");
      // Steps on which the pair set changed (a box left its skin, a particle came) took two passes.
      EXPECT_GT(one->sim->one_pass_steps(), steps / 3) << what;
      EXPECT_LT(one->sim->one_pass_steps(), steps) << what;
      if (threads > 1) {
        EXPECT_GT(one->sim->ordered_pass().deferred_blocks(), 0u) << what;
      }
      EXPECT_EQ(state_hash(one->world().bodies), state_hash(plain->world().bodies)) << what;
      EXPECT_EQ(one->world().contacts.size(), plain->world().contacts.size()) << what;
      if (text == unsorted_pour) {
        EXPECT_EQ(test::slurp(plain_dir + "/thermo.csv"), test::slurp(dir + "/thermo.csv")) << what;
      }
    }
  }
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
