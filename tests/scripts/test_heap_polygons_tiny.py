#!/usr/bin/python3
"""The heap_polygons suite's pipeline on a tiny ensemble: validation/run heap_polygons for 2 seeds
of 150 heptagons in polydem and as clumps of 12 discs in LAMMPS and YADE. Checks: every run has
its record, saying what ran (polydem: the case's variables; the peers: the exported model's
SHA-256); the rest rows of every code and polydem's own rows (the shared binning against its
probe, the pour against the exported plan) are there and pass; polydem is compared with each clump
code (profile, half-width, height, angle), reported and not judged at this size; the clumps
are compared with each other in the findings; a second call keeps every run, and --analyse-only
measures no run directory that does not say it ran this key. What it does not
check: whether the heaps agree (150 grains and 2 seeds cannot say; the full suite judges at 8 seeds
of 1000), and the clumps' mass and inertia (test_lammps_clumps.py, test_yade_clumps.py)."""
import json
import pathlib
import shutil
import subprocess
import sys

source, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
CODES = ("polydem", "lammps_clump", "yade_clump")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


shutil.rmtree(out, ignore_errors=True)
argv = ["/usr/bin/python3", str(source / "validation/run"), "heap_polygons", "--seeds", "2", "--particles", "150",
        "--codes", ",".join(CODES), "--out", str(out)]
first = subprocess.run(argv, capture_output=True, text=True)
print(first.stderr[-3000:])
check(first.returncode == 0, f"exit status {first.returncode}")
summary_path = out / "summary.json"
check(summary_path.exists(), "no summary.json")
if summary_path.exists():
    summary = json.loads(summary_path.read_text())
    rows = {(r["code"], r["metric"]): r for r in summary["results"]}
    for code in CODES:
        for metric in ("floor_force_over_weight_worst", "median_kinetic_energy_over_mgd_worst"):
            r = rows.get((code, metric))
            check(r is not None and r["pass"] and not r.get("reported"), f"{code}: no judged {metric} row that passes")
    for metric in ("shared_binning_vs_probe", "runs_pouring_other_particles_than_exported"):
        r = rows.get(("polydem", metric))
        check(r is not None and r["pass"], f"polydem: no {metric} row that passes")
    for code in CODES[1:]:
        for metric in ("same_as_polydem_profile_p", "same_as_polydem_half_width_p", "same_as_polydem_height_p",
                       "angle_deg_minus_polydem"):
            r = rows.get((code, metric))
            check(r is not None and r.get("reported") and "judged_pass" in r, f"{code}: {metric} not reported")
    check("| lammps_clump / yade_clump |" in (out / "report.md").read_text(), "the report has no control row")
    for seed in (1, 2):
        poly = json.loads((out / "measured" / f"seed{seed}" / "polydem.json").read_text())
        check(poly["variables"]["count"] == "150" and poly["variables"]["seed"] == str(seed), f"seed {seed}: polydem's record")
        for code in CODES[1:]:
            record = json.loads((out / "measured" / f"seed{seed}" / f"{code}.json").read_text())
            check(len(record.get("model_sha256", "")) == 64, f"seed {seed}: {code}'s record has no model key")
    second = subprocess.run(argv, capture_output=True, text=True)
    kept = second.stderr.count(": kept")
    check(second.returncode == 0 and kept == 6, f"the second call kept {kept} of 6 finished runs:\n{second.stderr[-2000:]}")
    # A run directory without its record counts only if it says it ran this key: an earlier
    # suite's run (another size, another case) left in runs/ is not measured as this one's.
    (out / "measured" / "seed2" / "polydem.json").unlink()
    (out / "runs" / "seed2" / "polydem" / "key.json").write_text(json.dumps({"code": "polydem", "case_sha256": "0" * 64}))
    third = subprocess.run(argv + ["--analyse-only"], capture_output=True, text=True)
    check("seed 2 polydem: --analyse-only: no record and no finished run of this key" in third.stderr
          and not (out / "measured" / "seed2" / "polydem.json").exists(),
          f"an earlier suite's run was taken for this one's:\n{third.stderr[-2000:]}")

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
