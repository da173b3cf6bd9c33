#!/usr/bin/python3
"""validation/translators/liggghts.py, polygons="clump": polydem's heptagons as LIGGGHTS multi-sphere
bodies (validation/translators/liggghts_clumps.py).

Exports the 20-heptagon pour of test_lammps_clumps.py (validation/cases/heap_polygons.case with its
force line replaced by `force hooke kn 5e5 damping 1500 friction 0.5`, `-var count 20`), but run
for 200000 steps (4 s) instead of 120000: LIGGGHTS's clumps settle later than LAMMPS's, and the
last motion decays slowly and depends on round-off (two runs whose insertion points differed by
1e-16 m: a cluster of three creeping until 2 s, 3e-6 m/s at 2.4 s, 1e-8 at 3 s; or one heptagon
rocking, 1e-5 m/s at 2.4 s, 1e-6 at 3 s, 1e-9 at 4 s).
Writes the clump deck (12 spheres per clump, the default), runs `liggghts` on it, reads the common
files back and checks them against references computed here from the exported model, not from the
translator:
  * placement: the same model with every particle spread along x, half of them inserted at step 0
    and half at step 1, each with a spin of its own, run for one step: every sphere of every clump
    lies inside its polygon placed at the model's x, y and angle (a particle of step 0 moved on by
    its free flight over one step: x + v dt + g dt^2/2, angle + omega dt), touching it, and the
    body moves with the model's velocity after the step's half kicks (v + g dt for step 0,
    v + g dt/2 for step 1: inserted after the position update) and the model's spin;
  * count: every particle of the model is a clump in final.csv and in the trajectory's last step;
  * insertion on the schedule: no particle before its step; at its first sample (every 500 steps)
    each is where free flight from its insertion puts it (LIGGGHTS's velocity Verlet: n steps after
    insertion y0 + n vy dt + n(n+1)/2 g dt^2, vy + (n + 1/2) g dt; n^2/2 and n g dt for step 0);
  * in the plane: every sphere and every body centre at z = 0 (|z| < 1e-12 m), vz = 0, no spin
    about x or y, and every body's principal axis ez along z;
  * at rest: the largest speed of a centre and the largest rim speed |omega| R (R the polygon's
    bounding radius) at the end below 1e-6 m/s;
  * mass and inertia: each body's mass (compute multisphere masstotal) is the model's mass and its
    largest principal moment the model's inertia, to 1e-12; every sphere's mass (which LIGGGHTS's
    contacts take for m_eff) is its body's;
  * the floor carries the weight: sum of floor.csv's fn = sum(m g) of the clumps, within 1%;
  * no clump in the floor: each centre lies above the floor by at least its polygon's smallest
    inscribed distance less 2 sum(m g)/kn; final.csv's radius column is the model's equal-area
    radius.
What it does not check: the heap's shape against polydem's or another code's, restitution or
friction of a clump contact, deletion of clumps that leave the domain, spheres other than 12, disc
particles in a clump run.
Usage: POLYDEM=path/to/polydem /usr/bin/python3 tests/scripts/test_liggghts_clumps.py
(POLYDEM unset: build/polydem of this tree).  Needs `liggghts` (Debian's) on PATH; exits 77
without it, non-zero on any failure.
"""
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "validation"))
from clump_pour import FORCE, Checks, check_common_files, dump_snapshots, export_pour, read_csv  # noqa: E402
from translators import liggghts, liggghts_clumps  # noqa: E402

VARIABLES = {"count": 20, "steps": 200000}
SAMPLE = 500


def polygon_at(p, x, y, angle):
    """The particle's corners placed at (x, y) turned by angle, counter-clockwise."""
    ca, sa = math.cos(angle), math.sin(angle)
    P = [(x + ca * u - sa * v, y + sa * u + ca * v) for u, v in p["corners"]]
    area2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(P, P[1:] + P[:1]))
    return P if area2 > 0 else P[::-1]


def rim_inside(P, x, y, r):
    """How far the disc (x, y, r) lies inside the convex polygon P: min over edges of the distance
    of the centre to the edge's line, less r (negative: pokes out)."""
    return min(((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / math.hypot(x1 - x0, y1 - y0)
               for (x0, y0), (x1, y1) in zip(P, P[1:] + P[:1])) - r


def run(model, directory):
    """Writes the clump deck of `model` in `directory`, runs it, reads the results back;
    returns the wall seconds of LIGGGHTS."""
    argv = liggghts.write_deck(model, directory, 1, polygons="clump")
    start = time.monotonic()
    done = subprocess.run(argv, cwd=directory, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - start
    assert done.returncode == 0, f"liggghts failed:\n{done.stdout[-3000:]}"
    liggghts.read_results(directory)
    return wall


def bodies(directory, step):
    """{model id: {column: value}} of LIGGGHTS's bodies (compute multisphere) at `step`."""
    order = json.loads((directory / liggghts_clumps.META).read_text())["model_id_of_body"]
    snap = [s for s in dump_snapshots(directory / liggghts_clumps.BODY_FINAL) if s[0] == step][-1]
    return {order[int(r[0]) - 1]: dict(zip(snap[1], r)) for r in snap[2]}


def atoms(directory, step):
    """[{column: value}] of LIGGGHTS's spheres at `step`, with the model id of their body."""
    order = json.loads((directory / liggghts_clumps.META).read_text())["model_id_of_body"]
    snap = [s for s in dump_snapshots(directory / liggghts_clumps.ATOMS_FINAL) if s[0] == step][-1]
    rows = [dict(zip(snap[1], r)) for r in snap[2]]
    for a in rows:
        a["pid"] = order[int(a["id_multisphere"]) - 1]
    return rows


def main():
    polydem = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem"))
    assert polydem.exists(), f"no polydem binary at {polydem} (set POLYDEM)"
    if shutil.which("liggghts") is None:
        print("test_liggghts_clumps: no liggghts on PATH; skipped")
        return 77
    check = Checks("test_liggghts_clumps")

    with tempfile.TemporaryDirectory(prefix="liggghts_clumps_") as tmp:
        tmp = pathlib.Path(tmp)
        model = export_pour(polydem, tmp, FORCE, VARIABLES)
        model["output"]["sample_every"] = SAMPLE
        parts = {int(p["id"]): p for p in model["particles"]}
        assert len(parts) == 20 and all(p["shape"] == "polygon" for p in parts.values())
        assert max(int(p["step"]) for p in parts.values()) < model["steps"]
        dt, (gx, gy) = model["timestep"], model["gravity"]

        # placement: spread along x, steps 0 and 1, a spin each, one step
        start = json.loads(json.dumps(model))
        start["steps"] = 1
        for k, p in enumerate(start["particles"]):
            p.update(step=k % 2, x=-0.5 + 0.05 * k, omega=3.0 * (k - 9.5))
        want = {}
        for p in start["particles"]:
            t = dt if p["step"] == 0 else 0.0          # step 0: one step of free flight
            kick = (2 - p["step"]) * 0.5 * dt          # the step's half kicks
            want[p["id"]] = (p["x"] + p["vx"] * t + 0.5 * gx * t * t, p["y"] + p["vy"] * t + 0.5 * gy * t * t,
                             p["angle"] + p["omega"] * t, p["vx"] + gx * kick, p["vy"] + gy * kick, p["omega"])
        run0 = tmp / "liggghts_start"
        run(start, run0)
        out_by, gap_by = 0.0, {}
        for a in atoms(run0, 1):
            p, (x, y, ang, *_) = parts[a["pid"]], want[a["pid"]]
            rim = rim_inside(polygon_at(p, x, y, ang), a["x"], a["y"], a["radius"])
            out_by = max(out_by, -rim / p["radius"])
            gap_by[a["pid"]] = min(gap_by.get(a["pid"], math.inf), abs(rim) / p["radius"])
        check(len(gap_by) == len(parts) and out_by < 1e-9,
              f"placement: the spheres of {len(gap_by)} clumps inside their polygons at the model's x, y, "
              f"angle (largest protrusion {out_by:.1e} r)")
        check(max(gap_by.values()) < 1e-9,
              f"placement: every clump touches its polygon (largest gap {max(gap_by.values()):.1e} r)")
        b0 = bodies(run0, 1)
        dx = max(math.hypot(b["c_b_x[1]"] - want[i][0], b["c_b_x[2]"] - want[i][1]) for i, b in b0.items())
        dv = max(max(abs(b["c_b_v[1]"] - want[i][3]), abs(b["c_b_v[2]"] - want[i][4]),
                     abs(b["c_b_w[3]"] - want[i][5])) for i, b in b0.items())
        check(sorted(b0) == sorted(parts) and dx < 1e-14 and dv < 1e-12,
              f"placement: {len(b0)} body centres at the model's x, y (max error {dx:.1e} m), velocity "
              f"and spin the model's after the step's half kicks (max error {dv:.1e})")

        # the pour
        pour = tmp / "liggghts"
        wall = run(model, pour)
        check_common_files(check, model, pour / "out")

        first, flight = {}, 0.0
        for r in read_csv(pour / "out" / "trajectory.csv"):
            first.setdefault(int(r["id"]), r)
        late = [i for i, p in parts.items() if not p["step"] <= int(first[i]["step"]) < p["step"] + SAMPLE]
        for i, p in parts.items():
            n = int(first[i]["step"]) - p["step"]
            if p["step"] == 0:
                y, vy = p["y"] + n * p["vy"] * dt + 0.5 * n * n * gy * dt * dt, p["vy"] + n * gy * dt
            else:
                y, vy = p["y"] + n * p["vy"] * dt + 0.5 * n * (n + 1) * gy * dt * dt, p["vy"] + (n + 0.5) * gy * dt
            got = [float(first[i][k]) for k in ("x", "y", "vx", "vy")]
            flight = max(flight, max(abs(a - b) for a, b in zip(got, (p["x"] + n * p["vx"] * dt, y, p["vx"], vy))))
        check(not late and flight < 1e-9,
              f"insertion: every clump first sampled within {SAMPLE} steps after its model step"
              f"{' (not: ' + str(late) + ')' if late else ''}, where free flight puts it (max error {flight:.1e})")

        spheres, body = atoms(pour, model["steps"]), bodies(pour, model["steps"])
        zmax = max(max(abs(a["z"]), abs(a["vz"])) for a in spheres)
        bzmax = max(max(abs(b["c_b_x[3]"]), abs(b["c_b_v[3]"]), abs(b["c_b_w[1]"]), abs(b["c_b_w[2]"]),
                        abs(b["c_b_ez[3]"] - 1)) for b in body.values())
        check(zmax < 1e-12 and bzmax < 1e-12,
              f"in the plane: {len(spheres)} spheres, max |z|, |vz| {zmax:.1e}; bodies max |z|, |vz|, "
              f"|omega_x|, |omega_y|, |ez - z| {bzmax:.1e}")

        dm = max(abs(b["c_b_m"] / parts[i]["mass"] - 1) for i, b in body.items())
        di = max(abs(max(b[f"c_b_i[{k}]"] for k in (1, 2, 3)) / parts[i]["inertia"] - 1) for i, b in body.items())
        da = max(abs(a["mass"] / parts[a["pid"]]["mass"] - 1) for a in spheres)
        check(dm < 1e-12, f"mass: each body's mass vs the model's, max relative error {dm:.1e}")
        check(di < 1e-12, f"inertia: each body's z moment vs the model's, max relative error {di:.1e}")
        check(da < 1e-12, f"m_eff: each sphere's mass vs its body's model mass, max relative error {da:.1e}")
        print(f"test_liggghts_clumps: the pour ({len(parts)} clumps, {model['steps']} steps) took "
              f"{wall:.1f} s in LIGGGHTS")
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
