#pragma once
// Progress of a long run: on a terminal a bar with steps per second and ETA, redrawn a few times
// per second; otherwise (a log file, CI) one line every few seconds.
#include <chrono>
#include <cstdio>
#include <string>

#include "sim/simulation.hpp"

namespace polydem {

// Installs handlers for SIGINT and SIGTERM that only raise a flag: the run stops after the step
// it is in, writes everything, and exits with kExitInterrupted. A second signal kills at once.
void watch_stop_signals();
int stop_signal();  // the signal received, 0 if none
inline constexpr int kExitInterrupted = 3;

class ProgressMonitor final : public RunMonitor {
 public:
  // `label`, when given, says what is running: "polydem: <label>: step ..." ("bench warm-up").
  explicit ProgressMonitor(bool quiet, std::string label = "");
  void step_done(const World& world, long long done, long long total) override;
  // True once SIGINT or SIGTERM has arrived (see watch_stop_signals).
  bool stop_requested() const override;
  void end();  // finishes the bar's line

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, terminal_;
  std::string label_;  // "" or "<label>: "
  bool drawn_ = false;
  Clock::time_point start_, last_;
  long long last_done_ = 0;
  double rate_ = 0;  // steps/s, smoothed
};

}  // namespace polydem
