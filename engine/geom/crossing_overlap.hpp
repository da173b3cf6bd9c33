#pragma once
// The overlap of two convex polygons from the two points where their boundaries cross: the
// packing's common case, found in constant time from the last step's crossing edges, as the
// distance kernel finds closest features from the last step's.
//
//              a                  a's boundary enters b at S1 (a's edge a_in, b's edge b_in)
//        .-----------.            and leaves at S2 (a_out, b_out). Between them the overlap
//        |     S1    |            is a's arc S1 -> S2 (a's corners inside b) and b's arc
//        |   .-x--.  |            S2 -> S1 (b's corners inside a).
//        |  /  |   \ |
//        '-x---'    \|            Checked, not assumed: both pairs of edges cross, a's arc lies
//         S2   b     '            in b and b's arc in a. By convexity, a and b then overlap in
//                                 that polygon and nowhere else (the chord S1 S2 splits each).
//
// The result depends on the geometry only, never on the warm start: the same overlap comes out
// whether the edges came from the last step, from clipping, or were guessed (the crossing tests
// are half-open, so a crossing through a corner belongs to one pair of edges).
#include "polygon_overlap.hpp"

namespace polydem {

// The overlap of a and b (counter-clockwise, world frame) if their boundaries cross at exactly
// the edges `at`; false otherwise (also for kUnknown), and `g` is then left as it was.
bool overlap_at_crossings(const PolygonView& a, const PolygonView& b, const CrossingEdges& at,
                          const Vec2& fallback_direction, OverlapGeometry& g);

// The crossing edges of a clipped overlap polygon (clip_overlap's, which records its edges);
// false, with `at` unknown, unless its boundaries cross exactly twice.
bool crossing_edges_of(const OverlapPolygon& p, CrossingEdges& at);

// The overlap geometry of a and b, as overlap_geometry(clip_overlap(a, b)) gives it: first from
// the crossings `at` (the warm start); when those no longer hold, by clipping, and `at` is set
// to the crossings found (kUnknown with no overlap, or more than two crossings). Inline, with
// the clip out of line: nearly every call in a packing's step takes the crossings, and a call
// of its own costs a noticeable part of what the kernel does (bench/HISTORY.md,
// "engine/geom/crossing_overlap.hpp: the warm start inline").
OverlapGeometry clipped_overlap_geometry(const PolygonView& a, const PolygonView& b, CrossingEdges& at,
                                         const Vec2& fallback_direction);
inline OverlapGeometry warm_overlap_geometry(const PolygonView& a, const PolygonView& b, CrossingEdges& at,
                                             const Vec2& fallback_direction) {
  OverlapGeometry g;
  if (overlap_at_crossings(a, b, at, fallback_direction, g)) return g;
  return clipped_overlap_geometry(a, b, at, fallback_direction);
}

}  // namespace polydem
