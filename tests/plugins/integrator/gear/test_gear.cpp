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

// Where x'' = -omega^2 x from x = 1, v = 0 ends after one period.
struct OscillatorEnd {
  double x, v;
};

// One period with `steps` steps, the force evaluated at the predicted position as the engine
// does; `exact_start`: the derivatives of cos(omega t) at 0, else the integrator's own start.
OscillatorEnd oscillate(Integrator& integrator, int steps, bool exact_start) {
  World w;
  test::add_disc(w, 0.1, Vec2(1, 0));
  const double omega = 2 * M_PI, m = w.bodies.mass[0];
  w.dt = 1.0 / steps;
  SerialTaskSystem tasks;
  auto force = [&] { w.bodies.force[0] = -omega * omega * m * w.bodies.position[0]; };
  force();
  auto& d = w.bodies.position_derivatives[0];
  if (exact_start) {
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
  return {w.bodies.position[0].x(), w.bodies.velocity[0].x()};
}

// |x(T) - 1| + |v(T)| / omega.
double oscillator_error(Integrator& integrator, int steps, bool exact_start) {
  const OscillatorEnd end = oscillate(integrator, steps, exact_start);
  return std::abs(end.x - 1) + std::abs(end.v) / (2 * M_PI);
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
  VelocityVerletIntegrator verlet;
  EXPECT_NEAR(measured_order(verlet, 400), 2.0, 0.1);
}

// The textbook method, written here in Allen and Tildesley's scaled (Nordsieck) form, as a twin:
// r_k = dt^k x^(k) / k!, predicted by the Pascal triangle r_k += sum_{j>k} C(j, k) r_j, then
// corrected by r_k += c_k (dt^2/2 a(x_predicted) - r_2), with the book's coefficients typed
// here (table E.1, second-order equations). The engine keeps unscaled derivatives and unrolled
// Taylor sums; on the oscillator both must make the same error, so its error constant, not
// only its order, is checked: c0 = 1/5 for 1/6 at order 3 doubles the error and keeps the order.
// What the twin does not check: the engine's start from the force alone (start()), bodies'
// angles (the same code as positions), and fixed bodies.
OscillatorEnd textbook_gear_oscillator(int order, int steps) {
  static const std::vector<std::vector<double>> kBook = {
      {0, 1, 1},
      {1.0 / 6, 5.0 / 6, 1, 1.0 / 3},
      {19.0 / 120, 3.0 / 4, 1, 1.0 / 2, 1.0 / 12},
      {3.0 / 16, 251.0 / 360, 1, 11.0 / 18, 1.0 / 6, 1.0 / 60},
  };
  const std::vector<double>& c = kBook[order - 2];
  const double omega = 2 * M_PI, h = 1.0 / steps, wh = omega * h;
  const int n = order + 1;
  // The exact derivatives of cos(omega t) at 0, scaled.
  std::vector<double> r(n, 0.0);
  double term = 1;
  for (int k = 0; k < n; ++k) {
    if (k % 2 == 0) r[k] = (k % 4 == 0 ? 1 : -1) * term;
    term *= wh / (k + 1);
  }
  for (int step = 0; step < steps; ++step) {
    std::vector<double> p(n, 0.0);
    for (int k = 0; k < n; ++k) {
      double binomial = 1;  // C(j, k) for j = k, k + 1, ...
      for (int j = k; j < n; ++j) {
        p[k] += binomial * r[j];
        binomial = binomial * (j + 1) / (j + 1 - k);
      }
    }
    const double delta = -wh * wh / 2 * p[0] - p[2];
    for (int k = 0; k < n; ++k) r[k] = p[k] + c[k] * delta;
  }
  return {r[0], r[1] / h};
}

TEST(Gear, ErrorConstantOfEachOrderIsTheTextbookMethods) {
  for (int order = 2; order <= 5; ++order)
    for (int steps : {50, 200}) {
      const OscillatorEnd book = textbook_gear_oscillator(order, steps);
      GearIntegrator gear(order);
      const OscillatorEnd engine = oscillate(gear, steps, true);
      const double book_error = std::abs(book.x - 1) + std::abs(book.v) / (2 * M_PI);
      const double engine_error = std::abs(engine.x - 1) + std::abs(engine.v) / (2 * M_PI);
      ASSERT_GT(book_error, 1e-11) << "order " << order << ": the error must stand above rounding";
      EXPECT_NEAR(engine_error, book_error, 1e-3 * book_error) << "order " << order << ", " << steps << " steps";
      EXPECT_NEAR(engine.x, book.x, 1e-3 * book_error) << "order " << order << ", " << steps << " steps";
      EXPECT_NEAR(engine.v, book.v, 2 * M_PI * 1e-3 * book_error) << "order " << order << ", " << steps << " steps";
    }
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
