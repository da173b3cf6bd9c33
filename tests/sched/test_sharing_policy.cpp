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
  EXPECT_DOUBLE_EQ(small.median(true), 1e-4);
  EXPECT_DOUBLE_EQ(small.median(false), 2e-4);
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
  EXPECT_DOUBLE_EQ(policy.median(true), 1e-4);
}

TEST(SharingPolicy, RetimesBothWaysEveryPeriodAndFollowsTheLoad) {
  // A system that grows: alone is faster at first, sharing from step 500 on. The periodic
  // windows (the preferred way, then the other) at the end of the first period find it.
  SharingPolicy policy;
  const auto grows = [](long s, bool alone) { return s < 500 ? (alone ? 1e-4 : 2e-4) : (alone ? 4e-3 : 2e-3); };
  const std::vector<bool> ways = drive(policy, 0, 2 * W + P + 50, grows);
  const long window = 2 * W + P - 2 * W;  // where the period's first timed window starts
  for (long s = 2 * W; s < window + W; ++s) EXPECT_TRUE(ways[s]) << "step " << s;  // alone, then timed alone
  for (long s = window + W; s < window + 2 * W; ++s) EXPECT_FALSE(ways[s]) << "step " << s;  // the other way
  for (long s = window + 2 * W; s < static_cast<long>(ways.size()); ++s) EXPECT_FALSE(ways[s]) << "step " << s;
  EXPECT_FALSE(policy.prefers_alone());
}

}  // namespace
}  // namespace polydem
