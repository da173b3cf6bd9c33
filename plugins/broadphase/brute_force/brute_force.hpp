#pragma once
// broadphase brute_force: every pair of bodies, kept when their bounding boxes overlap.
// O(n^2): the obviously correct reference for the fast broadphases, and fine for a few hundred
// particles.
#include "core/stages.hpp"
#include "core/box.hpp"

namespace polydem {

class BruteForceBroadphase final : public Broadphase {
 public:
  void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) override;

 private:
  std::vector<PairList> per_block_;
};

}  // namespace polydem
