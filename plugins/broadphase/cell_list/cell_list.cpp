#include "cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/memory_estimate.hpp"
#include "core/world.hpp"
#include "sched/task_system.hpp"

namespace polydem {
namespace {

// Cell coordinates packed into one key; offset so that negative coordinates sort correctly.
std::uint64_t key(std::int64_t cx, std::int64_t cy) {
  return (static_cast<std::uint64_t>(cx + (1ll << 31)) << 32) | static_cast<std::uint64_t>(cy + (1ll << 31));
}

}  // namespace

void CellListBroadphase::find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) {
  const std::vector<Box>& boxes = world.corners.boxes();
  const ParticleStore& b = world.bodies;
  pairs.clear();
  if (b.size() < 2) return;
  // Default cell: twice the mean bounding radius of the mobile bodies, about one particle.
  double cell = 0;
  if (cell_size_) {
    cell = *cell_size_;
  } else {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (!b.fixed(i)) {
        sum += b.radius[i];
        ++n;
      }
    cell = n ? 2 * sum / static_cast<double>(n) : 1.0;
  }
  const double inv = 1.0 / cell;
  auto coord = [&](double v) { return static_cast<std::int64_t>(std::floor(v * inv)); };
  if (entry_budget_ == 0) {
    const double have = physical_memory_bytes();
    entry_budget_ = (have > 0 ? 0.5 * have : 1e12) / sizeof(Entry);
  }
  double entries = 0;  // counted before they are made, in doubles: a tiny cell must not overflow
  entries_.clear();
  for (std::uint32_t i = 0; i < b.size(); ++i) {
    const Box& box = boxes[i];
    const double lo_x = std::floor(box.lo.x() * inv), hi_x = std::floor(box.hi.x() * inv);
    const double lo_y = std::floor(box.lo.y() * inv), hi_y = std::floor(box.hi.y() * inv);
    entries += (hi_x - lo_x + 1) * (hi_y - lo_y + 1);
    constexpr double kKeyRange = 2147483647.0;  // key() packs each coordinate in 32 bits
    if (!(entries <= entry_budget_) || !(std::max({-lo_x, hi_x, -lo_y, hi_y}) < kKeyRange)) {
      std::ostringstream what;
      what << "broadphase cell_list: cells of " << cell << " m: body " << i << "'s box alone spans "
           << (hi_x - lo_x + 1) << " x " << (hi_y - lo_y + 1) << " of them";
      if (!(entries <= entry_budget_))
        refuse_oversized_grid(what.str() + ", and the bodies so far", entries * sizeof(Entry),
                              "raise 'cell_size' (default: about a particle diameter)");
      throw std::runtime_error(what.str() + ", and its corners lie beyond the +-2^31 cells a key holds: raise 'cell_size'");
    }
    // The cells from the bounds just checked (coord() of the box's corners, computed once).
    const auto x0 = static_cast<std::int64_t>(lo_x), x1 = static_cast<std::int64_t>(hi_x);
    const auto y0 = static_cast<std::int64_t>(lo_y), y1 = static_cast<std::int64_t>(hi_y);
    for (std::int64_t cx = x0; cx <= x1; ++cx)
      for (std::int64_t cy = y0; cy <= y1; ++cy) entries_.push_back({key(cx, cy), i});
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& x, const Entry& y) { return x.cell != y.cell ? x.cell < y.cell : x.body < y.body; });
  cell_starts_.clear();
  for (std::size_t k = 0; k < entries_.size(); ++k)
    if (k == 0 || entries_[k].cell != entries_[k - 1].cell) cell_starts_.push_back(k);
  cell_starts_.push_back(entries_.size());

  const std::size_t cells = cell_starts_.size() - 1;
  constexpr std::size_t grain = 256;
  per_block_.resize(TaskSystem::block_count(cells, grain));
  tasks.parallel_for(cells, grain, [&](std::size_t begin, std::size_t end, unsigned) {
    PairList& out = per_block_[begin / grain];
    out.clear();
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint64_t here = entries_[cell_starts_[c]].cell;
      for (std::size_t x = cell_starts_[c]; x < cell_starts_[c + 1]; ++x)
        for (std::size_t y = x + 1; y < cell_starts_[c + 1]; ++y) {
          const std::uint32_t i = entries_[x].body, j = entries_[y].body;
          if (b.fixed(i) && b.fixed(j)) continue;
          const Box &bi = boxes[i], &bj = boxes[j];
          if (!overlap(bi, bj)) continue;
          if (key(coord(std::max(bi.lo.x(), bj.lo.x())), coord(std::max(bi.lo.y(), bj.lo.y()))) != here) continue;
          out.push_back({i, j});  // i < j: entries are sorted by body within a cell
        }
    }
  });
  for (const PairList& block : per_block_) pairs.insert(pairs.end(), block.begin(), block.end());
  std::sort(pairs.begin(), pairs.end());
}

}  // namespace polydem
