// The Gear predictor-corrector against the harmonic oscillator (the error must fall with the
// step at the method's order) and an elastic bounce (the rebound speed must return, closer for
// smaller steps).
#include "integrator/gear/gear.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "integrator/velocity_verlet/velocity_verlet.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

// x'' = -omega^2 x from x = 1, v = 0 over one period with `steps` steps, the force evaluated at
// the predicted position as the engine does; returns |x(T) - 1| + |v(T)| / omega.
double oscillator_error(Integrator& integrator, int steps, bool exact_start) {
  World w;
  test::add_disc(w, 0.1, Vec2(1, 0));
  const double omega = 2 * M_PI, m = w.bodies.mass[0];
  w.dt = 1.0 / steps;
  SerialTaskSystem tasks;
  auto force = [&] { w.bodies.force[0] = -omega * omega * m * w.bodies.position[0]; };
  force();
  auto& d = w.bodies.position_derivatives[0];
  if (exact_start) {  // the derivatives of cos(omega t) at 0
    d[0] = Vec2(-omega * omega, 0);
    d[1] = Vec2(0, 0);
    d[2] = Vec2(std::pow(omega, 4), 0);
    d[3] = Vec2(0, 0);
  }
  for (int k = 0; k < steps; ++k) {
    integrator.predict(w, tasks);
    force();
    integrator.correct(w, tasks);
  }
  return std::abs(w.bodies.position[0].x() - 1) + std::abs(w.bodies.velocity[0].x()) / omega;
}

double measured_order(Integrator& integrator, int coarse_steps) {
  const double coarse = oscillator_error(integrator, coarse_steps, true);
  const double fine = oscillator_error(integrator, 2 * coarse_steps, true);
  return std::log2(coarse / fine);
}

TEST(Gear, ConvergenceOrderOnTheHarmonicOscillator) {
  // Slopes of the global error, measured over 50..1600 steps a period: 2.00 (order 2), 3.0-3.4
  // (order 3), 5.0 (order 4: the 5-value scheme is one order better than its count on this
  // linear problem) and 5.0-5.2 (order 5), until rounding takes over near 1e-13.
  const double expected[] = {2, 3, 5, 5};
  for (int order = 2; order <= 5; ++order) {
    GearIntegrator gear(order);
    EXPECT_NEAR(measured_order(gear, order >= 4 ? 100 : 400), expected[order - 2], 0.3) << "order " << order;
  }
  VelocityVerlet verlet;
  EXPECT_NEAR(measured_order(verlet, 400), 2.0, 0.1);
}

TEST(Gear, HigherOrdersAreMoreAccurateAtTheSameStep) {
  double previous = 1;
  for (int order = 2; order <= 5; ++order) {
    GearIntegrator gear(order);
    const double error = oscillator_error(gear, 200, true);
    EXPECT_LT(error, previous) << "order " << order;
    previous = error;
  }
}

double elastic_rebound_loss(int order, double dt) {
  auto run = test::run_case("timestep " + std::to_string(dt) +
                            "\nboundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no\n"
                            "force hooke kn 1e6 restitution 1 friction 0\nintegrator gear order " +
                            std::to_string(order) + "\n");
  World& w = run->world();
  const std::size_t i = test::add_disc(w, 0.01, Vec2(0, 0.0101), Vec2(0, -1));
  const long long steps = static_cast<long long>(0.01 / dt);
  run->sim->run(steps, steps, nullptr);
  EXPECT_GT(w.bodies.position[i].y(), 0.0101);
  return std::abs(w.bodies.velocity[i].y() - 1.0);
}

TEST(Gear, ElasticBounceKeepsItsEnergyBetterWithSmallerSteps) {
  for (int order = 2; order <= 5; ++order) {
    const double coarse = elastic_rebound_loss(order, 4e-6);
    const double fine = elastic_rebound_loss(order, 1e-6);
    EXPECT_LT(fine, 2e-3) << "order " << order;
    EXPECT_LT(fine, coarse) << "order " << order << ": coarse " << coarse << " fine " << fine;
  }
}

}  // namespace
}  // namespace polydem
