#!/usr/bin/python3
"""validation/translators/clumps.py against references computed here, independently of it:
  * the medial axis of a rectangle and of a regular heptagon, known in closed form;
  * every disc of a clump is a maximal inscribed disc (its centre inside the polygon, its radius
    its distance to the nearest edge by brute force over the edge segments, touching two edges),
    and its rim lies inside the polygon and inside the bounding circle;
  * the exact union area against a Monte-Carlo estimate (uniform points in a box), for clumps
    and for hand-made unions with a hole and with two pieces;
  * the Hausdorff distance against a brute-force one (dense rim points that no other disc
    covers vs dense outline points), on hole-free clumps;
  * convergence: the union's area -> the polygon's and the deviation -> 0 as n grows;
  * symmetry: a regular heptagon's clump of 8 and of 15 discs maps onto itself under a turn
    of 2 pi / 7; equivariance: a turned, relabelled or clockwise copy of a polygon gives the
    same clump turned; disc_masses sum to the mass with their centre at the origin.
What it does not check: that the choice of discs is the best possible (it is a local optimum);
anything about mass or inertia of the clump (by design they are the polygon's, not the discs');
non-convex polygons (refused, checked only for the error); how the peers' contacts behave on a
clump; resolutions finer than the samples (the Hausdorff distance is sampled, to ~1e-3 of the
radius here).  Runs as `/usr/bin/python3 tests/scripts/test_clumps.py`; exits non-zero on failure.
"""
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "validation" / "translators"))
import clumps  # noqa: E402

RNG = np.random.default_rng(30)

# a roundish heptagon exported by polydem (heap_polygons, seed 1, particle 1), body frame
HEPTAGON = np.array([
    [0.0026496951371977532, 0.002981150495456008], [8.98524960840619e-05, 0.004013558806187018],
    [-0.003431473029334164, 0.002127489076250817], [-0.0033518137203591186, -0.0022195444451501237],
    [-0.0011324299141507069, -0.0038308745905293925], [0.0016753185805159642, -0.0036006581283157604],
    [0.003965337742068417, -2.1227012487759245e-05]])
REGULAR = np.array([[math.cos(2 * math.pi * i / 7), math.sin(2 * math.pi * i / 7)] for i in range(7)])


def turn(x, a):
    c, s = math.cos(a), math.sin(a)
    return np.asarray(x) @ np.array([[c, s], [-s, c]])


def edge_distance(P, x):
    """Distance of points x to the polygon's edge segments, by brute force."""
    d = np.full(len(x), np.inf)
    for a, b in zip(P, np.roll(P, -1, 0)):
        t = np.clip(((x - a) @ (b - a)) / ((b - a) @ (b - a)), 0, 1)
        d = np.minimum(d, np.hypot(*(x - a - t[:, None] * (b - a)).T))
    return d


def inside(P, x, tol=0.0):
    """x inside the counter-clockwise convex polygon P, or within tol of it."""
    ok = np.ones(len(x), bool)
    for a, b in zip(P, np.roll(P, -1, 0)):
        e = b - a
        ok &= (e[0] * (x[:, 1] - a[1]) - e[1] * (x[:, 0] - a[0])) / np.hypot(*e) >= -tol
    return ok


def monte_carlo_area(C, R, m=400_000):
    lo, hi = (C - R[:, None]).min(0), (C + R[:, None]).max(0)
    x = lo + RNG.random((m, 2)) * (hi - lo)
    hit = np.zeros(m, bool)
    for c, r in zip(C, R):
        hit |= np.hypot(*(x - c).T) <= r
    f = hit.mean()
    box = np.prod(hi - lo)
    return f * box, box * math.sqrt(f * (1 - f) / m)


def polygon_area(P):
    return 0.5 * abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(P, np.roll(P, -1, 0))))


def brute_hausdorff(P, C, R, m=3000):
    """Dense outline points vs dense rim points no other disc covers (for hole-free unions)."""
    ang = np.linspace(0, 2 * math.pi, m, endpoint=False)
    rim = []
    for i, (c, r) in enumerate(zip(C, R)):
        x = c + r * np.stack([np.cos(ang), np.sin(ang)], 1)
        free = np.ones(m, bool)
        for j, (c2, r2) in enumerate(zip(C, R)):
            if j != i:
                free &= np.hypot(*(x - c2).T) >= r2 * (1 - 1e-12)
        rim.append(x[free])
    rim = np.concatenate(rim)
    t = np.linspace(0, 1, m // len(P), endpoint=False)[:, None]
    out = np.concatenate([a + t * (b - a) for a, b in zip(P, np.roll(P, -1, 0))])
    d = np.hypot(*(out[:, None, :] - rim[None]).transpose(2, 0, 1))
    return max(d.min(1).max(), edge_distance(P, rim).max())


def same_discs(C1, R1, C2, R2, tol):
    """Every disc of one set has a twin in the other (centre and radius within tol)."""
    for C, R, D, S in ((C1, R1, C2, R2), (C2, R2, C1, R1)):
        for c, r in zip(C, R):
            if not np.any((np.hypot(*(D - c).T) < tol) & (np.abs(S - r) < tol)):
                return False
    return True


def main():
    # medial axis in closed form: rectangle 4 x 2, regular heptagon
    segs = clumps.medial_axis([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    want = [((-2, -1), (-1, 0)), ((-2, 1), (-1, 0)), ((2, -1), (1, 0)), ((2, 1), (1, 0)),
            ((-1, 0), (1, 0))]
    got = sorted(tuple(sorted((tuple(np.round(p, 12) + 0.0), tuple(np.round(q, 12) + 0.0))))
                 for p, q in segs)
    assert got == sorted(tuple(sorted(w)) for w in want), got
    segs = clumps.medial_axis(REGULAR)
    ends = sorted(tuple(np.round(p, 9) + 0.0) for p, q in segs if np.hypot(*q) < 1e-9)
    assert len(segs) == 7 and ends == sorted(tuple(np.round(c, 9) + 0.0) for c in REGULAR), segs

    req = math.sqrt(polygon_area(HEPTAGON) / math.pi)
    assert abs(clumps.equal_area_radius(HEPTAGON) - req) < 1e-15
    rows = []
    for n in (1, 3, 5, 8, 12, 20):
        C, R = clumps.clump(HEPTAGON, n)
        assert C.shape == (n, 2) and R.shape == (n,)
        # maximal inscribed discs: inside, radius = distance to the outline, touching 2 edges
        assert inside(HEPTAGON, C).all()
        assert np.allclose(edge_distance(HEPTAGON, C), R, rtol=0, atol=1e-12 * req)
        for c, r in zip(C, R):
            lines = []
            for a, b in zip(HEPTAGON, np.roll(HEPTAGON, -1, 0)):
                t = np.clip((c - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
                lines.append(np.hypot(*(c - a - t * (b - a))))
            assert sum(abs(d - r) < 1e-9 * req for d in lines) >= 2, (n, c, r)
        ang = np.linspace(0, 2 * math.pi, 360)
        rim = (C[:, None, :] + R[:, None, None] * np.stack([np.cos(ang), np.sin(ang)], 1)).reshape(-1, 2)
        assert inside(HEPTAGON, rim, tol=1e-12 * req).all()
        assert (np.hypot(*rim.T) <= np.hypot(*HEPTAGON.T).max() * (1 + 1e-12)).all()
        err = clumps.outline_error(HEPTAGON, C, R)
        mc, sd = monte_carlo_area(C, R)
        assert abs(err.area_ratio * polygon_area(HEPTAGON) - mc) < 4 * sd + 1e-12, (n, err, mc, sd)
        assert err.pieces == 1 and err.holes == 0, err
        bh = brute_hausdorff(HEPTAGON, C, R) / req
        assert abs(bh - err.max_deviation) < 3e-3, (n, bh, err)
        rows.append((n, err.area_ratio, err.max_deviation))
    # convergence: area up, deviation down, close at 20 discs
    assert all(b[1] >= a[1] - 1e-9 for a, b in zip(rows, rows[1:])), rows
    assert all(b[2] <= a[2] + 1e-9 for a, b in zip(rows, rows[1:])), rows
    assert rows[-1][1] > 0.99 and rows[-1][2] < 0.02, rows[-1]

    # symmetry of a regular heptagon's clump
    for n in (8, 15):
        C, R = clumps.clump(REGULAR, n)
        assert same_discs(C, R, turn(C, 2 * math.pi / 7), R, tol=1 / 150), (n, C, R)
    # equivariance: turned, relabelled, clockwise
    C, R = clumps.clump(HEPTAGON, 8)
    for P, back in ((turn(HEPTAGON, 1.0), -1.0), (np.roll(HEPTAGON, 3, 0), 0.0), (HEPTAGON[::-1], 0.0)):
        C2, R2 = clumps.clump(P, 8)
        assert same_discs(C, R, turn(C2, back), R2, tol=1e-6 * req), P

    # hand-made unions: a ring with a hole, two pieces, twins, one disc inside another
    ring = np.array([[math.cos(a), math.sin(a)] for a in np.linspace(0, 2 * math.pi, 8, endpoint=False)])
    cases = [(ring, np.full(8, 0.45), 1, 1), (np.array([[0, 0], [3, 0]]), np.array([1.0, 1.0]), 2, 0),
             (np.array([[0, 0], [0, 0], [0.5, 0]]), np.array([1.0, 1.0, 1.0]), 1, 0),
             (np.array([[0, 0], [0.2, 0.1]]), np.array([1.0, 0.3]), 1, 0)]
    big = np.array([[-5, -5], [5, -5], [5, 5], [-5, 5]], float)
    for C, R, pieces, holes in cases:
        mc, sd = monte_carlo_area(C, R)
        assert abs(clumps.union_area(C, R) - mc) < 4 * sd, (C, R, mc)
        err = clumps.outline_error(big, C, R)
        assert (err.pieces, err.holes) == (pieces, holes), (C, err)

    # disc masses: sum to the mass, centre at the origin, positive
    C, R = clumps.clump(HEPTAGON, 8)
    w = clumps.disc_masses(C, R, 0.1075)
    assert (w > 0).all() and abs(w.sum() - 0.1075) < 1e-15 and np.abs(w @ C).max() < 1e-14 * 0.1075 * req

    C, R = clumps.clump(HEPTAGON, 12)          # and the inertia too, with LAMMPS's 2/5 per atom
    w = clumps.disc_masses(C, R, 0.1075, inertia=7.43e-7, own=0.4)
    assert (w > 0).all() and abs(w @ ((C ** 2).sum(1) + 0.4 * R ** 2) / 7.43e-7 - 1) < 1e-12
    assert abs(w.sum() - 0.1075) < 1e-15 and np.abs(w @ C).max() < 1e-14 * 0.1075 * req
    for bad in (dict(inertia=7.43e-8), dict(inertia=7.43e-6)):   # out of the discs' reach
        try:
            clumps.disc_masses(C, R, 0.1075, **bad)
        except ValueError:
            pass
        else:
            raise AssertionError(f"disc_masses met an impossible inertia {bad}")

    # a non-convex outline is refused
    try:
        clumps.clump([[0, 0], [2, 0], [1, 0.2], [1, 2]], 4)
    except ValueError:
        pass
    else:
        raise AssertionError("non-convex polygon accepted")

    print("n  area_ratio  max_deviation/r")
    for n, a, d in rows:
        print(f"{n:2d}  {a:.4f}      {d:.4f}")
    print("test_clumps: ok")


if __name__ == "__main__":
    main()
