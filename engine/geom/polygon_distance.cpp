#include "polygon_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "corner_index.hpp"

namespace polydem {
namespace {

// Squared distance from p to the segment [e0, e1], and the nearest point on it. The one kernel
// both implementations end with, so that equal features give equal bits.
inline double corner_edge(const Vec2& p, const Vec2& e0, const Vec2& e1, Vec2& nearest) {
  const Vec2 e = e1 - e0;
  const double t = std::clamp((p - e0).dot(e) / e.squaredNorm(), 0.0, 1.0);
  nearest = e0 + t * e;
  return (p - nearest).squaredNorm();
}

struct Best {
  double d2 = std::numeric_limits<double>::infinity();
  Vec2 pa{0, 0}, pb{0, 0};
  int fa = 0, fb = 0;
  // Corner `c` of a against edge (e, e+1) of b.
  void corner_of_a(const PolygonView& a, int c, const PolygonView& b, int e) {
    Vec2 q;
    const double d2_ = corner_edge(a.corners[c], b.corners[e], b.corners[next_corner(e, b.count)], q);
    if (d2_ < d2) *this = {d2_, a.corners[c], q, c, (q - b.corners[e]).squaredNorm() <= (q - b.corners[next_corner(e, b.count)]).squaredNorm() ? e : next_corner(e, b.count)};
  }
  void corner_of_b(const PolygonView& a, int e, const PolygonView& b, int c) {
    Vec2 p;
    const double d2_ = corner_edge(b.corners[c], a.corners[e], a.corners[next_corner(e, a.count)], p);
    if (d2_ < d2) *this = {d2_, p, b.corners[c], (p - a.corners[e]).squaredNorm() <= (p - a.corners[next_corner(e, a.count)]).squaredNorm() ? e : next_corner(e, a.count), c};
  }
};

PolygonDistance finish(const Best& best) {
  PolygonDistance r;
  r.distance = std::sqrt(best.d2);
  r.point_a = best.pa;
  r.point_b = best.pb;
  r.feature_a = best.fa;
  r.feature_b = best.fb;
  return r;
}

// Corner of p furthest along d, climbing from `from`: on a convex polygon the projections rise
// and fall once around the outline, so the first local maximum is the maximum.
int support(const PolygonView& p, const Vec2& d, int from) {
  int k = from;
  double best = d.dot(p.corners[k]);
  for (;;) {
    const double up = d.dot(p.corners[next_corner(k, p.count)]);
    if (up > best) {
      k = next_corner(k, p.count);
      best = up;
      continue;
    }
    const double down = d.dot(p.corners[prev_corner(k, p.count)]);
    if (down > best) {
      k = prev_corner(k, p.count);
      best = down;
      continue;
    }
    return k;
  }
}

// A point of the Minkowski difference a - b, with the corners it came from.
struct Point {
  Vec2 w;
  int ia, ib;
};

// Closest point to the origin of the segment [p, q]; reduces the simplex to the part that holds it.
Vec2 reduce_segment(Point* s, int& count) {
  const Vec2 e = s[1].w - s[0].w;
  const double t = -s[0].w.dot(e) / e.squaredNorm();
  if (!(t > 0)) {
    count = 1;
    return s[0].w;
  }
  if (!(t < 1)) {
    s[0] = s[1];
    count = 1;
    return s[0].w;
  }
  return s[0].w + t * e;
}

}  // namespace

bool polygons_overlap(const PolygonView& a, const PolygonView& b) {
  // Edge (e0, e1) of a counter-clockwise polygon has the outward normal (dy, -dx); the other
  // polygon is separated by it when all its corners lie on or beyond the edge's line.
  auto separates = [](const PolygonView& p, const PolygonView& q) {
    for (int k = 0; k < p.count; ++k) {
      const Vec2& e0 = p.corners[k];
      const Vec2 d = p.corners[next_corner(k, p.count)] - e0;
      const Vec2 n(d.y(), -d.x());
      bool all_beyond = true;
      for (int j = 0; j < q.count && all_beyond; ++j) all_beyond = n.dot(q.corners[j] - e0) >= 0;
      if (all_beyond) return true;
    }
    return false;
  };
  return !separates(a, b) && !separates(b, a);
}

PolygonDistance exhaustive_distance(const PolygonView& a, const PolygonView& b) {
  if (polygons_overlap(a, b)) {
    PolygonDistance r;
    r.overlap = true;
    return r;
  }
  Best best;
  for (int c = 0; c < a.count; ++c)
    for (int e = 0; e < b.count; ++e) best.corner_of_a(a, c, b, e);
  for (int c = 0; c < b.count; ++c)
    for (int e = 0; e < a.count; ++e) best.corner_of_b(a, e, b, c);
  return finish(best);
}

PolygonDistance closest_feature_distance(const PolygonView& a, const PolygonView& b, int hint_a, int hint_b) {
  if (hint_a < 0 || hint_a >= a.count || hint_b < 0 || hint_b >= b.count) {
    // A new pair: start from the corners that face each other across the centres.
    const Vec2 towards_b = b.corners[0] - a.corners[0];
    hint_a = support(a, towards_b, 0);
    hint_b = support(b, -towards_b, 0);
  }
  // 2D GJK on the Minkowski difference a - b: the distance is that of the origin to it.
  Point s[3];
  int count = 1;
  s[0] = {a.corners[hint_a] - b.corners[hint_b], hint_a, hint_b};
  Vec2 v = s[0].w;
  // The largest |w|^2 met: v is known to about 1e-16 of that size, not of its own. A small
  // polygon grazing a 1.2 m floor slab put the origin 3e-11 m from a simplex edge 1.2 m long,
  // and the rounding of v then pointed the search away from the corner that was 1e-6 m deep.
  double scale2 = v.squaredNorm();
  bool converged = false;
  for (int iteration = 0; iteration < 64 && !converged; ++iteration) {
    const double vv = v.squaredNorm();
    // The origin on the simplex, or too near it (1e-10 of the size) for v to say which side it
    // is on: decided below by separating axes.
    if (vv <= 1e-20 * scale2) break;
    const int ia = support(a, -v, s[count - 1].ia);
    const int ib = support(b, v, s[count - 1].ib);
    const Point w{a.corners[ia] - b.corners[ib], ia, ib};
    scale2 = std::max(scale2, w.w.squaredNorm());
    // None that gets closer: v is the closest point of the difference.
    if (vv - v.dot(w.w) <= 1e-14 * vv) {
      converged = true;
      break;
    }
    // A point already held, yet one that gets closer: only rounding in v does that. The
    // search cannot go on from it; separating axes decide.
    bool seen = false;
    for (int k = 0; k < count; ++k) seen = seen || (s[k].ia == ia && s[k].ib == ib);
    if (seen) break;
    s[count++] = w;
    if (count == 2) {
      v = reduce_segment(s, count);
      continue;
    }
    // A triangle: the origin inside means overlap; else keep the edge (or corner) nearest it.
    const double area = cross(s[1].w - s[0].w, s[2].w - s[0].w);
    const double c0 = cross(s[1].w, s[2].w), c1 = cross(s[2].w, s[0].w), c2 = cross(s[0].w, s[1].w);
    if ((area > 0 && c0 > 0 && c1 > 0 && c2 > 0) || (area < 0 && c0 < 0 && c1 < 0 && c2 < 0)) {
      PolygonDistance r;
      r.overlap = true;
      r.feature_a = ia;
      r.feature_b = ib;
      return r;
    }
    double best = std::numeric_limits<double>::infinity();
    Point keep[2] = {s[0], s[1]};  // the loop below replaces them unless every distance is NaN
    int keep_count = 0;
    for (int k = 0; k < 3; ++k) {
      Point edge[2] = {s[k], s[(k + 1) % 3]};
      int n = 2;
      const Vec2 p = reduce_segment(edge, n);
      if (p.squaredNorm() < best) {
        best = p.squaredNorm();
        keep[0] = edge[0];
        keep[1] = edge[1];
        keep_count = n;
        v = p;
      }
    }
    s[0] = keep[0];
    s[1] = keep[1];
    count = keep_count;
  }
  if (!converged) {
    // The origin on or next to the simplex (touching, grazing), or no convergence: the
    // reference decides. Rare, so its cost does not matter.
    PolygonDistance r = exhaustive_distance(a, b);
    return r;
  }
  // The closest features are among the simplex corners and their edges.
  Best best;
  for (int k = 0; k < count; ++k) {
    for (int m = 0; m < count; ++m) {
      best.corner_of_a(a, s[k].ia, b, s[m].ib);
      best.corner_of_a(a, s[k].ia, b, prev_corner(s[m].ib, b.count));
      best.corner_of_b(a, s[m].ia, b, s[k].ib);
      best.corner_of_b(a, prev_corner(s[m].ia, a.count), b, s[k].ib);
    }
  }
  return finish(best);
}

}  // namespace polydem
