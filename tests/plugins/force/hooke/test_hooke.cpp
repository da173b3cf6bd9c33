// The hooke force law and the velocity-Verlet integrator against analytic answers: free fall,
// a disc bouncing on the floor, two discs head-on, energy conservation without damping, a disc
// that slides, then rolls, on a rough floor, and a sticking spring that turns with its contact.
#include "force/hooke/hooke.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/atomic_file.hpp"
#include "core/energy.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

using test::add_disc;
using test::run_case;

// A case without particles or `run`: the stages and the clock, so a test adds bodies by hand.
std::unique_ptr<test::CaseRun> setup(const std::string& force_line, double dt, const std::string& extra = "") {
  return run_case("timestep " + exact(dt) + "\n" + extra + "\nforce " + force_line + "\n");
}

TEST(Hooke, ClippedRestitutionFormulaMatchesItsInverse) {
  for (double e : {0.99, 0.9, 0.7, 0.5, 0.3, 0.2, 0.14}) {
    const double zeta = damping_ratio_for_restitution(e);
    EXPECT_NEAR(clipped_restitution(zeta), e, 1e-12) << "e = " << e;
  }
  EXPECT_DOUBLE_EQ(damping_ratio_for_restitution(1.0), 0.0);
  EXPECT_THROW(damping_ratio_for_restitution(0.1), ParamError);  // below e^-2, out of reach
}

TEST(Hooke, FreeFallIsExact) {
  auto run = setup("hooke", 1e-4, "gravity 0 -9.81");
  World& w = run->world();
  const std::size_t i = add_disc(w, 0.01, Vec2(0.1, 2.0), Vec2(0.3, 0.5));
  run->sim->run(2000, 2000, nullptr);
  const double t = w.time;
  EXPECT_NEAR(t, 0.2, 1e-12);
  EXPECT_NEAR(w.bodies.position[i].x(), 0.1 + 0.3 * t, 1e-12);
  EXPECT_NEAR(w.bodies.position[i].y(), 2.0 + 0.5 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(w.bodies.velocity[i].y(), 0.5 - 9.81 * t, 1e-12);
}

// Drops a disc onto a floor without gravity, so the rebound speed over the impact speed is the
// restitution of one isolated collision; returns it.
double measured_floor_restitution(double e, double dt) {
  auto run = setup("hooke kn 1e6 restitution " + exact(e) + " friction 0", dt,
                   "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no");
  World& w = run->world();
  const std::size_t i = add_disc(w, 0.01, Vec2(0, 0.0101), Vec2(0, -1));
  const long long steps = static_cast<long long>(0.02 / dt);  // contact lasts ~3 ms
  run->sim->run(steps, steps, nullptr);
  EXPECT_GT(w.bodies.position[i].y(), 0.0102) << "the disc must have left the floor";
  return w.bodies.velocity[i].y() / 1.0;
}

TEST(Hooke, BounceOnTheFloorHasTheRequestedRestitution) {
  for (double e : {0.9, 0.5, 0.2}) {
    // ~2800 steps per contact: the integrator's O(dt) error in the damped rebound is ~1e-4.
    EXPECT_NEAR(measured_floor_restitution(e, 1e-6), e, 1e-3 * e) << "e = " << e;
  }
}

// The `damping` branch: c_n = gamma_n m_eff, so zeta = c_n / (2 sqrt(kn m_eff)), and the clipped
// linear spring-dashpot rebounds with exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2)) (the
// formula written here, not the program's clipped_restitution). The floor's mass is infinite,
// so there m_eff is the disc's; in the pair it is m_a m_b / (m_a + m_b).
double analytic_restitution(double gamma_n, double kn, double m_eff) {
  const double zeta = gamma_n * m_eff / (2 * std::sqrt(kn * m_eff));
  return std::exp(-zeta * (M_PI - 2 * std::asin(zeta)) / std::sqrt(1 - zeta * zeta));
}

TEST(Hooke, DampingGammaNOnTheFloorGivesTheAnalyticRestitution) {
  const double kn = 1e6, r = 0.01, m = 2500 * M_PI * r * r;
  for (double gamma_n : {400.0, 1000.0}) {
    auto run = setup("hooke kn 1e6 damping " + exact(gamma_n) + " friction 0", 1e-6,
                     "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no");
    World& w = run->world();
    const std::size_t i = add_disc(w, r, Vec2(0, r + 1e-6), Vec2(0, -1));
    run->sim->run(20000, 20000, nullptr);
    ASSERT_GT(w.bodies.position[i].y(), r) << "the disc must have left the floor";
    const double e = analytic_restitution(gamma_n, kn, m);
    EXPECT_NEAR(w.bodies.velocity[i].y(), e, 1e-3 * e) << "gamma_n " << gamma_n;
  }
}

// A disc of radius 1 cm at 1 m/s meets one of 2 cm at -0.5 m/s head-on; the velocities after.
struct HeadOn {
  double ma, mb, va, vb;
};

HeadOn head_on_collision(const std::string& force_line) {
  auto run = setup(force_line, 1e-6);
  World& w = run->world();
  const std::size_t a = add_disc(w, 0.01, Vec2(-0.0101, 0), Vec2(1, 0));
  const std::size_t b = add_disc(w, 0.02, Vec2(0.0201, 0), Vec2(-0.5, 0));
  run->sim->run(20000, 20000, nullptr);
  EXPECT_TRUE(w.contacts.size() == 0 || !w.contacts.records()[0].touching) << "still in contact";
  EXPECT_EQ(w.bodies.velocity[a].y(), 0.0);
  EXPECT_EQ(w.bodies.omega[a], 0.0);  // central collision: no spin
  return {w.bodies.mass[a], w.bodies.mass[b], w.bodies.velocity[a].x(), w.bodies.velocity[b].x()};
}

TEST(Hooke, DampingGammaNBetweenUnequalDiscsUsesTheReducedMass) {
  const double kn = 1e6, gamma_n = 1000;
  const HeadOn h = head_on_collision("hooke kn 1e6 damping 1000 friction 0.5");
  const double e = analytic_restitution(gamma_n, kn, h.ma * h.mb / (h.ma + h.mb));
  EXPECT_NEAR(h.vb - h.va, e * 1.5, 1e-3 * e * 1.5);
}

TEST(Hooke, BounceRestitutionConvergesWithTheTimeStep) {
  // The error is first order (the damping sees the half-step velocity, and the contact ends
  // between steps) with a sign that depends on where in a step the impact falls, so compare
  // step sizes far apart: 90 and 2800 steps per contact (measured: 2.1e-3 and 1.0e-4).
  const double coarse = std::abs(measured_floor_restitution(0.5, 3.2e-5) - 0.5);
  const double fine = std::abs(measured_floor_restitution(0.5, 1e-6) - 0.5);
  EXPECT_LT(fine, coarse / 5) << "coarse error " << coarse << ", fine error " << fine;
}

TEST(Hooke, TextbookRestitutionWouldBeWrongUnderClipping) {
  // The reason the law inverts the clipped formula: the textbook one misses by far more than
  // the integration error checked above.
  const double zeta = damping_ratio_for_restitution(0.5);
  const double textbook = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  EXPECT_GT(std::abs(textbook - 0.5), 0.05);
}

TEST(Hooke, HeadOnCollisionOfUnequalDiscs) {
  const double e = 0.7, va = 1, vb = -0.5;
  const HeadOn h = head_on_collision("hooke kn 1e6 restitution 0.7 friction 0.5");
  const double expect_a = (h.ma * va + h.mb * vb - h.mb * e * (va - vb)) / (h.ma + h.mb);
  const double expect_b = (h.ma * va + h.mb * vb + h.ma * e * (va - vb)) / (h.ma + h.mb);
  EXPECT_NEAR(h.va, expect_a, 1e-3 * std::abs(expect_a));
  EXPECT_NEAR(h.vb, expect_b, 1e-3 * std::abs(expect_b));
  // Momentum is conserved to rounding: the two bodies get equal and opposite forces.
  EXPECT_NEAR(h.ma * h.va + h.mb * h.vb, h.ma * va + h.mb * vb, 1e-12);
}

// Discs with random positions bouncing in a closed box under gravity, no damping, no friction:
// the total energy (kinetic + gravitational + springs) is conserved up to the integrator's
// O(dt^2) oscillation. Returns the largest relative deviation seen.
double energy_drift(double dt, long long steps) {
  auto run = run_case("timestep " + exact(dt) + R"(
gravity 0 -9.81
boundary box xlo 0 xhi 0.1 ylo 0 yhi 0.2
source fill_region xlo 0 xhi 0.1 ylo 0.0 yhi 0.1 count 40 radii 0.004,0.006 vx 0.2 vy -0.3 seed 3
force hooke kn 1e5 restitution 1 friction 0
)");
  World& w = run->world();
  run->sim->run(0, 0, nullptr);
  const double e0 = energy_budget(w).total();
  double worst = 0;
  for (long long k = 0; k < steps; k += 100) {
    run->sim->run(100, steps, nullptr);
    worst = std::max(worst, std::abs(energy_budget(w).total() - e0) / std::abs(e0));
  }
  EXPECT_GT(w.contacts.size(), 0u);
  return worst;
}

TEST(Hooke, EnergyIsConservedWithoutDampingOrFriction) {
  const double coarse = energy_drift(2e-5, 20000);
  const double fine = energy_drift(1e-5, 40000);
  EXPECT_LT(coarse, 2e-3);
  // Second order: halving the step divides the error by about four.
  EXPECT_LT(fine, coarse / 2.5) << "coarse " << coarse << " fine " << fine;
}

// A disc (I = m r^2 / 2) launched at v0 without spin on the floor, under `law`: it slides with
// deceleration mu g while friction spins it up at 2 mu g / r, and rolls from t = v0 / (3 mu g)
// at 2 v0 / 3. Checks both at t = 0.05 s (sliding) and t = 0.2 s (rolling since 0.113 s).
void expect_slide_then_roll(const std::string& law, double mu) {
  const double g = 9.81, v0 = 1.0, r = 0.01, kn = 1e7;
  auto run = setup(law, 1e-6, "gravity 0 -9.81\nboundary box xlo -1 xhi 2 ylo 0 yhi 1 side_walls no");
  World& w = run->world();
  const double m = 2500 * M_PI * r * r;
  const std::size_t i = add_disc(w, r, Vec2(0, r - m * g / kn), Vec2(v0, 0));  // resting overlap
  run->sim->run(50000, 50000, nullptr);
  EXPECT_NEAR(w.bodies.velocity[i].x(), v0 - mu * g * 0.05, 1e-3) << law;
  EXPECT_NEAR(w.bodies.omega[i] * -r, 2 * mu * g * 0.05, 1e-3) << law;  // rolling to +x spins clockwise
  run->sim->run(150000, 150000, nullptr);
  EXPECT_NEAR(w.bodies.velocity[i].x(), 2 * v0 / 3, 1e-3 * 2 * v0 / 3) << law;
  EXPECT_NEAR(-w.bodies.omega[i] * r, w.bodies.velocity[i].x(), 1e-3) << law;
}

TEST(Hooke, SlidingDiscStartsRollingAtTheAnalyticTimeAndSpeed) {
  expect_slide_then_roll("hooke kn 1e7 restitution 0.5 friction 0.3", 0.3);
}

TEST(Hooke, SlidingDiscRollsWithTheFloorsWallFriction) {
  // The floor's mu is wall_friction; the grains' friction 0.9 has no contact to act in.
  expect_slide_then_roll("hooke kn 1e7 restitution 0.5 friction 0.9 wall_friction 0.3", 0.3);
}

TEST(Hooke, NoForceWithoutOverlapAndNeverAttractive) {
  auto run = setup("hooke kn 1e6 restitution 0.3", 1e-6);
  World& w = run->world();
  // Separating fast while barely overlapping: the damping term would pull; the law clips it.
  add_disc(w, 0.01, Vec2(0, 0), Vec2(-5, 0));
  add_disc(w, 0.01, Vec2(0.01999, 0), Vec2(5, 0));
  add_disc(w, 0.01, Vec2(1, 0));
  add_disc(w, 0.01, Vec2(1.0201, 0));  // a gap of 1e-4: no force
  run->sim->run(0, 0, nullptr);
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts.records()[k];
    const Vec2& f = w.contacts.loads()[k].force;
    if (!c.touching) {
      EXPECT_EQ(f, Vec2(0, 0));
      continue;
    }
    EXPECT_GE(f.dot(c.normal), 0.0) << "pair " << c.i << "," << c.j;
  }
  EXPECT_EQ(w.bodies.force[2], Vec2(0, 0));
  EXPECT_EQ(w.bodies.force[3], Vec2(0, 0));
}

// The tangential spring is a stretch along the tangent: as the contact turns, the spring turns
// with it, keeping its length, so a sticking contact's tangential force is -kt xi along the new
// tangent however far it turned (a spring only projected onto the new tangent, LAMMPS's rule,
// would have lost a factor cos 40 deg = 0.77 here).
TEST(Hooke, StickingSpringTurnsWithTheContactAndKeepsItsStretch) {
  const double kn = 1e6, kt = 4e5, overlap = 1e-3, stretch = -2e-5;
  auto run = setup("hooke kn 1e6 kt 4e5 damping 0 friction 1", 1e-6);
  World& w = run->world();
  add_disc(w, 0.01, Vec2(0, 0));
  add_disc(w, 0.01, Vec2(0.02 - overlap, 0));
  for (double turn : {0.0, 0.7}) {  // radians: the pair turned rigidly about body 0
    w.bodies.position[1] = (0.02 - overlap) * Vec2(std::cos(turn), std::sin(turn));
    run->sim->run(0, 0, nullptr);  // forces only: the set-up pass leaves the history as it is
    ASSERT_EQ(w.contacts.size(), 1u);
    Contact& c = w.contacts.records()[0];
    ASSERT_TRUE(c.touching);
    if (turn == 0) c.tangential_spring = stretch;
    ASSERT_EQ(c.tangential_spring, stretch) << "turn " << turn;
    run->sim->run(0, 0, nullptr);
    const Vec2 f = w.contacts.loads()[0].force, n(std::cos(turn), std::sin(turn));
    EXPECT_NEAR(f.dot(n), kn * overlap, 1e-9 * kn * overlap) << "turn " << turn;
    EXPECT_NEAR(f.dot(perp(n)), -kt * stretch, 1e-9 * kt * std::abs(stretch)) << "turn " << turn;
  }
}

// Without `kt` the tangential stiffness is 2/7 kn (LIGGGHTS' and the ARCHITECTURE's default).
TEST(Hooke, DefaultTangentialStiffnessIsTwoSeventhsOfKn) {
  const double kn = 1e6, overlap = 1e-3, stretch = 1e-5;
  auto run = setup("hooke kn 1e6 damping 0 friction 1", 1e-6);
  World& w = run->world();
  add_disc(w, 0.01, Vec2(0, 0));
  add_disc(w, 0.01, Vec2(0.02 - overlap, 0));
  run->sim->run(0, 0, nullptr);
  ASSERT_EQ(w.contacts.size(), 1u);
  w.contacts.records()[0].tangential_spring = stretch;
  run->sim->run(0, 0, nullptr);
  const Vec2 f = w.contacts.loads()[0].force;
  EXPECT_NEAR(f.dot(perp(Vec2(1, 0))), -2.0 / 7.0 * kn * stretch, 1e-9 * kn * stretch);
}

}  // namespace
}  // namespace polydem
