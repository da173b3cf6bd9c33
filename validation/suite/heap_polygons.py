"""Suite heap_polygons: polydem's heptagon heap against the same heptagons as rigid multi-sphere
clumps in the peers, and LAMMPS's own polygons.

polydem pours roundish heptagons from a point source with its overlap-area law
(validation/cases/heap_polygons.case). The peers run `polydem export` of the same case with the
force line swapped for a Hooke spring-dashpot (clump_twin): the same particles at the same steps,
each a clump of discs with the polygon's mass, centre of mass and moment of inertia
(translators/clumps.py; LAMMPS fix rigid/small, YADE clumps, LIGGGHTS fix multisphere).

Codes. A code name says which translator and how: `lammps_clump`, `yade_clump`, `liggghts_clump`
are clumps of 12 discs, `lammps_clump20` of 20 (runner.variant); `lammps_body` is LAMMPS's
body/rounded/polygon; `lammps`, `yade`, `liggghts` are the equal-area single discs of the earlier
suite (they roll away: a finding, not an approximation).

The rows, stated before the runs (each can fail):
  * every code, every run at rest: the floor carries the weight of what stayed within 2% (5%
    below 3 seeds or 1000 grains), and the median grain's kinetic energy is below 1e-4 m g d;
  * polydem: the shared binning gives its own probe to 1e-12; every run poured the exported plan;
  * polydem against each clump code and lammps_body: the ensembles agree when none of the three
    permutation tests of profiles.compare (the folded profile's load in three bands, the
    half-width R, the height H) rejects at 0.01 / 3 (judged where the seeds can reject: 5 against
    5 cannot), and the mean angles of repose are within ANGLE_TOLERANCE degrees. Below 3 seeds or
    1000 grains these rows are reported, not judged (`judged_pass` says what the rule says).
The clumps against each other (the same outline and spring-dashpot in two codes: the control
that tells a code's integration from the shape and the law) are in the findings, with their
p-values, not in the rows.

Records. Each run's measurement is OUT/measured/seedK/CODE.json, keyed by the case's SHA-256 and
variables (polydem) or the exported model's SHA-256 (the peers, whose deck is a function of it):
a finished run is kept and skipped, so a stopped suite goes on with the same command. A changed
translator does not change the key: delete its records to run it again.
"""
import concurrent.futures
import hashlib
import json
import math
import pathlib
import re
import statistics
import sys

from . import heap, profiles, runner
from .common import VALIDATION, RunFailed, write_record

CASE = VALIDATION / "cases" / "heap_polygons.case"
NAME = "heap_polygons"
DEFAULT_CODES = ("polydem", "lammps_clump", "yade_clump", "liggghts_clump")
ANGLE_TOLERANCE = 2.0  # degrees between mean angles of repose: a heap of the same shape
# The clumps' Hooke law: the disc suite's stiffness, friction 0.5 as polydem's, and a damping
# gamma_n (1/s) for each number of discs a clump, from validation/calibrate_clumps.py: the gamma_n
# whose flat impact on the floor has polydem's restitution (0.778). A flat edge touches through
# 3-8 discs in parallel, so the finer clump needs the smaller gamma_n.
CLUMP_LAW = "force hooke kn 5e5 kt 142857.14285714286 damping {gamma} tangential_damping no friction 0.5"
CALIBRATION = VALIDATION / "results" / "clump_calibration" / "summary.json"


def clump_gamma(spheres):
    """The calibrated gamma_n of clumps of `spheres` discs (ValueError for a count not calibrated)."""
    chosen = json.loads(CALIBRATION.read_text())["chosen_gamma_n"]
    if str(spheres) not in chosen:
        raise ValueError(f"clumps of {spheres} discs: no calibrated damping in {CALIBRATION} (it has "
                         f"{', '.join(sorted(chosen, key=int))}); add the count to validation/calibrate_clumps.py's "
                         f"SPHERES and run it")
    return chosen[str(spheres)]


def clump_twin(case_text, gamma):
    """The polygon case with the clumps' Hooke law, for export."""
    return re.sub(r"^force .*$", CLUMP_LAW.format(gamma=gamma), case_text, flags=re.M)


def study_variables(particles, seed):
    """heap.scaled_variables at the polygons' time step, 2e-5 s."""
    variables = heap.scaled_variables(particles, seed)
    variables["steps"] = int(round(variables["steps"] * 3e-5 / 2e-5))
    return variables


def sha256(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def key_of(code, variables, model_path):
    if code == "polydem":
        return {"code": code, "case_sha256": sha256(CASE), "variables": {k: str(v) for k, v in variables.items()}}
    return {"code": code, "model_sha256": sha256(model_path)}


def run_one(code, variables, seed_dir, record_path, processes):
    """Runs (or skips) one code's run of one seed; returns its record, or {"error": ...}. polydem
    is measured against the 12 discs' model: every model of a seed has the same particles."""
    model_path = seed_dir / f"export_{spheres_of(code)}" / "model" / "model.json"
    key = key_of(code, variables, model_path)
    if record_path.exists():
        record = json.loads(record_path.read_text())
        if {k: record.get(k) for k in key} == key:
            return {**record, "skipped": True}
    ran = seed_dir / code / "key.json"  # written when the run ended: what it ran
    if runner.ANALYSE_ONLY and not (ran.exists() and json.loads(ran.read_text()) == key):
        # No run of this key to read: none, one still going or stopped, or an earlier suite's.
        return {"not_run": f"--analyse-only: no record and no finished run of this key in {seed_dir / code}"}
    model = json.loads(model_path.read_text())
    try:
        wall = runner.run_code(code, CASE, variables, model, seed_dir, processes)
        if not runner.ANALYSE_ONLY:
            ran.write_text(json.dumps(key))
        measured = heap.measure(seed_dir / code, model)
        if code == "polydem":
            measured.update(heap.polydem_checks(seed_dir / code, model))
    except Exception as e:  # one run's failure, whatever a reader raises, is that run's row
        # (with --analyse-only too: the run ended, by its key.json, and its files cannot be read)
        return {"error": str(e).strip() if isinstance(e, RunFailed) else f"{type(e).__name__}: {e}"}
    record = {**key, "wall": wall, **measured}
    write_record(record_path, record)
    return {**record, "skipped": False}


def spheres_of(code):
    """Discs a clump of this code's (12 for a code that runs no clumps: its law is the 12's)."""
    options = runner.variant(code)[1]
    return options["spheres"] if options.get("polygons") == "clump" else 12


def export_seed(seed_dir, variables, spheres):
    """The peers' model of one seed for clumps of `spheres` discs (cheap: no step is taken), from
    the clumps' twin of the case with that count's damping; returns the model's directory."""
    where = seed_dir / f"export_{spheres}"
    if not (runner.ANALYSE_ONLY and (where / "model" / "model.json").exists()):
        where.mkdir(parents=True, exist_ok=True)
        twin = where / "heap_polygons_as_clumps.case"
        twin.write_text(clump_twin(CASE.read_text(), clump_gamma(spheres)))
        runner.export_model(twin, variables, where)
    return where


def run(directory, codes, processes, jobs, seeds, particles):
    directory = pathlib.Path(directory).resolve()
    out = directory.parent
    codes = list(codes)
    try:
        for code in codes:
            clump_gamma(spheres_of(code))
    except ValueError as e:
        raise SystemExit(f"validation/run {NAME}: {e}")
    tasks = []
    for seed in range(1, seeds + 1):
        variables = study_variables(particles, seed)
        for spheres in sorted({spheres_of(c) for c in codes}):
            export_seed(directory / f"seed{seed}", variables, spheres)
        tasks += [(seed, code, variables) for code in codes]
    # Seed by seed, so that a suite stopped early has whole seeds; in a seed the slow codes first.
    order = {c: k for k, c in enumerate(("yade_clump", "liggghts_clump", "lammps_clump", "lammps_body"))}
    tasks.sort(key=lambda t: (t[0], order.get(re.sub(r"\d+$", "", t[1]), 9)))

    def one(task):
        seed, code, variables = task
        record = run_one(code, variables, directory / f"seed{seed}", out / "measured" / f"seed{seed}" / f"{code}.json",
                         processes)
        state = ("kept" if record.get("skipped") else "done") if "wall" in record else record.get("error", record.get("not_run", ""))
        wall = f" ({record['wall']:.0f} s)" if "wall" in record and record["wall"] == record["wall"] else ""
        print(f"{NAME}: seed {seed} {code}: {state.splitlines()[0] if state else ''}{wall}", file=sys.stderr, flush=True)
        return task, record

    outcome = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        for (seed, code, _), record in pool.map(one, tasks):
            outcome[(seed, code)] = record
    return analyse(out, codes, seeds, particles, outcome)


def analyse(out, codes, seeds, particles, outcome):
    runs, results, per_code = [], [], {}
    for (seed, code), record in sorted(outcome.items()):
        case = f"{NAME}_seed{seed}"
        if "not_run" in record:
            runs.append({"case": case, "code": code, "not_run": record["not_run"]})
            continue
        runs.append({"case": case, "code": code, "wall": record.get("wall"), **({"error": record["error"]} if "error" in record else {})})
        if "error" in record:
            results.append({"case": case, "code": code, "metric": "run", "value": None, "reference": None,
                            "tolerance": None, "pass": False, "error": record["error"]})
            continue
        per_code.setdefault(code, []).append(record)
    judged = seeds >= 3 and particles >= 1000
    results += heap.rest_rows(per_code, NAME, 0.02 if judged else 0.05)
    results += heap.polydem_rows(per_code.get("polydem", []), NAME)
    results += agreement_rows(per_code, judged)
    heap.write_profiles(out, per_code, "profiles.csv")
    waiting = [r for r in runs if "not_run" in r]
    progress = ([f"**Under way: {len(runs) - len(waiting)} of {len(runs)} runs finished**; not yet run: "
                 + ", ".join(f"{r['case'].split('_')[-1]} {r['code']}" for r in waiting)
                 + ". The same command goes on with them."] if waiting else [])
    extra = {"findings": progress + [heap.findings(per_code, NAME), control_table(per_code)]
             + ([] if judged else ["Fewer than 3 seeds or 1000 particles: the tolerances of the rest rows are 5%, and the "
                                   "agreement rows with fewer seeds than can reject are reported (`judged_pass`)."]),
             "plots": [heap.plot(out, per_code, f"{NAME}: normalised base pressure, mean and spread over seeds",
                                 "profiles.png")]}
    return results, runs, extra


def _ensemble(runs):
    return [{"profile": m["folded"], "half_width": m["shape"]["half_width"], "height": m["shape"]["height"]} for m in runs]


def _angles(runs):
    return [m["shape"]["angle_deg"] for m in runs]


def agreement_rows(per_code, judged):
    """polydem against every other code that ran polygons (clumps, bodies)."""
    rows = []
    if len(per_code.get("polydem", [])) < 2:
        return rows
    mine = per_code["polydem"]
    for code, theirs in per_code.items():
        if code == "polydem" or not _polygonal(code) or len(theirs) < 2:
            continue
        c = profiles.compare(_ensemble(mine), _ensemble(theirs))
        can_reject = profiles.smallest_p(len(mine), len(theirs)) < c["alpha"] / 3
        for test in ("profile", "half_width", "height"):
            row = {"case": NAME, "code": code, "metric": f"same_as_polydem_{test}_p", "value": c[test]["p"],
                   "reference": None, "tolerance": c["alpha"] / 3, "pass": not c[test]["rejects"], "against": ["polydem"]}
            if not (judged and can_reject):
                row.update({"pass": True, "reported": True, "judged_pass": not c[test]["rejects"]})
            rows.append(row)
        a, b = _angles(mine), _angles(theirs)
        difference = statistics.mean(b) - statistics.mean(a)
        se = math.sqrt(statistics.variance(a) / len(a) + statistics.variance(b) / len(b))
        row = {"case": NAME, "code": code, "metric": "angle_deg_minus_polydem", "value": difference,
               "reference": 0.0, "tolerance": ANGLE_TOLERANCE, "standard_error": se,
               "pass": bool(abs(difference) <= ANGLE_TOLERANCE)}
        if not judged:
            row.update({"pass": True, "reported": True, "judged_pass": row["pass"]})
        rows.append(row)
    return rows


def _polygonal(code):
    return code == "lammps_body" or "_clump" in code


def control_table(per_code):
    """The clump codes against each other (same outline, same law) and every code's mean angle."""
    lines = ["### The control: the same clumps and spring-dashpot in two codes", "",
             "| codes | p profile | p half-width | p height | angle difference (deg) |", "|---|---|---|---|---|"]
    clumps = [c for c in per_code if "_clump" in c and len(per_code[c]) >= 2]
    for k, a in enumerate(clumps):
        for b in clumps[k + 1:]:
            c = profiles.compare(_ensemble(per_code[a]), _ensemble(per_code[b]))
            d = statistics.mean(_angles(per_code[b])) - statistics.mean(_angles(per_code[a]))
            lines.append(f"| {a} / {b} | {c['profile']['p']:.3g} | {c['half_width']['p']:.3g} | "
                         f"{c['height']['p']:.3g} | {d:+.2f} |")
    if len(clumps) < 2:
        lines.append("| (fewer than two clump codes with 2 seeds or more) | | | | |")
    lines += ["", "| code | seeds | angle of repose (deg), mean +- standard error |", "|---|---|---|"]
    for code, runs in per_code.items():
        v = _angles(runs)
        se = statistics.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
        lines.append(f"| {code} | {len(v)} | {statistics.mean(v):.2f} +- {se:.2f} |")
    return "\n".join(lines)
