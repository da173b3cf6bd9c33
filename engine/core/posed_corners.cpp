#include "posed_corners.hpp"

#include <cmath>
#include <limits>

#include "stages.hpp"
#include "sin_cos.hpp"
#include "world.hpp"
#include "../sched/task_system.hpp"

namespace polydem {

std::uint64_t PosedCorners::prepare(const World& world) {
  const ParticleStore& b = world.bodies;
  if (laid_out_for_ != b.layout_version()) {
    // Bodies only added since (a pour): the bodies before keep their corners where they are.
    std::size_t from = 0;
    if (renumbered_for_ == b.renumber_version() && !offset_.empty() && offset_.size() <= b.size() + 1) {
      from = offset_.size() - 1;
    } else {
      offset_.assign(1, 0);
      local_.clear();
    }
    offset_.resize(b.size() + 1);
    for (std::size_t i = from; i < b.size(); ++i) {
      const std::vector<Vec2>& v = world.shapes[b.shape[i]].vertices;
      offset_[i + 1] = offset_[i] + static_cast<std::uint32_t>(v.size());
      local_.insert(local_.end(), v.begin(), v.end());
    }
    corners_.resize(offset_.back());
    boxes_.resize(b.size());
    last_position_.resize(b.size());
    last_angle_.resize(b.size());
    motion_.resize(b.size());
    laid_out_for_ = b.layout_version();
    renumbered_for_ = b.renumber_version();
    fresh_ = true;
  } else {
    fresh_ = false;
  }
  return laid_out_for_;
}

void PosedCorners::update(const World& world, TaskSystem& tasks) {
  prepare(world);
  tasks.parallel_for(world.bodies.size(), kBodyGrain,
                     [&](std::size_t begin, std::size_t end, unsigned) { update_range(world, begin, end); });
}

void PosedCorners::update_range(const World& world, std::size_t begin, std::size_t end) {
  const ParticleStore& b = world.bodies;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec2& x = b.position[i];
    if (!polygon(i)) {  // a disc: its radius is the body's, no need to fetch its Shape
      motion_[i] = std::numeric_limits<double>::infinity();
      const Vec2 r(b.radius[i], b.radius[i]);
      boxes_[i] = {x - r, x + r};
      continue;
    }
    motion_[i] = fresh_ ? std::numeric_limits<double>::infinity()
                        : (x - last_position_[i]).norm() + b.radius[i] * std::abs(b.angle[i] - last_angle_[i]);
    last_position_[i] = x;
    last_angle_[i] = b.angle[i];
    double s, c;
    sin_cos(b.angle[i], s, c);
    Vec2* out = corners_.data() + offset_[i];
    const Vec2* local = local_.data() + offset_[i];
    const std::size_t n = offset_[i + 1] - offset_[i];
    // The box grows with each corner as it is posed, while the corner is in a register.
    const Vec2 first = x + rotate(local[0], c, s);
    out[0] = first;
    Box box{first, first};
    for (std::size_t k = 1; k < n; ++k) {
      const Vec2 corner = x + rotate(local[k], c, s);
      out[k] = corner;
      box.lo = box.lo.cwiseMin(corner);
      box.hi = box.hi.cwiseMax(corner);
    }
    boxes_[i] = box;
  }
}

}  // namespace polydem
