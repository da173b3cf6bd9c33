#pragma once
// broadphase cell_list: a uniform grid. Each body is entered in every cell its box covers (so
// large bodies, walls and a wide size mix need no special case), and the bodies sharing a cell
// are tested pairwise. A pair sharing several cells is reported by one of them only: the cell
// holding the corner (max of the two lower x, max of the two lower y) of their boxes' overlap.
#include <optional>
#include <vector>

#include "core/stages.hpp"
#include "core/box.hpp"

namespace polydem {

class CellListBroadphase final : public Broadphase {
 public:
  explicit CellListBroadphase(std::optional<double> cell_size) : cell_size_(cell_size) {}
  void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) override;

 private:
  struct Entry {
    std::uint64_t cell;
    std::uint32_t body;
  };
  std::optional<double> cell_size_;
  double entry_budget_ = 0;  // the most entries half this machine's memory holds (0: not yet known)
  std::vector<Entry> entries_;
  std::vector<std::size_t> cell_starts_;
  std::vector<PairList> per_block_;
};

}  // namespace polydem
