// The per-step choice between sharing a step and running it alone (sched/sharing_policy.hpp):
// its schedule of timed windows, and that it keeps to the faster way, robustly, and notices
// when the other way becomes faster. Fed synthetic step times, so nothing here is timed.
#include "sched/sharing_policy.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

namespace polydem {
namespace {

constexpr long W = SharingPolicy::kWindow, P = SharingPolicy::kPeriod;

// Runs `steps` steps; `seconds(step, alone)` says how long each took. Returns the ways taken.
std::vector<bool> drive(SharingPolicy& policy, long first, long steps, const std::function<double(long, bool)>& seconds) {
  std::vector<bool> ways;
  for (long s = first; s < first + steps; ++s) {
    const bool alone = policy.alone();
    ways.push_back(alone);
    policy.record(seconds(s, alone));
  }
  return ways;
}

TEST(SharingPolicy, TimesEachWayThenKeepsToTheFaster) {
  SharingPolicy small, large;
  const auto small_times = [](long, bool alone) { return alone ? 1e-4 : 2e-4; };  // alone faster
  const auto large_times = [](long, bool alone) { return alone ? 4e-3 : 2e-3; };  // shared faster
  const std::vector<bool> a = drive(small, 0, 2 * W + 100, small_times);
  const std::vector<bool> b = drive(large, 0, 2 * W + 100, large_times);
  for (long s = 0; s < 2 * W + 100; ++s) {
    const bool expected_first = s >= W && s < 2 * W;  // shared window, then the alone window
    EXPECT_EQ(a[s], s < 2 * W ? expected_first : true) << "step " << s;
    EXPECT_EQ(b[s], s < 2 * W ? expected_first : false) << "step " << s;
  }
  EXPECT_TRUE(small.prefers_alone());
  EXPECT_FALSE(large.prefers_alone());
  EXPECT_DOUBLE_EQ(small.step_time(true), 1e-4);
  EXPECT_DOUBLE_EQ(small.step_time(false), 2e-4);
}

TEST(SharingPolicy, OneSlowStepOrTheFirstStepsOfAWindowDoNotDecide) {
  // Alone is faster, but one timed step alone took a second, and the settling steps at the
  // start of the alone window (caches refilling) were slow too: neither counts.
  SharingPolicy policy;
  drive(policy, 0, 2 * W, [](long s, bool alone) {
    if (alone && s == W + SharingPolicy::kSettle + 3) return 1.0;
    if (alone && s < W + SharingPolicy::kSettle) return 5e-4;
    return alone ? 1e-4 : 2e-4;
  });
  EXPECT_TRUE(policy.prefers_alone());
  EXPECT_DOUBLE_EQ(policy.step_time(true), 1e-4);
}

TEST(SharingPolicy, SharedStepsWithATailAreSlowerThoughTheirMedianIsNot) {
  // What 1000 discs did on two threads: most shared steps as fast as alone or a little faster,
  // but one in four much slower (a late wake-up). The run gets the mean, so alone is faster:
  // shared (9 x 0.9 + 2 x 2.0) / 11 = 1.1 (its 12 timed steps, the slowest left out), alone
  // 1.0, while the medians would have been 0.9 and 1.0.
  SharingPolicy policy;
  drive(policy, 0, 2 * W, [](long s, bool alone) {
    if (alone) return 1e-4;
    return (s - SharingPolicy::kSettle) % 4 == 3 ? 2e-4 : 0.9e-4;
  });
  EXPECT_TRUE(policy.prefers_alone());
  EXPECT_NEAR(policy.step_time(false), 1.1e-4, 1e-12);
  EXPECT_DOUBLE_EQ(policy.step_time(true), 1e-4);
}

// The steps where the documented schedule (sharing_policy.hpp) times the other way, for a choice
// that never changes: periods of 256, 256, then 4096 steps from step 32 on, each ending with a
// window the preferred way and then one the other way.
const std::vector<long> kOtherWindows{272, 528, 4624, 8720, 12816};

TEST(SharingPolicy, RetimesAfterTwoShortPeriodsThenEvery4096Steps) {
  SharingPolicy policy;
  const std::vector<bool> ways = drive(policy, 0, 12900, [](long, bool alone) { return alone ? 4e-3 : 2e-3; });
  std::vector<long> other;
  for (long s = 2 * W; s < static_cast<long>(ways.size()); ++s)
    if (ways[s] && !ways[s - 1]) other.push_back(s);
  EXPECT_EQ(other, kOtherWindows);
  for (long start : kOtherWindows)
    for (long s = start; s < start + W && s < static_cast<long>(ways.size()); ++s) EXPECT_TRUE(ways[s]) << "step " << s;
  EXPECT_EQ(policy.period(), P);
  EXPECT_EQ(policy.alone_steps(), W * static_cast<long>(1 + kOtherWindows.size()));
}

TEST(SharingPolicy, AFirstChoiceSpoiledByABurstOfOtherWorkLastsOnePeriod) {
  // Sharing is faster, but something else ran on the machine while the shared window was
  // timed (its first 16 steps), so the first choice is to run alone. The first period's timing
  // finds sharing faster, 256 steps later, and the short periods start again.
  SharingPolicy policy;
  const long F = SharingPolicy::kShortPeriod;
  const std::vector<bool> ways =
      drive(policy, 0, 2 * W + 2 * P, [](long s, bool alone) { return s < W ? 1e-2 : (alone ? 4e-3 : 2e-3); });
  const long changed = 2 * W + F;  // the first step after the spoiled period
  for (long s = 2 * W; s < changed - W; ++s) EXPECT_TRUE(ways[s]) << "step " << s;  // alone (and timed so)
  for (long s = changed - W; s < changed + F - W; ++s) EXPECT_FALSE(ways[s]) << "step " << s;  // shared
  for (long s = changed + F - W; s < changed + F; ++s) EXPECT_TRUE(ways[s]) << "step " << s;  // alone, timed
  EXPECT_FALSE(policy.prefers_alone());
  // Steps alone: the first window, the spoiled period but its last window, and a window per
  // timing since the change, at the ends of periods of 256, 256 and 4096 steps (the next would
  // end at step 8992, after the run's 8224).
  std::vector<long> timings;
  for (long s = changed + 1; s < static_cast<long>(ways.size()); ++s)
    if (ways[s] && !ways[s - 1]) timings.push_back(s);
  EXPECT_EQ(timings, (std::vector<long>{528, 784, 4880}));
  EXPECT_EQ(policy.alone_steps(), W + (F - W) + W * static_cast<long>(timings.size()));
}

TEST(SharingPolicy, FollowsTheLoadAndStartsTheShortPeriodsAgainOnAChange) {
  // A system that grows: alone is faster at first, sharing from step 500 on. The second short
  // period's windows (alone, the preferred way, then shared) end at step 544 and find it.
  SharingPolicy policy;
  const auto grows = [](long s, bool alone) { return s < 500 ? (alone ? 1e-4 : 2e-4) : (alone ? 4e-3 : 2e-3); };
  const std::vector<bool> ways = drive(policy, 0, 2000, grows);
  for (long s = 2 * W; s < 528; ++s) {
    const bool shared_window = s >= 272 && s < 288;  // the first period's timing of the other way
    EXPECT_EQ(ways[s], !shared_window) << "step " << s;
  }
  for (long s = 528; s < 544; ++s) EXPECT_FALSE(ways[s]) << "step " << s;  // shared, timed: faster now
  // Shared from then on, but for the timings of alone at the ends of two short periods.
  for (long s = 544; s < 2000; ++s) {
    const bool timed_alone = (s >= 784 && s < 800) || (s >= 1040 && s < 1056);
    EXPECT_EQ(ways[s], timed_alone) << "step " << s;
  }
  EXPECT_FALSE(policy.prefers_alone());
  EXPECT_EQ(policy.period(), P);
}

}  // namespace
}  // namespace polydem
