#pragma once
// Whether the next step runs shared among the threads or on the calling thread alone, decided
// from the steps' measured wall times. Sharing a pass costs a wake-up (tens of microseconds on
// a virtual machine) and moves cache lines between the cores; a small system's step, a few
// short passes, does not earn that back and runs slower on two threads than on one
// (bench/HISTORY.md, "engine/sched/sharing_policy.hpp: small systems run alone"). Per step,
// not per pass, because what sharing costs lands partly in the passes after it (a body moved
// on one core is read on the other).
//
//   steps:   0..15 shared | 16..31 alone | then the faster way; at the end of each period after
//            that, the faster way is timed for a window and the other way for the next, and the
//            faster is kept. The periods are 256 steps long for the first two timings after the
//            choice is made or changed, 4096 after that: 256, 256, 4096, 4096, ...
//
// Why the short periods first: a program that starts beside the run while the first windows
// are timed makes sharing look slower, and with a long first period that wrong choice held for
// a whole benchmark (bench/HISTORY.md, "engine/sched/sharing_policy.hpp: two short periods
// first"). With them a wrong first choice lasts 256 steps, unless what slowed it lasts too.
// Two short periods, not more, so that they are over by step
// 544, within `polydem bench`'s 1000 warm-up steps: its timed steps are timed as before. Once
// the periods are long, 16 steps in 4096 run the slower way (0.4%); a heap poured at one particle
// per hundred steps has grown by some 40 particles between two timings.
//
// Each window's first kSettle steps are not counted (caches refilling after the switch); the
// rest give a mean without their slowest step, which one slow step (an output written, the
// host taking the core) does not move. A mean, not a median: what a run gets is the mean, and
// shared steps have a tail that a median does not see, so the medians of the two ways can
// nearly tie while one way is much the slower run (bench/HISTORY.md,
// "engine/sched/sharing_policy.hpp: a mean, not a median"). Which way a step runs never
// changes what it computes (task_system.hpp).
#include <algorithm>
#include <array>

namespace polydem {

class SharingPolicy {
 public:
  static constexpr long kWindow = 16, kSettle = 4, kShortPeriod = 256, kShortPeriods = 2, kPeriod = 4096;

  // For the step about to run.
  bool alone() const { return where(step_).alone; }
  // That step's wall time (seconds).
  void record(double seconds) {
    const Place p = where(step_++);
    alone_steps_ += p.alone;
    if (p.offset < kSettle || p.offset >= kWindow) return;
    samples_[p.offset - kSettle] = seconds;
    if (p.offset + 1 < kWindow) return;
    // Summed without the slowest, not summed and then less it: a slow second would swallow
    // the others' digits.
    const auto slowest = std::max_element(samples_.begin(), samples_.end());
    double sum = 0;
    for (auto t = samples_.begin(); t != samples_.end(); ++t)
      if (t != slowest) sum += *t;
    step_time_[p.alone] = sum / static_cast<double>(samples_.size() - 1);
    if (!p.decides) return;
    const bool alone_faster = step_time_[1] < step_time_[0];
    // The first decision, or a change of mind, starts the short periods again.
    const bool first = step_ == 2 * kWindow;
    confirmed_ = first || alone_faster != prefer_alone_ ? 0 : confirmed_ + 1;
    prefer_alone_ = alone_faster;
    period_start_ = step_;
  }
  bool prefers_alone() const { return prefer_alone_; }
  // The mean step time (without the slowest step) of the last windows, shared and alone
  // (< 0: not timed yet).
  double step_time(bool alone) const { return step_time_[alone]; }
  // The length of the period running now (0 before the first decision).
  long period() const { return step_ < 2 * kWindow ? 0 : confirmed_ < kShortPeriods ? kShortPeriod : kPeriod; }
  // Steps recorded, and how many of them ran alone (for the run's report).
  long steps() const { return step_; }
  long alone_steps() const { return alone_steps_; }

 private:
  struct Place {
    bool alone;
    long offset;   // in a timed window; kWindow when the step is not timed
    bool decides;  // the last step of the window after which the faster way is chosen
  };
  Place where(long step) const {
    if (step < 2 * kWindow) {
      const long offset = step % kWindow;
      return {step >= kWindow, offset, step == 2 * kWindow - 1};
    }
    const long q = step - period_start_;  // within the period, which ends with its two windows
    const long period = this->period();
    if (q < period - 2 * kWindow) return {prefer_alone_, kWindow, false};
    if (q < period - kWindow) return {prefer_alone_, q - (period - 2 * kWindow), false};
    const long offset = q - (period - kWindow);
    return {!prefer_alone_, offset, offset == kWindow - 1};
  }

  long step_ = 0, alone_steps_ = 0;
  long period_start_ = 0;  // the first step of the period after the last decision
  long confirmed_ = 0;     // timings since the choice was made or last changed (the period's length)
  bool prefer_alone_ = false;
  double step_time_[2] = {-1, -1};
  std::array<double, kWindow - kSettle> samples_{};
};

}  // namespace polydem
