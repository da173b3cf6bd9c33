#include "crossing_overlap.hpp"

#include "corner_index.hpp"

namespace polydem {

namespace {

// k mod n for 0 <= k < 2n.
inline int wrap(int k, int n) { return k >= n ? k - n : k; }

// p's side of the line e0 -> e1, times |e1 - e0|: positive to the left, which is inside for an
// edge of a counter-clockwise polygon.
inline double side(const Vec2& e0, const Vec2& e1, const Vec2& p) { return cross(e1 - e0, p - e0); }

// Whether point c lies inside or on the polygon p: on the inner side of every edge.
[[gnu::noinline]] bool inside(const Vec2& c, const PolygonView& p) {
  for (int e = 0; e < p.count; ++e)
    if (side(p.corners[e], p.corners[next_corner(e, p.count)], c) < 0) return false;
  return true;
}

// Whether c lies inside or on the quadrilateral of p's corners e - 1, e, e + 1 and e + 2: its
// edge e, the edges on either side, and the diagonal that closes them. By convexity a part of p,
// and the part where a corner lies that crossed edge e by a step's motion: four tests instead
// of one per edge (a heptagon's seven). The edges' tests are those inside() makes,
// so a corner on one of them gets the same verdict; only a corner within rounding of p's corner
// e - 1 or e + 2 could be judged otherwise, and then the result differs by a rounding error.
inline bool inside_near_edge(const Vec2& c, const PolygonView& p, int e) {
  const int n = p.count;
  const int before = prev_corner(e, n), after = next_corner(e, n), beyond = next_corner(after, n);
  const Vec2 &p0 = p.corners[before], &p1 = p.corners[e], &p2 = p.corners[after], &p3 = p.corners[beyond];
  return side(p1, p2, c) >= 0 && side(p0, p1, c) >= 0 && side(p2, p3, c) >= 0 && side(p3, p0, c) >= 0;
}

// Whether corners c[first], c[first + 1], ... (count of them, indices wrapping) all lie inside
// or on the polygon p, whose edge `near` they crossed: each is tried against the part of p
// around that edge first (polygons of four corners or more), then against all of p.
inline bool corners_inside(const Vec2* c, int n, int first, int count, const PolygonView& p, int near) {
  const bool quick = p.count >= 4;
  for (int s = 0, k = first; s < count; ++s, k = next_corner(k, n)) {
    if (quick && inside_near_edge(c[k], p, near)) continue;
    if (!inside(c[k], p)) return false;
  }
  return true;
}

// One crossing: edge p0 -> p1 of one polygon enters the other polygon through its edge q0 -> q1.
// Half-open: p0 strictly outside q's line, p1 inside or on it; q0 inside or on p's line, q1
// strictly outside. Gives the parameters along both edges (t along p, u along q).
bool enters(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1, double& t, double& u) {
  const double s0 = side(q0, q1, p0), s1 = side(q0, q1, p1);
  if (!(s0 < 0 && s1 >= 0)) return false;
  const double r0 = side(p0, p1, q0), r1 = side(p0, p1, q1);
  if (!(r0 >= 0 && r1 < 0)) return false;
  t = s0 / (s0 - s1);
  u = r0 / (r0 - r1);
  return true;
}

// Adds the edge p -> q (relative to the origin) to twice the area and six times its moment.
inline void add_edge(const Vec2& p, const Vec2& q, double& twice, Vec2& moment) {
  const double w = cross(p, q);
  twice += w;
  moment += w * (p + q);
}

}  // namespace

bool overlap_at_crossings(const PolygonView& a, const PolygonView& b, const CrossingEdges& at,
                          const Vec2& fallback_direction, OverlapGeometry& g) {
  const int n = a.count, m = b.count;
  if (at.a_in >= n || at.b_in >= m || at.a_out >= n || at.b_out >= m) return false;
  const Vec2 &a_in0 = a.corners[at.a_in], &a_in1 = a.corners[next_corner(at.a_in, n)];
  const Vec2 &b_in0 = b.corners[at.b_in], &b_in1 = b.corners[next_corner(at.b_in, m)];
  const Vec2 &a_out0 = a.corners[at.a_out], &a_out1 = a.corners[next_corner(at.a_out, n)];
  const Vec2 &b_out0 = b.corners[at.b_out], &b_out1 = b.corners[next_corner(at.b_out, m)];
  double t1, u1, t2, u2;
  // S1: a enters b. S2: a leaves b, which is b entering a there.
  if (!enters(a_in0, a_in1, b_in0, b_in1, t1, u1)) return false;
  if (!enters(b_out0, b_out1, a_out0, a_out1, u2, t2)) return false;
  // Both crossings on one edge: the arc between them is that edge's piece when S1 comes first
  // along it (a's edge cuts a corner of b off); the other way round, the arc would be all the
  // rest of the polygon, a deep overlap left to the clip.
  if (at.a_in == at.a_out && !(t1 < t2)) return false;
  if (at.b_in == at.b_out && !(u2 < u1)) return false;
  // a's corners a_in + 1 .. a_out lie inside b, b's corners b_out + 1 .. b_in inside a. (The
  // indices are below the counts: a wrap is one subtraction, not a division.)
  const int a_arc = wrap(at.a_out - at.a_in + n, n);
  const int b_arc = wrap(at.b_in - at.b_out + m, m);
  if (!corners_inside(a.corners, n, next_corner(at.a_in, n), a_arc, b, at.b_in)) return false;
  if (!corners_inside(b.corners, m, next_corner(at.b_out, m), b_arc, a, at.a_out)) return false;

  // The overlap polygon S1, a's arc, S2, b's arc, counter-clockwise; moments about S1.
  const Vec2 s1 = a_in0 + t1 * (a_in1 - a_in0);
  const Vec2 s2 = a_out0 + t2 * (a_out1 - a_out0);
  double twice = 0;
  Vec2 moment(0, 0);
  Vec2 p(0, 0);  // S1 - S1
  for (int s = 0, k = next_corner(at.a_in, n); s < a_arc; ++s, k = next_corner(k, n)) {
    const Vec2 q = a.corners[k] - s1;
    add_edge(p, q, twice, moment);
    p = q;
  }
  const Vec2 chord = s2 - s1;
  add_edge(p, chord, twice, moment);
  p = chord;
  for (int s = 0, k = next_corner(at.b_out, m); s < b_arc; ++s, k = next_corner(k, m)) {
    const Vec2 q = b.corners[k] - s1;
    add_edge(p, q, twice, moment);
    p = q;
  }
  // The closing edge back to S1 (the origin) adds nothing.
  g = OverlapGeometry{};
  const double area = 0.5 * twice;
  if (!(area > 0)) return true;  // touching boundaries: no overlap area
  g.area = area;
  g.centroid = s1 + moment / (6.0 * area);
  // Both pieces share the chord, so the normal is the chord's, towards a's arc (into b).
  const double length = chord.norm();
  g.chord = length;
  if (length > 0) g.normal = Vec2(chord.y() / length, -chord.x() / length);
  else if (fallback_direction.norm() > 0) g.normal = fallback_direction.normalized();
  return true;
}

bool crossing_edges_of(const OverlapPolygon& p, CrossingEdges& at) {
  at = CrossingEdges{};
  int in = -1, out = -1, crossings = 0;
  for (int k = 0; k < p.count; ++k) {
    if (p.kind[k] != OverlapCorner::Crossing) continue;
    ++crossings;
    (p.edge_on_a[k] ? in : out) = k;
  }
  if (crossings != 2 || in < 0 || out < 0) return false;
  // Each crossing's edge leaves along one polygon; the one before it arrives along the other.
  const int before_in = prev_corner(in, p.count), before_out = prev_corner(out, p.count);
  if (p.edge_on_a[before_in] || !p.edge_on_a[before_out]) return false;
  at.a_in = p.edge[in];
  at.b_in = p.edge[before_in];
  at.a_out = p.edge[before_out];
  at.b_out = p.edge[out];
  return true;
}

OverlapGeometry clipped_overlap_geometry(const PolygonView& a, const PolygonView& b, CrossingEdges& at,
                                         const Vec2& fallback_direction) {
  OverlapGeometry g;
  OverlapPolygon clipped;
  clip_overlap(a, b, clipped);
  if (crossing_edges_of(clipped, at) && overlap_at_crossings(a, b, at, fallback_direction, g)) return g;
  return overlap_geometry(clipped, fallback_direction);
}

}  // namespace polydem
