"""Multi-sphere clumps for polygon particles: a convex polygon -> n overlapping discs (issue 30).

The peers (YADE, LIGGGHTS, LAMMPS) run a polygon as a clump: discs (spheres) fixed in one rigid
body.  The discs only give the clump its contact outline.  Its mass, centre of mass and moment of
inertia are NOT taken from the discs: the body gets the polygon's exact mass and inertia from the
model ("mass", "inertia") and its centre of mass is the polygon's centroid, the origin of the body
frame in which "corners" are given.  (The union of overlapping discs has another area and
inertia, and each peer would correct the overlaps its own way.)

Method: maximal inscribed discs on the medial axis, chosen to hug the outline.
  * The medial axis of a convex polygon is its straight skeleton: the centres of the discs that
    lie inside the polygon and touch two or more edges (the maximal inscribed discs).  Every
    point of the polygon is in one of them, so their union is the polygon.  A finite choice of
    them is therefore inside the polygon (no disc pokes out; a corner is cut, never extended)
    and touches the outline at its tangent points, and neighbouring discs on one branch overlap.
  * Candidates: the skeleton sampled every bounding_radius/150, each point with its radius (its
    distance to the outline).  Discs smaller than rmin * (equal-area radius) are not offered.
  * Choice: the n candidates that minimise J = max + mean/10 of the outline's normal depth over
    a sample of the outline: the max is the aim, the mean breaks its ties (many choices share
    the max set by the worst corner).  Greedy from the empty set, then swap descent (replace one
    disc by another candidate while J drops).  Deterministic; a local optimum, so a regular
    polygon's clump is symmetric only up to the candidate spacing.
    The normal depth at a point p of the polygon's outline is how far along the inward normal
    (the bisector at a corner) a ray coming from outside first enters a disc (negative where a
    disc pokes out; a ray that misses every disc gets the continuous extension, closest
    approach plus gap).  It bounds from above the distance from p to the union and it sees the
    bays between discs; it is a cheap surrogate (a candidates x samples matrix, min over the
    chosen rows) for the measure that outline_error reports.
outline_error: the union's exact area against the polygon's, and the Hausdorff distance between
the two outlines (the union's outline being its boundary without holes), sampled, relative to
the equal-area radius; also how many pieces and holes the union has.

disc_masses: per-disc masses with the polygon's mass, centroid and (optionally) inertia, for a
code that builds a body from its atoms and weighs each atom (LAMMPS fix rigid/small).
The peers place a clump by rotating the body-frame centres by the particle's "angle" and adding
its position; the radii do not change.

Invariants: corners are made counter-clockwise; collinear and repeated corners are dropped; the
input must be convex (ValueError otherwise).  Pure numpy, no state.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


# --------------------------------------------------------------------------------------------
# polygon helpers

def _polygon(corners):
    """Corners as a (k,2) float array, counter-clockwise, without repeated or collinear corners;
    ValueError if not a convex polygon."""
    P = np.asarray(corners, dtype=float).reshape(-1, 2)
    scale = np.abs(P).max() if P.size else 0.0
    if _area2(P) < 0:
        P = P[::-1]
    keep = []
    for i in range(len(P)):                      # drop a corner that sits on its neighbours' line
        a, b, c = P[i - 1], P[i], P[(i + 1) % len(P)]
        if abs(_cross(b - a, c - b)) > 1e-12 * scale * scale:
            keep.append(i)
    P = P[keep]
    if len(P) < 3:
        raise ValueError("clumps: fewer than 3 distinct corners")
    e = np.roll(P, -1, 0) - P
    if np.any(_cross(e, np.roll(e, -1, 0)) <= 0):
        raise ValueError("clumps: the polygon is not convex")
    return P


def _cross(u, v):
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _area2(P):
    return float(_cross(P, np.roll(P, -1, 0)).sum())


def _lines(P):
    """Inward unit normal n_i and offset c_i of each edge i (P[i] -> P[i+1]): inside is
    n_i.x >= c_i, and n_i.x - c_i is the distance to edge i's line."""
    e = np.roll(P, -1, 0) - P
    n = np.stack([-e[:, 1], e[:, 0]], 1) / np.hypot(e[:, 0], e[:, 1])[:, None]
    return n, (n * P).sum(1)


def _depth_to_outline(P, x):
    """Distance of interior points x (m,2) to the outline: min over edge lines (convex P)."""
    n, c = _lines(P)
    return (x @ n.T - c).min(1)


def equal_area_radius(corners):
    return float(np.sqrt(0.5 * _area2(_polygon(corners)) / np.pi))


# --------------------------------------------------------------------------------------------
# medial axis (= straight skeleton of a convex polygon)

def medial_axis(corners):
    """Segments (x0, x1) of the medial axis of a convex polygon, as a list of (2,) pairs.

    Wavefront: every edge line moves inwards at unit speed; the vertex between two neighbouring
    edges traces a skeleton segment.  An edge disappears when the vertices at its two ends meet,
    at the point equidistant from its line and its two neighbours' (time = that distance).  For a
    convex polygon these edge events are all there is: take the earliest, record the two
    segments that end there, join the neighbours, repeat; the last three lines meet at one point.
    """
    P = _polygon(corners)
    n, c = _lines(P)
    active = list(range(len(P)))
    start = {(i - 1) % len(P): P[i] for i in range(len(P))}   # vertex after edge i: start point
    segs = []

    def meet(a, e, b):                        # point at equal distance t from three edge lines
        A = np.array([[n[a, 0], n[a, 1], -1.0], [n[e, 0], n[e, 1], -1.0], [n[b, 0], n[b, 1], -1.0]])
        return np.linalg.solve(A, [c[a], c[e], c[b]])

    while len(active) > 3:
        m = len(active)
        events = [(meet(active[j - 1], active[j], active[(j + 1) % m]), j) for j in range(m)]
        (x, y, _t), j = min(events, key=lambda ev: ev[0][2])
        a, e = active[j - 1], active[j]
        segs.append((start.pop(a), np.array([x, y])))   # vertex between a and e
        segs.append((start.pop(e), np.array([x, y])))   # vertex between e and b
        start[a] = np.array([x, y])                     # the new vertex between a and b
        del active[j]
    x, y, _t = meet(*active)
    segs += [(start[a], np.array([x, y])) for a in active]
    tiny = 1e-12 * np.abs(P).max()                      # simultaneous events (regular polygons)
    return [(p, q) for p, q in segs if np.hypot(*(q - p)) > tiny]


# --------------------------------------------------------------------------------------------
# the outline sample and its normal depth

def _outline_sample(P, count):
    """Points on the outline with the inward direction used there: about `count` points spread
    by length over the edges (their ends included, with the edge's normal), plus every corner
    with its bisector."""
    n, _ = _lines(P)
    e = np.roll(P, -1, 0) - P
    L = np.hypot(e[:, 0], e[:, 1])
    pts, dirs = [], []
    for i in range(len(P)):
        m = max(2, int(np.ceil(count * L[i] / L.sum())))
        t = np.linspace(0.0, 1.0, m + 1)[:, None]
        pts.append(P[i] + t * e[i])
        dirs.append(np.repeat(n[i][None, :], m + 1, 0))
        b = n[i - 1] + n[i]                       # bisector at corner i (between edges i-1, i)
        pts.append(P[i][None, :])
        dirs.append((b / np.hypot(*b))[None, :])
    return np.concatenate(pts), np.concatenate(dirs)


def _normal_depth(pts, dirs, centres, radii):
    """depth[d, s]: where the ray p_s + s u_s (s from -inf) first enters disc d; continuous
    extension (closest approach + gap) for a miss."""
    rel = centres[:, None, :] - pts[None, :, :]              # (D, S, 2)
    along = (rel * dirs[None, :, :]).sum(2)
    lateral = np.abs(_cross(dirs[None, :, :], rel))
    gap = radii[:, None] ** 2 - lateral ** 2
    hit = along - np.sqrt(np.clip(gap, 0.0, None))
    return np.where(gap >= 0.0, hit, along + lateral - radii[:, None])


# --------------------------------------------------------------------------------------------
# the clump

def clump(corners, n, rmin=0.0, samples=600):
    """n discs approximating the convex polygon `corners` (body frame): (centres (n,2), radii (n,)).

    rmin: smallest disc radius offered, as a fraction of the equal-area radius (the peers may want
    a floor on sphere size).  See the module docstring for the method."""
    P = _polygon(corners)
    n = int(n)
    if n < 1:
        raise ValueError("clumps: n must be >= 1")
    req = np.sqrt(0.5 * _area2(P) / np.pi)
    h = np.hypot(P[:, 0], P[:, 1]).max() / 150.0
    cand = [p + np.linspace(0.0, 1.0, int(np.ceil(np.hypot(*(q - p)) / h)) + 1)[:, None] * (q - p)
            for p, q in medial_axis(P)]
    cand = np.unique(np.round(np.concatenate(cand) / (1e-9 * req)), axis=0) * (1e-9 * req)
    rad = _depth_to_outline(P, cand)
    ok = rad > max(rmin, 1e-3) * req             # radius-0 discs at the corners are no use
    cand, rad = cand[ok], rad[ok]
    if len(cand) == 0:
        raise ValueError("clumps: rmin leaves no disc")
    pts, dirs = _outline_sample(P, samples)
    D = _normal_depth(pts, dirs, cand, rad)

    def J(depth):                                 # depth (..., S) -> objective per row
        return depth.max(-1) + 0.1 * depth.mean(-1)

    chosen, cur = [], np.full(len(pts), np.inf)
    for _ in range(n):                            # greedy; a candidate may be taken twice only
        trial = np.minimum(cur[None, :], D)       # if nothing else helps (then it changes nothing)
        j = int(np.argmin(J(trial)))
        chosen.append(j)
        cur = trial[j]
    best = J(cur)
    for _sweep in range(100):                     # swap descent
        improved = False
        for i in range(n):
            others = [chosen[k] for k in range(n) if k != i]
            base = D[others].min(0) if others else np.full(len(pts), np.inf)
            Jt = J(np.minimum(base[None, :], D))
            j = int(np.argmin(Jt))
            if Jt[j] < best - 1e-12 * req:
                chosen[i], best, improved = j, Jt[j], True
        if not improved:
            break
    chosen = np.array(chosen)
    return cand[chosen].copy(), rad[chosen].copy()


# --------------------------------------------------------------------------------------------
# measuring a clump against its polygon

def _arcs(C, R):
    """The union's boundary: arcs (disc i, angle a, angle b), a < b, of the circles that no other
    disc covers, each counter-clockwise on its own circle."""
    arcs = []
    for i in range(len(R)):
        cover, inside = [], False
        for j in range(len(R)):
            if j == i:
                continue
            d = np.hypot(*(C[j] - C[i]))
            if d + R[i] <= R[j] and (d + R[i] < R[j] or j < i):   # i inside j (twins: keep one)
                inside = True
                break
            if d >= R[i] + R[j] or d + R[j] <= R[i]:
                continue
            phi = np.arctan2(*(C[j] - C[i])[::-1])
            alpha = np.arccos(np.clip((R[i] ** 2 + d * d - R[j] ** 2) / (2 * R[i] * d), -1, 1))
            lo = (phi - alpha) % (2 * np.pi)
            hi = lo + 2 * alpha
            cover += [(lo, min(hi, 2 * np.pi))] + ([(0.0, hi - 2 * np.pi)] if hi > 2 * np.pi else [])
        if inside:
            continue
        t = 0.0                                    # the complement of the covered intervals
        for lo, hi in sorted(cover):
            if lo > t:
                arcs.append((i, t, lo))
            t = max(t, hi)
        if t < 2 * np.pi:
            arcs.append((i, t, 2 * np.pi))
    return arcs


def _arc_area(C, R, arc):
    """1/2 of the integral of x dy - y dx along one arc (Green's theorem)."""
    i, a, b = arc
    return 0.5 * (R[i] ** 2 * (b - a) + C[i, 0] * R[i] * (np.sin(b) - np.sin(a))
                  - C[i, 1] * R[i] * (np.cos(b) - np.cos(a)))


def _loops(C, R, arcs):
    """The boundary arcs grouped into closed loops (an arc's end is the next one's start).  A
    loop's Green integral is its enclosed area: positive for the outline of a connected piece of
    the union, negative for a hole."""
    at = lambda i, t: C[i] + R[i] * np.array([np.cos(t), np.sin(t)])
    starts = np.array([at(i, a) for i, a, _ in arcs]).reshape(-1, 2)
    left, loops = set(range(len(arcs))), []
    while left:
        k = min(left)
        loop = []
        while k in left:
            left.remove(k)
            loop.append(k)
            i, _, b = arcs[k]
            k = int(np.argmin(np.hypot(*(starts - at(i, b)).T)))
        loops.append(loop)
    return loops


def union_area(centres, radii):
    """Exact area of a union of discs (holes excluded)."""
    C = np.asarray(centres, float).reshape(-1, 2)
    R = np.asarray(radii, float).ravel()
    return float(sum(_arc_area(C, R, arc) for arc in _arcs(C, R)))


class OutlineError(NamedTuple):
    area_ratio: float       # union area / polygon area (exact)
    max_deviation: float    # Hausdorff distance, polygon outline <-> union outline, / equal-area radius
    mean_deviation: float   # mean distance from the polygon outline to the union outline, / same
    pieces: int             # connected pieces of the union (a clump should have 1)
    holes: int              # holes inside the union (they are not part of its outline)


def outline_error(corners, centres, radii, samples=4000):
    """The union of the discs against the polygon, both in the body frame; see OutlineError.

    The union's outline is its boundary without the holes' boundaries.  Both outlines are
    sampled (about `samples` points each); the distance from a sample to the other outline is
    exact (to the polygon's edges; to the union's outline arcs)."""
    P = _polygon(corners)
    C = np.asarray(centres, float).reshape(-1, 2)
    R = np.asarray(radii, float).ravel()
    req = np.sqrt(0.5 * _area2(P) / np.pi)
    arcs = _arcs(C, R)
    loops = _loops(C, R, arcs)
    sign = [sum(_arc_area(C, R, arcs[k]) for k in loop) > 0 for loop in loops]
    outer = [arcs[k] for loop, s in zip(loops, sign) if s for k in loop]
    # samples of the union's outline, spread by arc length
    total = sum(R[i] * (b - a) for i, a, b in outer)
    q = np.concatenate([C[i] + R[i] * np.stack([np.cos(t), np.sin(t)], 1)
                        for i, a, b in outer
                        for t in [np.linspace(a, b, 2 + int(samples * R[i] * (b - a) / total))]])
    # samples of the polygon's outline
    e = np.roll(P, -1, 0) - P
    L = np.hypot(e[:, 0], e[:, 1])
    p = np.concatenate([P[k] + np.linspace(0, 1, 2 + int(samples * L[k] / L.sum()))[:, None] * e[k]
                        for k in range(len(P))])
    # union outline -> polygon outline: distance to the nearest edge segment
    s = np.clip((((q[:, None, :] - P[None]) * e[None]).sum(2)) / (L ** 2)[None], 0, 1)
    d_qp = np.hypot(*(q[:, None, :] - P[None] - s[..., None] * e[None]).transpose(2, 0, 1)).min(1)
    # polygon outline -> union outline: to each arc, radially if p's direction is on the arc,
    # else to the arc's nearer end
    d_pq = np.full(len(p), np.inf)
    for i, a, b in outer:
        rel = p - C[i]
        t = np.arctan2(rel[:, 1], rel[:, 0]) % (2 * np.pi)
        on = ((t >= a) & (t <= b)) | ((t + 2 * np.pi >= a) & (t + 2 * np.pi <= b))
        ends = np.minimum(np.hypot(*(p - C[i] - R[i] * np.array([np.cos(a), np.sin(a)])).T),
                          np.hypot(*(p - C[i] - R[i] * np.array([np.cos(b), np.sin(b)])).T))
        d_pq = np.minimum(d_pq, np.where(on, np.abs(np.hypot(*rel.T) - R[i]), ends))
    return OutlineError(union_area(C, R) / (0.5 * _area2(P)), float(max(d_qp.max(), d_pq.max()) / req),
                        float(d_pq.mean() / req), int(sum(sign)), int(len(sign) - sum(sign)))


def disc_masses(centres, radii, mass, inertia=None, own=0.4):
    """Masses for the discs that sum to `mass`, with their centre of mass at the origin (the
    polygon's centroid) and, if `inertia` is given, whose moment of inertia about the origin is
    `inertia`: sum w (|c|^2 + own r^2), `own` being the factor the code gives each disc about its
    own centre (LAMMPS's fix rigid adds 2/5 m r^2 for a finite-size atom, whatever the dimension).
    For a code that builds the body from its atoms (LAMMPS's fix rigid/small without an infile)
    and applies gravity per atom (fix gravity): the body then gets the polygon's mass, centroid
    and inertia, and gravity no torque.  The smallest change (least squares) from shares
    proportional to the disc areas, moved as little as possible in the sense of relative entropy,
    w_i = w0_i exp(lambda . a_i) (so every mass stays positive), lambda by Newton's method on the
    convex dual; ValueError if no positive masses meet the constraints (the origin must lie
    inside the hull of the centres, and the inertia within what the discs can reach)."""
    C = np.asarray(centres, float).reshape(-1, 2)
    R = np.asarray(radii, float).ravel()
    s = np.sqrt((R ** 2).sum() / len(R)) + np.abs(C).max()        # a length to scale the rows
    w0 = R ** 2 / (R ** 2).sum()
    rows, target = [np.ones(len(C)), C[:, 0] / s, C[:, 1] / s], [1.0, 0.0, 0.0]
    if inertia is not None:
        rows.append(((C ** 2).sum(1) + own * R ** 2) / s ** 2)
        target.append(inertia / (mass * s * s))
    A, target = np.vstack(rows), np.array(target)
    lam = np.zeros(len(target))
    weights = lambda lam: w0 * np.exp(np.clip(A.T @ lam, -700, 700))
    for _ in range(100):                          # damped Newton, |residual| as the merit
        w = weights(lam)
        g = A @ w - target
        if np.abs(g).max() < 1e-15:
            break
        step = np.linalg.lstsq((A * w) @ A.T, g, rcond=None)[0]
        t = 1.0
        while t > 1e-6 and np.linalg.norm(A @ weights(lam - t * step) - target) \
                > (1 - 0.5 * t) * np.linalg.norm(g):
            t *= 0.5
        lam = lam - t * step
    w = w0 * np.exp(A.T @ lam)
    if np.abs(A @ w - target).max() > 1e-12:
        raise ValueError("clumps: no positive disc masses meet the constraints")
    return mass * w
