#pragma once
// The system's energy budget: kinetic, rotational and gravitational energy of the mobile bodies
// and the energy stored in the contacts (the force law's own account). Engine-wide, not a
// plugin's: the thermo output prints it, bench reports it, and tests check conservation by it.
#include "world.hpp"

namespace polydem {

struct EnergyBudget {
  double kinetic = 0, rotational = 0, gravitational = 0, contact = 0;
  double total() const { return kinetic + rotational + gravitational + contact; }
};
// Gravitational energy is -m g.x, zero at the origin.
EnergyBudget energy_budget(const World& world);
// The bodies' part alone (contact left 0): no contact is clipped, for callers that watch motion.
EnergyBudget body_energy(const World& world);

}  // namespace polydem
