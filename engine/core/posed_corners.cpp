#include "posed_corners.hpp"

#include <cmath>

#include "world.hpp"
#include "../sched/task_system.hpp"

namespace polydem {

void PosedCorners::update(const World& world, TaskSystem& tasks) {
  const ParticleStore& b = world.bodies;
  if (laid_out_for_ != b.layout_version()) {
    offset_.assign(b.size() + 1, 0);
    for (std::size_t i = 0; i < b.size(); ++i)
      offset_[i + 1] = offset_[i] + static_cast<std::uint32_t>(world.shapes[b.shape[i]].vertices.size());
    corners_.resize(offset_.back());
    laid_out_for_ = b.layout_version();
  }
  tasks.parallel_for(b.size(), 512, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::vector<Vec2>& local = world.shapes[b.shape[i]].vertices;
      if (local.empty()) continue;
      const double c = std::cos(b.angle[i]), s = std::sin(b.angle[i]);
      Vec2* out = corners_.data() + offset_[i];
      for (std::size_t k = 0; k < local.size(); ++k) out[k] = b.position[i] + rotate(local[k], c, s);
    }
  });
}

}  // namespace polydem
