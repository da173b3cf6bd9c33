// The overlap_area force law against its formulas, written out here (docs/physics.md):
//
//   F_n = E A / L_c + gamma sqrt(m_eff E) (dA/dt) / L_c,   L_c = 4 r_i r_j / (r_i + r_j),
//   against a fixed body L_c = 4 r_i;  k_t = 2/7 E,  c_t = gamma sqrt(m_eff k_t),  |F_t| <= mu F_n
//   (mu = wall_friction against a fixed body).
//
// Each expected value comes from the geometry of the case (overlap rectangles of axis-aligned
// squares, a circular segment) and these formulas, never from the program's own output, so a
// changed coefficient (L_c's 4, k_t's 2/7, the damping's root) fails here. What they do not
// check: the clipping of general polygons (test_overlap_area.cpp checks it against CGAL) and
// the normal of overlaps with more than two crossings.
#include <gtest/gtest.h>

#include <cmath>

#include "io/atomic_file.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

constexpr double kModulus = 1e7, kDensity = 2500, kSide = 0.02;

// Adds a polygon with the given world-frame corners (its centre of mass where they put it).
std::size_t add_polygon(World& w, const std::vector<Vec2>& corners, bool fixed = false, Vec2 velocity = {0, 0}) {
  NewBody b;
  Vec2 centroid;
  b.shape = w.shapes.add(make_polygon(corners, &centroid));
  b.position = centroid;
  b.velocity = velocity;
  b.density = kDensity;
  b.fixed = fixed;
  return w.bodies.add(b, w.shapes, w.time);
}

std::vector<Vec2> square(Vec2 lower_left, double side) {
  return {lower_left, lower_left + Vec2(side, 0), lower_left + Vec2(side, side), lower_left + Vec2(0, side)};
}

std::unique_ptr<test::CaseRun> setup(const std::string& force, double dt, const std::string& extra = "") {
  return test::run_case("timestep " + exact(dt) + "\n" + extra + "\nforce " + force + "\n");
}

// The one touching contact of the world, after a set-up pass (forces only, no history change).
std::size_t only_contact(test::CaseRun& run) {
  run.sim->run(0, 0, nullptr);
  const auto& records = run.world().contacts.records();
  std::size_t found = records.size(), touching = 0;
  for (std::size_t k = 0; k < records.size(); ++k)
    if (records[k].touching) found = k, ++touching;
  EXPECT_EQ(touching, 1u);
  return found;
}

// The force on the upper square of a known rectangle overlap, and the torque it carries.
TEST(OverlapAreaLaw, NormalForceOfTwoSquaresIsEAOverLc) {
  auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6);
  World& w = run->world();
  const double s = kSide;
  const std::size_t a = add_polygon(w, square(Vec2(0, 0), s));
  const std::size_t b = add_polygon(w, square(Vec2(0.5 * s, 0.25 * s), 2 * s));  // unequal: r_i != r_j
  const std::size_t k = only_contact(*run);
  ASSERT_LT(k, w.contacts.size());
  const Contact& c = w.contacts.records()[k];
  ASSERT_EQ(c.i, a);
  ASSERT_EQ(c.j, b);
  // The overlap is the rectangle [s/2, s] x [s/4, s]; its centroid C is the contact point.
  const double area = 0.5 * s * 0.75 * s;
  const Vec2 centroid(0.75 * s, 0.625 * s), com_a(0.5 * s, 0.5 * s), com_b(1.5 * s, 1.25 * s);
  const double ri = (centroid - com_a).norm(), rj = (centroid - com_b).norm();
  const double lc = 4 * ri * rj / (ri + rj);
  // The boundaries cross at (s, s/4) and (s/2, s): the normal is perpendicular to that chord.
  const Vec2 n = Vec2(0.75, 0.5).normalized();
  const Vec2 expected = kModulus * area / lc * n;
  const Vec2 f = w.contacts.loads()[k].force;
  EXPECT_NEAR(f.x(), expected.x(), 1e-12 * expected.norm());
  EXPECT_NEAR(f.y(), expected.y(), 1e-12 * expected.norm());
  EXPECT_NEAR(w.contacts.loads()[k].torque_j, cross(centroid - com_b, f), 1e-12 * s * f.norm());
  EXPECT_NEAR(w.contacts.loads()[k].torque_i, cross(centroid - com_a, -f), 1e-12 * s * f.norm());
}

// A square pressed `depth` into a flat wall: A = s depth, C at depth / 2 below the face, so
// r_i = s/2 - depth/2 and L_c = 4 r_i.
double wall_force_expected(double depth) {
  return kModulus * kSide * depth / (4 * (kSide / 2 - depth / 2));
}

double pressed_square_force(const std::string& floor_line, double x, double depth) {
  auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6, floor_line);
  World& w = run->world();
  const std::size_t p = add_polygon(w, square(Vec2(x - kSide / 2, -depth), kSide));
  const std::size_t k = only_contact(*run);
  if (k >= w.contacts.size()) return NAN;
  const Contact& c = w.contacts.records()[k];
  const Vec2 f = w.contacts.loads()[k].force * (c.j == p ? 1.0 : -1.0);  // on the square
  EXPECT_NEAR(f.x(), 0.0, 1e-12 * f.norm()) << "x " << x;
  return f.y();
}

TEST(OverlapAreaLaw, FloorIsAsStiffEverywhereAlongItAndForAnyThickness) {
  const double depth = 1e-4;
  for (const char* thickness : {"0.02", "0.3"})
    for (double x : {-0.9, -0.013, 0.0, 0.004, 0.25, 0.5}) {
      const std::string floor =
          std::string("boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no thickness ") + thickness;
      EXPECT_NEAR(pressed_square_force(floor, x, depth), wall_force_expected(depth), 1e-9 * wall_force_expected(depth))
          << "x " << x << ", thickness " << thickness;
    }
}

TEST(OverlapAreaLaw, SideWallIsAsStiffAtEveryHeight) {
  const double depth = 1e-4;
  for (double y : {0.05, 0.5, 0.95}) {
    auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6,
                     "boundary box xlo 0 xhi 1 ylo 0 yhi 1 thickness 0.05");
    World& w = run->world();
    const std::size_t p = add_polygon(w, square(Vec2(-depth, y - kSide / 2), kSide));
    const std::size_t k = only_contact(*run);
    ASSERT_LT(k, w.contacts.size());
    const double sign = w.contacts.records()[k].j == p ? 1.0 : -1.0;
    EXPECT_NEAR(sign * w.contacts.loads()[k].force.x(), wall_force_expected(depth), 1e-9 * wall_force_expected(depth))
        << "y " << y;
  }
}

TEST(OverlapAreaLaw, AnyFixedPolygonIsAWall) {
  // A small fixed square, not a box slab: its centre of mass lies 1 cm below the face, where a
  // slab's did, and must not count either.
  const double depth = 1e-4;
  for (double x : {0.0, 0.004, -0.008}) {
    auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6);
    World& w = run->world();
    add_polygon(w, square(Vec2(-0.01, -0.02), 0.02), true);
    add_polygon(w, square(Vec2(x - kSide / 2, -depth), kSide));
    const std::size_t k = only_contact(*run);
    ASSERT_LT(k, w.contacts.size());
    // Only the part of the square over the fixed one overlaps: width s - |x|. The chord from
    // one crossing to the other then leans by depth / width, and the normal with it.
    const double width = kSide - std::abs(x);
    const Vec2 centroid(x / 2, -depth / 2);
    const Vec2 com(x, kSide / 2 - depth);
    const double expected = kModulus * width * depth / (4 * (centroid - com).norm());
    EXPECT_NEAR(w.contacts.loads()[k].force.norm(), expected, 1e-9 * expected) << "x " << x;
  }
}

TEST(OverlapAreaLaw, DiscOnTheFloorPressesWithItsCircularSegment) {
  const double r = 0.01, depth = 2e-4;
  for (double x : {0.0, 0.3}) {
    auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6,
                     "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no thickness 0.02");
    World& w = run->world();
    const std::size_t d = test::add_disc(w, r, Vec2(x, r - depth));
    const std::size_t k = only_contact(*run);
    ASSERT_LT(k, w.contacts.size());
    const double sign = w.contacts.records()[k].j == d ? 1.0 : -1.0;
    const double h = r - depth;  // centre to the face
    const double area = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
    // A disc's contact point is midway through the overlap's depth (the narrowphase's).
    const double expected = kModulus * area / (4 * (r - depth / 2));
    EXPECT_NEAR(sign * w.contacts.loads()[k].force.y(), expected, 1e-9 * expected) << "x " << x;
  }
}

// Two discs: the lens as two circular segments cut by the chord through the circles' crossings
// (at distance x_a = (d^2 + R_a^2 - R_b^2) / 2d from a's centre); their contact point lies midway
// through the overlap's depth on the line of centres.
TEST(OverlapAreaLaw, TwoDiscsPressWithTheirLens) {
  auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.5", 1e-6);
  World& w = run->world();
  const double ra = 0.01, rb = 0.02, depth = 2e-4, d = ra + rb - depth;
  const Vec2 axis = Vec2(3, 4).normalized();
  test::add_disc(w, ra, Vec2(0, 0));
  test::add_disc(w, rb, d * axis);
  const std::size_t k = only_contact(*run);
  ASSERT_LT(k, w.contacts.size());
  const auto segment = [](double r, double x) { return r * r * std::acos(x / r) - x * std::sqrt(r * r - x * x); };
  const double xa = (d * d + ra * ra - rb * rb) / (2 * d);
  const double area = segment(ra, xa) + segment(rb, d - xa);
  const double li = ra - depth / 2, lj = rb - depth / 2;
  const Vec2 expected = kModulus * area / (4 * li * lj / (li + lj)) * axis;  // on b, from a to b
  const Vec2 f = w.contacts.loads()[k].force;
  EXPECT_NEAR(f.x(), expected.x(), 1e-9 * expected.norm());
  EXPECT_NEAR(f.y(), expected.y(), 1e-9 * expected.norm());
}

// At rest on the floor the elastic force carries the weight: E s d / L_c = m g with
// L_c = 4 (s/2 - d/2), so d = 2 m g s / (E s + 2 m g).
TEST(OverlapAreaLaw, RestingDepthOnTheFloorIsTheSameAlongIt) {
  const double g = 9.81, m = kDensity * kSide * kSide;
  const double expected = 2 * m * g * kSide / (kModulus * kSide + 2 * m * g);
  for (double x : {0.0, 0.25, 0.5}) {
    auto run = setup("overlap_area modulus 1e7 damping 0.7 friction 0.5", 1e-5,
                     "gravity 0 -9.81\nintegrator gear order 3\n"
                     "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no thickness 0.02");
    World& w = run->world();
    const std::size_t p = add_polygon(w, square(Vec2(x - kSide / 2, 1e-6), kSide));
    run->sim->run(20000, 20000, nullptr);  // 0.2 s: the bounce decays as exp(-550 t)
    const double depth = kSide / 2 - w.bodies.position[p].y();
    EXPECT_NEAR(depth, expected, 1e-9 * expected) << "x " << x;
    EXPECT_NEAR(w.bodies.position[p].x(), x, 1e-12) << "x " << x;
  }
}

// Restitution of the clipped linear spring-dashpot with damping ratio zeta.
double clipped_spring_dashpot_restitution(double zeta) {
  return std::exp(-zeta * (M_PI - 2 * std::asin(zeta)) / std::sqrt(1 - zeta * zeta));
}

// A flat face of length s meets the floor: A = s d, so k = E s / L_c and the damping
// gamma sqrt(m E) s d' / L_c = 2 zeta sqrt(k m) d' with zeta = gamma / 2 sqrt(s / L_c), where
// L_c = 4 (s/2 - d/2) stays 2 s within the 1e-4 of s that the square goes in.
TEST(OverlapAreaLaw, FlatFaceBouncesWithTheClippedSpringDashpotRestitution) {
  for (double gamma : {0.2, 0.8}) {
    auto run = setup("overlap_area modulus 1e7 damping " + exact(gamma) + " friction 0", 1e-7,
                     "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no thickness 0.02");
    World& w = run->world();
    const double v0 = 0.01;
    const std::size_t p = add_polygon(w, square(Vec2(-kSide / 2, 1e-8), kSide), false, Vec2(0, -v0));
    run->sim->run(30000, 30000, nullptr);  // the contact lasts about 1.4 ms
    ASSERT_GT(w.bodies.position[p].y() - kSide / 2, 0.0) << "the square must have left the floor";
    const double zeta = gamma / 2 * std::sqrt(kSide / (2 * kSide));
    const double expected = clipped_spring_dashpot_restitution(zeta);
    // Measured: within 8e-6 (gamma 0.2) and 2.5e-5 (0.8) of the formula.
    EXPECT_NEAR(w.bodies.velocity[p].y() / v0, expected, 2e-4 * expected) << "gamma " << gamma;
    EXPECT_NEAR(w.bodies.omega[p], 0.0, 1e-9);
  }
}

// Two squares of sides s1 < s2 meet face to face, centred on one line: A = s1 d, C midway
// through the depth, r_i = s1/2 and r_j = s2/2, so L_c = 2 s1 s2 / (s1 + s2). The damping
// gamma sqrt(m_eff E) s1 d' / L_c against k = E s1 / L_c gives zeta = gamma / 2 sqrt(s1 / L_c)
// whatever m_eff, but only if the law's m_eff is the pair's m_i m_j / (m_i + m_j).
TEST(OverlapAreaLaw, SquaresFaceToFaceBounceWithTheReducedMassDashpot) {
  const double s1 = kSide, s2 = 2 * kSide, gamma = 0.6, v = 0.005;
  auto run = setup("overlap_area modulus 1e7 damping " + exact(gamma) + " friction 0.5", 1e-7);
  World& w = run->world();
  const std::size_t a = add_polygon(w, square(Vec2(-s1 - 1e-8, -s1 / 2), s1), false, Vec2(v, 0));
  const std::size_t b = add_polygon(w, square(Vec2(0, -s2 / 2), s2), false, Vec2(-v, 0));
  run->sim->run(30000, 30000, nullptr);
  ASSERT_LT(w.bodies.position[a].x() + s1 / 2, w.bodies.position[b].x() - s2 / 2) << "they must have parted";
  const double lc = 2 * s1 * s2 / (s1 + s2);
  const double expected = clipped_spring_dashpot_restitution(gamma / 2 * std::sqrt(s1 / lc));
  const double e = (w.bodies.velocity[b].x() - w.bodies.velocity[a].x()) / (2 * v);
  EXPECT_NEAR(e, expected, 2e-4 * expected);
  EXPECT_NEAR(w.bodies.velocity[a].y(), 0.0, 1e-12);
}

// A square pressed 1e-4 into the floor, its contact's spring stretched by hand: the set-up pass
// gives the force of that stretch. Returns the force on the square along the spring's direction
// t = perp(n) (n from the floor into the square) and along the normal.
struct SpringForce {
  double along_t, normal, along_x;
};

SpringForce stretched_spring_force(double stretch, double slide_speed, double gamma,
                                   const std::string& friction = "friction 0.5") {
  auto run = setup("overlap_area modulus 1e7 " + friction + " damping " + exact(gamma), 1e-6,
                   "boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no thickness 0.02");
  World& w = run->world();
  const double depth = 1e-4;
  const std::size_t p = add_polygon(w, square(Vec2(0.1, -depth), kSide), false, Vec2(slide_speed, 0));
  std::size_t k = only_contact(*run);
  Contact& c = w.contacts.records()[k];
  EXPECT_EQ(c.j, p) << "the floor, added first, is body i";
  c.tangential_spring = stretch;
  c.old_area = kSide * depth;  // no normal damping: the area is not changing
  k = only_contact(*run);
  const Vec2 f = w.contacts.loads()[k].force, n = w.contacts.records()[k].normal;
  return {f.dot(perp(n)), f.dot(n), f.x()};
}

TEST(OverlapAreaLaw, TangentialSpringIsTwoSeventhsOfTheModulus) {
  const double kt = 2.0 / 7.0 * kModulus, stretch = 1e-5;
  for (double sign : {1.0, -1.0}) {
    const SpringForce f = stretched_spring_force(sign * stretch, 0, 0);
    EXPECT_NEAR(f.normal, wall_force_expected(1e-4), 1e-9 * f.normal);
    ASSERT_LT(kt * stretch, 0.5 * f.normal) << "the test needs a sticking contact";
    EXPECT_NEAR(f.along_t, -kt * sign * stretch, 1e-9 * kt * stretch);
  }
}

TEST(OverlapAreaLaw, CoulombCapsTheTangentialForce) {
  const double mu = 0.5, stretch = 1e-3;  // k_t times it is 11 times mu F_n
  for (double sign : {1.0, -1.0}) {
    const SpringForce f = stretched_spring_force(sign * stretch, 0, 0);
    EXPECT_NEAR(f.along_t, -sign * mu * f.normal, 1e-12 * f.normal);
  }
}

TEST(OverlapAreaLaw, WallFrictionCapsTheFloorContact) {
  // wall_friction where given, else the grains' friction.
  const double stretch = 1e-3;
  for (const auto& [words, mu_wall] : {std::pair<std::string, double>{"friction 0.9 wall_friction 0.2", 0.2},
                                       std::pair<std::string, double>{"friction 0.3", 0.3}})
    for (double sign : {1.0, -1.0}) {
      const SpringForce f = stretched_spring_force(sign * stretch, 0, 0, words);
      EXPECT_NEAR(f.along_t, -sign * mu_wall * f.normal, 1e-12 * f.normal) << words;
    }
}

TEST(OverlapAreaLaw, WallFrictionLeavesContactsBetweenFreeBodies) {
  // Two free squares overlapping by a 0.02 x 1e-4 rectangle, the spring stretched far past the
  // cap: |F_t| = friction F_n, not wall_friction F_n.
  auto run = setup("overlap_area modulus 1e7 damping 0 friction 0.9 wall_friction 0.2", 1e-6);
  World& w = run->world();
  add_polygon(w, square(Vec2(0, 0), kSide));
  add_polygon(w, square(Vec2(0, kSide - 1e-4), kSide));
  std::size_t k = only_contact(*run);
  Contact& c = w.contacts.records()[k];
  c.tangential_spring = 1e-3;
  c.old_area = kSide * 1e-4;
  k = only_contact(*run);
  const Vec2 f = w.contacts.loads()[k].force, n = w.contacts.records()[k].normal;
  ASSERT_GT(f.dot(n), 0);
  EXPECT_NEAR(std::abs(f.dot(perp(n))), 0.9 * f.dot(n), 1e-12 * f.dot(n));
}

TEST(OverlapAreaLaw, TangentialDashpotIsGammaRootMassTimesKt) {
  // Sliding at u without a stretch: F_t = -c_t u, c_t = gamma sqrt(m 2/7 E) (the floor's mass
  // is infinite, so m_eff = m), well inside the cap.
  const double gamma = 0.3, u = 1e-3, m = kDensity * kSide * kSide;
  const double ct = gamma * std::sqrt(m * 2.0 / 7.0 * kModulus);
  const SpringForce f = stretched_spring_force(0, u, gamma);
  ASSERT_LT(ct * u, 0.5 * f.normal);
  EXPECT_NEAR(f.along_x, -ct * u, 1e-9 * ct * u);
}

}  // namespace
}  // namespace polydem
