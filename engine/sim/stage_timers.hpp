#pragma once
// Wall-clock seconds spent in each part of the step, like LAMMPS's end-of-run breakdown, and
// for each part what its parallel_for calls cost (ParallelAccount): the serial time is the
// part's time outside them. From these the run's table predicts the speedup (Amdahl).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

#include "../sched/task_system.hpp"

namespace polydem {

enum class StagePart { Predict, Sources, Broadphase, Narrowphase, Force, Sum, Correct, Observe };
inline constexpr std::size_t kStageParts = 8;
inline constexpr const char* kStagePartNames[kStageParts] = {
    "predict", "sources", "broadphase", "narrowphase", "force", "sum", "correct", "observe"};

// What the blocks of a pass that runs several parts fused measured of each, per worker (a
// cache line each, so that two workers never write one line), in ticks: only their ratios are
// used, to share the pass's time among its parts.
struct alignas(64) PassClock {
  static constexpr std::size_t kParts = 8;
  double ticks[kParts] = {};
  // The processor's time-stamp counter where there is one: a fused pass reads the clock after
  // every kernel of every block, and the counter is cheaper to read than steady_clock, whose
  // reads were a measurable part of a disc step (bench/HISTORY.md,
  // "engine/sim/stage_timers.hpp: the time-stamp counter").
  static std::uint64_t now() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
  }
};

class StageTimers {
 public:
  using Clock = std::chrono::steady_clock;
  // Charges the time since the last lap (or start) to `part`.
  // The task system whose parallel_for calls are charged to the parts; may be null.
  void attach(const TaskSystem* tasks) {
    tasks_ = tasks;
    if (tasks_) last_account_ = tasks_->account();
  }
  void start() {
    last_ = Clock::now();
    if (tasks_) last_account_ = tasks_->account();
  }
  struct Share {
    StagePart part;
    double share;
  };
  void lap(StagePart part) {
    const Share whole{part, 1.0};
    lap_shares(&whole, 1);
  }
  // For a pass that ran several parts fused block by block: each part gets its share of the
  // time since the last lap (and of the parallel accounts); the shares, summing to one, are
  // what the blocks measured of each part. The pass's call is counted for the first part.
  void lap_shares(const Share* shares, std::size_t count) {
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    ParallelAccount delta;
    if (tasks_) {
      const ParallelAccount& a = tasks_->account();
      delta = {a.wall - last_account_.wall, a.work - last_account_.work, a.critical - last_account_.critical,
               a.calls - last_account_.calls};
      last_account_ = a;
    }
    for (std::size_t k = 0; k < count; ++k)
      charge(static_cast<std::size_t>(shares[k].part), shares[k].share, elapsed, delta, k == 0 ? delta.calls : 0);
  }
  const ParallelAccount& parallel(std::size_t part) const { return parallel_[part]; }
  // Seconds of the part outside parallel_for calls.
  double serial(std::size_t part) const { return std::max(0.0, seconds_[part] - parallel_[part].wall); }
  double seconds(std::size_t part) const { return seconds_[part]; }
  void add(std::size_t part, double seconds, const ParallelAccount& parallel = {}) {
    seconds_[part] += seconds;
    parallel_[part].wall += parallel.wall;
    parallel_[part].work += parallel.work;
    parallel_[part].critical += parallel.critical;
    parallel_[part].calls += parallel.calls;
  }
  double total() const {
    double t = 0;
    for (double s : seconds_) t += s;
    return t;
  }

 private:
  void charge(std::size_t k, double share, double elapsed, const ParallelAccount& delta, std::uint64_t calls) {
    seconds_[k] += share * elapsed;
    parallel_[k].wall += share * delta.wall;
    parallel_[k].work += share * delta.work;
    parallel_[k].critical += share * delta.critical;
    parallel_[k].calls += calls;
  }

  std::array<double, kStageParts> seconds_{};
  std::array<ParallelAccount, kStageParts> parallel_{};
  Clock::time_point last_ = Clock::now();
  const TaskSystem* tasks_ = nullptr;
  ParallelAccount last_account_;
};

}  // namespace polydem
