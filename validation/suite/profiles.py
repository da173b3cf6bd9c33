"""Base-pressure profiles as ensembles over seeds: centring, scaling, the dip statistic with its
bootstrap interval, and a comparison of two ensembles that can fail.

One run's profile. The floor contacts (x, f) are centred on the heap's load centre
x_c = sum x f / sum f and scaled by its half-width R (the flank fit of floor.heap_shape):
u = (x - x_c) / R. They are binned in u with bins of width BIN_U (a box smoothing over that
fraction of the half-width), one bin centred on u = 0, and normalised by the total load W:
p(u) = (load in the bin) / (W BIN_U), so that sum p BIN_U = 1 over the whole floor. Then the
heap is folded about its centre (p(|u|) the mean of u and -u): its two flanks are one
measurement twice.

The dip. D = 1 - p(0) / max p of the ensemble's mean folded profile, with the bootstrap's 90%
interval over seeds (resampled with replacement, D computed again each time, the 5th and 95th
percentiles). D >= 0 by construction, and its maximum is one over noisy bins: on a flat top the
noise alone makes D > 0, and its interval then excludes 0 far more often than 5% (in synthetic
ensembles of 8 seeds with 8% noise per bin, a flat top half the heap wide gave 48 "dips" in 100).
So the verdict comes from the cross-fitted dip D_x: the seeds are split in two halves (alternate
seeds); where the maximum lies is found on one half and the dip measured there on the other, and
the other way round, and the two are averaged. A half's noise then cannot choose its own
maximum. The verdict is "dip" when D_x's bootstrap 90% interval (each half resampled within
itself) lies above 0. On the same synthetic flat tops it gave 0-3 false dips in 100, and found
a true dip of 0.2 in 99-100 of 100 (8 seeds, 8% noise; 56-82 with 15%).

Two ensembles. A and B (their seeds independent) differ when any of three permutation tests
rejects at level ALPHA / 3 (Bonferroni): the folded profiles, the half-width R and the height H.
The profiles are compared by the load in three bands, |u| < 0.25, 0.25-0.55 and 0.55-0.95 (the
folded bins 0-2, 3-5 and 6-9: COMPARED_BANDS), with T = sum over the bands of
(mean_A - mean_B)^2 / (se_A^2 + se_B^2); R and H by the same T of one number. Each p-value is
the share of relabellings of the pooled seeds with a T at least the observed. A scaled profile
cannot see a change of width, which is why R and H are tested beside it.
Why bands and not the 0.1 R bins: a bin of a 1000-grain heap holds a few floor contacts, and its
seed-to-seed scatter (9-24%) buries a 20% central dip in ten bins' noise. On the committed
records of 1000 heptagons (validation/results/dip_n1000), 16 pours against 16 rains with a 20%
dip added to the rains gave p = 0.02 over the ten bins and 0.0005 over the bands; the bands were
chosen after that (the dip's width, 0.3 R, spans the first). test_profile_comparison.py then
checks them on two ensembles of one case (16 pours against 16 more): the bands reject a 20% dip
and a 30% excess (p = 0.0002 and 0.0015, against 0.0033), the ten bins reject neither. With 8
seeds against 8 the bands still miss the 20% dip (p = 0.07): at 1000 grains that takes 16 a side.
"""
import math

import numpy as np

BIN_U = 0.1  # bin width in u = x / R: the smoothing, a tenth of the half-width
U_MAX = 1.5  # the folded profile covers 0 <= |u| <= U_MAX
COMPARED_BANDS = ((0, 1, 2), (3, 4, 5), (6, 7, 8, 9))  # folded bins of the comparison's bands
ALPHA = 0.01
BOOTSTRAP = 4000
PERMUTATIONS = 4000


def folded_bins():
    """Centres of the folded bins: 0, BIN_U, 2 BIN_U, ... (bin 0 is [-BIN_U/2, BIN_U/2])."""
    return np.arange(0, U_MAX + 1e-9, BIN_U)


def load_centre(floor):
    """x_c = sum x f / sum f of floor contacts (x, f)."""
    total = sum(f for _, f in floor)
    return sum(x * f for x, f in floor) / total


def unfolded_profile(floor, centre, half_width):
    """Bin centres u = -U_MAX..U_MAX (one on 0) and p(u) of one run, normalised so that
    sum p BIN_U = 1 over the whole floor (the load beyond U_MAX counts in the total)."""
    k_max = len(folded_bins()) - 1
    total = sum(f for _, f in floor)
    load = np.zeros(2 * k_max + 1)
    for x, f in floor:
        k = math.floor((x - centre) / half_width / BIN_U + 0.5)
        if -k_max <= k <= k_max:
            load[k + k_max] += f
    return np.arange(-k_max, k_max + 1) * BIN_U, load / (total * BIN_U)


def folded_profile(floor, centre, half_width):
    """p(|u|) of one run: the mean of the unfolded profile at u and -u."""
    _, p = unfolded_profile(floor, centre, half_width)
    k_max = len(folded_bins()) - 1
    return 0.5 * (p[k_max:] + p[k_max::-1])


def ensemble(profiles):
    """Mean and standard error over seeds of stacked folded profiles (seeds x bins)."""
    a = np.asarray(profiles, dtype=float)
    mean = a.mean(axis=0)
    se = a.std(axis=0, ddof=1) / math.sqrt(len(a)) if len(a) > 1 else np.zeros(a.shape[1])
    return mean, se


def dip(mean_profile):
    """D = 1 - p(0) / max p of a (mean) folded profile."""
    return 1 - mean_profile[0] / max(mean_profile)


def _cross_fitted_dip(a):
    first, second = a[0::2], a[1::2]
    m1, m2 = first.mean(axis=0), second.mean(axis=0)
    return 0.5 * ((1 - m2[0] / m2[np.argmax(m1)]) + (1 - m1[0] / m1[np.argmax(m2)]))


def dip_with_interval(profiles, rng=None, draws=BOOTSTRAP, level=0.90):
    """The ensemble's D with its percentile interval, the cross-fitted D_x with its interval, and
    the verdict from D_x (see above). Profiles in seed order (stacked seeds x bins)."""
    rng = rng or np.random.default_rng(12345)
    a = np.asarray(profiles, dtype=float)
    value = dip(a.mean(axis=0))
    if len(a) < 4:
        nan = float("nan")
        return {"D": float(value), "low": nan, "high": nan, "D_x": nan, "low_x": nan, "high_x": nan,
                "verdict": "too few seeds"}
    q = [(1 - level) / 2, (1 + level) / 2]
    picks = rng.integers(0, len(a), size=(draws, len(a)))
    low, high = np.quantile([dip(a[p].mean(axis=0)) for p in picks], q)
    first, second = a[0::2], a[1::2]
    boot = []
    for _ in range(draws):
        resampled = np.empty_like(a)
        resampled[0::2] = first[rng.integers(0, len(first), len(first))]
        resampled[1::2] = second[rng.integers(0, len(second), len(second))]
        boot.append(_cross_fitted_dip(resampled))
    low_x, high_x = np.quantile(boot, q)
    return {"D": float(value), "low": float(low), "high": float(high), "D_x": float(_cross_fitted_dip(a)),
            "low_x": float(low_x), "high_x": float(high_x), "verdict": "dip" if low_x > 0 else "no dip"}


def band_loads(profiles_, bands=COMPARED_BANDS):
    """Each folded profile's share of the load in each band (seeds x bands): bin 0 spans the
    centre once, every other folded bin both sides."""
    a = np.asarray(profiles_, dtype=float)
    sides = np.where(np.arange(a.shape[1]) == 0, 1.0, 2.0)
    return np.stack([(a[:, list(band)] * sides[list(band)]).sum(axis=1) * BIN_U for band in bands], axis=1)


def with_central_dip(profile, dip, width=0.3):
    """The folded profile times 1 - dip b(u), b = max(0, 1 - |u| / width), rescaled so that the
    load within the folded range is what it was: a dip of that depth added at the centre."""
    p = np.asarray(profile, dtype=float)
    q = p * (1 - dip * np.clip(1 - folded_bins() / width, 0, None))
    return q * (p[0] + 2 * p[1:].sum()) / (q[0] + 2 * q[1:].sum())


def smallest_found_dip(profiles_, steps=np.arange(0.05, 0.51, 0.05), draws=1000):
    """The power of the verdict on these seeds: the smallest dip (with_central_dip, in steps of
    0.05) that, added to every seed's profile, the verdict calls a dip; nan if none up to 0.5
    (always with fewer than 4 seeds, which have no verdict)."""
    for d in steps:
        rng = np.random.default_rng(2468)
        if dip_with_interval([with_central_dip(p, d) for p in profiles_], rng=rng, draws=draws)["verdict"] == "dip":
            return float(round(d, 2))
    return float("nan")


def _profile_t(a, b):
    ma, sa = ensemble(band_loads(a))
    mb, sb = ensemble(band_loads(b))
    var = sa ** 2 + sb ** 2
    var = np.where(var > 0, var, np.inf)
    return float(np.sum((ma - mb) ** 2 / var))


def _scalar_t(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    var = a.var(ddof=1) / len(a) + b.var(ddof=1) / len(b)
    return float((a.mean() - b.mean()) ** 2 / var) if var > 0 else (0.0 if a.mean() == b.mean() else math.inf)


def _permutation_p(a, b, statistic, rng, draws):
    pooled = np.concatenate([np.asarray(a, float), np.asarray(b, float)])
    observed = statistic(pooled[:len(a)], pooled[len(a):])
    hits = 1  # the observed labelling counts as one of the relabellings
    for _ in range(draws):
        order = rng.permutation(len(pooled))
        hits += statistic(pooled[order[:len(a)]], pooled[order[len(a):]]) >= observed
    return observed, hits / (draws + 1)


def smallest_p(n_a, n_b):
    """The smallest p-value the permutation tests can give for ensembles of n_a and n_b seeds: one
    labelling in all (two when n_a = n_b, as T is symmetric). When it is above the level, the
    comparison cannot reject anything and says nothing by accepting."""
    return (2 if n_a == n_b else 1) / math.comb(n_a + n_b, n_a)


def compare(a, b, rng=None, draws=PERMUTATIONS, alpha=ALPHA):
    """a, b: lists of runs, each {"profile": folded profile, "half_width": R, "height": H}.
    Returns the three tests' statistics and p-values, and whether the ensembles differ."""
    rng = rng or np.random.default_rng(54321)
    tests = {
        "profile": _permutation_p([r["profile"] for r in a], [r["profile"] for r in b], _profile_t, rng, draws),
        "half_width": _permutation_p([r["half_width"] for r in a], [r["half_width"] for r in b],
                                     _scalar_t, rng, draws),
        "height": _permutation_p([r["height"] for r in a], [r["height"] for r in b], _scalar_t, rng, draws),
    }
    out = {name: {"T": t, "p": p, "rejects": p < alpha / len(tests)} for name, (t, p) in tests.items()}
    out["differ"] = any(v["rejects"] for v in out.values() if isinstance(v, dict))
    out["alpha"] = alpha
    return out
