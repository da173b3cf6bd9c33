#!/usr/bin/python3
"""Turn a heap run's output directory into PNG figures like figures 4-10 of the paper.

    paper_figures.py RUN_DIR [--out DIR]             one run: every figure
    paper_figures.py RUN_DIR RUN_DIR... --out DIR     an ensemble (seeds): the base pressure only

Reads RUN_DIR/{particles,outlines,contacts,base_pressure,stress}.csv and summary.json and
writes into the output directory (default RUN_DIR/figures):

  pile.png                    fig 4   particles coloured by pour time
  force_network.png           fig 5   contact force network
  stress_axes.png             fig 6   principal stress axes per cell
  stress_angle_by_layer.png   fig 7   major-axis angle against x, one curve per layer
  base_pressure.png           fig 8   pressure on the floor: the probe's bins, and the dip
                                      study's profile (centred on the load, in bins of 0.1 R)
  isobars.png                 fig 9   contours of sigma_yy (sigma_zz of the paper)
  force_angles.png            fig 10  polar histogram of contact normal directions
  area_histogram.png          fig 10  histogram of particle areas
  figures.json                the numbers shown (particles, contacts, the load centre, the
                              half-width, the dip D, ...)

Given several RUN_DIRs (an ensemble over seeds), base_pressure.png shows their mean folded
profile +- standard error, with D's bootstrap interval and the verdict of validation/run dip
(scripts/pressure_profile.py, validation/suite/profiles.py), and figures.json their numbers.

Only numpy and matplotlib (Debian: apt-get install -y python3-numpy python3-matplotlib).
Exit status: 0 done (figures that cannot be drawn from the data are skipped and listed);
1 a figure failed unexpectedly (the others are still written); 2 bad usage, RUN_DIR or a
needed file missing or unreadable.
"""

import argparse
import os
import sys
import traceback

import numpy as np
import matplotlib

matplotlib.use("Agg")  # no display: write files only
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.colors import ListedColormap, Normalize  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

import pressure_profile  # noqa: E402  (beside this script)
from run_tables import (PROG, fail, ids, make_out, read_contacts, read_csv, read_particles, read_summary,  # noqa: E402
                        run_label, run_paths, warn, write_json)


WIDTH_IN, DPI = 16.0, 100  # 1600 px wide
SKIPPED = []  # "file: reason" for every figure not written


def skip(name, reason):
    SKIPPED.append(f"{name}: {reason}")
    print(f"skipped {name}: {reason}")


# ---------------------------------------------------------------------------------------------
# Consistency checks: cheap, and they tell the engine's writers when a convention slipped.


def check_contacts(C):
    if C["_rows"] == 0 or not all(k in C for k in ("ft", "fx", "fy")):
        return
    nx, ny = C["nx"], C["ny"]
    px = C["fn"] * nx - C["ft"] * ny  # fn n + ft t, t = n turned +90 degrees = (-ny, nx)
    py = C["fn"] * ny + C["ft"] * nx
    scale = np.hypot(C["fx"], C["fy"]) + np.abs(C["fn"]) + np.abs(C["ft"]) + 1e-300
    bad = np.hypot(C["fx"] - px, C["fy"] - py) > 1e-6 * scale
    if bad.any():
        flipped = np.hypot(C["fx"] + px, C["fy"] + py) <= 1e-6 * scale
        hint = " (they match -(fn n + ft t): the force j exerts on i?)" if flipped[bad].all() else ""
        warn(f"contacts.csv: in {bad.sum()} of {bad.size} rows (fx,fy) != fn n + ft t "
             f"with t = (-ny, nx){hint}")
    if (C["fn"] < 0).any():
        warn(f"contacts.csv: {(C['fn'] < 0).sum()} rows with fn < 0")
    norm = np.hypot(nx, ny)
    if (np.abs(norm - 1) > 1e-6).any():
        warn(f"contacts.csv: {(np.abs(norm - 1) > 1e-6).sum()} normals are not unit vectors")


def check_stress(S, full):
    if not full.any():
        return
    sxx, sxy, syy = S["sxx"][full], S["sxy"][full], S["syy"][full]
    centre = 0.5 * (sxx + syy)
    radius = np.hypot(0.5 * (sxx - syy), sxy)
    scale = np.abs(centre) + radius + 1e-300
    bad_s = (np.abs(S["s1"][full] - (centre + radius)) > 1e-6 * scale) | \
            (np.abs(S["s2"][full] - (centre - radius)) > 1e-6 * scale)
    angle = np.degrees(0.5 * np.arctan2(2 * sxy, sxx - syy))
    diff = (2 * (S["angle"][full] - angle) + 180) % 360 - 180  # axial: compare doubled angles
    bad_a = (np.abs(diff) > 1e-3) & (radius > 1e-6 * scale)
    if bad_s.any():
        warn(f"stress.csv: in {bad_s.sum()} of {full.sum()} cells s1,s2 are not the "
             "eigenvalues of [[sxx,sxy],[sxy,syy]]")
    if bad_a.any():
        warn(f"stress.csv: in {bad_a.sum()} of {full.sum()} cells angle is not "
             "0.5*atan2(2 sxy, sxx - syy)")


# ---------------------------------------------------------------------------------------------
# Geometry helpers


def particle_shapes(P, outlines):
    """One vertex array per particle: its polygon outline, or a 32-gon for a disc."""
    by_id = {}
    if outlines is not None and outlines["_rows"]:
        oid, k = ids(outlines["id"]), outlines["k"]
        order = np.lexsort((k, oid))
        oid, xy = oid[order], np.column_stack((outlines["x"], outlines["y"]))[order]
        starts = np.r_[0, np.flatnonzero(np.diff(oid)) + 1]
        for part in np.split(np.arange(oid.size), starts[1:]):
            by_id[int(oid[part[0]])] = xy[part]
    circle = np.column_stack((np.cos(np.linspace(0, 2 * np.pi, 32, endpoint=False)),
                              np.sin(np.linspace(0, 2 * np.pi, 32, endpoint=False))))
    shapes, no_outline, wrong_count = [], 0, 0
    for pid, x, y, r, corners in zip(P["pid"], P["x"], P["y"], P["radius"], P["corners"]):
        verts = by_id.get(int(pid))
        if corners > 0 and verts is not None and len(verts) >= 3:
            wrong_count += len(verts) != int(corners)
            shapes.append(verts)
        else:
            no_outline += corners > 0
            shapes.append(np.array([x, y]) + r * circle)
    if no_outline:
        warn(f"outlines.csv: {no_outline} polygons have no outline rows; drawn as discs")
    if wrong_count:
        warn(f"outlines.csv: {wrong_count} polygons have a number of rows != corners")
    return shapes


def particle_collection(shapes, **style):
    return PolyCollection(shapes, closed=True, **style)


def limits(P, extra=()):
    """Bounding box of the particles (and of extra (x, y, half_size) boxes), 3 % margin."""
    xs, ys = [], []
    if P["n"]:
        xs += [np.min(P["x"] - P["radius"]), np.max(P["x"] + P["radius"])]
        ys += [np.min(P["y"] - P["radius"]), np.max(P["y"] + P["radius"])]
    for x, y, hx, hy in extra:
        if len(x):
            xs += [np.min(x) - hx, np.max(x) + hx]
            ys += [np.min(y) - hy, np.max(y) + hy]
    if not xs:
        return (-1.0, 1.0), (-1.0, 1.0)
    (x0, x1), (y0, y1) = (min(xs), max(xs)), (min(ys), max(ys))
    span = max(x1 - x0, y1 - y0, 1e-9)
    pad = 0.03 * span
    return (x0 - pad, x1 + pad), (y0 - pad, y1 + pad)


def geometric_figure(xlim, ylim, **kw):
    """A 1600 px wide figure whose height suits an equal-aspect plot of the box."""
    aspect = (ylim[1] - ylim[0]) / max(xlim[1] - xlim[0], 1e-300)
    height = float(np.clip(WIDTH_IN * 0.85 * aspect + 1.6, 3.5, 14.0))
    fig = plt.figure(figsize=(WIDTH_IN, height), dpi=DPI, layout="constrained", **kw)
    ax = fig.add_subplot()
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return fig, ax


def grid_index(values):
    """Cluster cell-centre coordinates into grid lines: (sorted centres, index per value).

    Tolerant to last-digit differences so that one grid column is one column.
    """
    if values.size == 0:
        return np.zeros(0), np.zeros(0, dtype=int)
    order = np.argsort(values)
    v = values[order]
    tol = 1e-6 * max(v[-1] - v[0], 1e-300)
    group = np.r_[0, np.cumsum(np.diff(v) > tol)]
    index = np.empty_like(group)
    index[order] = group
    centres = np.array([v[group == g].mean() for g in range(group[-1] + 1)])
    return centres, index


def cell_size(centres, fallback):
    return float(np.min(np.diff(centres))) if centres.size > 1 else fallback


# ---------------------------------------------------------------------------------------------
# Figures. Each returns the file name it wrote, or None after calling skip().


def fig_pile(ctx):
    name, P = "pile.png", ctx["P"]
    if P["n"] == 0:
        return skip(name, "no particles")
    fig, ax = geometric_figure(*limits(P))
    t = P["pour_time"]
    known = np.isfinite(t)
    lo, hi = (np.min(t[known]), np.max(t[known])) if known.any() else (0.0, 1.0)
    if hi <= lo:  # all poured at once: still a valid colour bar
        hi = lo + 1.0
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.7")  # particles without a pour time (nan) in grey
    coll = particle_collection(ctx["shapes"], cmap=cmap, norm=Normalize(lo, hi),
                               edgecolors="k", linewidths=0.2)
    coll.set_array(t)
    ax.add_collection(coll)
    fig.colorbar(coll, ax=ax, label="pour time (s)", shrink=0.9)
    grey = "" if known.all() else f"; grey: {np.sum(~known)} without a pour time"
    ax.set_title(f"Pile of {P['n']} particles, shaded by the time they were poured{grey} (fig. 4)")
    return save(fig, name, ctx)


def fig_force_network(ctx):
    name, P, C = "force_network.png", ctx["P"], ctx["C"]
    if P["n"] == 0:
        return skip(name, "no particles")
    pos = {int(p): k for k, p in enumerate(P["pid"])}
    segs, fn, unknown = [], [], 0
    for i, j, cx, cy, f in zip(ids(C["i"]), ids(C["j"]), C["x"], C["y"], C["fn"]):
        a, b = pos.get(int(i)), pos.get(int(j))
        if (a is None and i >= 0) or (b is None and j >= 0):
            unknown += 1
            continue
        if a is not None and b is not None:  # particle-particle: centre to centre
            segs.append(((P["x"][a], P["y"][a]), (P["x"][b], P["y"][b])))
        elif a is not None or b is not None:  # wall: particle centre to contact point
            k = a if a is not None else b
            segs.append(((P["x"][k], P["y"][k]), (cx, cy)))
        else:
            continue  # wall-wall, nothing to draw
        fn.append(f)
    if unknown:
        warn(f"contacts.csv: {unknown} contacts name particle ids not in particles.csv; skipped")
    fn = np.array(fn)
    with plt.style.context("dark_background"):
        xlim, ylim = limits(P)
        fig, ax = geometric_figure(xlim, ylim)
        ax.add_collection(particle_collection(ctx["shapes"], facecolors=(1, 1, 1, 0.05),
                                              edgecolors=(1, 1, 1, 0.15), linewidths=0.3))
        if fn.size:
            mean = fn.mean()
            rel = fn / mean if mean > 0 else np.ones_like(fn)
            # a mean-force line is 0.15 of a mean particle diameter wide on the page
            pt_per_m = WIDTH_IN * 0.85 * 72 / (xlim[1] - xlim[0])
            lw_mean = float(np.clip(0.15 * 2 * np.mean(P["radius"]) * pt_per_m, 0.3, 3.0))
            vmax = max(np.percentile(fn, 99), 1e-300)
            cmap = ListedColormap(matplotlib.colormaps["inferno"](np.linspace(0.25, 1, 256)))
            order = np.argsort(fn)  # strong chains on top
            lines = LineCollection([segs[k] for k in order], cmap=cmap, norm=Normalize(0, vmax),
                                   linewidths=lw_mean * np.clip(rel[order], 0.1, 3.0),
                                   capstyle="round")
            lines.set_array(fn[order])
            ax.add_collection(lines)
            fig.colorbar(lines, ax=ax, label="normal force fn (N/m)", shrink=0.9)
            title = (f"Force network: {fn.size} contacts, width and brightness grow with fn "
                     f"(mean fn = {mean:.3g} N/m) (fig. 5)")
        else:
            ax.text(0.5, 0.5, "no contacts", transform=ax.transAxes, ha="center",
                    va="center", fontsize=20, color="0.8")
            title = "Force network: no contacts (fig. 5)"
        ax.set_title(title)
        return save(fig, name, ctx)


def fig_stress_axes(ctx):
    name, S, full = "stress_axes.png", ctx["S"], ctx["full"]
    if not full.any():
        return skip(name, "no non-empty stress cells")
    x, y = S["x"][full], S["y"][full]
    s1, s2, ang = S["s1"][full], S["s2"][full], np.radians(S["angle"][full])
    dx = cell_size(ctx["xc"], None)
    dy = cell_size(ctx["yc"], dx)
    dx = dx or dy or (4 * np.mean(ctx["P"]["radius"]) if ctx["P"]["n"] else 1.0)
    dy = dy or dx
    smax = np.max(np.abs(np.r_[s1, s2]))
    scale = 0.9 * min(dx, dy) / smax if smax > 0 else 0.0  # largest cross fills its cell
    fig, ax = geometric_figure(*limits(ctx["P"], [(x, y, dx / 2, dy / 2)]))
    if ctx["P"]["n"]:
        ax.add_collection(particle_collection(ctx["shapes"], facecolors="0.92",
                                              edgecolors="0.8", linewidths=0.2))
    for s, a, colour in ((s1, ang, "tab:blue"), (s2, ang + np.pi / 2, "tab:orange")):
        half = 0.5 * scale * np.abs(s)
        u, v = half * np.cos(a), half * np.sin(a)
        segs = np.stack([np.column_stack((x - u, y - v)), np.column_stack((x + u, y + v))], 1)
        colours = np.where(s < 0, "tab:red", colour)  # tension (negative) stands out
        ax.add_collection(LineCollection(segs, colors=colours, linewidths=1.5))
    ax.legend(handles=[Line2D([], [], color="tab:blue", label="major axis, length ~ s1"),
                       Line2D([], [], color="tab:orange", label="minor axis, length ~ s2"),
                       Line2D([], [], color="tab:red", label="tension (s < 0)")],
              loc="upper right")
    ax.set_title(f"Principal axes of the stress tensor in {full.sum()} cells; a cell-wide "
                 f"line is {(min(dx, dy) / scale if scale else 0):.3g} Pa (fig. 6)")
    return save(fig, name, ctx)


def fig_stress_angle(ctx):
    name, S, full = "stress_angle_by_layer.png", ctx["S"], ctx["full"]
    if not full.any():
        return skip(name, "no non-empty stress cells")
    ix, iy = ctx["ix"][full], ctx["iy"][full]
    doubled = 2 * np.radians(S["angle"][full])
    rows = np.unique(iy)  # only rows with something in them
    layers = np.array_split(rows, min(5, rows.size))
    fig = plt.figure(figsize=(WIDTH_IN, 7), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    colours = matplotlib.colormaps["viridis"](np.linspace(0, 0.9, len(layers)))
    for layer, colour in zip(layers, colours):
        xs, angles = [], []
        for column in np.unique(ix[np.isin(iy, layer)]):
            sel = np.isin(iy, layer) & (ix == column)
            # axial mean: average the doubled angle as a unit vector, then halve
            mean = 0.5 * np.degrees(np.arctan2(np.sin(doubled[sel]).sum(),
                                               np.cos(doubled[sel]).sum()))
            xs.append(ctx["xc"][column])
            angles.append(mean % 180.0)  # [0, 180): vertical (90) is mid-range, no wrap
        y0, y1 = ctx["yc"][layer[0]], ctx["yc"][layer[-1]]
        label = f"y = {y0:.3g} m" if layer.size == 1 else f"y = {y0:.3g} .. {y1:.3g} m"
        ax.plot(xs, angles, "o-", color=colour, ms=4, label=f"{label} ({layer.size} rows)")
    ax.axhline(90, color="0.5", ls="--", lw=1, label="vertical")
    ax.set_ylim(0, 180)
    ax.set_yticks(range(0, 181, 30))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("angle of the major axis from the x axis (degrees)")
    ax.legend(title="layer (cell rows, bottom to top)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.set_title("Direction of the major principal stress across the pile, by layer (fig. 7)")
    return save(fig, name, ctx)


def fig_base_pressure(ctx):
    name, B, study = "base_pressure.png", ctx["B"], ctx["study"]
    if B["_rows"] == 0:
        return skip(name, "base_pressure.csv has no rows")
    if study is None:
        return skip(name, ctx["study_reason"])
    fig = plt.figure(figsize=(WIDTH_IN, 7), dpi=DPI, layout="constrained")
    title = pressure_profile.draw_run(fig, B, study)
    fig.axes[0].set_title("Pressure on the floor (fig. 8), the probe's bins")
    fig.axes[1].set_title(title, fontsize=10)
    return save(fig, name, ctx)


def fig_isobars(ctx):
    name, S, full = "isobars.png", ctx["S"], ctx["full"]
    nx, ny = ctx["xc"].size, ctx["yc"].size
    if not full.any():
        return skip(name, "no non-empty stress cells")
    if nx < 2 or ny < 2:
        return skip(name, f"contours need at least 2 x 2 stress cells, the grid is {nx} x {ny}")
    Z = np.full((ny, nx), np.nan)
    Z[ctx["iy"][full], ctx["ix"][full]] = S["syy"][full]
    Z = np.ma.masked_invalid(Z)  # empty cells: outside the pile, no contour there
    lo, hi = float(Z.min()), float(Z.max())
    if hi <= lo:
        hi = lo + (abs(lo) or 1.0)
    levels = MaxNLocator(12).tick_values(lo, hi)
    dx, dy = cell_size(ctx["xc"], 1.0), cell_size(ctx["yc"], 1.0)
    fig, ax = geometric_figure(*limits(ctx["P"], [(ctx["xc"], ctx["yc"], dx / 2, dy / 2)]))
    X, Y = np.meshgrid(ctx["xc"], ctx["yc"])
    filled = ax.contourf(X, Y, Z, levels=levels, cmap="RdBu")  # red low, blue high as in paper
    lines = ax.contour(X, Y, Z, levels=levels, colors="k", linewidths=0.6)
    if len(lines.levels) > 1:
        ax.clabel(lines, lines.levels[::2], fmt="%g", fontsize=8)
    if ctx["P"]["n"]:
        ax.add_collection(particle_collection(ctx["shapes"], facecolors="none",
                                              edgecolors=(0, 0, 0, 0.12), linewidths=0.2))
    fig.colorbar(filled, ax=ax, label="vertical normal stress $\\sigma_{yy}$ (Pa)", shrink=0.9)
    ax.set_title("Isobars: lines of equal vertical stress $\\sigma_{yy}$ ($\\sigma_{zz}$ of the "
                 f"paper), {full.sum()} non-empty cells of {nx} x {ny} (fig. 9)")
    return save(fig, name, ctx)


def fig_force_angles(ctx):
    name, C = "force_angles.png", ctx["C"]
    pp = (C["i"] >= 0) & (C["j"] >= 0)  # the packing's own contacts, not the floor's
    if not pp.any():
        return skip(name, "no particle-particle contacts")
    # a normal and its opposite are the same contact line: fold to [0, pi), then mirror
    theta = np.arctan2(C["ny"][pp], C["nx"][pp]) % np.pi
    bins = 36
    edges = np.linspace(0, np.pi, bins + 1)
    by_count = np.histogram(theta, edges)[0] / theta.size
    fn = C["fn"][pp]
    by_fn = np.histogram(theta, edges, weights=fn)[0] / fn.sum() if fn.sum() > 0 else None
    centres = 0.5 * (edges[:-1] + edges[1:])
    full_centres = np.r_[centres, centres + np.pi]
    fig = plt.figure(figsize=(WIDTH_IN, 12), dpi=DPI, layout="constrained")
    ax = fig.add_subplot(projection="polar")
    ax.bar(full_centres, np.r_[by_count, by_count], width=np.pi / bins, color="tab:blue",
           alpha=0.5, edgecolor="tab:blue", label="weighted by count")
    if by_fn is not None:
        ring = np.r_[by_fn, by_fn, by_fn[:1]]
        ax.plot(np.r_[full_centres, full_centres[:1]], ring, color="tab:red", lw=2,
                label="weighted by fn")
    ax.set_xlabel(f"fraction of contacts per {180 // bins} degree bin "
                  "(direction folded to 0..180 degrees and mirrored)")
    ax.legend(loc="upper right", bbox_to_anchor=(1.12, 1.08))
    ax.set_title(f"Directions of the contact normals, {pp.sum()} particle-particle "
                 "contacts (fig. 10 left)")
    return save(fig, name, ctx)


def fig_area_histogram(ctx):
    name, P = "area_histogram.png", ctx["P"]
    if P["n"] == 0:
        return skip(name, "no particles")
    a = P["area"]
    lo, hi = float(a.min()), float(a.max())
    pad = 0.05 * (hi - lo) if hi > lo else 0.1 * (abs(lo) or 1.0)  # one size: still a bar
    fig = plt.figure(figsize=(WIDTH_IN, 7), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    ax.hist(a, bins=60, range=(lo - pad, hi + pad), color="tab:green", edgecolor="k", lw=0.3)
    ax.set_xlabel("particle area (m$^2$)")
    ax.set_ylabel("number of particles")
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 3))
    ax.grid(alpha=0.3)
    ax.set_title(f"Particle areas, {P['n']} particles, mean {a.mean():.3g} m$^2$ "
                 "(fig. 10 right)")
    return save(fig, name, ctx)


def save(fig, name, ctx):
    fig.suptitle(ctx["label"], fontsize=9, color="0.5")
    fig.savefig(os.path.join(ctx["out"], name), dpi=DPI)
    plt.close(fig)
    return name


FIGURES = [fig_pile, fig_force_network, fig_stress_axes, fig_stress_angle, fig_base_pressure,
           fig_isobars, fig_force_angles, fig_area_histogram]


# ---------------------------------------------------------------------------------------------


def ensemble(run_dirs, out):
    """Several runs: the base pressure's mean +- standard error, and figures.json."""
    measured, per_run = [], []
    for run_dir in run_dirs:
        path = run_paths(run_dir)
        missing = [path[n] for n in ("particles", "contacts") if not os.path.isfile(path[n])]
        if missing:
            fail("missing input file(s): " + ", ".join(missing))
        m, reason = pressure_profile.measure(read_particles(path["particles"]), read_contacts(path["contacts"]))
        if m is None:
            fail(f"{run_dir}: {reason}")
        measured.append(m)
        per_run.append({"run": run_dir, "load_centre_x": m["load_centre_x"], "half_width": m["half_width"],
                        "height": m["height"], "dip_D": m["dip_D"], "strays": m["strays"]})
    make_out(out)
    fig = plt.figure(figsize=(WIDTH_IN * 0.6, 7), dpi=DPI, layout="constrained")
    d, title = pressure_profile.draw_ensemble(fig, measured)
    fig.axes[0].set_title(f"Pressure on the floor, {len(measured)} runs (fig. 8): {title}")
    fig.savefig(os.path.join(out, "base_pressure.png"), dpi=DPI)
    plt.close(fig)
    write_json(out, {"runs": per_run, "profile_bin_over_half_width": pressure_profile.profiles.BIN_U,
                     "dip": d, "files": ["base_pressure.png"]})
    print("wrote:\n  " + os.path.join(out, "base_pressure.png") + "\n  " + os.path.join(out, "figures.json"))
    return 0


def main():
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Turn a heap run's output directory into PNG figures like figures 4-10 "
                    "of the paper, plus figures.json with the numbers they show; given several "
                    "runs (seeds), their ensemble's base pressure.",
        epilog="Reads particles.csv, outlines.csv (if there are polygons), contacts.csv, "
               "base_pressure.csv, stress.csv and summary.json (optional, titles only). "
               "Exit status: 0 done (undrawable figures are skipped and listed), 1 a figure "
               "failed unexpectedly, 2 bad usage or a missing/unreadable input.")
    parser.add_argument("run_dir", metavar="RUN_DIR", nargs="+", help="a run's output directory, or several")
    parser.add_argument("--out", metavar="DIR",
                        help="where to write the figures (default RUN_DIR/figures; needed for several runs)")
    args = parser.parse_args()
    if len(args.run_dir) > 1:
        if not args.out:
            fail("several runs need --out DIR for their ensemble's figure")
        return ensemble(args.run_dir, args.out)

    run_dir = args.run_dir[0]
    path = run_paths(run_dir)
    missing = [p for n, p in path.items() if n != "outlines" and not os.path.isfile(p)]
    if missing:
        fail("missing input file(s): " + ", ".join(missing))
    P = read_particles(path["particles"])
    outlines = None
    if (P["corners"] > 0).any():
        if not os.path.isfile(path["outlines"]):
            fail(f"missing input file: {path['outlines']} (particles.csv has polygons)")
        outlines = read_csv(path["outlines"], ["id", "k", "x", "y"])
    C = read_contacts(path["contacts"])
    B = read_csv(path["base_pressure"], ["x", "p", "contacts"])
    S = read_csv(path["stress"], ["x", "y", "sxx", "sxy", "syy", "s1", "s2", "angle",
                                  "particles"])
    summary = read_summary(os.path.join(run_dir, "summary.json"))

    check_contacts(C)
    full = S["particles"] > 0
    check_stress(S, full)
    xc, ix = grid_index(S["x"])
    yc, iy = grid_index(S["y"])

    out = args.out or os.path.join(run_dir, "figures")
    make_out(out)
    study, reason = pressure_profile.measure(P, C) if P["n"] else (None, "no particles")
    ctx = dict(P=P, C=C, B=B, S=S, full=full, xc=xc, ix=ix, yc=yc, iy=iy, out=out,
               shapes=particle_shapes(P, outlines) if P["n"] else [],
               study=study, study_reason=reason, label=run_label(summary, run_dir))
    written, failed = [], []
    for figure in FIGURES:
        try:
            name = figure(ctx)
            if name:
                written.append(name)
        except Exception:  # one broken figure must not cost the others
            failed.append(figure.__name__)
            print(f"{PROG}: {figure.__name__} failed:", file=sys.stderr)
            traceback.print_exc()
            plt.close("all")

    numbers = {k: study[k] for k in ("load_centre_x", "half_width", "height", "dip_D", "strays")} if study else {}
    write_json(out, {"particles": P["n"], "contacts": int(C["_rows"]), **numbers,
                     "profile_bin_over_half_width": pressure_profile.profiles.BIN_U,
                     "files": written, "skipped": SKIPPED})
    print("wrote:")
    for name in written + ["figures.json"]:
        print("  " + os.path.join(out, name))
    if failed:
        print(f"{PROG}: failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
