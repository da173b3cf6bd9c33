"""Suite heap_discs: a disc heap poured from a point source in every code.

heap_discs: the same polydisperse disc heap in every code (one export per seed). Per run: the
floor contacts as the dip study takes them (profiles.py): centred on the load centre, scaled by
the half-width R, in bins of 0.1 R, folded, normalised by the total load; the heap's height H,
half-width R and angle of repose from the final particles. polydem's ensemble is compared with
each peer's by profiles.compare: the profile's load in three bands, R and H, each by permutation
over the seeds at 0.01 / 3; polydem agrees with a peer when none of the three rejects. A
comparison that cannot reject with the seeds given (5 against 5 cannot reach p < 0.0033) is
reported, not judged; 8 seeds a code can. The peers are compared with each other the same way,
reported (their differences are documented in validation/README.md). The angle is reported as a
mean with its standard error. The plot and profiles.csv keep the 3-bin smoothed p / max p
against x / R, for the eye.

heap_polygons (heap_polygons.py) uses this module's measurement, rest rows and plots.
"""
import math
import statistics

from . import profiles
from .common import VALIDATION, read_csv, write_csv
from .floor import bin_floor_contacts, heap_shape, resample, smooth
from .runner import run_everywhere

GRID = [round(-1.2 + 0.05 * k, 10) for k in range(49)]  # x / R
BIN = 0.02  # m: two mean diameters, as the case's probe
AGITATION = 1e-4  # at rest: the median particle's kinetic energy below this many m g d (agitation())


def scaled_variables(particles, seed):
    """The heap case's variables for N particles: the pour lasts N / rate, the spot and the
    floor grow with the heap's size (~ sqrt N), and the heap gets time to come to rest: 2 s and
    a second per 500 particles, and at least 5 s, for a small heap slumps on for seconds (300
    discs given 2.6 s still had avalanches, and 1 seed in 8 had its floor carrying 12% more
    than the weight at the end; with 5 s the worst of 12 seeds was off by 1.0%)."""
    size = math.sqrt(particles / 1500)
    pour, rest = particles / 100, max(5, 2 + particles / 500)
    return {"seed": seed, "count": particles, "height": round(0.1 + 0.3 * size, 4),
            "half": round(0.3 + 0.9 * size, 4), "steps": int(round((pour + rest) / 3e-5))}


def measure(run_dir, model):
    """One run's profile and shape from its common files."""
    floor = [(r["x"], r["fn"]) for r in read_csv(run_dir / "out" / "floor.csv")]
    wall = next(w for w in model["walls"] if w["name"] == "floor")
    x, p = bin_floor_contacts(floor, wall["extent"][0], wall["extent"][1], BIN)
    final = read_csv(run_dir / "out" / "final.csv")
    particles = [(r["x"], r["y"], r["radius"]) for r in final]
    shape = heap_shape(particles, BIN)
    mass = {pm["id"]: pm["mass"] for pm in model["particles"]}
    strays = sorted(int(r["id"]) for r in final if int(r["id"]) not in mass)
    if strays:
        raise ValueError(f"{run_dir / 'out' / 'final.csv'}: particle ids not in the model: {strays[:5]}")
    g = -model["gravity"][1]
    weight = g * sum(mass[int(r["id"])] for r in final)
    if not (shape and math.isfinite(shape["half_width"])):
        raise ValueError(f"{run_dir / 'out' / 'final.csv'}: no heap's flanks to fit (the {len(particles)} grains left "
                         f"lie {shape['height'] if shape else 0:.3g} m high at most): too few grains for a heap")
    ps = smooth(p, 1)
    peak = max(ps)
    u = [(xk - shape["centre"]) / shape["half_width"] for xk in x]
    folded = profiles.folded_profile(floor, profiles.load_centre(floor), shape["half_width"]).tolist()
    return {"x": x, "p": p, "profile": resample(u, [v / peak for v in ps], GRID), "folded": folded, "shape": shape,
            "floor_force": sum(fn for _, fn in floor), "weight": weight, "remaining": len(particles),
            "agitation": agitation(final, g), "rolling": rolling(final)}


def agitation(final, g):
    """The median over the particles left of their translational kinetic energy over m g d (d
    the mean diameter), v^2 / (2 g d): the second half of the rest check. The floor can carry
    the weight at an instant while the heap still moves as a whole (a slump, a sway through its
    balance); its median particle cannot also be still then. A median, not a mean: discs
    without rolling resistance keep rolling down the flanks and along the floor at several
    cm/s (in the 300-disc heaps of the quick suite, 25-98 of the 263-286 particles left after
    5 s of rest, in every code), while the bulk is at rest. 1e-4 is a median speed of 0.44 cm/s
    for 1 cm discs; the quick suite's runs had 4e-10 to 2e-5 (2026-12-20)."""
    if not final:
        return float("nan")
    d = sum(2 * r["radius"] for r in final) / len(final)
    return statistics.median((r["vx"] ** 2 + r["vy"] ** 2) / (2 * g * d) for r in final)


def rolling(final, speed=0.01):
    """How many of the particles left still move faster than `speed` (m/s): the rollers."""
    return sum(math.hypot(r["vx"], r["vy"]) > speed for r in final)


def judge(rows, judged):
    """Agreement needs an ensemble: below 3 seeds of 1000 particles the spread over seeds is not
    known well enough to judge, so the rows are reported (pass = the run worked), not judged."""
    if not judged:
        for r in rows:
            r.update({"pass": True, "reported": True, "judged_pass": r["pass"]})
    return rows


def compare(per_code, codes, case):
    """Result rows: polydem's ensemble against each peer's (judged where the seeds can reject),
    the peers against each other (reported), and each code's angle of repose (reported)."""
    results = []
    ensembles = {code: [{"profile": m["folded"], "half_width": m["shape"]["half_width"],
                         "height": m["shape"]["height"]} for m in runs] for code, runs in per_code.items()}
    present = [c for c in codes if c in ensembles]
    for k, a in enumerate(present):
        for b in present[k + 1:]:
            if len(ensembles[a]) < 2 or len(ensembles[b]) < 2:
                continue
            c = profiles.compare(ensembles[a], ensembles[b])
            can_reject = profiles.smallest_p(len(ensembles[a]), len(ensembles[b])) < c["alpha"] / 3
            for test in ("profile", "half_width", "height"):
                row = {"case": case, "code": a, "metric": f"same_as_{b}_{test}_p", "value": c[test]["p"],
                       "reference": None, "tolerance": c["alpha"] / 3, "pass": not c[test]["rejects"],
                       "against": [b]}
                if a != "polydem" or not can_reject:
                    row.update({"pass": True, "reported": True, "judged_pass": not c[test]["rejects"]})
                results.append(row)
    for code in present:
        v = [m["shape"]["angle_deg"] for m in per_code[code]]
        results.append({"case": case, "code": code, "metric": "angle_deg_mean", "value": statistics.mean(v),
                        "reference": None, "tolerance": None,
                        "standard_error": statistics.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else None,
                        "pass": True, "reported": True})
    return results


def rest_rows(per_code, case, tolerance):
    """Per code, its worst run at rest: the floor carries the weight of what stayed (within
    `tolerance`, as a few grains may still roll or bounce), and the median grain is still."""
    results = []
    for code, runs in per_code.items():
        worst = max(abs(m["floor_force"] / m["weight"] - 1) for m in runs)
        results.append({"case": case, "code": code, "metric": "floor_force_over_weight_worst", "value": worst,
                        "reference": 0.0, "tolerance": tolerance, "pass": bool(worst <= tolerance)})
        worst = max(m["agitation"] for m in runs)
        results.append({"case": case, "code": code, "metric": "median_kinetic_energy_over_mgd_worst", "value": worst,
                        "reference": 0.0, "tolerance": AGITATION, "pass": bool(worst <= AGITATION)})
    return results


def polydem_checks(run_dir, model):
    """What polydem's run adds to its measurement: the largest difference between the shared
    binning of its floor contacts and its own base_pressure probe, over the probe's largest bin
    (1 when the bins do not line up), and the first particle it poured off the exported plan."""
    probe = read_csv(run_dir / "raw" / "base_pressure.csv")
    floor = [(r["x"], r["fn"]) for r in read_csv(run_dir / "out" / "floor.csv")]
    wall = next(w for w in model["walls"] if w["name"] == "floor")
    _, p = bin_floor_contacts(floor, wall["extent"][0], wall["extent"][1], BIN)
    scale = max(r["p"] for r in probe)
    worst = max(abs(a - r["p"]) / scale for a, r in zip(p, probe)) if len(p) == len(probe) else 1.0
    return {"probe_difference": worst, "first_particle_off_plan": pour_mismatch(run_dir, model)}


def polydem_rows(runs, case):
    """The shared binning reproduces polydem's own probe; every run poured the exported plan. The
    peers run the plan, which assumes every first placement try succeeds: if the source found its
    spot taken and tried again, its random stream moved on, and every later particle polydem
    poured differs from the peers' (size, place): the codes ran different heaps."""
    if not runs:
        return []
    worst = max(m["probe_difference"] for m in runs)
    off_plan = sum(m["first_particle_off_plan"] is not None for m in runs)
    return [{"case": case, "code": "polydem", "metric": "shared_binning_vs_probe", "value": worst,
             "reference": 0.0, "tolerance": 1e-12, "pass": bool(worst <= 1e-12)},
            {"case": case, "code": "polydem", "metric": "runs_pouring_other_particles_than_exported",
             "value": off_plan, "reference": 0, "tolerance": 0, "pass": off_plan == 0}]


def pour_mismatch(run_dir, model):
    """The first particle id whose radius or insertion step in polydem's run differs from the
    exported model's, or None when the run poured exactly the plan."""
    planned = {p["id"]: p for p in model["particles"]}
    dt = model["timestep"]
    for r in sorted(read_csv(run_dir / "raw" / "particles.csv"), key=lambda r: r["id"]):
        p = planned.get(int(r["id"]) + 1)
        # pour_time is the clock when the source placed it, the start of the model's step - 1;
        # a particle placed at the clock's 0 may also be one the source placed before the run,
        # which the model lists at step 0 (it exists before the first step). The check missed
        # that only while the first particle drained away: in 1 of 3 seeds of 1000 discs it
        # stayed, and the run was counted as pouring other particles (2026-12-20).
        steps = {0, 1} if r["pour_time"] == 0 else {round(r["pour_time"] / dt) + 1}
        # particles.csv's radius is the bounding circle's, which the model gives a polygon beside
        # its equal-area radius (the one the disc codes run).
        radius = p.get("bounding_radius", p["radius"]) if p is not None else None
        if p is None or abs(r["radius"] - radius) > 1e-12 * radius or p["step"] not in steps:
            return int(r["id"]) + 1
    return None


def plot(out, per_code, title, name):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for code, runs in per_code.items():
        mean, lo, hi, grid = [], [], [], []
        for k, u in enumerate(GRID):
            v = [m["profile"][k] for m in runs if m["profile"][k] is not None]
            if not v:
                continue
            m_ = statistics.mean(v)
            s = statistics.stdev(v) if len(v) > 1 else 0.0
            grid.append(u)
            mean.append(m_)
            lo.append(m_ - s)
            hi.append(m_ + s)
        line, = ax.plot(grid, mean, label=f"{code} ({len(runs)} seeds)", lw=2 if code == "polydem" else 1.2)
        ax.fill_between(grid, lo, hi, color=line.get_color(), alpha=0.15)
    ax.set_xlabel("x / R (R: the heap's half-width)")
    ax.set_ylabel("p / max p (3-bin smoothed)")
    ax.set_title(title)
    ax.set_xlim(-1.2, 1.2)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / name, dpi=120)
    plt.close(fig)
    return name


def write_profiles(out, per_code, name):
    rows = []
    for code, runs in per_code.items():
        for seed, m in enumerate(runs, 1):
            for u, v in zip(GRID, m["profile"]):
                rows.append((code, seed, u, "" if v is None else v))
    write_csv(out / name, ["code", "seed", "x_over_R", "p_over_max"], rows)


def findings(per_code, case):
    lines = [f"### {case}: heap shape, mean +- standard deviation over seeds", "",
             "| code | seeds | height H (m) | half-width R (m) | angle of repose (deg) | particles left | floor force / weight | median kinetic energy / m g d | moving > 1 cm/s |",
             "|---|---|---|---|---|---|---|---|---|"]
    for code, runs in per_code.items():
        def ms(key, f=lambda m, key=None: m["shape"][key]):
            v = [f(m, key) for m in runs]
            return f"{statistics.mean(v):.4g} +- {statistics.stdev(v) if len(v) > 1 else 0:.2g}"
        lines.append(f"| {code} | {len(runs)} | {ms('height')} | {ms('half_width')} | {ms('angle_deg')} | "
                     f"{ms('remaining', lambda m, k: m[k])} | {ms('ratio', lambda m, k: m['floor_force'] / m['weight'])} | "
                     f"{ms('agitation', lambda m, k: m[k])} | {ms('rolling', lambda m, k: m[k])} |")
    return "\n".join(lines)


def run_discs(directory, codes, processes, jobs, seeds, particles):
    case = VALIDATION / "cases" / "heap_discs.case"
    name = "heap_discs"
    per_code, runs, results = {}, [], []
    for seed in range(1, seeds + 1):
        variables = scaled_variables(particles, seed)
        run_dir = directory / f"seed{seed}"
        model, outcome = run_everywhere(case, variables, run_dir, codes, processes, 0, jobs, label=f"{name} seed {seed}")
        for code in codes:
            if "error" not in outcome[code]:
                try:
                    measured = measure(run_dir / code, model)
                    if code == "polydem":
                        measured.update(polydem_checks(run_dir / code, model))
                except ValueError as e:  # the code's files disagree with its model: a failed run too
                    outcome[code]["error"] = str(e)
            runs.append({"case": f"{name}_seed{seed}", "code": code, **outcome[code]})
            if "error" in outcome[code]:
                results.append({"case": f"{name}_seed{seed}", "code": code, "metric": "run", "value": None,
                                "reference": None, "tolerance": None, "pass": False, "error": outcome[code]["error"]})
                continue
            per_code.setdefault(code, []).append(measured)
    judged = seeds >= 3 and particles >= 1000
    results += rest_rows(per_code, name, 0.02 if judged else 0.05)
    results += polydem_rows(per_code.get("polydem", []), name)
    results += judge(compare(per_code, codes, name), judged)
    out = directory.parent
    write_profiles(out, per_code, "profiles.csv")
    extra = {"findings": [findings(per_code, name)] + ([] if judged else [
                 "Fewer than 3 seeds or 1000 particles: the agreement rows are reported, not judged "
                 "(`judged_pass` says what the full rule would say)."]),
             "plots": [plot(out, per_code, f"{name}: normalised base pressure, mean and spread over seeds",
                            "profiles.png")]}
    return results, runs, extra
