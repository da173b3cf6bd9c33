// Polygon mass properties against CGAL: area from CGAL's Polygon_2, centroid and polar second
// moment in CGAL's exact number type from the corners as given (off-centre, any orientation),
// for random convex polygons of 3 to 64 corners.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <gtest/gtest.h>

#include "core/shape_library.hpp"
#include "geom/shape_generator.hpp"

namespace polydem {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;

// The exact value rounded once: to_double of a lazy number returns its interval's estimate,
// which widens with every operation.
double rounded(const FT& x) { return CGAL::to_double(CGAL::exact(x)); }

TEST(ShapeLibraryCgal, AreaCentroidAndSecondMomentAreExact) {
  Rng rng(64);
  for (int k = 0; k < 500; ++k) {
    const int n = 3 + k % 62;
    std::vector<Vec2> corners = roundish_polygon_corners(n, rng.uniform(0.001, 2), rng.uniform(0.2, 1), 0.9, rng);
    const Vec2 offset(rng.uniform(-10, 10), rng.uniform(-10, 10));
    for (Vec2& c : corners) c += offset;
    if (k % 2) std::reverse(corners.begin(), corners.end());  // clockwise input too

    CGAL::Polygon_2<Kernel> poly;
    for (const Vec2& c : corners) poly.push_back(Kernel::Point_2(c.x(), c.y()));
    const FT area = CGAL::abs(poly.area());
    // Centroid and second moment about the origin, exactly, then moved to the centroid.
    FT cx = 0, cy = 0, j = 0;
    for (std::size_t a = 0; a < poly.size(); ++a) {
      const auto& p = poly[a];
      const auto& q = poly[(a + 1) % poly.size()];
      const FT w = p.x() * q.y() - q.x() * p.y();
      cx += w * (p.x() + q.x());
      cy += w * (p.y() + q.y());
      j += w * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x() + p.y() * p.y() + p.y() * q.y() + q.y() * q.y());
    }
    const FT signed_area = poly.area();
    cx /= 6 * signed_area;
    cy /= 6 * signed_area;
    const FT j_centroid = CGAL::abs(j / 12) - area * (cx * cx + cy * cy);

    Vec2 centroid;
    const Shape s = make_polygon(corners, &centroid);
    const double a = rounded(area);
    EXPECT_NEAR(s.area, a, 1e-12 * a) << n << " corners";
    const double scale = std::sqrt(a);
    EXPECT_NEAR(centroid.x(), rounded(cx), 1e-12 * (std::abs(offset.x()) + scale)) << n << " corners";
    EXPECT_NEAR(centroid.y(), rounded(cy), 1e-12 * (std::abs(offset.y()) + scale)) << n << " corners";
    const double jj = rounded(j_centroid);
    // The engine computes about the centroid after shifting, so it loses nothing to the offset.
    EXPECT_NEAR(s.second_moment, jj, 1e-12 * jj) << n << " corners";
  }
}

}  // namespace
}  // namespace polydem
