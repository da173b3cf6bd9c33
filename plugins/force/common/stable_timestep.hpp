#pragma once
// The time-step rule of thumb every force law here uses (ARCHITECTURE.md section 6):
// dt <= 0.1 pi sqrt(m_min / k), m_min the lightest mobile particle, k the law's stiffness
// (kn, or the modulus E). +inf while there are no mobile particles.
#include <cmath>
#include <limits>

#include "core/world.hpp"

namespace polydem {

inline double rule_of_thumb_timestep(const World& world, double stiffness) {
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < world.bodies.size(); ++i)
    if (!world.bodies.fixed(i)) m_min = std::min(m_min, world.bodies.mass[i]);
  return std::isfinite(m_min) ? 0.1 * M_PI * std::sqrt(m_min / stiffness) : std::numeric_limits<double>::infinity();
}

}  // namespace polydem
