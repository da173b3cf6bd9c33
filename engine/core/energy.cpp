#include "energy.hpp"

#include "stages.hpp"

namespace polydem {

EnergyBudget body_energy(const World& w) {
  EnergyBudget e;
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    e.kinetic += 0.5 * b.mass[i] * b.velocity[i].squaredNorm();
    e.rotational += 0.5 * b.inertia[i] * b.omega[i] * b.omega[i];
    e.gravitational -= b.mass[i] * w.gravity.dot(b.position[i]);
  }
  return e;
}

EnergyBudget energy_budget(const World& w) {
  EnergyBudget e = body_energy(w);
  if (w.force_law) e.contact = w.force_law->stored_energy(w);
  return e;
}

}  // namespace polydem
