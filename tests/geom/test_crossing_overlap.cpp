// The overlap from two boundary crossings against the general clip and CGAL's exact area, on
// known triangles, and its promise that the warm start changes only the speed, never the bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "force/overlap_area_cgal/cgal_overlap.hpp"
#include "geom/crossing_overlap.hpp"
#include "geom/shape_generator.hpp"
#include "support/posed_polygon.hpp"
#include "support/sanitizer_scale.hpp"

namespace polydem {
namespace {

using test::Posed;
using test::place;

bool same_bits(const OverlapGeometry& x, const OverlapGeometry& y) {
  return std::memcmp(&x.area, &y.area, sizeof(double)) == 0 && x.centroid == y.centroid &&
         x.normal == y.normal && std::memcmp(&x.chord, &y.chord, sizeof(double)) == 0;
}

// A pair of polygons from deep overlap to a graze (`shallow`: the packing's near-touching pairs
// of like heptagons only).
struct RandomPair {
  Posed a, b;
};
RandomPair random_pair(Rng& rng, bool shallow) {
  const int na = shallow ? 7 : 3 + static_cast<int>(rng.uniform() * 10);
  const int nb = shallow ? 7 : 3 + static_cast<int>(rng.uniform() * 10);
  const double r = shallow ? rng.uniform(1.6, 2.0) : rng.uniform(0.8, 2.2);
  const double t = rng.uniform(0, 2 * M_PI);
  return {place(roundish_polygon_corners(na, 1, shallow ? 1 : rng.uniform(0.4, 1), 0.8, rng), Vec2(0, 0), 0),
          place(roundish_polygon_corners(nb, shallow ? 1 : rng.uniform(0.5, 1.5), shallow ? 1 : rng.uniform(0.4, 1),
                                         0.8, rng),
                Vec2(r * std::cos(t), r * std::sin(t)), rng.uniform(0, 6.3))};
}

TEST(CrossingOverlap, AgreesWithTheClipAndWithCgal) {
  Rng rng(2026);
  const int pairs = test::sanitizer_scaled(40000, 200);
  int overlapping = 0, by_crossings = 0;
  for (int k = 0; k < pairs; ++k) {
    const RandomPair p = random_pair(rng, k % 2 == 0);
    OverlapPolygon clipped;
    clip_overlap(p.a.view(), p.b.view(), clipped);
    const OverlapGeometry ref = overlap_geometry(clipped, Vec2(1, 0));
    CrossingEdges at;
    const OverlapGeometry g = warm_overlap_geometry(p.a.view(), p.b.view(), at, Vec2(1, 0));
    const double exact = cgal_overlap_area(p.a.view(), p.b.view());
    if (exact == 0) {
      ASSERT_EQ(g.area, 0.0) << "pair " << k;
      continue;
    }
    ++overlapping;
    OverlapGeometry unused;
    by_crossings += overlap_at_crossings(p.a.view(), p.b.view(), at, Vec2(1, 0), unused);
    // As for the clip: 1e-12 relative where the overlap is at least 1e-4 of a polygon, grazes
    // lose digits to cancellation in any double computation.
    if (exact > 1e-4) {
      ASSERT_NEAR(g.area, exact, 1e-12 * exact) << "pair " << k;
      ASSERT_NEAR((g.centroid - ref.centroid).norm(), 0, 1e-12) << "pair " << k;
      ASSERT_NEAR(g.normal.dot(ref.normal), 1.0, 1e-12) << "pair " << k;
      ASSERT_NEAR(g.chord, ref.chord, 1e-12) << "pair " << k;
    } else {
      ASSERT_NEAR(g.area, exact, 1e-15) << "pair " << k;
      if (exact > 1e-10) {
        ASSERT_NEAR(g.normal.dot(ref.normal), 1.0, 1e-6) << "pair " << k;
      }
    }
  }
  // Shallow pairs cross twice, so most overlaps must have come from the crossings, not the clip.
  EXPECT_GT(overlapping, pairs / 3);
  EXPECT_GT(by_crossings, 6 * overlapping / 10);
  RecordProperty("overlaps_by_crossings", std::to_string(by_crossings) + " of " + std::to_string(overlapping));
}

TEST(CrossingOverlap, AnyWarmStartGivesTheSameBits) {
  Rng rng(7);
  int tried = 0;
  const int pairs = test::sanitizer_scaled(4000, 40);
  for (int k = 0; k < pairs; ++k) {
    const RandomPair p = random_pair(rng, k % 2 == 0);
    const int n = p.a.view().count, m = p.b.view().count;
    CrossingEdges found;
    const OverlapGeometry cold = warm_overlap_geometry(p.a.view(), p.b.view(), found, Vec2(1, 0));
    if (!(cold.area > 0)) continue;
    for (int guess = 0; guess < 30; ++guess) {
      CrossingEdges at;
      if (guess > 0) {  // guess 0: the edges just found
        at.a_in = static_cast<std::uint8_t>(rng.uniform() * n);
        at.b_in = static_cast<std::uint8_t>(rng.uniform() * m);
        at.a_out = static_cast<std::uint8_t>(rng.uniform() * n);
        at.b_out = static_cast<std::uint8_t>(rng.uniform() * m);
      } else {
        at = found;
      }
      const CrossingEdges before = at;
      OverlapGeometry direct;
      if (overlap_at_crossings(p.a.view(), p.b.view(), before, Vec2(1, 0), direct)) {
        // Only the true crossings pass the checks.
        ASSERT_EQ(before.a_in, found.a_in) << "pair " << k;
        ASSERT_EQ(before.b_in, found.b_in) << "pair " << k;
        ASSERT_EQ(before.a_out, found.a_out) << "pair " << k;
        ASSERT_EQ(before.b_out, found.b_out) << "pair " << k;
      }
      ASSERT_TRUE(same_bits(warm_overlap_geometry(p.a.view(), p.b.view(), at, Vec2(1, 0)), cold)) << "pair " << k;
      ++tried;
    }
  }
  EXPECT_GT(tried, 30 * pairs / 4);  // a third or more of the pairs overlap
}

// One polygon sliding and turning against another, step by step as in a run: the last step's
// crossings nearly always still hold, and the result is the cold one to the bit.
TEST(CrossingOverlap, WarmStartFollowsASlidingPair) {
  Rng rng(11);
  const std::vector<Vec2> shape_a = roundish_polygon_corners(7, 1, 1, 0.8, rng);
  const std::vector<Vec2> shape_b = roundish_polygon_corners(7, 1, 1, 0.8, rng);
  const Posed a = place(shape_a, Vec2(0, 0), 0);
  CrossingEdges at;
  int steps = 0, still_held = 0;
  for (int s = 0; s < 2000; ++s) {
    const double phase = 2 * M_PI * s / 2000;
    // Circling a at about the distance of touching, turning slowly.
    const Posed b = place(shape_b, 1.85 * Vec2(std::cos(phase), std::sin(phase)), 3 * phase);
    OverlapGeometry unused;
    const bool held = overlap_at_crossings(a.view(), b.view(), at, Vec2(1, 0), unused);
    const OverlapGeometry warm = warm_overlap_geometry(a.view(), b.view(), at, Vec2(1, 0));
    CrossingEdges none;
    ASSERT_TRUE(same_bits(warm, warm_overlap_geometry(a.view(), b.view(), none, Vec2(1, 0)))) << "step " << s;
    if (warm.area > 0) {
      ++steps;
      still_held += held;
    }
  }
  ASSERT_GT(steps, 200);
  EXPECT_GT(still_held, 9 * steps / 10);
  RecordProperty("warm_start_held", std::to_string(still_held) + " of " + std::to_string(steps));
}

// A square's corner pushed h into another square's face: the triangle of area h^2, centroid h/3
// under the face, normal across the face, chord 2h. The square whose corner pokes in is a (its
// arc has the corner) or b (its arc has the corner, a's has none).
TEST(CrossingOverlap, CornerIntoFaceKnownTriangle) {
  const double h = 0.01, r = std::sqrt(0.5);
  const Posed square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed diamond{{{0.5, 1 - h}, {0.5 + r, 1 - h + r}, {0.5, 1 - h + 2 * r}, {0.5 - r, 1 - h + r}}};
  for (const bool diamond_is_a : {false, true}) {
    const Posed& a = diamond_is_a ? diamond : square;
    const Posed& b = diamond_is_a ? square : diamond;
    CrossingEdges at;
    const OverlapGeometry g = warm_overlap_geometry(a.view(), b.view(), at, Vec2(1, 0));
    OverlapGeometry again;
    ASSERT_TRUE(overlap_at_crossings(a.view(), b.view(), at, Vec2(1, 0), again)) << diamond_is_a;
    EXPECT_NEAR(g.area, h * h, 1e-15);
    EXPECT_NEAR(g.centroid.x(), 0.5, 1e-14);
    EXPECT_NEAR(g.centroid.y(), 1 - h / 3, 1e-14);
    EXPECT_NEAR(g.chord, 2 * h, 1e-14);
    const Vec2 a_to_b = diamond_is_a ? Vec2(0, -1) : Vec2(0, 1);
    EXPECT_NEAR(g.normal.dot(a_to_b), 1.0, 1e-14) << diamond_is_a;
  }
}

// No overlap, and one polygon inside the other (no crossings at all): the clip decides, and the
// warm start is left unknown.
TEST(CrossingOverlap, ApartAndInsideFallBackToTheClip) {
  const Posed big{{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}}};
  const Posed small{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed far{{{5, 0}, {6, 0}, {6, 1}, {5, 1}}};
  CrossingEdges at;
  EXPECT_NEAR(warm_overlap_geometry(small.view(), big.view(), at, Vec2(1, 0)).area, 1.0, 1e-15);
  EXPECT_EQ(at.a_in, CrossingEdges::kUnknown);
  EXPECT_EQ(warm_overlap_geometry(far.view(), big.view(), at, Vec2(1, 0)).area, 0.0);
  EXPECT_EQ(at.b_out, CrossingEdges::kUnknown);
}

}  // namespace
}  // namespace polydem
