#pragma once
// Wall-clock seconds spent in each part of the step, like LAMMPS's end-of-run breakdown.
#include <array>
#include <chrono>

namespace polydem {

enum class StagePart { Predict, Sources, Broadphase, Narrowphase, Force, Sum, Correct, Observe };
inline constexpr std::size_t kStageParts = 8;
inline constexpr const char* kStagePartNames[kStageParts] = {
    "predict", "sources", "broadphase", "narrowphase", "force", "sum", "correct", "observe"};

class StageTimers {
 public:
  using Clock = std::chrono::steady_clock;
  // Charges the time since the last lap (or start) to `part`.
  void start() { last_ = Clock::now(); }
  void lap(StagePart part) {
    const auto now = Clock::now();
    seconds_[static_cast<std::size_t>(part)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  double seconds(std::size_t part) const { return seconds_[part]; }
  void add(std::size_t part, double seconds) { seconds_[part] += seconds; }
  double total() const {
    double t = 0;
    for (double s : seconds_) t += s;
    return t;
  }

 private:
  std::array<double, kStageParts> seconds_{};
  Clock::time_point last_ = Clock::now();
};

}  // namespace polydem
