#pragma once
// Every polygon's corners in the world frame, for the current positions and angles, and every
// body's bounding box: computed once per step in one parallel pass and shared by the broadphase,
// the narrowphase and the force law, instead of each rotating the same corners again. Discs
// have no corners; their box is the centre plus and minus the radius.
#include <vector>

#include "box.hpp"

namespace polydem {

struct World;
class TaskSystem;

class PosedCorners {
 public:
  void update(const World& world, TaskSystem& tasks);
  // update() in parts, for the engine's fused pass: prepare() sizes the arrays for the store's
  // current layout (serial, cheap unless bodies came or went), then update_range() poses
  // bodies [begin, end), any split, any order. Returns the layout version prepared for.
  std::uint64_t prepare(const World& world);
  void update_range(const World& world, std::size_t begin, std::size_t end);
  const Vec2* of(std::size_t body) const { return corners_.data() + offset_[body]; }
  int count(std::size_t body) const { return static_cast<int>(offset_[body + 1] - offset_[body]); }
  // Whether the body is a polygon (a disc has no corners), from the offsets the kernels read
  // anyway: the pair loops need not fetch both bodies' Shape, a line of its own for every
  // roundish polygon, only to learn its kind.
  bool polygon(std::size_t body) const { return offset_[body + 1] != offset_[body]; }
  // One box per body, in store order: tight around the corners of a polygon (so a long floor
  // slab does not get a box as tall as it is wide).
  const std::vector<Box>& boxes() const { return boxes_; }
  // How far any point of the body can have moved since the pose before this one:
  // |x - x_before| + R |angle - angle_before|, R the bounding radius (a chord is no longer than
  // its arc). Infinite after a change of layout, when there is no pose before to compare with,
  // and for discs, whose pairs are measured in closed form every step anyway (the root it
  // would take is a sizeable part of posing a disc: bench/HISTORY.md,
  // "engine/core/posed_corners.hpp: no motion for discs"). Lets a narrowphase keep a separated
  // pair apart without measuring it (the gap it had, less both bodies' motion, is still a gap).
  double motion(std::size_t body) const { return motion_[body]; }

 private:
  std::vector<std::uint32_t> offset_;
  std::vector<Vec2> corners_;
  // Each polygon's corners in its own frame, copied from its Shape in store order, beside the
  // posed ones. Posing read them through the body's Shape (a line of its own, and the corners on
  // the heap between the edge normals); one stream instead is faster (bench/HISTORY.md,
  // "engine/core/posed_corners.hpp: the corners in their own frame, in store order"). Bodies
  // added (a pour) have theirs appended; a renumbering copies all again.
  std::vector<Vec2> local_;
  std::vector<Box> boxes_;
  std::vector<Vec2> last_position_;
  std::vector<double> last_angle_, motion_;
  bool fresh_ = true;  // the layout is new: no pose before this one
  std::uint64_t laid_out_for_ = ~0ull;  // the store's layout version the offsets were built for
  std::uint64_t renumbered_for_ = ~0ull;  // and its renumbering version
};

}  // namespace polydem
