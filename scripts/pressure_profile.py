"""The base-pressure figure of scripts/paper_figures.py, with the dip study's centring and
smoothing (validation/suite/profiles.py): the heap's floor contacts centred on its load centre
x_c, scaled by its half-width R, in bins of 0.1 R, normalised by the total load W, and the dip
D = 1 - p(0)/max p of the profile folded about the centre. For one run, that run's profile;
for several, the ensemble's mean +- standard error with D's interval and the verdict."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "validation"))
from suite import profiles  # noqa: E402
from suite.floor import heap_floor_contacts, heap_members, heap_shape  # noqa: E402


def measure(P, C):
    """One run's study numbers from its particle table P and contact table C (paper_figures'
    column arrays), or a reason why there are none."""
    if C["_rows"] == 0 or "fy" not in C:
        return None, "contacts.csv has no contacts, or no fy column"
    rows = [{"i": round(a), "j": round(b), "x": x, "fy": fy} for a, b, x, fy in zip(C["i"], C["j"], C["x"], C["fy"])]
    heap = heap_members(rows)
    floor = heap_floor_contacts(rows, heap)
    members = np.isin(P["pid"], list(heap))
    if not floor or not members.any():
        return None, "no heap on the floor (no particles in contact with each other and the floor)"
    shape = heap_shape(list(zip(P["x"][members], P["y"][members], P["radius"][members])), 0.02)
    if not shape["half_width"] > 0:
        return None, "the heap's flanks give no half-width"
    centre = profiles.load_centre(floor)
    u, p = profiles.unfolded_profile(floor, centre, shape["half_width"])
    folded = profiles.folded_profile(floor, centre, shape["half_width"])
    return {"load_centre_x": centre, "half_width": shape["half_width"], "height": shape["height"],
            "u": u, "p": p, "profile": folded, "dip_D": float(profiles.dip(folded)),
            "strays": int(P["n"] - members.sum())}, None


def draw_run(fig, B, m):
    """Left: the probe's own bins in Pa with the load centre; right: the study's profile."""
    left, right = fig.subplots(1, 2, width_ratios=[3, 2])
    order = np.argsort(B["x"])
    left.step(B["x"][order], B["p"][order], where="mid", color="tab:blue", lw=1,
              label="base_pressure probe, its bins")
    left.axvline(m["load_centre_x"], color="k", ls="--", lw=1, label=f"load centre x_c = {m['load_centre_x']:.4g} m")
    for side in (-1, 1):
        left.axvline(m["load_centre_x"] + side * m["half_width"], color="0.5", ls=":", lw=1)
    left.set_xlabel("x (m)   (dotted: x_c +- R)")
    left.set_ylabel("pressure on the floor p (Pa)")
    left.legend(loc="upper right")
    left.grid(alpha=0.3)
    right.step(m["u"], m["p"], where="mid", color="tab:blue", lw=1, label=f"bins of {profiles.BIN_U} R")
    folded_u = profiles.folded_bins()
    right.plot(np.concatenate([-folded_u[::-1], folded_u]), np.concatenate([m["profile"][::-1], m["profile"]]),
               color="tab:red", lw=2.5, label=f"folded about x_c: D = {m['dip_D']:.2f}")
    right.set_xlim(-1.3, 1.3)
    right.set_ylim(bottom=0)
    right.set_xlabel("(x - x_c) / R   (R: the heap's half-width)")
    right.set_ylabel("p R / W   (W: the heap's load)")
    right.legend(loc="upper right", fontsize=9)
    right.grid(alpha=0.3)
    return f"D = 1 - p(0)/max p = {m['dip_D']:.2f} in bins of {profiles.BIN_U} R (one heap: no verdict)"


def draw_ensemble(fig, measured):
    """The ensemble's folded mean +- standard error, D with its interval and the verdict."""
    ax = fig.subplots()
    stack = [m["profile"] for m in measured]
    mean, se = profiles.ensemble(stack)
    d = profiles.dip_with_interval(stack)
    u = profiles.folded_bins()
    ax.plot(u, mean, "o-", color="tab:red", lw=2, label=f"mean of {len(stack)} runs")
    ax.fill_between(u, mean - se, mean + se, color="tab:red", alpha=0.25, label="+- standard error")
    for m in measured:
        ax.plot(u, m["profile"], color="0.6", lw=0.6)
    ax.set_xlim(0, profiles.U_MAX)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("|x - x_c| / R   (x_c: the load centre, R: the heap's half-width; grey: each run)")
    ax.set_ylabel("p R / W   (W: the heap's load)")
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3)
    return d, (f"D = {d['D']:.2f} [{d['low']:.2f}, {d['high']:.2f}], cross-fitted {d['D_x']:.2f} "
               f"[{d['low_x']:.2f}, {d['high_x']:.2f}] (90%): {d['verdict']}")
