#!/usr/bin/python3
"""YADE's polygons-as-clumps deck (validation/translators/yade.py, polygons="clump") on a small pour.

Exports validation/cases/heap_polygons.case with the disc suite's hooke law (force line replaced
by `force hooke kn 5e5 damping 1500 tangential_damping no friction 0.5`; the YADE deck refuses
tangential damping) and 20 heptagons, writes the clump deck (12 spheres per clump), runs YADE on
it through a probe that executes the deck and then dumps every clump's YADE state, reads the
results back with read_results and checks, against references computed here from the corners
(shoelace area and polygon moment of inertia, density 2500 from the case), not from the
translator:
  * every polygon of the model is one clump (final.csv and YADE's bodies), each of `spheres`
    spheres whose radii and distances to the clump's centre are the body-frame discs of
    clumps.clump, i.e. the clump is rigid and its centre of mass is the polygon's centroid;
  * YADE's clump mass and z inertia are the polygon's (and the model's), blockedDOFs 'zXY';
  * in the plane: the clump centres and every sphere stay at z = 0, no x/y rotation and no z
    velocity;
  * insertion: particle 1 at step 0 with the model's position and velocity; every particle
    absent from the samples before its step and, at its first sample, where free flight from
    its insertion puts it (gravity acts on it);
  * at rest at the end (|v| and |omega| R below 1e-6 m/s), final.csv's radius the equal-area one;
  * the floor (floor.csv, the force it receives) carries sum(m g) within 1 %.
What it does not check: the contact law of a clump against polydem's polygons (restitution,
stiffness of an edge resting on several spheres: issue 30's calibration), heap shape or profile.
Run: POLYDEM=path/to/polydem /usr/bin/python3 tests/scripts/test_yade_clumps.py [WORK_DIR]
(LD_LIBRARY_PATH as that binary needs); exits 77 if yade is not installed, non-zero on failure.
"""
import csv
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "validation"))
from translators import clumps, yade  # noqa: E402

COUNT, STEPS, SAMPLE, SPHERES = 20, 120000, 500, 12
DENSITY, G = 2500.0, 9.81
FORCE = "force hooke kn 5e5 damping 1500 tangential_damping no friction 0.5"

polydem = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem"))
assert polydem.exists(), f"no polydem binary at {polydem}; set POLYDEM"
if shutil.which("yade") is None:
    print("SKIP: yade is not installed")
    sys.exit(77)
work = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(tempfile.mkdtemp(prefix="yade-clumps-"))
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)

# --- the model -----------------------------------------------------------------------------
case = (REPO / "validation/cases/heap_polygons.case").read_text()
case, n = re.subn(r"^force .*$", FORCE, case, flags=re.M)
assert n == 1, "heap_polygons.case has one force line"
(work / "heap.case").write_text(case)
subprocess.run([str(polydem), "export", "--to", "json", str(work / "heap.case"), str(work / "model"),
                "-var", "count", str(COUNT), "-var", "steps", str(STEPS)], check=True)
model = json.loads((work / "model" / "model.json").read_text())
model["output"]["sample_every"] = SAMPLE
parts = model["particles"]
assert len(parts) == COUNT and all(p["shape"] == "polygon" for p in parts)
assert model["contact"]["tangential_damping"] is False


def polygon_properties(corners):
    """Area, centroid and polar moment of inertia per unit density about the centroid, from
    the corners (triangle fan from the origin)."""
    P = np.asarray(corners, float)
    x, y = P[:, 0], P[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    area = cr.sum() / 2
    cx, cy = ((x + x1) * cr).sum() / (6 * area), ((y + y1) * cr).sum() / (6 * area)
    j0 = (cr * (x * x + x * x1 + x1 * x1 + y * y + y * y1 + y1 * y1)).sum() / 12   # about the origin
    return area, (cx, cy), j0 - area * (cx * cx + cy * cy)


ref = {}
for p in parts:
    area, (cx, cy), j = polygon_properties(p["corners"])
    if area < 0:
        area, j = -area, -j
    assert math.hypot(cx, cy) < 1e-12, f"particle {p['id']}: the body frame is about the centroid"
    ref[p["id"]] = {"mass": DENSITY * area, "inertia": DENSITY * j, "radius": math.sqrt(area / math.pi),
                    "R": max(math.hypot(*c) for c in p["corners"])}
    assert abs(p["mass"] / ref[p["id"]]["mass"] - 1) < 1e-9, f"model mass of {p['id']}"
    assert abs(p["inertia"] / ref[p["id"]]["inertia"] - 1) < 1e-9, f"model inertia of {p['id']}"

# --- the deck, run through a probe ---------------------------------------------------------
deck = work / "yade"
argv = yade.write_deck(model, deck, 1, polygons="clump", spheres=SPHERES)
assert argv[-1] == yade.DECK_NAME
(deck / "probe.py").write_text('''# runs the deck, then writes every clump's state and its spheres
exec(compile(open("deck.py").read(), "deck.py", "exec"))
with open("raw_clumps.csv", "w") as f:
    f.write("id,mass,ix,iy,iz,z,vz,wx,wy,blocked,members\\n")
    for b in O.bodies:
        if b is not None and b.isClump:
            s = b.state
            f.write("%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%d\\n" % (
                model_id[b.id], s.mass, s.inertia[0], s.inertia[1], s.inertia[2], s.pos[2], s.vel[2],
                s.angVel[0], s.angVel[1], s.blockedDOFs, len(b.shape.members)))
with open("raw_members.csv", "w") as f:
    f.write("id,r,dx,dy,z\\n")
    for b in O.bodies:
        if b is not None and b.isClumpMember:
            c = O.bodies[b.clumpId].state.pos
            f.write("%d,%.17g,%.17g,%.17g,%.17g\\n" % (model_id[b.clumpId], b.shape.radius,
                                                     b.state.pos[0] - c[0], b.state.pos[1] - c[1], b.state.pos[2]))
''')
run = subprocess.run(argv[:-1] + ["probe.py"], cwd=deck, capture_output=True, text=True)
assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
yade.read_results(deck)


def rows(path):
    with open(path, newline="") as f:
        return [{k: (v if k == "blocked" else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]


final = {int(r["id"]): r for r in rows(deck / "out" / "final.csv")}
traj = rows(deck / "out" / "trajectory.csv")
floor = rows(deck / "out" / "floor.csv")
state = {int(r["id"]): r for r in rows(deck / "raw_clumps.csv")}
members = rows(deck / "raw_members.csv")
ids = sorted(ref)

# every clump present, one per polygon, rigid, centred on the centroid
assert sorted(final) == ids, f"final.csv ids {sorted(final)}"
assert sorted(state) == ids, f"YADE clumps {sorted(state)}"
for p in parts:
    pid = p["id"]
    centres, radii = clumps.clump(p["corners"], SPHERES)
    mine = [m for m in members if int(m["id"]) == pid]
    assert len(mine) == SPHERES == state[pid]["members"], f"clump {pid}: {len(mine)} spheres"
    got = sorted((m["r"], math.hypot(m["dx"], m["dy"])) for m in mine)
    want = sorted((r, math.hypot(*c)) for c, r in zip(centres, radii))
    err = max(max(abs(a[0] - b[0]), abs(a[1] - b[1])) for a, b in zip(got, want))
    assert err < 1e-12 * ref[pid]["R"], f"clump {pid}: spheres off the polygon's discs by {err}"

# mass, inertia, the plane
worst = {"mass": 0.0, "inertia": 0.0, "z": 0.0, "w_xy": 0.0}
for pid in ids:
    s, r = state[pid], ref[pid]
    worst["mass"] = max(worst["mass"], abs(s["mass"] / r["mass"] - 1))
    worst["inertia"] = max(worst["inertia"], abs(s["iz"] / r["inertia"] - 1))
    worst["z"] = max(worst["z"], abs(s["z"]), abs(s["vz"]))
    worst["w_xy"] = max(worst["w_xy"], abs(s["wx"]), abs(s["wy"]))
    assert s["blocked"] == "zXY", f"clump {pid}: blockedDOFs {s['blocked']}"
worst["z"] = max([worst["z"]] + [abs(m["z"]) for m in members])
assert worst["mass"] < 1e-12, f"clump mass off the polygon's by {worst['mass']:.3g}"
assert worst["inertia"] < 1e-9, f"clump z inertia off the polygon's by {worst['inertia']:.3g}"
assert worst["z"] < 1e-12 and worst["w_xy"] == 0.0, f"out of the plane: {worst}"

# insertion on the model's schedule, free flight until the first sample
dt, gy = model["timestep"], model["gravity"][1]
first = {}
for r in traj:
    first.setdefault(int(r["id"]), r)
assert sorted(first) == ids
flight = 0.0
for p in parts:
    f = first[p["id"]]
    assert f["step"] >= p["step"] and f["step"] - p["step"] < SAMPLE, f"particle {p['id']} first at {f['step']}"
    t, n = (f["step"] - p["step"]) * dt, f["step"] - p["step"]
    # leapfrog from (x0, v0): v_n = v0 + n g dt, y_n = y0 + n v0 dt + n (n + 1) / 2 g dt^2
    want = (p["x"] + p["vx"] * t, p["y"] + p["vy"] * t + n * (n + 1) / 2 * gy * dt * dt, p["vx"], p["vy"] + n * gy * dt)
    got = (f["x"], f["y"], f["vx"], f["vy"])
    flight = max(flight, max(abs(a - b) for a, b in zip(got, want)))
    if p["step"] == 0:
        assert f["step"] == 0 and got == (p["x"], p["y"], p["vx"], p["vy"]), f"particle {p['id']} at step 0: {got}"
assert flight < 1e-9, f"free flight after insertion off by {flight}"

# at rest, radius
end = max(r["step"] for r in traj)
assert end == STEPS
speed = max(math.hypot(final[i]["vx"], final[i]["vy"]) for i in ids)
spin = max(abs(r["omega"]) * ref[int(r["id"])]["R"] for r in traj if r["step"] == end)
assert speed < 1e-6 and spin < 1e-6, f"not at rest: |v| {speed:.3g} m/s, |omega| R {spin:.3g} m/s"
assert max(abs(final[i]["radius"] / ref[i]["radius"] - 1) for i in ids) < 1e-9, "final.csv radius"

# the floor carries the weight
load, weight = sum(r["fn"] for r in floor), G * sum(ref[i]["mass"] for i in ids)
assert all(r["fn"] > 0 for r in floor)
assert abs(load / weight - 1) < 0.01, f"floor carries {load:.6g} N/m of {weight:.6g}"

print(f"test_yade_clumps: {COUNT} clumps of {SPHERES} spheres, {STEPS} steps in {work}")
print(f"  mass {worst['mass']:.2g}, z inertia {worst['inertia']:.2g} (relative, YADE vs polygon); "
      f"|z| {worst['z']:.2g} m, x/y spin {worst['w_xy']:.2g}")
print(f"  free flight to the first sample {flight:.2g}; at rest |v| {speed:.2g} m/s, |omega| R {spin:.2g} m/s")
print(f"  floor {load:.9g} N/m over {len(floor)} sphere contacts, weight {weight:.9g}: ratio {load / weight:.12f}")
print("OK")
