#pragma once
// Passes that run several ranged kernels of the step one after the other on each block, so
// that the threads are woken and awaited once for all of them, and the blocks' clocks that share
// such a pass's time among the stage parts it ran.
#include <cstddef>
#include <initializer_list>
#include <vector>

#include "../sched/task_system.hpp"
#include "stage_timers.hpp"

namespace polydem {

// One kernel of a fused pass: a part of the step and a callable on [begin, end), by reference
// (no std::function, whose captures may allocate, in the step loop).
struct PassKernel {
  StagePart part;
  void (*call)(const void* callable, std::size_t begin, std::size_t end);
  const void* callable;
  void operator()(std::size_t begin, std::size_t end) const { call(callable, begin, end); }
};

template <class F>
PassKernel kernel(StagePart part, const F& f) {
  return {part, [](const void* c, std::size_t begin, std::size_t end) { (*static_cast<const F*>(c))(begin, end); },
          &f};
}

// A kernel that calls `Method` of `self` on [begin, end).
template <auto Method, class T>
PassKernel method_kernel(StagePart part, T& self) {
  return {part,
          [](const void* c, std::size_t begin, std::size_t end) {
            (static_cast<T*>(const_cast<void*>(c))->*Method)(begin, end);
          },
          &self};
}

// Runs the kernels one after the other on every block of [0, n) in one parallel pass, and
// charges the pass to their parts in proportion to what the blocks measured of each. A `side`
// task (its range is empty) runs once, as the pass's first item, beside the blocks: work that
// needs no block's results.
void fused_pass(TaskSystem& tasks, StageTimers& timers, std::vector<PassClock>& clocks, std::size_t n,
                std::size_t grain, std::initializer_list<PassKernel> kernels, const PassKernel* side = nullptr);

// Charges the time since the timers' last lap to `parts`, in proportion to the ticks the clocks
// (one per worker or per item) measured of each: clock k's ticks[p] belong to parts[p].
void charge_pass(StageTimers& timers, const std::vector<PassClock>& clocks, const StagePart* parts, std::size_t count);

}  // namespace polydem
