"""The one path from floor contacts to a pressure profile, used for every code: the binning of
polydem's base_pressure probe (bins of fixed width from the floor's left end, vertical force per
bin over the width, in Pa for forces per unit depth), then smoothing, normalising and the heap's
shape from the final particles."""
import math


def bin_floor_contacts(contacts, lo, hi, width):
    """contacts: (x, fn) pairs. Returns bin centres and pressures, as base_pressure does: bin k
    holds lo + k*width <= x < lo + (k+1)*width; contacts outside [lo, hi) are dropped."""
    bins = max(1, math.ceil((hi - lo) / width))
    force = [0.0] * bins
    for x, fn in contacts:
        k = math.floor((x - lo) / width)
        if 0 <= k < bins:
            force[k] += fn
    return [lo + (k + 0.5) * width for k in range(bins)], [f / width for f in force]


def smooth(values, half=1):
    """Running mean over 2*half+1 bins (shorter at the ends): single bins swing with force chains."""
    n = len(values)
    out = []
    for k in range(n):
        window = values[max(0, k - half): min(n, k + half + 1)]
        out.append(sum(window) / len(window))
    return out


def heap_shape(particles, bin_width):
    """From final particles (x, y, radius): the heap's centre, height H, half-width R and angle of
    repose. The surface h(x) is the highest particle top per bin; the flanks between 0.2 H and
    0.8 H are fitted by one least-squares line in |x - centre| (both flanks together), whose root
    is R and whose slope gives the angle. Stray particles rolling far out have no effect."""
    if not particles:
        return None
    lo = min(p[0] for p in particles)
    hi = max(p[0] for p in particles)
    bins = max(1, math.ceil((hi - lo) / bin_width) + 1)
    top = [None] * bins
    for x, y, r in particles:
        k = int((x - lo) / bin_width)
        top[k] = max(top[k] or 0.0, y + r)
    peak = max(range(bins), key=lambda k: top[k] or 0.0)
    height = top[peak]
    # The centre: the mean x of the particles weighted by their height (robust to one tall grain).
    weight = sum(y for _, y, _ in particles)
    centre = sum(x * y for x, y, _ in particles) / weight
    pts = []
    for k, h in enumerate(top):
        if h is not None and 0.2 * height <= h <= 0.8 * height:
            pts.append((abs(lo + (k + 0.5) * bin_width - centre), h))
    if len(pts) < 3:
        return {"centre": centre, "height": height, "half_width": float("nan"), "angle_deg": float("nan")}
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    slope = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    intercept = my - slope * mx
    half_width = -intercept / slope if slope < 0 else float("nan")
    return {"centre": centre, "height": height, "half_width": half_width,
            "angle_deg": math.degrees(math.atan(-slope)) if slope < 0 else float("nan")}


def resample(x, y, grid):
    """Linear interpolation of (x, y) at the grid points (x increasing); None outside."""
    out = []
    for g in grid:
        if g < x[0] or g > x[-1]:
            out.append(None)
            continue
        k = 0
        while k + 1 < len(x) and x[k + 1] < g:
            k += 1
        if k + 1 == len(x):
            out.append(y[-1])
            continue
        t = (g - x[k]) / (x[k + 1] - x[k])
        out.append(y[k] + t * (y[k + 1] - y[k]))
    return out


def heap_members(contacts):
    """Ids of the heap: the largest set of particles joined by particle-particle contacts. A stray
    rolling or bouncing alone on the floor is not the heap (one bounce at the final instant put
    a 113-grain floor's load 34% above the weight)."""
    parent = {}

    def root(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for c in contacts:
        i, j = int(c["i"]), int(c["j"])
        if i >= 0 and j >= 0:
            parent[root(i)] = root(j)
    groups = {}
    for a in list(parent):
        groups.setdefault(root(a), set()).add(a)
    return max(groups.values(), key=len) if groups else set()


def heap_floor_contacts(contacts, heap):
    """(x, load) of the floor's contacts (body -1) with the heap's particles `heap`: the load the
    floor bears, pressing down positive (a contact row gives the force on its body j)."""
    floor = []
    for c in contacts:
        i, j = int(c["i"]), int(c["j"])
        if i == -1 and j in heap:
            floor.append((c["x"], c["fy"]))
        elif j == -1 and i in heap:
            floor.append((c["x"], -c["fy"]))
    return floor
