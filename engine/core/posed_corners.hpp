#pragma once
// Every polygon's corners in the world frame, for the current positions and angles: computed
// once per step (in parallel) and shared by the broadphase boxes, the narrowphase and the force
// law, instead of each rotating the same corners again. Discs have no corners.
#include <vector>

#include "types.hpp"

namespace polydem {

struct World;
class TaskSystem;

class PosedCorners {
 public:
  void update(const World& world, TaskSystem& tasks);
  const Vec2* of(std::size_t body) const { return corners_.data() + offset_[body]; }
  int count(std::size_t body) const { return static_cast<int>(offset_[body + 1] - offset_[body]); }

 private:
  std::vector<std::uint32_t> offset_;
  std::vector<Vec2> corners_;
  std::uint64_t laid_out_for_ = ~0ull;  // the store's layout version the offsets were built for
};

}  // namespace polydem
