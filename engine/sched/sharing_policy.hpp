#pragma once
// Whether the next step runs shared among the threads or on the calling thread alone, decided
// from the steps' measured wall times. Sharing a pass costs a wake-up (~25 microseconds on a
// 2-vCPU virtual machine) and moves cache lines between the cores; a small system's step
// (1000 discs: a few passes of tens of microseconds) does not earn that back, and ran slower
// on two threads than on one. Per step, not per pass, because what sharing costs lands partly
// in the passes after it (a body moved on one core is read on the other).
//
//   steps:   0..15 shared | 16..31 alone | then the faster way; every kPeriod steps the faster
//            way is timed for a window and the other way for the next, and the faster is kept
//
// So 16 steps in 4096 run the slower way (0.4%); a heap poured at one particle per hundred
// steps has grown by some 40 particles between two timings.
//
// Each window's first kSettle steps are not counted (caches refilling after the switch); the
// rest give a median, which one slow step (an output written, the host taking the core) does
// not move. Which way a step runs never changes what it computes (task_system.hpp).
#include <algorithm>
#include <array>

namespace polydem {

class SharingPolicy {
 public:
  static constexpr long kWindow = 16, kSettle = 4, kPeriod = 4096;

  // For the step about to run.
  bool alone() const { return where(step_).alone; }
  // That step's wall time (seconds).
  void record(double seconds) {
    const Place p = where(step_++);
    alone_steps_ += p.alone;
    if (p.offset < kSettle || p.offset >= kWindow) return;
    samples_[p.offset - kSettle] = seconds;
    if (p.offset + 1 < kWindow) return;
    auto mid = samples_.begin() + samples_.size() / 2;
    std::nth_element(samples_.begin(), mid, samples_.end());
    median_[p.alone] = *mid;
    if (p.decides) prefer_alone_ = median_[1] < median_[0];
  }
  bool prefers_alone() const { return prefer_alone_; }
  // The medians of the last windows, shared and alone (< 0: not timed yet).
  double median(bool alone) const { return median_[alone]; }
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
    const long q = (step - 2 * kWindow) % kPeriod;
    if (q < kPeriod - 2 * kWindow) return {prefer_alone_, kWindow, false};
    if (q < kPeriod - kWindow) return {prefer_alone_, q - (kPeriod - 2 * kWindow), false};
    const long offset = q - (kPeriod - kWindow);
    return {!prefer_alone_, offset, offset == kWindow - 1};
  }

  long step_ = 0, alone_steps_ = 0;
  bool prefer_alone_ = false;
  double median_[2] = {-1, -1};
  std::array<double, kWindow - kSettle> samples_{};
};

}  // namespace polydem
