// The overlap polygon by clipping against CGAL's exact intersection, the contact normal from the
// boundary crossings, and the two overlap_area plugins side by side on a falling pile.
#include <gtest/gtest.h>

#include <cmath>

#include "force/overlap_area_cgal/cgal_overlap.hpp"
#include "geom/polygon_overlap.hpp"
#include "geom/shape_generator.hpp"
#include "support/posed_polygon.hpp"
#include "support/sanitizer_scale.hpp"
#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

using test::Posed;
using test::place;

TEST(OverlapArea, ClippedAreaMatchesCgalExactArea) {
  Rng rng(99);
  int compared = 0;
  double worst = 0;
  const int pairs = test::sanitizer_scaled(100000, 100);
  for (int k = 0; k < pairs; ++k) {
    const int na = 3 + static_cast<int>(rng.uniform() * 10), nb = 3 + static_cast<int>(rng.uniform() * 10);
    const Posed a = place(roundish_polygon_corners(na, 1, rng.uniform(0.4, 1), 0.8, rng), Vec2(0, 0), 0);
    // Offsets from deep overlap to a graze, as in a dense packing.
    const double r = rng.uniform(0.8, 2.2);
    const double t = rng.uniform(0, 2 * M_PI);
    const Posed b = place(roundish_polygon_corners(nb, rng.uniform(0.5, 1.5), rng.uniform(0.4, 1), 0.8, rng),
                          Vec2(r * std::cos(t), r * std::sin(t)), rng.uniform(0, 6.3));
    OverlapPolygon clipped;
    clip_overlap(a.view(), b.view(), clipped);
    const double fast = overlap_geometry(clipped, Vec2(1, 0)).area;
    const double exact = cgal_overlap_area(a.view(), b.view());
    if (exact == 0) {
      ASSERT_EQ(fast, 0.0) << "pair " << k;
      continue;
    }
    ++compared;
    worst = std::max(worst, std::abs(fast - exact) / exact);
    // Grazing overlaps (area ~1e-6 of the polygons) lose digits to cancellation in any double
    // computation; require 1e-12 relative where the overlap is at least 1e-4 of a polygon.
    if (exact > 1e-4) ASSERT_NEAR(fast, exact, 1e-12 * exact) << "pair " << k;
    else ASSERT_NEAR(fast, exact, 1e-15) << "pair " << k;
  }
  EXPECT_GT(compared, 3 * pairs / 10);
  RecordProperty("worst_relative_area_error", std::to_string(worst));
}

TEST(OverlapArea, CornerKindsMatchCgal) {
  Rng rng(3);
  for (int k = 0; k < test::sanitizer_scaled(2000, 4); ++k) {
    const Posed a = place(roundish_polygon_corners(7, 1, 1, 0.8, rng), Vec2(0, 0), 0);
    const Posed b = place(roundish_polygon_corners(7, 1, 1, 0.8, rng), Vec2(rng.uniform(0.5, 1.8), rng.uniform(-0.5, 0.5)), 1);
    OverlapPolygon fast, exact;
    clip_overlap(a.view(), b.view(), fast);
    cgal_clip_overlap(a.view(), b.view(), exact);
    if (exact.count < 3) continue;
    ASSERT_EQ(fast.count, exact.count) << "pair " << k;
    int crossings_fast = 0, crossings_exact = 0;
    for (int c = 0; c < fast.count; ++c) {
      crossings_fast += fast.kind[c] == OverlapCorner::Crossing;
      crossings_exact += exact.kind[c] == OverlapCorner::Crossing;
    }
    ASSERT_EQ(crossings_fast, crossings_exact) << "pair " << k;
    const OverlapGeometry gf = overlap_geometry(fast, Vec2(1, 0)), ge = overlap_geometry(exact, Vec2(1, 0));
    ASSERT_NEAR(gf.normal.dot(ge.normal), 1.0, 1e-9) << "pair " << k;
  }
}

TEST(OverlapArea, TwoSquaresKnownOverlap) {
  const Posed a{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed b{{{0.5, 0.25}, {1.5, 0.25}, {1.5, 1.25}, {0.5, 1.25}}};
  OverlapPolygon p;
  clip_overlap(a.view(), b.view(), p);
  const OverlapGeometry g = overlap_geometry(p, Vec2(1, 0));
  EXPECT_DOUBLE_EQ(g.area, 0.5 * 0.75);
  EXPECT_NEAR(g.centroid.x(), 0.75, 1e-15);
  EXPECT_NEAR(g.centroid.y(), 0.625, 1e-15);
  // Crossings at (1, 0.25) and (0.5, 1): the normal is perpendicular to that line, from a to b.
  const Vec2 expected = Vec2(0.75, 0.5).normalized();
  EXPECT_NEAR(g.normal.dot(expected), 1.0, 1e-14);
  EXPECT_NEAR(g.chord, std::hypot(0.5, 0.75), 1e-15);
}

TEST(OverlapArea, SideBySideSquaresPushApartAlongTheLine) {
  const Posed a{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed b{{{0.9, 0.2}, {1.9, 0.2}, {1.9, 1.2}, {0.9, 1.2}}};
  OverlapPolygon p;
  clip_overlap(a.view(), b.view(), p);
  const OverlapGeometry g = overlap_geometry(p, Vec2(1, 0));
  EXPECT_NEAR(g.area, 0.1 * 0.8, 1e-15);
  // The crossings (1, 0.2) and (0.9, 1) make a line that leans, so the Matuttis normal leans
  // too: perpendicular to it, (0.8, 0.1) normalised, not the face normal (1, 0).
  EXPECT_NEAR(g.normal.dot(Vec2(0.8, 0.1).normalized()), 1.0, 1e-14);
}

// The shortcuts of clip_overlap: a polygon inside every line of the other is the overlap itself,
// corner for corner; one wholly beyond a line has none; and a line that crosses a's bounding
// circle near its rim still cuts (the circle test may skip only lines that cannot cut).
TEST(OverlapArea, InsideOutsideAndGrazingLines) {
  const Posed big{{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}}};
  const Posed small = place({{0.3, 0}, {0, 0.3}, {-0.3, 0}, {0, -0.3}}, Vec2(0.5, -0.4), 0.3);
  OverlapPolygon p;
  clip_overlap(small.view(), big.view(), p);
  ASSERT_EQ(p.count, 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(p.corners[k], small.corners[k]);
    EXPECT_EQ(p.kind[k], OverlapCorner::A);
  }
  const Posed beyond = place({{0.3, 0}, {0, 0.3}, {-0.3, 0}, {0, -0.3}}, Vec2(2.31, 0), 0);
  clip_overlap(beyond.view(), big.view(), p);
  EXPECT_LT(p.count, 3);
  // A corner of the diamond 1e-6 inside the square's right face: its bounding circle reaches past
  // that face, so the face must cut, leaving a sliver triangle of area depth^2.
  const Posed poking = place({{0.3, 0}, {0, 0.3}, {-0.3, 0}, {0, -0.3}}, Vec2(2.3 - 1e-6, 0), 0);
  clip_overlap(poking.view(), big.view(), p);
  const OverlapGeometry g = overlap_geometry(p, Vec2(1, 0));
  EXPECT_NEAR(g.area, 1e-12, 1e-16);
  EXPECT_NEAR(g.area, cgal_overlap_area(poking.view(), big.view()), 1e-18);
}

// Heptagons falling into a box: the clipped and the exact twin give the same trajectory within
// rounding. Rounding differences grow through the collisions (measured: 1e-17 m after 2000
// steps, 3e-14 m after 6000, 1e-11 m after 20000); the bound leaves room for that growth and
// is still a millionth of a particle. CGAL makes this the slowest unit test (~8 s).
TEST(OverlapArea, TwinPluginsGiveTheSameTrajectory) {
  const std::string base = R"(
timestep 2e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.1 ylo 0 yhi 0.3
source fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.08 count 30 shape roundish corners 7 radii 0.006 seed 8
narrowphase closest_feature
integrator velocity_verlet
)";
  auto fast = test::run_case(base + "force overlap_area modulus 1e6 damping 0.3 friction 0.5\nrun 6000\n");
  auto exact = test::run_case(base + "force overlap_area_cgal modulus 1e6 damping 0.3 friction 0.5\nrun 6000\n");
  const ParticleStore& f = fast->world().bodies;
  const ParticleStore& e = exact->world().bodies;
  std::size_t touching = 0;
  for (const Contact& c : fast->world().contacts.records()) touching += c.touching;
  EXPECT_GT(touching, 20u);
  double worst = 0;
  for (std::size_t i = 0; i < f.size(); ++i) worst = std::max(worst, (f.position[i] - e.position[i]).norm());
  EXPECT_LT(worst, 1e-9) << "largest position difference (m)";
  EXPECT_NE(state_hash(f), state_hash(e)) << "the twins compute differently; equal bits would mean one ran twice";
}

}  // namespace
}  // namespace polydem
