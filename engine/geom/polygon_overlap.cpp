#include "polygon_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace polydem {

void clip_overlap(const PolygonView& a, const PolygonView& b, OverlapPolygon& out) {
  OverlapPolygon scratch;
  OverlapPolygon* in = &out;
  OverlapPolygon* next = &scratch;
  in->count = a.count;
  for (int k = 0; k < a.count; ++k) {
    in->corners[k] = a.corners[k];
    in->kind[k] = OverlapCorner::A;
    in->edge_on_a[k] = true;
  }
  for (int e = 0; e < b.count && in->count > 0; ++e) {
    const Vec2& e0 = b.corners[e];
    const Vec2 d = b.corners[e + 1 == b.count ? 0 : e + 1] - e0;
    // Signed distance (times |d|) to the edge's line, positive inside b (to the left).
    auto side = [&](const Vec2& p) { return cross(d, p - e0); };
    next->count = 0;
    auto emit = [&](const Vec2& p, OverlapCorner kind, bool on_a) {
      const int k = next->count++;
      next->corners[k] = p;
      next->kind[k] = kind;
      next->edge_on_a[k] = on_a;
    };
    for (int k = 0; k < in->count; ++k) {
      const int l = k + 1 == in->count ? 0 : k + 1;
      const Vec2& p = in->corners[k];
      const Vec2& q = in->corners[l];
      const double sp = side(p), sq = side(q);
      // The edge p -> q runs along a's boundary when p says so; where it crosses this line of
      // b it makes a crossing, else (it ran along an earlier line of b) a corner of b.
      const OverlapCorner made = in->edge_on_a[k] ? OverlapCorner::Crossing : OverlapCorner::B;
      const bool p_in = sp >= 0, q_in = sq >= 0;
      if (p_in != q_in) {
        const Vec2 x = p + (sp / (sp - sq)) * (q - p);
        // Leaving b: the new corner's edge runs along this line of b. Entering: along p -> q.
        emit(x, made, q_in ? in->edge_on_a[k] : false);
      }
      if (q_in) emit(q, in->kind[l], in->edge_on_a[l]);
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

  // Walk the pieces between consecutive crossings.
  int first = -1;
  for (int k = 0; k < p.count && first < 0; ++k)
    if (p.kind[k] == OverlapCorner::Crossing) first = k;
  Vec2 sum(0, 0);
  if (first >= 0) {
    Vec2 piece[OverlapPolygon::kMax];
    int k = first;
    do {
      // The piece from crossing k along the boundary to the next crossing, closed by the chord.
      int n = 0;
      const bool along_a = p.edge_on_a[k];
      int l = k;
      do {
        piece[n++] = p.corners[l];
        l = l + 1 == p.count ? 0 : l + 1;
      } while (p.kind[l] != OverlapCorner::Crossing);
      piece[n++] = p.corners[l];
      const Vec2 chord = p.corners[l] - p.corners[k];
      const double length = chord.norm();
      if (length > 0) {
        g.chord = std::max(g.chord, length);
        double piece_area;
        Vec2 piece_moment;
        area_and_moment(piece, n, p.corners[k], piece_area, piece_moment);
        // The piece lies to the left of its run, so to the right of the chord k -> l; the chord's
        // normal into the piece is (chord.y, -chord.x). Pieces along a point into b's side.
        Vec2 into_piece(chord.y() / length, -chord.x() / length);
        sum += std::abs(piece_area) * (along_a ? into_piece : Vec2(-into_piece));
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
