#include "velocity_verlet.hpp"

#include "core/world.hpp"

namespace polydem {
namespace {

// Fixed bodies have zero inverse mass and zero velocity, so they fall through unchanged.
void kick(ParticleStore& b, std::size_t i, double half_dt) {
  b.velocity[i] += half_dt * b.inv_mass[i] * b.force[i];
  b.omega[i] += half_dt * b.inv_inertia[i] * b.torque[i];
}

}  // namespace

void VelocityVerletIntegrator::predict_range(World& world, std::size_t begin, std::size_t end) {
  ParticleStore& b = world.bodies;
  const double dt = world.dt;
  for (std::size_t i = begin; i < end; ++i) {
    kick(b, i, 0.5 * dt);
    b.position[i] += dt * b.velocity[i];
    b.angle[i] += dt * b.omega[i];
  }
}

void VelocityVerletIntegrator::correct_range(World& world, std::size_t begin, std::size_t end) {
  ParticleStore& b = world.bodies;
  for (std::size_t i = begin; i < end; ++i) kick(b, i, 0.5 * world.dt);
}

}  // namespace polydem
