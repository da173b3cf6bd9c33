#include "drain.hpp"

#include "core/world.hpp"

namespace polydem {

void DrainBoundary::update(World& world) {
  const ParticleStore& b = world.bodies;
  doomed_.assign(b.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    const Vec2& x = b.position[i];
    const bool out = x.y() < p_.below || (p_.left && x.x() < *p_.left) || (p_.right && x.x() > *p_.right);
    doomed_[i] = out;
    any = any || out;
  }
  if (any) world.remove_bodies(doomed_);
}

}  // namespace polydem
