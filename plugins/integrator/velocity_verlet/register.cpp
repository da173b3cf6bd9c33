#include "core/registry.hpp"
#include "velocity_verlet.hpp"

namespace polydem {

void register_velocity_verlet(Registry& registry) {
  registry.add({StageKind::Integrator, "velocity_verlet",
                "kick-drift-kick velocity Verlet (LAMMPS nve/sphere): exact in free fall",
                {},
                [](const ParamSet&) { return std::make_unique<VelocityVerletIntegrator>(); }});
}

}  // namespace polydem
