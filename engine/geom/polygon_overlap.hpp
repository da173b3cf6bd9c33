#pragma once
// The overlap of two convex polygons (counter-clockwise, world frame) as a polygon, by clipping
// a against each edge line of b (Sutherland-Hodgman; exact for convex polygons). Every corner of
// the result says what it is, because the polygon force law needs the points where the two
// boundaries cross:
//
//          a's boundary               a corner inside b:   kind A
//        .------------.               b corner inside a:   kind B
//        |        S1  x------.        S1, S2 (crossings):  kind Crossing
//        |          / |      |
//        |   piece /  | ...  |        `edge_on_a`: whether the edge leaving the corner runs
//        |        x---'      |        along a's boundary (else along b's); `edge`: which edge
//        '-------S2----------'        of that polygon it runs along (clip_overlap only)
#include "polygon_distance.hpp"

namespace polydem {

enum class OverlapCorner : std::uint8_t { A, B, Crossing };

struct OverlapPolygon {
  static constexpr int kMax = 2 * 64 + 4;  // a convex n-gon and m-gon overlap in <= n + m corners
  int count = 0;
  Vec2 corners[kMax];
  OverlapCorner kind[kMax];
  bool edge_on_a[kMax];
  std::uint8_t edge[kMax];
};

// The overlap of a and b; `out.count` < 3 when they do not overlap in an area.
void clip_overlap(const PolygonView& a, const PolygonView& b, OverlapPolygon& out);

struct OverlapGeometry {
  double area = 0;
  Vec2 centroid{0, 0};
  Vec2 normal{1, 0};  // unit, from a's side to b's
  double chord = 0;   // length of the contact line between the crossings
};

// Area and centroid of the overlap polygon, and the contact normal: perpendicular to the line
// through the boundary crossings S1, S2, pointing from the piece bounded by b's boundary to the
// piece bounded by a's (that is, from a into b). With more than two crossings the pieces'
// normals are combined weighted by their areas; with none (one polygon inside the other) the
// normal falls back to `fallback_direction` (centre of a to centre of b).
OverlapGeometry overlap_geometry(const OverlapPolygon& p, const Vec2& fallback_direction);

}  // namespace polydem
