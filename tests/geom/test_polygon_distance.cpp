// closest_feature_distance against its exhaustive twin on 10^5 random pairs of convex polygons,
// with constructed parallel-edge and corner-on-corner cases: the same overlap verdict for every
// pair, and the same distance to 1e-12 relative for separated ones; warm starts from stale
// features must not change the answer.
#include "geom/polygon_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geom/shape_generator.hpp"
#include "support/posed_polygon.hpp"

namespace polydem {
namespace {

using test::Posed;
using test::place;

void expect_twins_agree(const Posed& a, const Posed& b, int hint_a, int hint_b, const std::string& what) {
  const PolygonDistance fast = closest_feature_distance(a.view(), b.view(), hint_a, hint_b);
  const PolygonDistance slow = exhaustive_distance(a.view(), b.view());
  ASSERT_EQ(fast.overlap, slow.overlap) << what << " exhaustive distance " << slow.distance;
  if (!slow.overlap) {
    ASSERT_NEAR(fast.distance, slow.distance, 1e-12 * slow.distance) << what;
    // The closest points are where the distance says.
    ASSERT_NEAR((fast.point_b - fast.point_a).norm(), fast.distance, 1e-12 * (1 + fast.distance)) << what;
  }
}

TEST(PolygonDistance, TwinsAgreeOnRandomPairs) {
  Rng rng(2024);
  int overlapping = 0, separated = 0;
  for (int k = 0; k < 100000; ++k) {
    const int na = 3 + static_cast<int>(rng.uniform() * 12), nb = 3 + static_cast<int>(rng.uniform() * 12);
    const auto la = roundish_polygon_corners(na, rng.uniform(0.5, 2), rng.uniform(0.3, 1), rng.uniform(0, 0.9), rng);
    const auto lb = roundish_polygon_corners(nb, rng.uniform(0.5, 2), rng.uniform(0.3, 1), rng.uniform(0, 0.9), rng);
    const Posed a = place(la, Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(0, 6.3));
    const Posed b = place(lb, Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(0, 6.3));
    // Cold starts, and warm starts from arbitrary (stale) corners.
    const bool cold = rng.uniform() < 0.3;
    const int ha = cold ? -1 : static_cast<int>(rng.uniform() * na);
    const int hb = cold ? -1 : static_cast<int>(rng.uniform() * nb);
    expect_twins_agree(a, b, ha, hb, "pair " + std::to_string(k));
    (exhaustive_distance(a.view(), b.view()).overlap ? overlapping : separated)++;
  }
  EXPECT_GT(overlapping, 10000);  // both verdicts well represented
  EXPECT_GT(separated, 10000);
}

TEST(PolygonDistance, ParallelEdgesAndCornerOnCorner) {
  const auto square = regular_polygon_corners(4, std::sqrt(0.5), M_PI / 4);  // unit square
  const auto hexagon = regular_polygon_corners(6, 1.0);
  Rng rng(5);
  for (double gap : {0.5, 1e-3, 1e-9, -1e-9, -1e-3}) {
    for (int k = 0; k < 50; ++k) {
      const double turn = rng.uniform(0, 6.3);
      const Vec2 along(std::cos(turn), std::sin(turn));
      // Face to face: two squares turned alike, offset along a face normal (parallel edges).
      const Posed a = place(square, Vec2(0, 0), turn);
      const Posed b = place(square, (1 + gap) * along, turn);
      expect_twins_agree(a, b, -1, -1, "faces, gap " + std::to_string(gap));
      expect_twins_agree(a, b, 2, 0, "faces warm, gap " + std::to_string(gap));
      // Corner to corner: squares on the diagonal.
      const Vec2 diagonal = rotate(Vec2(1, 1), std::cos(turn), std::sin(turn));
      const Posed c = place(square, diagonal * (1 + gap), turn);
      expect_twins_agree(a, c, -1, -1, "corners, gap " + std::to_string(gap));
      // Hexagons face to face (distance between opposite faces is sqrt(3)).
      const Posed h1 = place(hexagon, Vec2(0, 0), turn);
      const Vec2 face = rotate(Vec2(std::cos(M_PI / 6), std::sin(M_PI / 6)), std::cos(turn), std::sin(turn));
      const Posed h2 = place(hexagon, face * (std::sqrt(3.0) + gap), turn);
      expect_twins_agree(h1, h2, 3, 1, "hexagons, gap " + std::to_string(gap));
    }
  }
}

TEST(PolygonDistance, ExactTouchingIsNotOverlap) {
  // Integer corners: the shared edge and the shared corner are exact in floating point.
  const Posed a{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed face{{{1, 0}, {2, 0}, {2, 1}, {1, 1}}};
  const Posed corner{{{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  for (const Posed* b : {&face, &corner}) {
    EXPECT_FALSE(exhaustive_distance(a.view(), b->view()).overlap);
    EXPECT_FALSE(closest_feature_distance(a.view(), b->view(), -1, -1).overlap);
    EXPECT_EQ(closest_feature_distance(a.view(), b->view(), 0, 2).distance, 0.0);
  }
}

TEST(PolygonDistance, KnownDistances) {
  const Posed a{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const Posed right{{{3, 0.5}, {4, 0}, {4, 1}}};  // corner (3, 0.5) faces a's right edge
  const PolygonDistance d = closest_feature_distance(a.view(), right.view(), -1, -1);
  EXPECT_FALSE(d.overlap);
  EXPECT_DOUBLE_EQ(d.distance, 2.0);
  EXPECT_EQ(d.feature_b, 0);
  const Posed diagonal{{{2, 2}, {3, 2}, {3, 3}, {2, 3}}};
  EXPECT_DOUBLE_EQ(closest_feature_distance(a.view(), diagonal.view(), -1, -1).distance, std::sqrt(2.0));
}

TEST(PolygonDistance, WarmStartFollowsSmallMotions) {
  // A heptagon circling another: the features found last step start the next search, and the
  // answer always equals the reference.
  const auto hept = regular_polygon_corners(7, 1.0);
  int fa = -1, fb = -1;
  for (int step = 0; step < 2000; ++step) {
    const double t = step * 0.005;
    const Posed a = place(hept, Vec2(0, 0), 0.3 * t);
    const Posed b = place(hept, Vec2(2.05 * std::cos(t), 2.05 * std::sin(t)), -t);
    const PolygonDistance fast = closest_feature_distance(a.view(), b.view(), fa, fb);
    const PolygonDistance slow = exhaustive_distance(a.view(), b.view());
    ASSERT_EQ(fast.overlap, slow.overlap) << "step " << step;
    if (!slow.overlap) {
      ASSERT_NEAR(fast.distance, slow.distance, 1e-12 * slow.distance) << "step " << step;
    }
    fa = fast.feature_a;
    fb = fast.feature_b;
  }
}

// A floor slab (a long thin rectangle) and small heptagons whose lowest corner is a nanometre to
// ten micrometres below or above its top: the origin of the Minkowski difference then lies
// within ~1e-10 of its size from a long simplex edge. The first case is one a 120-heptagon pour
// (cases/heap_small.case) met: the search stopped on the wrong side and called a corner 1e-6 m
// deep a gap of 5e-7 m, for one step.
TEST(PolygonDistance, SmallPolygonGrazingALongSlab) {
  const Posed slab{{{-0.62, -0.02}, {0.62, -0.02}, {0.62, 0}, {-0.62, 0}}};
  const Posed heptagon{{{0.21523773756867859, 0.0065729079151480938},
                        {0.213831807230798, 0.0023642115509135741},
                        {0.21560640937649833, 5.0726836097999065e-07},
                        {0.21977421183524262, -1.0533006926270391e-06},
                        {0.22163838141323866, 0.0027637599247426082},
                        {0.22089342512809046, 0.0058115635674394917},
                        {0.21836719119447046, 0.0073565460469114542}}};
  expect_twins_agree(slab, heptagon, 3, 3, "the pour's case");
  EXPECT_TRUE(closest_feature_distance(slab.view(), heptagon.view(), 3, 3).overlap);

  Rng rng(7);
  int overlapping = 0;
  for (int k = 0; k < 20000; ++k) {
    const double half = rng.uniform(0.05, 2), thick = rng.uniform(0.005, 0.05);
    const Posed floor{{{-half, -thick}, {half, -thick}, {half, 0}, {-half, 0}}};
    const auto local = roundish_polygon_corners(7, 0.005, rng.uniform(0.7, 1), rng.uniform(0, 0.5), rng);
    Posed small = place(local, Vec2(rng.uniform(-half + 0.01, half - 0.01), 0), rng.uniform(0, 6.3));
    double lowest = small.corners[0].y();
    for (const Vec2& c : small.corners) lowest = std::min(lowest, c.y());
    const double depth = (rng.uniform() < 0.5 ? -1 : 1) * std::pow(10.0, rng.uniform(-9, -5));
    for (Vec2& c : small.corners) c.y() += depth - lowest;  // lowest corner at `depth` above the top
    const int ha = static_cast<int>(rng.uniform() * 4), hb = static_cast<int>(rng.uniform() * 7);
    const std::string what = "grazing pair " + std::to_string(k) + " depth " + std::to_string(depth);
    if (rng.uniform() < 0.5) expect_twins_agree(floor, small, ha, hb, what);
    else expect_twins_agree(small, floor, hb, ha, what);
    overlapping += depth < 0;
  }
  EXPECT_GT(overlapping, 5000);
}

}  // namespace
}  // namespace polydem
