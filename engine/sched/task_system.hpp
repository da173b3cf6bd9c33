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
#include <cstddef>
#include <algorithm>
#include <functional>

namespace polydem {

class TaskSystem {
 public:
  using RangeFn = std::function<void(std::size_t begin, std::size_t end, unsigned worker)>;
  virtual ~TaskSystem() = default;
  virtual unsigned workers() const = 0;
  // Returns when every block has run; an exception from any block is rethrown here.
  virtual void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) = 0;

  static std::size_t block_count(std::size_t n, std::size_t grain) {
    return grain == 0 ? 0 : (n + grain - 1) / grain;
  }
};

class SerialTaskSystem final : public TaskSystem {
 public:
  unsigned workers() const override { return 1; }
  void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) override {
    if (grain == 0) grain = 1;
    for (std::size_t begin = 0; begin < n; begin += grain) fn(begin, std::min(n, begin + grain), 0);
  }
};

}  // namespace polydem
