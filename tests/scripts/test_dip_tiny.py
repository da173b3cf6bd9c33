#!/usr/bin/python3
"""The dip study's pipeline end to end on a tiny ensemble: validation/run dip runs 4 seeds of 200
heptagons for each construction, writes its summary, report, profiles and plot; a second call
keeps every finished run (its record in OUT/measured/) and reports the same numbers; the two case
files differ in their source line only. What it does not check: whether 200 grains show a dip
(they are too few), and the resume of a run stopped half-way (tests/app/test_resume_cli.cpp
checks polydem's --resume)."""
import json
import pathlib
import shutil
import subprocess
import sys

source, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def physics_lines(path):
    return [line for line in path.read_text().splitlines()
            if line.strip() and not line.startswith("#") and not line.startswith("variable half")]


point = physics_lines(source / "validation/cases/dip_point.case")
rain = physics_lines(source / "validation/cases/dip_rain.case")
differing = [(a, b) for a, b in zip(point, rain) if a != b]
check(len(point) == len(rain) and len(differing) == 1 and differing[0][0].startswith("source point_source")
      and differing[0][1].startswith("source rain"), f"the dip cases differ in more than the source: {differing}")

shutil.rmtree(out, ignore_errors=True)
argv = ["/usr/bin/python3", str(source / "validation/run"), "dip", "--seeds", "4", "--particles", "200", "--out", str(out)]
first = subprocess.run(argv, capture_output=True, text=True)
print(first.stderr[-3000:])
summary_path = out / "summary.json"
check(summary_path.exists(), "no summary.json")
if summary_path.exists():
    summary = json.loads(summary_path.read_text())
    rows = {(r["case"], r["metric"]): r for r in summary["results"]}
    for construction in ("point", "rain"):
        row = rows.get((f"dip_{construction}", "dip_D_cross_fitted"))
        check(row is not None and row["verdict"] in ("dip", "no dip") and len(row["interval_90"]) == 2,
              f"{construction}: no dip verdict with its interval")
        records = []
        for seed in range(1, 5):
            path = out / "measured" / f"{construction}_seed{seed}.json"
            check(path.exists(), f"{construction} seed {seed}: no record {path}")
            if path.exists():
                records.append(json.loads(path.read_text()))
        if len(records) == 4 and row is not None:
            # The report's D is the mean of the recorded profiles' D, computed here again.
            sys.path.insert(0, str(source / "validation"))
            from suite import profiles
            mean = [sum(r["profile"][k] for r in records) / 4 for k in range(len(records[0]["profile"]))]
            plain = rows[(f"dip_{construction}", "dip_D")]["value"]
            check(abs(profiles.dip(mean) - plain) < 1e-12, f"{construction}: D {plain} is not the records' {profiles.dip(mean)}")
            check(all(r["variables"]["count"] == "200" and len(r["case_sha256"]) == 64 for r in records),
                  f"{construction}: the records do not say what ran")
    failed = [r for r in summary["results"] if not r["pass"]]
    check(first.returncode == (1 if failed else 0), f"exit status {first.returncode} with {len(failed)} failed rows")
    check(not [r for r in failed if r["metric"] == "run"], f"runs failed: {[r.get('error') for r in failed]}")
    for name in ("report.md", "profiles.png", "profiles.csv"):
        check((out / name).exists() and (out / name).stat().st_size > 0, f"no {name}")

    # The second call names --out relative to its working directory, as a user typing it would.
    relative = argv[:-1] + [out.name]
    second = subprocess.run(relative, capture_output=True, text=True, cwd=out.parent)
    kept = second.stderr.count(" kept ")
    check(kept == 8, f"the second call kept {kept} of 8 finished runs:\n{second.stderr[-2000:]}")
    again = json.loads(summary_path.read_text())
    check([(r["metric"], r["value"]) for r in again["results"]] == [(r["metric"], r["value"]) for r in summary["results"]],
          "the second call's results differ from the first's")

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
