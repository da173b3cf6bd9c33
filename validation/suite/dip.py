"""Suite dip: the paper's pressure dip as an ensemble over seeds, for two constructions.

point: validation/cases/dip_point.case, the paper's heap poured from a point source.
rain:  validation/cases/dip_rain.case, the same particles at the same rate rained over a band
       that narrows as sqrt(1 - t/T) (rain taper triangle) from 0.6 of the pour's half-width
       to nothing, so that a constant flux raises a triangle by horizontal layers (see RAIN_BAND).

Each run's floor contacts become a folded profile p(|x - x_c| / R), normalised by the total load
(profiles.py). Per construction: the mean profile with its standard error over seeds, and the
dip D = 1 - p(0) / max p of the mean with its bootstrap 90% interval; "dip" when it excludes 0.
Stated before the runs: the verdict is that interval; the rain's heap must match the pour's
height and half-width within 10% for the two constructions to be compared at all; each run's
floor must carry its particles' weight within 2% (the heap is at rest).

A finished run is recorded in OUT/measured/SOURCE_seedN.json: what it ran (the case file's
SHA-256 and the variables), the polydem version, state hash and clock, and its measurement with
the heap's floor contacts. These records are small and committed, so that a study spread over
sessions or machines goes on where it was: a run whose record matches is skipped. A run stopped
half-way resumes from its newest checkpoint in OUT/runs/SOURCE/seedN/ (not committed), and one
whose case or variables changed starts again. After a change of the engine's physics, delete
OUT/measured/ (the records cannot tell).
"""
import concurrent.futures
import hashlib
import json
import math
import pathlib
import shutil
import statistics
import subprocess
import sys

from . import profiles, runner
from .common import VALIDATION, RunFailed, freeze_polydem, polydem_binary, read_csv, run_logged, write_csv, write_record
from .floor import heap_floor_contacts, heap_members, heap_shape

CASES = {"point": VALIDATION / "cases" / "dip_point.case", "rain": VALIDATION / "cases" / "dip_rain.case"}
# The rain's band starts RAIN_BAND times the pour's half-width R_POUR wide on each side, at N
# particles R_POUR sqrt(N / 4500) (a 2D heap's area grows as N). Grains landing near the band's
# ends roll outwards to the angle of repose, so a band as wide as the heap builds a wider, lower
# one. Chosen from pilots (2026-12-22, validation/README.md): the pour's R is 0.90 m at 4500
# (one seed) and 0.419 +- 0.008 m at 1000 (4 seeds); rain bands of 0.6 and 0.8 R at 1000 gave
# heaps 1.02 and 0.93 times the pour's height and 1.04 and 1.02 times its half-width.
R_POUR = 0.90
RAIN_BAND = 0.6
SHAPE_TOLERANCE = 0.10
WEIGHT_TOLERANCE = 0.02
CHECKPOINT_EVERY = 100000  # steps: 2 s of a heap's time, a few minutes of a 4500-grain run


class NotRecorded(RunFailed):
    """--analyse-only met a run without its record: a run not yet done, not a failed one."""


def case_variables():
    """The names both dip cases declare with `variable` lines."""
    names = [set(line.split()[1] for line in path.read_text().splitlines() if line.startswith("variable "))
             for path in CASES.values()]
    return set.intersection(*names)


def study_variables(particles, seed, extra):
    """The cases' variables for N particles: lengths scale as sqrt(N / 4500) (a 2D heap's area
    grows as N), the launch speed as the square root of the drop's height."""
    scale = math.sqrt(particles / 4500)
    variables = {"seed": seed, "count": particles, "half": round(RAIN_BAND * R_POUR * scale, 4), "drop": round(0.6 * scale, 4),
                 "vy": round(-1.5 * math.sqrt(scale), 4)}
    variables.update(extra)
    return {k: str(v) for k, v in variables.items()}


def run_key(source, variables):
    text = CASES[source].read_bytes()
    return {"case": CASES[source].name, "case_sha256": hashlib.sha256(text).hexdigest(), "variables": variables}


def run_one(source, variables, directory, record_path, threads):
    """Runs (or resumes, or skips) one seed of one construction; returns its record."""
    directory, record_path = pathlib.Path(directory), pathlib.Path(record_path)
    key = run_key(source, variables)
    if record_path.exists():
        record = json.loads(record_path.read_text())
        if {k: record.get(k) for k in key} == key:
            return {**record, "skipped": True}
    if runner.ANALYSE_ONLY:
        raise NotRecorded(f"--analyse-only: no record of a finished run in {record_path}")
    started = directory / "started.json"
    resume = (started.exists() and json.loads(started.read_text()) == key
              and any((directory / "raw" / "checkpoint").glob("*.ckpt")))
    if not resume:
        shutil.rmtree(directory, ignore_errors=True)  # nothing of another run may be read as this one's
        directory.mkdir(parents=True)
        started.write_text(json.dumps(key))
    binary = polydem_binary()  # the study's frozen copy (common.freeze_polydem)
    argv = [binary, "run", CASES[source], "--out", directory / "raw", "--threads", threads, "--quiet",
            "--checkpoint-every", CHECKPOINT_EVERY] + (["--resume"] if resume else [])
    for k, v in variables.items():
        argv += ["-var", k, v]
    wall = run_logged(argv, directory, "run.log" if not resume else "resume.log")
    summary = json.loads((directory / "raw" / "summary.json").read_text())
    if summary.get("status", "finished") != "finished" or summary.get("interrupted") or not summary.get("settled", True):
        raise RunFailed(f"{directory}: the run ended without settling (summary.json: status "
                        f"{summary.get('status')}, settled {summary.get('settled')}, "
                        f"t = {summary.get('time')} s)")
    version = subprocess.run([str(binary), "--version"], capture_output=True, text=True).stdout.strip()
    record = {**key, "polydem": version, "state_hash": summary["state_hash"], "steps": summary["steps"],
              "settled_time": summary.get("settled_time"), "threads": summary["threads"],
              "wall": wall, "resumed": resume, **measure(directory / "raw")}
    write_record(record_path, record)
    return {**record, "skipped": False}


def measure(run_dir):
    """One finished run (polydem's output directory): its heap's folded profile, shape and load."""
    raw = pathlib.Path(run_dir)
    contacts = read_csv(raw / "contacts.csv")
    heap = heap_members(contacts)
    floor = heap_floor_contacts(contacts, heap)
    everyone = read_csv(raw / "particles.csv")
    particles = [p for p in everyone if int(p["id"]) in heap]
    if not particles or not floor:
        raise ValueError("no heap: no particles in contact with each other and the floor")
    shape = heap_shape([(p["x"], p["y"], p["radius"]) for p in particles], 0.02)
    if not (shape["half_width"] > 0 and math.isfinite(shape["half_width"])):
        raise ValueError(f"no heap's flanks to fit ({len(particles)} grains on the floor): too few grains for a heap")
    density = 2500.0
    weight = 9.81 * density * sum(p["area"] for p in particles)
    load = sum(f for _, f in floor)
    centre = profiles.load_centre(floor)
    return {"floor": floor, "profile": profiles.folded_profile(floor, centre, shape["half_width"]).tolist(),
            "half_width": shape["half_width"], "height": shape["height"], "angle_deg": shape["angle_deg"],
            "load_centre": centre, "floor_over_weight": load / weight, "particles": len(particles),
            "strays": len(everyone) - len(particles)}


def execute(tasks, processes, jobs, runs_dir, label="dip"):
    """Runs tasks {key: (source, variables, run directory, record path)}, `jobs` at once with
    `processes` threads each, with a copy of polydem in runs_dir/.bin; returns {key: record, or
    {"error": message}}."""
    def one(key):
        source, variables, directory, record_path = tasks[key]
        record = run_one(source, variables, directory, record_path, processes)
        print(f"{label}: {' '.join(map(str, key))} {'kept' if record['skipped'] else 'done'} ({record['wall']:.0f} s)",
              file=sys.stderr, flush=True)
        return record

    if not runner.ANALYSE_ONLY and tasks:
        freeze_polydem(pathlib.Path(runs_dir) / ".bin")
    outcome = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(one, key): key for key in tasks}
        for future in concurrent.futures.as_completed(futures):
            key = futures[future]
            try:
                outcome[key] = future.result()
            except NotRecorded as e:
                outcome[key] = {"not_run": str(e)}
            except (RunFailed, OSError, ValueError, KeyError, ZeroDivisionError) as e:
                outcome[key] = {"error": f"{type(e).__name__}: {e}" if not isinstance(e, RunFailed) else str(e)}
    return outcome


def collect(case, seed, o, results, runs, measured):
    """One task's outcome into the suite's results and runs, and its measurement into `measured`.
    A run not yet done (--analyse-only) is listed in the runs, neither a result nor a failure."""
    if "not_run" in o:
        runs.append({"case": case, "code": "polydem", "not_run": o["not_run"]})
        return
    if "error" in o:
        runs.append({"case": case, "code": "polydem", "error": o["error"]})
        results.append({"case": case, "code": "polydem", "metric": "run", "value": None, "reference": None,
                        "tolerance": None, "pass": False, "error": o["error"]})
        return
    runs.append({"case": case, "code": "polydem", "wall": o["wall"], "skipped": o["skipped"],
                 "threads": o["threads"], "state_hash": o["state_hash"]})
    # Binned again from the record's floor contacts, so that a change of the bins applies to
    # every record, old or new.
    profile = profiles.folded_profile(o["floor"], o["load_centre"], o["half_width"]).tolist()
    measured.append({"seed": seed, **o, "profile": profile})


def ensemble_results(case, ms, results):
    """An ensemble's rows: the floor's load against the weight (judged), the dip with its
    intervals and the heap's shape (reported). Returns the dip's statistics."""
    worst = max(abs(m["floor_over_weight"] - 1) for m in ms)
    results.append({"case": case, "code": "polydem", "metric": "floor_over_weight_worst",
                    "value": worst, "reference": 0.0, "tolerance": WEIGHT_TOLERANCE,
                    "pass": bool(worst <= WEIGHT_TOLERANCE)})
    d = profiles.dip_with_interval([m["profile"] for m in ms])
    results.append({"case": case, "code": "polydem", "metric": "dip_D", "value": d["D"],
                    "reference": 0.0, "tolerance": None, "interval_90": [d["low"], d["high"]],
                    "seeds": len(ms), "pass": True, "reported": True})
    results.append({"case": case, "code": "polydem", "metric": "dip_D_cross_fitted", "value": d["D_x"],
                    "reference": 0.0, "tolerance": None, "interval_90": [d["low_x"], d["high_x"]],
                    "verdict": d["verdict"], "seeds": len(ms), "pass": True, "reported": True})
    for metric in ("height", "half_width", "angle_deg"):
        v = [m[metric] for m in ms]
        results.append({"case": case, "code": "polydem", "metric": metric + "_mean",
                        "value": statistics.mean(v), "reference": None, "tolerance": None,
                        "standard_error": standard_error(v), "pass": True, "reported": True})
    return d


def run(directory, codes, processes, jobs, seeds, particles, sources=("point", "rain"), variables=None):
    """The suite. `processes`: threads per run; `jobs`: runs at once."""
    directory = pathlib.Path(directory).resolve()  # polydem runs in each run's own directory
    variables = variables or {}
    # Seed by seed, both constructions of a seed together, so that a study stopped early has as
    # many seeds of each.
    tasks = {(source, f"seed {seed}"): (source, study_variables(particles, seed, variables),
                                        directory / source / f"seed{seed}",
                                        directory.parent / "measured" / f"{source}_seed{seed}.json")
             for seed in range(1, seeds + 1) for source in sources}
    outcome = execute(tasks, processes, jobs, directory)
    results, runs, measured = [], [], {s: [] for s in sources}
    for seed in range(1, seeds + 1):
        for source in sources:
            collect(f"dip_{source}_seed{seed}", seed, outcome[(source, f"seed {seed}")], results, runs, measured[source])
    stats = {source: ensemble_results(f"dip_{source}", ms, results) for source, ms in measured.items() if ms}
    if measured.get("point") and measured.get("rain"):
        for metric in ("height", "half_width"):
            ratio = (statistics.mean(m[metric] for m in measured["rain"])
                     / statistics.mean(m[metric] for m in measured["point"]))
            results.append({"case": "dip_rain_vs_point", "code": "polydem", "metric": f"rain_over_point_{metric}",
                            "value": ratio, "reference": 1.0, "tolerance": SHAPE_TOLERANCE,
                            "pass": bool(abs(ratio - 1) <= SHAPE_TOLERANCE)})
        if len(measured["point"]) > 1 and len(measured["rain"]) > 1:
            c = profiles.compare(measured["point"], measured["rain"])
            for name in ("profile", "half_width", "height"):
                results.append({"case": "dip_rain_vs_point", "code": "polydem", "metric": f"differ_{name}_p",
                                "value": c[name]["p"], "reference": None, "tolerance": c["alpha"] / 3,
                                "verdict": "differ" if c[name]["rejects"] else "same", "pass": True,
                                "reported": True})
    out = directory.parent
    write_profiles(out, measured)
    extra = {"findings": [findings(measured, stats)], "plots": [plot(out, measured, stats)], "sources": list(sources),
             "variables": variables}
    return results, runs, extra


def standard_error(values):
    return statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else float("nan")


def write_profiles(out, measured):
    rows = []
    for source, ms in measured.items():
        for m in ms:
            for u, p in zip(profiles.folded_bins(), m["profile"]):
                rows.append((source, m["seed"], round(float(u), 10), p))
    write_csv(out / "profiles.csv", ["source", "seed", "abs_x_over_R", "p_over_load"], rows)


def findings(measured, stats):
    lines = ["### dip: the mean folded profile's dip D = 1 - p(0)/max p, with its bootstrap 90% interval over seeds",
             "", f"Profiles centred on each heap's load centre, scaled by its half-width R, binned in bins of "
             f"{profiles.BIN_U} R (the smoothing), folded about the centre, normalised by the total load.", "",
             "| construction | seeds | D | 90% interval | D cross-fitted | 90% interval | verdict | finds a dip of | "
             "height H (m) | half-width R (m) | angle (deg) | floor / weight |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for source, ms in measured.items():
        if not ms:
            continue
        d = stats[source]

        def ms_(key):
            v = [m[key] for m in ms]
            return f"{statistics.mean(v):.4g} +- {standard_error(v):.2g}"
        found = profiles.smallest_found_dip([m["profile"] for m in ms])  # nan below 4 seeds
        lines.append(f"| {source} | {len(ms)} | {d['D']:.3f} | [{d['low']:.3f}, {d['high']:.3f}] | {d['D_x']:.3f} | "
                     f"[{d['low_x']:.3f}, {d['high_x']:.3f}] | {d['verdict']} | {found:.2f} | "
                     f"{ms_('height')} | {ms_('half_width')} | {ms_('angle_deg')} | {ms_('floor_over_weight')} |")
    lines += ["", "(+- : standard error over seeds. The verdict is the cross-fitted dip's: its interval above 0. "
              "The plain D's maximum is chosen on the same noisy bins, so its interval is reported, not judged: "
              "validation/suite/profiles.py says why. \"Finds a dip of\": the verdict's power on these seeds, the "
              "smallest central dip (1 - |u|/0.3 deep at the centre, in steps of 0.05) that, added to every seed's "
              "profile, it calls a dip; a dip smaller than that would go unseen.)"]
    return "\n".join(lines)


def plot(out, measured, stats):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    u = profiles.folded_bins()
    for source, ms in measured.items():
        if not ms:
            continue
        mean, se = profiles.ensemble([m["profile"] for m in ms])
        d = stats[source]
        line, = ax.plot(u, mean, marker="o", ms=3, label=f"{source} ({len(ms)} seeds): D = {d['D']:.2f}, "
                        f"cross-fitted {d['D_x']:.2f} [{d['low_x']:.2f}, {d['high_x']:.2f}]: {d['verdict']}")
        ax.fill_between(u, mean - se, mean + se, color=line.get_color(), alpha=0.25)
    ax.set_xlabel("|x - x_c| / R   (x_c: the load centre, R: the heap's half-width)")
    ax.set_ylabel("p R / W   (W: the total load)")
    ax.set_title(f"dip: base pressure, mean +- standard error over seeds (bins of {profiles.BIN_U} R)")
    ax.set_xlim(0, profiles.U_MAX)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "profiles.png", dpi=120)
    plt.close(fig)
    return "profiles.png"
