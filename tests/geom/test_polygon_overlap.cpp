// clip_overlap and overlap_geometry on their own: the overlap polygon of two convex polygons,
// what each of its corners is, its area and centroid, the contact normal and chord. References:
// overlaps worked out by hand (squares, a square and its 45-degree turn, one polygon inside the
// other) and, for random convex pairs, an independent twin: the overlap's area and centroid by
// counting the points of a fine grid that lie in both polygons (point-in-polygon tests, no
// clipping). What the twin does not check: the corner kinds and the normal (the hand cases do),
// and areas below the grid's resolution (the overlap_area law's CGAL twin checks those).
#include "geom/polygon_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace polydem {
namespace {

OverlapPolygon overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  OverlapPolygon out;
  clip_overlap({a.data(), static_cast<int>(a.size())}, {b.data(), static_cast<int>(b.size())}, out);
  return out;
}

std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

int count_of(const OverlapPolygon& p, OverlapCorner kind) {
  int n = 0;
  for (int k = 0; k < p.count; ++k) n += p.kind[k] == kind;
  return n;
}

// The corner of p at `at`, or -1.
int corner_at(const OverlapPolygon& p, const Vec2& at) {
  for (int k = 0; k < p.count; ++k)
    if ((p.corners[k] - at).norm() < 1e-12) return k;
  return -1;
}

TEST(PolygonOverlap, TwoSquaresCornerToCorner) {
  // a = [0,2]^2 and b = [1,3]^2 overlap in [1,2]^2: a's corner (2,2) lies in b, b's corner
  // (1,1) in a, and the boundaries cross at (2,1) and (1,2).
  const OverlapPolygon p = overlap(box(0, 0, 2, 2), box(1, 1, 3, 3));
  ASSERT_EQ(p.count, 4);
  const int a_corner = corner_at(p, {2, 2}), b_corner = corner_at(p, {1, 1});
  const int s1 = corner_at(p, {2, 1}), s2 = corner_at(p, {1, 2});
  ASSERT_GE(a_corner, 0);
  ASSERT_GE(b_corner, 0);
  ASSERT_GE(s1, 0);
  ASSERT_GE(s2, 0);
  EXPECT_EQ(p.kind[a_corner], OverlapCorner::A);
  EXPECT_EQ(p.kind[b_corner], OverlapCorner::B);
  EXPECT_EQ(p.kind[s1], OverlapCorner::Crossing);
  EXPECT_EQ(p.kind[s2], OverlapCorner::Crossing);
  // Counter-clockwise: (1,1) (2,1) (2,2) (1,2). The edge leaving (2,1) runs up a's right edge
  // (a's edge 1), the edge leaving (2,2) along a's top (edge 2); leaving (1,2) it runs down b's
  // left edge (b's edge 3), leaving (1,1) along b's bottom (edge 0).
  EXPECT_TRUE(p.edge_on_a[s1]);
  EXPECT_EQ(p.edge[s1], 1);
  EXPECT_TRUE(p.edge_on_a[a_corner]);
  EXPECT_EQ(p.edge[a_corner], 2);
  EXPECT_FALSE(p.edge_on_a[s2]);
  EXPECT_EQ(p.edge[s2], 3);
  EXPECT_FALSE(p.edge_on_a[b_corner]);
  EXPECT_EQ(p.edge[b_corner], 0);

  const OverlapGeometry g = overlap_geometry(p, {1, 0});
  EXPECT_NEAR(g.area, 1.0, 1e-14);
  EXPECT_NEAR(g.centroid.x(), 1.5, 1e-14);
  EXPECT_NEAR(g.centroid.y(), 1.5, 1e-14);
  // Perpendicular to the chord (2,1)-(1,2), from a into b; the chord is the crossings' distance.
  EXPECT_NEAR(g.normal.x(), std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(g.normal.y(), std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(g.chord, std::sqrt(2.0), 1e-14);
  // From b's side, the normal turns round.
  const OverlapGeometry h = overlap_geometry(overlap(box(1, 1, 3, 3), box(0, 0, 2, 2)), {-1, 0});
  EXPECT_NEAR(h.area, 1.0, 1e-14);
  EXPECT_NEAR(h.normal.x(), -std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(h.normal.y(), -std::sqrt(0.5), 1e-14);
}

TEST(PolygonOverlap, AnEdgePressedIntoAFace) {
  // b = [1.5,3.5] x [0.5,1.5] pushes its left end into a's right face: the overlap is
  // [1.5,2] x [0.5,1.5], with b's two left corners in a and crossings on a's face x = 2.
  const OverlapPolygon p = overlap(box(0, 0, 2, 2), box(1.5, 0.5, 3.5, 1.5));
  ASSERT_EQ(p.count, 4);
  EXPECT_EQ(count_of(p, OverlapCorner::B), 2);
  EXPECT_EQ(count_of(p, OverlapCorner::Crossing), 2);
  EXPECT_EQ(count_of(p, OverlapCorner::A), 0);
  const OverlapGeometry g = overlap_geometry(p, {0, 1});
  EXPECT_NEAR(g.area, 0.5, 1e-14);
  EXPECT_NEAR(g.centroid.x(), 1.75, 1e-14);
  EXPECT_NEAR(g.centroid.y(), 1.0, 1e-14);
  EXPECT_NEAR(g.normal.x(), 1.0, 1e-14);  // the face's normal, not the fallback
  EXPECT_NEAR(g.normal.y(), 0.0, 1e-14);
  EXPECT_NEAR(g.chord, 1.0, 1e-14);
}

TEST(PolygonOverlap, ASquareAndItsTurnMakeARegularOctagon) {
  // [-1,1]^2 and the same square turned by 45 degrees: a regular octagon of inradius 1, area
  // 8 tan(pi/8), every corner a crossing; its centre is the squares'.
  std::vector<Vec2> turned;
  for (int k = 0; k < 4; ++k) {
    const double t = M_PI / 4 + k * M_PI / 2 - M_PI / 4;
    turned.push_back({std::sqrt(2.0) * std::cos(t), std::sqrt(2.0) * std::sin(t)});
  }
  const OverlapPolygon p = overlap(box(-1, -1, 1, 1), turned);
  ASSERT_EQ(p.count, 8);
  EXPECT_EQ(count_of(p, OverlapCorner::Crossing), 8);
  const OverlapGeometry g = overlap_geometry(p, {1, 0});
  EXPECT_NEAR(g.area, 8 * std::tan(M_PI / 8), 1e-14);
  EXPECT_NEAR(g.centroid.x(), 0.0, 1e-14);
  EXPECT_NEAR(g.centroid.y(), 0.0, 1e-14);
  EXPECT_NEAR(g.normal.norm(), 1.0, 1e-14);
}

TEST(PolygonOverlap, OneInsideTheOtherAndApart) {
  const std::vector<Vec2> triangle = {{0.5, 0.5}, {1.5, 0.5}, {0.5, 1.5}};
  // The triangle inside the square: the overlap is the triangle, every corner a's; no
  // crossings, so the normal is the fallback direction, made unit.
  OverlapPolygon p = overlap(triangle, box(0, 0, 2, 2));
  ASSERT_EQ(p.count, 3);
  EXPECT_EQ(count_of(p, OverlapCorner::A), 3);
  OverlapGeometry g = overlap_geometry(p, {0, 3});
  EXPECT_NEAR(g.area, 0.5, 1e-14);
  EXPECT_NEAR(g.centroid.x(), 2.5 / 3, 1e-14);
  EXPECT_NEAR(g.centroid.y(), 2.5 / 3, 1e-14);
  EXPECT_EQ(g.normal, Vec2(0, 1));
  EXPECT_EQ(g.chord, 0.0);
  // The square around the triangle: the triangle's corners, each b's.
  p = overlap(box(0, 0, 2, 2), triangle);
  ASSERT_EQ(p.count, 3);
  EXPECT_EQ(count_of(p, OverlapCorner::B), 3);
  EXPECT_NEAR(overlap_geometry(p, {1, 0}).area, 0.5, 1e-14);
  // Apart, or touching along an edge: no area.
  EXPECT_LT(overlap(box(0, 0, 1, 1), box(2, 0, 3, 1)).count, 3);
  EXPECT_EQ(overlap_geometry(overlap(box(0, 0, 1, 1), box(1, 0, 2, 1)), {1, 0}).area, 0.0);
}

// A random convex polygon: `n` corners at sorted random angles on an ellipse, turned and moved.
std::vector<Vec2> random_convex(std::mt19937& rng, int n, const Vec2& centre) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> angles(n);
  for (double& t : angles) t = 2 * M_PI * u(rng);
  std::sort(angles.begin(), angles.end());
  const double ax = 0.6 + 0.8 * u(rng), ay = 0.6 + 0.8 * u(rng), turn = 2 * M_PI * u(rng);
  std::vector<Vec2> out;
  for (double t : angles) {
    const Vec2 e(ax * std::cos(t), ay * std::sin(t));
    out.push_back(centre + Vec2(std::cos(turn) * e.x() - std::sin(turn) * e.y(),
                                std::sin(turn) * e.x() + std::cos(turn) * e.y()));
  }
  return out;
}

bool inside(const std::vector<Vec2>& poly, const Vec2& x) {
  for (std::size_t k = 0; k < poly.size(); ++k)
    if (cross(poly[(k + 1) % poly.size()] - poly[k], x - poly[k]) < 0) return false;
  return true;
}

TEST(PolygonOverlap, RandomPairsAgreeWithAGridCount) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  const int grid = 500;
  int compared = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const auto a = random_convex(rng, 3 + trial % 8, {0, 0});
    const auto b = random_convex(rng, 3 + (trial * 5) % 9, {u(rng), u(rng)});
    const OverlapPolygon p = overlap(a, b);
    const OverlapGeometry g = overlap_geometry(p, {1, 0});
    // The twin: cells of a grid over [-2.5, 2.5]^2 whose centres lie in both polygons.
    const double lo = -2.5, h = 5.0 / grid;
    double area = 0;
    Vec2 moment(0, 0);
    for (int ix = 0; ix < grid; ++ix)
      for (int iy = 0; iy < grid; ++iy) {
        const Vec2 x(lo + (ix + 0.5) * h, lo + (iy + 0.5) * h);
        if (inside(a, x) && inside(b, x)) {
          area += h * h;
          moment += h * h * x;
        }
      }
    // The grid's error is about its cells along the boundary: perimeter x h.
    const double resolution = 12 * h;
    EXPECT_NEAR(g.area, area, resolution * 1.0) << "trial " << trial;
    if (area < 50 * h) continue;  // too small an overlap for the grid's centroid
    ++compared;
    EXPECT_NEAR(g.centroid.x(), moment.x() / area, h) << "trial " << trial;
    EXPECT_NEAR(g.centroid.y(), moment.y() / area, h) << "trial " << trial;
    // Every corner of the overlap lies in both polygons, and the overlap is convex.
    for (int k = 0; k < p.count; ++k) {
      for (const auto* poly : {&a, &b})
        for (std::size_t e = 0; e < poly->size(); ++e)
          EXPECT_GE(cross((*poly)[(e + 1) % poly->size()] - (*poly)[e], p.corners[k] - (*poly)[e]), -1e-12);
      const Vec2 &c0 = p.corners[k], &c1 = p.corners[(k + 1) % p.count], &c2 = p.corners[(k + 2) % p.count];
      EXPECT_GE(cross(c1 - c0, c2 - c1), -1e-12) << "trial " << trial << " corner " << k;
    }
    EXPECT_NEAR(g.normal.norm(), 1.0, 1e-12);
  }
  EXPECT_GE(compared, 30);  // the random pairs overlap often enough to have compared something
}

}  // namespace
}  // namespace polydem
