#pragma once
// The one way stages run work in parallel. Stages never create threads themselves; the engine
// injects a TaskSystem (a thread pool, or the serial one for tests and debugging).
//
//   parallel_for(n, grain, fn):   [0, n) is cut into blocks of `grain` items
//
//     | block 0 | block 1 | block 2 | ... | last (shorter) |
//        worker ?   worker ?   worker ?
//
// Block boundaries depend only on n and grain, never on the number of threads, so a kernel that
// writes only its own items, or a per-block partial sum combined in block order, gives the same
// bits for any thread count. Which worker runs a block is not fixed: use the worker index for
// scratch space only, never for results.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <functional>

namespace polydem {

// What the parallel_for calls cost, summed since the task system was made: the wall time spent
// inside them, the busy time of all workers together (the work, which one thread would need
// alone), and per call the busy time of the busiest worker (what the call would take with
// perfect wake-ups: wall - critical is the synchronisation cost, critical / (work / workers)
// the load imbalance). Read by the stage timers for the end-of-run table.
struct ParallelAccount {
  double wall = 0, work = 0, critical = 0;
  std::uint64_t calls = 0;
};

class TaskSystem {
 public:
  using RangeFn = std::function<void(std::size_t begin, std::size_t end, unsigned worker)>;
  virtual ~TaskSystem() = default;
  virtual unsigned workers() const = 0;
  // Returns when every block has run; an exception from any block is rethrown here.
  virtual void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) = 0;
  // While set, every parallel_for runs its blocks on the calling thread, in order: the engine
  // sets it for the steps that have run faster so (SharingPolicy). Results do not change.
  virtual void set_alone(bool /*alone*/) {}

  static std::size_t block_count(std::size_t n, std::size_t grain) {
    return grain == 0 ? 0 : (n + grain - 1) / grain;
  }

  const ParallelAccount& account() const { return account_; }

 protected:
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  // A call that ran on the calling thread alone: its wall time is its work and its critical path.
  void charge_serial_call(double seconds) {
    account_.wall += seconds;
    account_.work += seconds;
    account_.critical += seconds;
    ++account_.calls;
  }
  ParallelAccount account_;
};

class SerialTaskSystem final : public TaskSystem {
 public:
  unsigned workers() const override { return 1; }
  void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) override {
    if (grain == 0) grain = 1;
    const auto start = Clock::now();
    for (std::size_t begin = 0; begin < n; begin += grain) fn(begin, std::min(n, begin + grain), 0);
    charge_serial_call(seconds_since(start));
  }
};

}  // namespace polydem
