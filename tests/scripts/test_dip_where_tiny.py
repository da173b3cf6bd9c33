#!/usr/bin/python3
"""The dip_where study's pipeline on a tiny ensemble: validation/run dip_where --choices runs the
base and one choice (the floor's friction 0.1) for 4 seeds of 200 heptagons. Checks: each choice
has its verdict with its interval and its comparison with the base; the table lists every
choice, run or not; the records say which variables ran; the choice reaches the law (a floor of
friction 0.1 under grains of 0.5 lets the heap spread: its half-width is more than twice the
base's in every seed, where the base's seeds lie within 20% of their mean); a second call keeps
every run. What it does not check: whether 200 grains show a dip (too few), and the comparison's
power (4 seeds against 4 cannot reach p < 0.01 / 3 by permutation; test_profiles.py checks it)."""
import json
import pathlib
import shutil
import subprocess
import sys

source, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
sys.path.insert(0, str(source / "validation"))
from suite import dip_where  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


shutil.rmtree(out, ignore_errors=True)
argv = ["/usr/bin/python3", str(source / "validation/run"), "dip_where", "--seeds", "4", "--particles", "200",
        "--choices", "floor_friction_0.1", "--out", str(out)]
first = subprocess.run(argv, capture_output=True, text=True)
print(first.stderr[-3000:])
summary_path = out / "summary.json"
check(first.returncode == 0, f"exit status {first.returncode}")
check(summary_path.exists(), "no summary.json")
if summary_path.exists():
    summary = json.loads(summary_path.read_text())
    rows = {(r["case"], r["metric"]): r for r in summary["results"]}
    for case in ("base", "floor_friction_0.1"):
        row = rows.get((case, "dip_D_cross_fitted"))
        check(row is not None and row["verdict"] in ("dip", "no dip") and len(row["interval_90"]) == 2,
              f"{case}: no dip verdict with its interval")
    for test in ("profile", "half_width", "height"):
        check(("floor_friction_0.1", f"differs_from_base_{test}_p") in rows, f"no comparison of the {test} with the base")
    report = (out / "report.md").read_text() if (out / "report.md").exists() else ""
    for name, _ in dip_where.CHOICES + [(n, c) for n, c, _ in dip_where.NOT_RUN]:
        check(f"| {name} |" in report, f"the report's table has no row for {name}")
    check("| friction 0.3 | friction 0.3 | 0 | not yet run" in report, "a choice not run is not said to be so")

    def records(choice):
        return [json.loads((out / "measured" / choice / f"point_seed{s}.json").read_text()) for s in range(1, 5)]
    base, smooth = records("base"), records("floor_friction_0.1")
    check(all(r["variables"].get("floor_friction") == "0.1" and r["variables"]["count"] == "200" for r in smooth),
          "the floor_friction_0.1 records do not say what ran")
    check(all("floor_friction" not in r["variables"] for r in base), "the base ran with a changed variable")
    mean = sum(r["half_width"] for r in base) / 4
    check(all(abs(r["half_width"] / mean - 1) < 0.2 for r in base), f"base half-widths {[r['half_width'] for r in base]}")
    check(all(r["half_width"] > 2 * mean for r in smooth),
          f"the smooth floor's heaps are not wider: {[r['half_width'] for r in smooth]} against the base's {mean}")

    second = subprocess.run(argv, capture_output=True, text=True)
    kept = second.stderr.count(" kept ")
    check(kept == 8, f"the second call kept {kept} of 8 finished runs:\n{second.stderr[-2000:]}")

print("ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
