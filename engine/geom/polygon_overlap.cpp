#include "polygon_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace polydem {

void clip_overlap(const PolygonView& a, const PolygonView& b, OverlapPolygon& out) {
  // Most of b's edge lines cannot cut a in a packing's shallow contacts: a's bounding disc lies
  // wholly inside them. Those are skipped (one test each, not one per corner), and the clipping
  // starts at the line a's centre is farthest outside, the face a presses into, which leaves a
  // small piece for the rest. So the clip tests fewer lines and corners than clipping by every
  // line, and takes less time (bench/HISTORY.md, "engine/geom/polygon_overlap.cpp: the lines
  // that cannot cut skipped").
  Vec2 centre(0, 0);
  for (int k = 0; k < a.count; ++k) centre += a.corners[k];
  centre /= a.count;
  double radius2 = 0;
  for (int k = 0; k < a.count; ++k) radius2 = std::max(radius2, (a.corners[k] - centre).squaredNorm());
  radius2 *= 1 + 1e-9;  // far above the rounding of the centre, far below any overlap that matters
  bool cuts[OverlapPolygon::kMax];
  int first = -1;
  double most_outside = 0;
  for (int e = 0; e < b.count; ++e) {
    const Vec2& e0 = b.corners[e];
    const Vec2 d = b.corners[e + 1 == b.count ? 0 : e + 1] - e0;
    const double s = cross(d, centre - e0);  // distance of the centre times |d|, positive inside b
    const bool clear = s * s >= radius2 * d.squaredNorm();
    if (clear && s < 0) {  // a lies wholly outside this line of b: no overlap
      out.count = 0;
      return;
    }
    cuts[e] = !clear;
    if (!clear && (first < 0 || s < most_outside)) {
      most_outside = s;
      first = e;
    }
  }
  OverlapPolygon scratch;
  OverlapPolygon* in = &out;
  OverlapPolygon* next = &scratch;
  in->count = a.count;
  for (int k = 0; k < a.count; ++k) {
    in->corners[k] = a.corners[k];
    in->kind[k] = OverlapCorner::A;
    in->edge_on_a[k] = true;
    in->edge[k] = static_cast<std::uint8_t>(k);
  }
  if (first < 0) return;  // a inside every line of b: a is the overlap
  double side[OverlapPolygon::kMax];  // signed distance (times |d|) to the line, positive inside b
  for (int step = 0, e = first; step < b.count && in->count > 0; ++step, e = e + 1 == b.count ? 0 : e + 1) {
    if (!cuts[e]) continue;
    const Vec2& e0 = b.corners[e];
    const Vec2 d = b.corners[e + 1 == b.count ? 0 : e + 1] - e0;
    bool all_inside = true;
    for (int k = 0; k < in->count; ++k) {
      side[k] = cross(d, in->corners[k] - e0);
      all_inside = all_inside && side[k] >= 0;
    }
    if (all_inside) continue;  // the piece left needs no cut here
    next->count = 0;
    auto emit = [&](const Vec2& p, OverlapCorner kind, bool on_a, std::uint8_t edge) {
      const int k = next->count++;
      next->corners[k] = p;
      next->kind[k] = kind;
      next->edge_on_a[k] = on_a;
      next->edge[k] = edge;
    };
    for (int k = 0; k < in->count; ++k) {
      const int l = k + 1 == in->count ? 0 : k + 1;
      const double sp = side[k], sq = side[l];
      // The edge p -> q runs along a's boundary when p says so; where it crosses this line of
      // b it makes a crossing, else (it ran along an earlier line of b) a corner of b.
      const OverlapCorner made = in->edge_on_a[k] ? OverlapCorner::Crossing : OverlapCorner::B;
      const bool p_in = sp >= 0, q_in = sq >= 0;
      if (p_in != q_in) {
        const Vec2& p = in->corners[k];
        const Vec2 x = p + (sp / (sp - sq)) * (in->corners[l] - p);
        // Leaving b: the new corner's edge runs along this line of b. Entering: along p -> q.
        if (q_in) emit(x, made, in->edge_on_a[k], in->edge[k]);
        else emit(x, made, false, static_cast<std::uint8_t>(e));
      }
      if (q_in) emit(in->corners[l], in->kind[l], in->edge_on_a[l], in->edge[l]);
    }
    std::swap(in, next);
  }
  // Only the corners in use: the rest of the arrays was never written, and copying an unset
  // bool is undefined behaviour (UBSan: "not a valid value for type 'bool'").
  if (in != &out) {
    out.count = in->count;
    std::copy_n(in->corners, in->count, out.corners);
    std::copy_n(in->kind, in->count, out.kind);
    std::copy_n(in->edge_on_a, in->count, out.edge_on_a);
    std::copy_n(in->edge, in->count, out.edge);
  }
}

namespace {

// Area (signed, counter-clockwise positive) and area moment of the polygon c[0..n), relative
// to `origin` for accuracy.
void area_and_moment(const Vec2* c, int n, const Vec2& origin, double& area, Vec2& moment) {
  double twice = 0;
  Vec2 m(0, 0);
  for (int k = 0; k < n; ++k) {
    const Vec2 p = c[k] - origin, q = c[k + 1 == n ? 0 : k + 1] - origin;
    const double w = cross(p, q);
    twice += w;
    m += w * (p + q);
  }
  area = 0.5 * twice;
  moment = m / 6.0;  // centroid = origin + moment / area
}

}  // namespace

OverlapGeometry overlap_geometry(const OverlapPolygon& p, const Vec2& fallback_direction) {
  OverlapGeometry g;
  if (p.count < 3) return g;
  const Vec2 origin = p.corners[0];
  Vec2 moment;
  area_and_moment(p.corners, p.count, origin, g.area, moment);
  if (!(g.area > 0)) {
    g.area = 0;
    return g;
  }
  g.centroid = origin + moment / g.area;

  // Walk the pieces between consecutive crossings, each weighted by its area.
  int first = -1;
  for (int k = 0; k < p.count && first < 0; ++k)
    if (p.kind[k] == OverlapCorner::Crossing) first = k;
  Vec2 sum(0, 0);
  if (first >= 0) {
    int k = first;
    do {
      // The piece runs from crossing k along the boundary to the next crossing l, closed by the
      // chord l -> k; its area is the fan from corner k over the run (no copy of the piece).
      const bool along_a = p.edge_on_a[k];
      double twice_area = 0;
      int l = k;
      do {
        const int m = l + 1 == p.count ? 0 : l + 1;
        twice_area += cross(p.corners[l] - p.corners[k], p.corners[m] - p.corners[k]);
        l = m;
      } while (p.kind[l] != OverlapCorner::Crossing);
      const Vec2 chord = p.corners[l] - p.corners[k];
      const double length = chord.norm();
      if (length > 0) {
        g.chord = std::max(g.chord, length);
        // The piece lies to the left of its run, so to the right of the chord k -> l; the chord's
        // normal into the piece is (chord.y, -chord.x). Pieces along a point into b's side.
        Vec2 into_piece(chord.y() / length, -chord.x() / length);
        sum += 0.5 * std::abs(twice_area) * (along_a ? into_piece : Vec2(-into_piece));
      }
      k = l;
    } while (k != first);
  }
  const double norm = sum.norm();
  if (norm > 0) g.normal = sum / norm;
  else if (fallback_direction.norm() > 0) g.normal = fallback_direction.normalized();
  return g;
}

}  // namespace polydem
