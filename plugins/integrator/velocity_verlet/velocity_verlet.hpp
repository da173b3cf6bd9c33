#pragma once
// integrator velocity_verlet: the kick-drift-kick scheme of LAMMPS/LIGGGHTS nve/sphere.
//   predict: v += dt/2 F/m,  x += dt v   (and the same for angle and omega)
//   correct: v += dt/2 F/m               with the forces of the new positions
// Exact for constant forces (free fall), symplectic for conservative ones.
#include "core/stages.hpp"

namespace polydem {

class VelocityVerletIntegrator final : public Integrator {
 public:
  void predict_range(World& world, std::size_t begin, std::size_t end) override;
  void correct_range(World& world, std::size_t begin, std::size_t end) override;
};

}  // namespace polydem
