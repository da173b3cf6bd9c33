"""The clump tests' 20-heptagon pour and the checks of the common files any code's clump deck must
pass (used by test_liggghts_clumps.py; test_lammps_clumps.py and test_yade_clumps.py carry their own
copies of the same steps).

export_pour(polydem, directory, force, variables): validation/cases/heap_polygons.case with its
force line replaced by `force`, exported with `-var NAME VALUE` for each of `variables`, into
directory/model/model.json; returns the model.
Checks: prints "ok   ..." or "FAIL ..." per check and keeps the failures; finish() is the exit code.
check_common_files(checks, model, out): what out/final.csv, out/trajectory.csv and out/floor.csv of
a clump run must hold, against references from the model alone: every particle once in final.csv
and in the trajectory's last step, at rest (speed and rim speed |omega| R below 1e-6 m/s), the floor
carrying sum(m g) within 1%, every centre above the floor by its polygon's smallest inscribed
distance less 2 sum(m g)/kn, final.csv's radius the model's equal-area radius.
"""
import json
import math
import pathlib
import re
import subprocess

from test_lammps_clumps import read_csv, smallest_inscribed

REPO = pathlib.Path(__file__).resolve().parents[2]


def export_pour(polydem, directory, force, variables):
    directory = pathlib.Path(directory)
    case, n = re.subn(r"(?m)^force\s.*$", force,
                      (REPO / "validation" / "cases" / "heap_polygons.case").read_text())
    assert n == 1, "heap_polygons.case: one force line expected"
    (directory / "clumps.case").write_text(case)
    argv = [str(polydem), "export", "--to", "json", str(directory / "clumps.case"), str(directory / "model")]
    for name, value in variables.items():
        argv += ["-var", name, str(value)]
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    return json.loads((directory / "model" / "model.json").read_text())


class Checks:
    def __init__(self, name):
        self.name, self.failures = name, []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)

    def finish(self):
        if self.failures:
            print(f"{self.name}: {len(self.failures)} check(s) failed")
            return 1
        print(f"{self.name}: all checks passed")
        return 0


def check_common_files(check, model, out):
    out = pathlib.Path(out)
    parts = {int(p["id"]): p for p in model["particles"]}
    final = read_csv(out / "final.csv")
    traj = read_csv(out / "trajectory.csv")
    floor = read_csv(out / "floor.csv")
    ids = sorted(int(r["id"]) for r in final)
    check(ids == sorted(parts), f"count: {len(ids)} clumps in final.csv, model has {len(parts)}")
    last = [r for r in traj if int(r["step"]) == model["steps"]]
    check(sorted(int(r["id"]) for r in last) == sorted(parts),
          f"trajectory's last step {model['steps']}: {len(last)} rows, one per clump")

    speed = max(math.hypot(float(r["vx"]), float(r["vy"])) for r in final)
    rim = max(abs(float(r["omega"])) * parts[int(r["id"])]["bounding_radius"] for r in last)
    check(speed < 1e-6 and rim < 1e-6,
          f"at rest: largest speed {speed:.1e} m/s, largest rim speed {rim:.1e} m/s (< 1e-6)")

    weight = math.hypot(*model["gravity"]) * sum(parts[i]["mass"] for i in ids)
    carried = sum(float(r["fn"]) for r in floor)
    check(abs(carried / weight - 1) < 0.01,
          f"floor: carries {carried:.9g} N/m of sum(m g) = {weight:.9g} N/m "
          f"(ratio {carried / weight:.9f}, {len(floor)} contacts)")

    wall = next(w for w in model["walls"] if w["name"] == "floor")
    (px, py), (nx, ny) = wall["point"], wall["normal"]
    tol = 2 * weight / model["contact"]["kn"]
    worst = min(((float(r["x"]) - px) * nx + (float(r["y"]) - py) * ny) / math.hypot(nx, ny)
                - smallest_inscribed(parts[int(r["id"])]["corners"]) for r in final)
    check(worst >= -tol, f"above the floor: smallest (centre height - smallest inscribed "
          f"distance) {worst:.2e} m (>= -{tol:.1e} m)")
    dr = max(abs(float(r["radius"]) - parts[int(r["id"])]["radius"]) for r in final)
    check(dr == 0.0, f"final.csv radius = the model's equal-area radius (max difference {dr:.1e})")
