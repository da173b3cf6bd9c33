#include "particle.hpp"

#include <stdexcept>

#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "source/common/placement.hpp"

namespace polydem {

void ParticleSource::save_state(StateWriter& out) const { out.put(done_); }

void ParticleSource::load_state(StateReader& in, const World&) { in.get(done_); }

void ParticleSource::insert(World& world) {
  if (done_) return;
  done_ = true;
  const double r = p_.radius;
  if (!circle_is_free(world, p_.position, r))
    throw std::runtime_error("the particle at (" + std::to_string(p_.position.x()) + ", " +
                             std::to_string(p_.position.y()) + ") would overlap a wall or another particle");
  Rng rng(p_.seed);
  NewBody body;
  body.shape = world.shapes.add(make_shape(p_.shape, r, rng));
  body.position = p_.position;
  body.angle = p_.angle;
  body.velocity = p_.velocity;
  body.omega = p_.omega;
  body.density = p_.density;
  world.bodies.add(body, world.shapes, world.time);
}

}  // namespace polydem
