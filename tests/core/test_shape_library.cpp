// Shapes: mass properties against closed forms, the polygon's normalised frame (centroid at the
// origin, counter-clockwise corners, outward unit normals), what make_polygon refuses, and the
// library's sharing of identical shapes.
#include "core/shape_library.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/posed_polygon.hpp"

namespace polydem {
namespace {

constexpr double kTol = 1e-12;

// Relative closeness, for quantities whose scale varies (areas, fourth powers of lengths).
::testing::AssertionResult near_rel(double actual, double expected, double rel = kTol) {
  if (std::abs(actual - expected) <= rel * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " differs from " << expected << " by more than " << rel
                                       << " relative";
}

using test::regular_polygon;

TEST(MakeDisc, AreaAndSecondMoment) {
  for (double r : {0.001, 0.5, 3.0}) {
    const Shape s = make_disc(r);
    EXPECT_EQ(s.kind, ShapeKind::Disc);
    EXPECT_EQ(s.radius, r);
    EXPECT_TRUE(near_rel(s.area, M_PI * r * r));
    EXPECT_TRUE(near_rel(s.second_moment, M_PI * std::pow(r, 4) / 2));
    EXPECT_TRUE(s.vertices.empty());
    EXPECT_TRUE(s.edge_normals.empty());
  }
}

TEST(MakeDisc, RejectsNonPositiveOrNonFiniteRadius) {
  EXPECT_THROW(make_disc(0), ShapeError);
  EXPECT_THROW(make_disc(-1), ShapeError);
  EXPECT_THROW(make_disc(std::nan("")), ShapeError);
  EXPECT_THROW(make_disc(INFINITY), ShapeError);
}

// A w x h rectangle centred at (cx, cy), given clockwise: the polygon must come out
// counter-clockwise about its centroid with the rectangle's mass properties.
TEST(MakePolygon, OffCentreClockwiseRectangle) {
  const double w = 3.0, h = 1.2, cx = 5.0, cy = -2.0;
  const std::vector<Vec2> clockwise = {{cx - w / 2, cy - h / 2}, {cx - w / 2, cy + h / 2},
                                       {cx + w / 2, cy + h / 2}, {cx + w / 2, cy - h / 2}};
  Vec2 centroid(99, 99);
  const Shape s = make_polygon(clockwise, &centroid);
  EXPECT_EQ(s.kind, ShapeKind::Polygon);
  EXPECT_TRUE(near_rel(s.area, w * h));
  EXPECT_TRUE(near_rel(s.second_moment, w * h * (w * w + h * h) / 12));
  EXPECT_NEAR(centroid.x(), cx, kTol);
  EXPECT_NEAR(centroid.y(), cy, kTol);
  EXPECT_TRUE(near_rel(s.radius, 0.5 * std::hypot(w, h)));

  ASSERT_EQ(s.vertices.size(), 4u);
  ASSERT_EQ(s.edge_normals.size(), 4u);
  // Centroid at the origin: for a rectangle the corners' mean, and every corner at the half diagonal.
  Vec2 mean(0, 0);
  for (const Vec2& v : s.vertices) {
    mean += v / 4.0;
    EXPECT_NEAR(v.norm(), 0.5 * std::hypot(w, h), kTol);
  }
  EXPECT_NEAR(mean.norm(), 0, kTol);
  // The same corners, shifted: each output corner is an input corner minus the centre.
  for (const Vec2& v : s.vertices) {
    bool found = false;
    for (const Vec2& c : clockwise) found = found || (v + Vec2(cx, cy) - c).norm() < kTol;
    EXPECT_TRUE(found) << v.transpose();
  }
  // Counter-clockwise: every turn is to the left, and the signed area is positive.
  double twice_area = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2& a = s.vertices[k];
    const Vec2& b = s.vertices[(k + 1) % 4];
    const Vec2& c = s.vertices[(k + 2) % 4];
    EXPECT_GT(cross(b - a, c - b), 0) << "corner " << (k + 1) % 4;
    twice_area += cross(a, b);
  }
  EXPECT_TRUE(near_rel(0.5 * twice_area, w * h));
}

TEST(MakePolygon, EdgeNormalsAreUnitAndOutward) {
  const std::vector<Vec2> clockwise = {{1, 1}, {1, 2}, {4, 2}, {4, 1}};
  for (const Shape& s : {make_polygon(clockwise), make_polygon(regular_polygon(7, 0.3, {2, 2}, 0.1))}) {
    const std::size_t n = s.vertices.size();
    ASSERT_EQ(s.edge_normals.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& a = s.vertices[k];
      const Vec2& b = s.vertices[(k + 1) % n];
      const Vec2& normal = s.edge_normals[k];
      EXPECT_NEAR(normal.norm(), 1, kTol);
      EXPECT_NEAR(normal.dot(b - a), 0, kTol);  // perpendicular to its edge
      // Outward: every other corner lies behind the edge's line.
      for (std::size_t m = 0; m < n; ++m)
        if (m != k && m != (k + 1) % n) {
          EXPECT_LT(normal.dot(s.vertices[m] - a), 0) << "edge " << k;
        }
    }
  }
}

TEST(MakePolygon, RectangleNormalsAlongTheAxes) {
  const Shape s = make_polygon({{0, 0}, {2, 0}, {2, 1}, {0, 1}});  // counter-clockwise from (0,0)
  // Edge k runs from corner k to corner k+1: bottom, right, top, left.
  const std::vector<Vec2> expected = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR((s.edge_normals[k] - expected[k]).norm(), 0, kTol) << k;
  EXPECT_NEAR((s.vertices[0] - Vec2(-1, -0.5)).norm(), 0, kTol);  // the order is kept when already CCW
}

TEST(MakePolygon, RegularHexagonPolarMoment) {
  for (double side : {0.01, 1.0, 2.5}) {
    Vec2 centroid;
    const Shape s = make_polygon(regular_polygon(6, side, {0.3, -0.7}, 0.2), &centroid);
    EXPECT_TRUE(near_rel(s.area, 3 * std::sqrt(3.0) / 2 * side * side, 1e-12));
    EXPECT_TRUE(near_rel(s.second_moment, 5 * std::sqrt(3.0) / 8 * std::pow(side, 4), 1e-12));
    EXPECT_TRUE(near_rel(s.radius, side, 1e-12));  // a regular hexagon's circumradius is its side
    EXPECT_NEAR((centroid - Vec2(0.3, -0.7)).norm(), 0, 1e-12);
  }
}

TEST(MakePolygon, Triangle) {
  // Right triangle with legs a, b: area ab/2, centroid at (a/3, b/3), J = ab(a^2+b^2)/36.
  const double a = 3, b = 2;
  Vec2 centroid;
  const Shape s = make_polygon({{0, 0}, {a, 0}, {0, b}}, &centroid);
  EXPECT_TRUE(near_rel(s.area, a * b / 2));
  EXPECT_TRUE(near_rel(s.second_moment, a * b * (a * a + b * b) / 36));
  EXPECT_NEAR((centroid - Vec2(a / 3, b / 3)).norm(), 0, kTol);
}

TEST(MakePolygon, CornerCountLimits) {
  EXPECT_THROW(make_polygon({}), ShapeError);
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}}), ShapeError);
  EXPECT_NO_THROW(make_polygon(regular_polygon(3, 1)));
  EXPECT_NO_THROW(make_polygon(regular_polygon(kMaxPolygonCorners, 1)));
  try {
    make_polygon(regular_polygon(kMaxPolygonCorners + 1, 1));
    ADD_FAILURE() << "65 corners accepted";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("65"), std::string::npos) << e.what();
  }
}

TEST(MakePolygon, RejectsNonConvexQuadrilateral) {
  // An arrowhead: corner (2,1) points inwards. Both orientations.
  std::vector<Vec2> dart = {{0, 0}, {2, 1}, {4, 0}, {2, 4}};
  EXPECT_THROW(make_polygon(dart), ShapeError);
  std::reverse(dart.begin(), dart.end());
  EXPECT_THROW(make_polygon(dart), ShapeError);
}

TEST(MakePolygon, RejectsSelfIntersectingQuadrilateral) {
  EXPECT_THROW(make_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), ShapeError);  // symmetric bow tie: no area
  EXPECT_THROW(make_polygon({{0, 0}, {2, 2}, {2, 0}, {0, 1}}), ShapeError);  // lopsided bow tie
}

TEST(MakePolygon, RejectsStarThatWindsTwice) {
  // A pentagram visits the pentagon's corners 0,2,4,1,3: every turn is to the left, but the
  // outline winds twice around its centre, so it is not convex.
  const std::vector<Vec2> pentagon = regular_polygon(5, 1);
  const std::vector<Vec2> star = {pentagon[0], pentagon[2], pentagon[4], pentagon[1], pentagon[3]};
  EXPECT_THROW(make_polygon(star), ShapeError);
}

TEST(MakePolygon, RejectsDegenerateOutlines) {
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}, {2, 0}}), ShapeError);                  // collinear
  EXPECT_THROW(make_polygon({{0, 0}, {1, 1}, {2, 2}, {3, 3}}), ShapeError);          // collinear
  EXPECT_THROW(make_polygon({{1, 1}, {1, 1}, {1, 1}}), ShapeError);                  // one point
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}), ShapeError);  // corner on an edge
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}), ShapeError);  // repeated corner
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}, {std::nan(""), 1}}), ShapeError);       // not finite
}

TEST(ShapeLibrary, SharesIdenticalShapes) {
  ShapeLibrary lib;
  const std::uint32_t a = lib.add(make_disc(0.01));
  const std::uint32_t b = lib.add(make_disc(0.02));
  const std::uint32_t a2 = lib.add(make_disc(0.01));
  EXPECT_EQ(a, a2);
  EXPECT_NE(a, b);
  EXPECT_EQ(lib.size(), 2u);

  const std::vector<Vec2> rect = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const std::uint32_t p = lib.add(make_polygon(rect));
  // The same rectangle elsewhere in the plane normalises to the same corners.
  const std::uint32_t p2 = lib.add(make_polygon({{5, 5}, {7, 5}, {7, 6}, {5, 6}}));
  const std::uint32_t q = lib.add(make_polygon({{0, 0}, {3, 0}, {3, 1}, {0, 1}}));
  EXPECT_EQ(p, p2);
  EXPECT_NE(p, q);
  EXPECT_NE(p, a);
  EXPECT_NE(p, b);
  EXPECT_EQ(lib.size(), 4u);
  EXPECT_EQ(lib[a].radius, 0.01);
  EXPECT_EQ(lib[b].radius, 0.02);
  EXPECT_EQ(lib[q].kind, ShapeKind::Polygon);
  EXPECT_DOUBLE_EQ(lib[q].area, 3.0);
}

TEST(ShapeLibrary, DiscAndPolygonWithTheSameRadiusStayApart) {
  ShapeLibrary lib;
  const Shape square = make_polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  const std::uint32_t p = lib.add(square);
  const std::uint32_t d = lib.add(make_disc(square.radius));
  EXPECT_NE(p, d);
  EXPECT_EQ(lib[d].kind, ShapeKind::Disc);
  EXPECT_EQ(lib[p].kind, ShapeKind::Polygon);
}

}  // namespace
}  // namespace polydem
