#include "fused_pass.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace polydem {

void fused_pass(TaskSystem& tasks, StageTimers& timers, std::vector<PassClock>& clocks, std::size_t n,
                std::size_t grain, std::initializer_list<PassKernel> kernels, const PassKernel* side) {
  if (kernels.size() + (side ? 1 : 0) > PassClock::kParts) throw std::logic_error("fused_pass: too many kernels");
  clocks.assign(tasks.workers(), PassClock{});
  const std::size_t skip = side ? 1 : 0, items = TaskSystem::block_count(n, grain) + skip;
  // One item per block, so the blocks are exactly those of parallel_for(n, grain).
  tasks.parallel_for(items, 1, [&](std::size_t first, std::size_t last, unsigned worker) {
    for (std::size_t item = first; item < last; ++item) {
      std::uint64_t start = PassClock::now();
      if (item < skip) {
        (*side)(0, 0);
        clocks[worker].ticks[kernels.size()] += static_cast<double>(PassClock::now() - start);
        continue;
      }
      const std::size_t begin = (item - skip) * grain, end = std::min(n, begin + grain);
      std::size_t k = 0;
      for (const PassKernel& kernel : kernels) {
        kernel(begin, end);
        const std::uint64_t now = PassClock::now();
        clocks[worker].ticks[k++] += static_cast<double>(now - start);
        start = now;
      }
    }
  });
  std::array<StagePart, PassClock::kParts> parts{};
  std::size_t count = 0;
  for (const PassKernel& kernel : kernels) parts[count++] = kernel.part;
  if (side) parts[count++] = side->part;
  charge_pass(timers, clocks, parts.data(), count);
}

void charge_pass(StageTimers& timers, const std::vector<PassClock>& clocks, const StagePart* parts, std::size_t count) {
  std::array<StageTimers::Share, PassClock::kParts> shares{};
  double total = 0;
  for (const PassClock& c : clocks)
    for (std::size_t k = 0; k < count; ++k) total += c.ticks[k];
  for (std::size_t k = 0; k < count; ++k) {
    double ticks = 0;
    for (const PassClock& c : clocks) ticks += c.ticks[k];
    shares[k] = {parts[k], total > 0 ? ticks / total : 1.0 / static_cast<double>(count)};
  }
  timers.lap_shares(shares.data(), count);
}

}  // namespace polydem
