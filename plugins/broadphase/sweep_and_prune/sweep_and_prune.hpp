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
// and sorted in like any other move. A renumbering (the spatial sort, removals) renames the
// bodies in the sorted bounds, the grown boxes and the pairs, which keep their order and
// meaning: no body moved. Rebuilding from scratch instead, as a restored run must, grows every
// box afresh, so that the next step measures a new set of pairs: a spatial sort takes several
// times as long that way (bench/HISTORY.md,
// "plugins/broadphase/sweep_and_prune/sweep_and_prune.hpp: a renumbering renamed, not rebuilt").
//
// `skin` (m) sorts boxes grown by that much on every side, as LAMMPS's neighbour skin: the pairs
// are those whose grown boxes overlap (a superset), and while every body's box stays inside the
// grown box it had at the last sort, no pair can have come or gone, so the step skips the sort
// and the pair list (and with it the contact table) stays as it is. Forces do not change: a
// candidate that does not touch gets none, and every contact law forgets a contact's history
// when it stops touching, not when it stops being a candidate. skin 0: exactly the overlapping
// boxes (the brute_force twin's set), sorted every step something moved.
#include <atomic>
#include <vector>

#include "core/stages.hpp"
#include "core/box.hpp"

namespace polydem {

class SweepAndPruneBroadphase final : public Broadphase {
 public:
  explicit SweepAndPruneBroadphase(double skin = 0) : skin_(skin) {}
  void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) override;
  Found current_pairs(const World& world, TaskSystem& tasks, PairList& scratch) override;
  // Checks the posed boxes against the grown ones in the posing pass, so that current_pairs
  // need not, serially (bench/HISTORY.md,
  // "plugins/broadphase/sweep_and_prune/sweep_and_prune.hpp: the skin checked in the posing pass").
  void boxes_posed(const World& world, std::size_t begin, std::size_t end) override;

 private:
  struct Bound {
    double value;
    std::uint32_t body;
    bool upper;
  };
  void rebuild(const World& world);
  // Follows the store's last renumbering (old -> new, ParticleStore::kRemoved for a body gone).
  void rename(const std::vector<std::uint32_t>& old_to_new);
  void append_new_bodies(const World& world);
  void sort_axis(int axis, const World& world, PairList& touched);
  void grow_boxes(const World& world);
  bool boxes_inside(const World& world, std::size_t begin, std::size_t end) const;

  double skin_;
  std::vector<Box> boxes_;  // the bodies' boxes grown by the skin, as of the last sort
  std::vector<Bound> bounds_[2];
  PairList touched_[2], candidates_, merged_;
  std::vector<std::uint32_t> pair_ends_;  // sort_pairs' scratch: where each body's pairs end
  std::size_t bodies_ = 0;
  std::uint64_t renumber_version_ = ~0ull;
  // Since the last current_pairs: bodies boxes_posed has checked, and whether a box had left.
  std::atomic<std::size_t> checked_{0};
  std::atomic<bool> box_left_{false};
};

}  // namespace polydem
