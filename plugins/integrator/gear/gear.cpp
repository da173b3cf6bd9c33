#include "gear.hpp"

#include <stdexcept>

#include "core/world.hpp"

namespace polydem {
namespace {

// Corrector coefficients for second-order equations by order (values = order + 1).
constexpr double kCoefficients[4][6] = {
    {0.0, 1.0, 1.0, 0, 0, 0},                                          // order 2
    {1.0 / 6, 5.0 / 6, 1.0, 1.0 / 3, 0, 0},                            // order 3
    {19.0 / 120, 3.0 / 4, 1.0, 1.0 / 2, 1.0 / 12, 0},                  // order 4
    {3.0 / 16, 251.0 / 360, 1.0, 11.0 / 18, 1.0 / 6, 1.0 / 60},        // order 5
};

// One coordinate (a Vec2 or an angle) with its velocity and derivatives 2..order.
template <class T>
void predict_one(T& x, T& v, std::array<T, 4>& d, int order, double dt) {
  // Horner-like Taylor update from the top derivative down; d[0] is the acceleration.
  const double h2 = dt * dt / 2, h3 = h2 * dt / 3, h4 = h3 * dt / 4, h5 = h4 * dt / 5;
  switch (order) {
    case 5:
      x += dt * v + h2 * d[0] + h3 * d[1] + h4 * d[2] + h5 * d[3];
      v += dt * d[0] + h2 * d[1] + h3 * d[2] + h4 * d[3];
      d[0] += dt * d[1] + h2 * d[2] + h3 * d[3];
      d[1] += dt * d[2] + h2 * d[3];
      d[2] += dt * d[3];
      break;
    case 4:
      x += dt * v + h2 * d[0] + h3 * d[1] + h4 * d[2];
      v += dt * d[0] + h2 * d[1] + h3 * d[2];
      d[0] += dt * d[1] + h2 * d[2];
      d[1] += dt * d[2];
      break;
    case 3:
      x += dt * v + h2 * d[0] + h3 * d[1];
      v += dt * d[0] + h2 * d[1];
      d[0] += dt * d[1];
      break;
    default:
      x += dt * v + h2 * d[0];
      v += dt * d[0];
      break;
  }
}

template <class T>
void correct_one(T& x, T& v, std::array<T, 4>& d, const T& acceleration, int order, const double* c, double dt) {
  const T dr = (dt * dt / 2) * (acceleration - d[0]);
  x += c[0] * dr;
  v += (c[1] / dt) * dr;
  d[0] += (c[2] * 2 / (dt * dt)) * dr;
  if (order >= 3) d[1] += (c[3] * 6 / (dt * dt * dt)) * dr;
  if (order >= 4) d[2] += (c[4] * 24 / (dt * dt * dt * dt)) * dr;
  if (order >= 5) d[3] += (c[5] * 120 / (dt * dt * dt * dt * dt)) * dr;
}

}  // namespace

GearIntegrator::GearIntegrator(int order) : order_(order) {
  if (order < 2 || order > 5) throw std::invalid_argument("the Gear order must be 2 to 5");
  for (int k = 0; k < 6; ++k) c_[k] = kCoefficients[order - 2][k];
}

void GearIntegrator::start(World& world) {
  ParticleStore& b = world.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    auto& dp = b.position_derivatives[i];
    auto& da = b.angle_derivatives[i];
    const bool blank = dp[0].isZero(0) && dp[1].isZero(0) && dp[2].isZero(0) && dp[3].isZero(0) && da[0] == 0 &&
                       da[1] == 0 && da[2] == 0 && da[3] == 0;
    if (!blank) continue;
    dp[0] = b.inv_mass[i] * b.force[i];
    da[0] = b.inv_inertia[i] * b.torque[i];
  }
}

void GearIntegrator::predict_range(World& world, std::size_t begin, std::size_t end) {
  ParticleStore& b = world.bodies;
  const double dt = world.dt;
  for (std::size_t i = begin; i < end; ++i) {
    if (b.fixed(i)) continue;
    predict_one(b.position[i], b.velocity[i], b.position_derivatives[i], order_, dt);
    predict_one(b.angle[i], b.omega[i], b.angle_derivatives[i], order_, dt);
  }
}

void GearIntegrator::correct_range(World& world, std::size_t begin, std::size_t end) {
  ParticleStore& b = world.bodies;
  const double dt = world.dt;
  for (std::size_t i = begin; i < end; ++i) {
    if (b.fixed(i)) continue;
    const Vec2 a = b.inv_mass[i] * b.force[i];
    const double alpha = b.inv_inertia[i] * b.torque[i];
    correct_one(b.position[i], b.velocity[i], b.position_derivatives[i], a, order_, c_, dt);
    correct_one(b.angle[i], b.omega[i], b.angle_derivatives[i], alpha, order_, c_, dt);
  }
}

}  // namespace polydem
