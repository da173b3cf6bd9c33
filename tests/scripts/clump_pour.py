"""The clump tests' 20-heptagon pour and the checks of the common files any code's clump deck must
pass, and the readers they share (used by test_lammps_clumps.py and test_liggghts_clumps.py;
test_yade_clumps.py still carries its own copies of the same steps).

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
import csv
import json
import math
import pathlib
import re
import subprocess


REPO = pathlib.Path(__file__).resolve().parents[2]
# The pour: 20 heptagons under the disc suite's Hooke law, 2.4 s (the pour ends at 0.19 s).
FORCE = "force hooke kn 5e5 damping 1500 friction 0.5"
VARIABLES = {"count": "20", "steps": "120000"}


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def dump_snapshots(path):
    """(step, columns, rows of floats) of each snapshot of a LAMMPS text dump."""
    out = []
    lines = pathlib.Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[k + 1]), int(lines[k + 3])
            cols = lines[k + 8].split()[2:]
            rows = [[float(v) for v in lines[k + 9 + i].split()] for i in range(n)]
            out.append((step, cols, rows))
            k += 9 + n
        else:
            k += 1
    return out


def smallest_inscribed(corners):
    """Distance from the centre of mass (the body frame's origin) to the nearest edge line."""
    d = math.inf
    for (x0, y0), (x1, y1) in zip(corners, corners[1:] + corners[:1]):
        ex, ey = x1 - x0, y1 - y0
        d = min(d, abs(x0 * ey - y0 * ex) / math.hypot(ex, ey))
    return d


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
