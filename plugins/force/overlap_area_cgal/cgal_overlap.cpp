#include "cgal_overlap.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <list>

namespace polydem {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

Polygon to_cgal(const PolygonView& p) {
  Polygon out;
  for (int k = 0; k < p.count; ++k) out.push_back(Point(p.corners[k].x(), p.corners[k].y()));
  return out;
}

// The intersection's outer boundary (two convex polygons meet in one convex piece, or none).
bool intersect(const PolygonView& a, const PolygonView& b, Polygon& result) {
  std::list<PolygonWithHoles> pieces;
  CGAL::intersection(to_cgal(a), to_cgal(b), std::back_inserter(pieces));
  if (pieces.empty()) return false;
  result = pieces.front().outer_boundary();
  if (result.orientation() == CGAL::CLOCKWISE) result.reverse_orientation();
  return result.size() >= 3;
}

}  // namespace

void cgal_clip_overlap(const PolygonView& a, const PolygonView& b, OverlapPolygon& out) {
  out.count = 0;
  Polygon result;
  if (!intersect(a, b, result)) return;
  const Polygon pa = to_cgal(a), pb = to_cgal(b);
  const std::size_t n = result.size();
  for (std::size_t k = 0; k < n && out.count < OverlapPolygon::kMax; ++k) {
    const Point& p = result[k];
    const Point& q = result[(k + 1) % n];
    const bool on_a = pa.bounded_side(p) == CGAL::ON_BOUNDARY;
    const bool on_b = pb.bounded_side(p) == CGAL::ON_BOUNDARY;
    const int i = out.count++;
    // Round the exact values once (to_double of a lazy number is only its interval estimate).
    out.corners[i] = Vec2(CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())));
    // A corner of the result on both boundaries is where they cross (or touch).
    out.kind[i] = on_a && on_b ? OverlapCorner::Crossing : on_a ? OverlapCorner::A : OverlapCorner::B;
    out.edge_on_a[i] = pa.bounded_side(CGAL::midpoint(p, q)) == CGAL::ON_BOUNDARY;
  }
}

double cgal_overlap_area(const PolygonView& a, const PolygonView& b) {
  Polygon result;
  return intersect(a, b, result) ? CGAL::to_double(CGAL::exact(result.area())) : 0.0;
}

}  // namespace polydem
