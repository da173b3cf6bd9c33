"""Reading a code's out/trajectory.csv into per-particle time series, and the measurements the
elementary cases make on them."""
import collections

from .common import read_csv


def by_particle(path, dt):
    """{id: {"t": [...], "x": [...], ...}} in step order."""
    series = collections.defaultdict(lambda: collections.defaultdict(list))
    rows = sorted(read_csv(path), key=lambda r: (r["id"], r["step"]))
    for r in rows:
        s = series[int(r["id"])]
        if s["step"] and s["step"][-1] == r["step"]:
            continue  # a state written twice (a sample at the last step)
        s["step"].append(r["step"])
        s["t"].append(r["step"] * dt)
        for k in ("x", "y", "vx", "vy", "omega"):
            s[k].append(r[k])
    return series


def apex_after_bounce(t, y, vy):
    """Height of the top of the first rebound: the first sample moving up, then the highest
    sample after it, refined by the parabola through it and its neighbours (free flight is a
    parabola, so this is exact but for rounding)."""
    k0 = next(k for k in range(1, len(vy)) if vy[k - 1] < 0 <= vy[k])
    k = max(range(k0, len(y)), key=lambda j: y[j])
    if k == 0 or k + 1 >= len(y):
        return y[k]
    (t0, t1, t2), (y0, y1, y2) = t[k - 1:k + 2], y[k - 1:k + 2]
    # Vertex of the interpolating parabola.
    d1, d2 = (y1 - y0) / (t1 - t0), (y2 - y1) / (t2 - t1)
    a = (d2 - d1) / (t2 - t0)
    if a >= 0:
        return y1
    tm = 0.5 * (t0 + t1) - d1 / (2 * a)  # p(t) = y0 + d1 (t - t0) + a (t - t0)(t - t1), p'(tm) = 0
    return y0 + d1 * (tm - t0) + a * (tm - t0) * (tm - t1)


def first_zero_crossing(t, u):
    """When u first falls from positive to <= 0, by linear interpolation between samples."""
    for k in range(1, len(u)):
        if u[k - 1] > 0 >= u[k]:
            return t[k - 1] + (t[k] - t[k - 1]) * u[k - 1] / (u[k - 1] - u[k])
    return float("nan")


def mean_over(t, v, t_from):
    values = [vk for tk, vk in zip(t, v) if tk >= t_from]
    return sum(values) / len(values) if values else float("nan")


def slope_fit(t, v, t_from):
    """Least-squares slope of v(t) over t >= t_from."""
    pts = [(tk, vk) for tk, vk in zip(t, v) if tk >= t_from]
    n = len(pts)
    mt = sum(p[0] for p in pts) / n
    mv = sum(p[1] for p in pts) / n
    return sum((p[0] - mt) * (p[1] - mv) for p in pts) / sum((p[0] - mt) ** 2 for p in pts)
