#include "brute_force.hpp"

#include "core/world.hpp"
#include "sched/task_system.hpp"

namespace polydem {

void BruteForceBroadphase::find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) {
  const std::vector<Box>& boxes = world.corners.boxes();
  const ParticleStore& b = world.bodies;
  const std::size_t n = b.size();
  // Rows i of the pair triangle are cut into blocks; each block collects its own pairs, and
  // the blocks are joined in order, so the list comes out sorted for any thread count.
  constexpr std::size_t grain = 64;
  per_block_.resize(TaskSystem::block_count(n, grain));
  tasks.parallel_for(n, grain, [&](std::size_t begin, std::size_t end, unsigned) {
    PairList& out = per_block_[begin / grain];
    out.clear();
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (!(b.fixed(i) && b.fixed(j)) && overlap(boxes[i], boxes[j]))
          out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
  });
  pairs.clear();
  for (const PairList& block : per_block_) pairs.insert(pairs.end(), block.begin(), block.end());
}

}  // namespace polydem
