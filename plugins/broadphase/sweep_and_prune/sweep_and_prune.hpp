#pragma once
// broadphase sweep_and_prune: the paper's bounding-box algorithm (section 3.2). The box bounds
// of all bodies are kept sorted along x and along y; each step re-sorts them by insertion sort
// from the last order (nearly sorted: O(n + swaps)). A swap of a lower and an upper bound is
// the only way two boxes can start or stop overlapping, so only the pairs touched by such swaps
// are looked at again:
//
//   x: ...[a---]   [b---]...   a moves right     ...[b-[a-]--]...   lo_a passes hi_b: touched
//
// x and y are two tasks on the task system; their touched pairs are merged in a fixed order, so
// the pair list is the same for any thread count. Bodies added since the last step are appended
// and sorted in like any other move; removals (indices shift) rebuild from scratch.
#include <vector>

#include "core/stages.hpp"
#include "core/box.hpp"

namespace polydem {

class SweepAndPrune final : public Broadphase {
 public:
  void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) override;

 private:
  struct Bound {
    double value;
    std::uint32_t body;
    bool upper;
  };
  void rebuild(const World& world);
  void append_new_bodies(const World& world);
  void sort_axis(int axis, const World& world, PairList& touched);

  const Box* boxes_ = nullptr;  // world.corners.boxes() of the current step
  std::vector<Bound> bounds_[2];
  PairList touched_[2], candidates_, merged_;
  std::size_t bodies_ = 0;
  std::uint64_t removal_version_ = ~0ull;
};

}  // namespace polydem
