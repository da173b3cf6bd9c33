#!/usr/bin/python3
"""validation/translators/lammps.py, polygons="clump": polydem's heptagons as LAMMPS rigid clumps.

Exports a 20-heptagon pour (validation/cases/heap_polygons.case with its force line replaced by
`force hooke kn 5e5 damping 1500 friction 0.5`, `-var count 20`, `-var steps 120000`: 2.4 s,
the pour ends at 0.19 s and the clumps stand still from about 1.8 s on), writes the clump deck
(12 discs per clump, the default), runs `lmp` on it, reads the common files back and checks them
against references computed here from the exported model, not from the translator:
  * placement: the same model with every particle inserted at step 0 and no step run: every
    disc of every clump lies inside its polygon placed at the model's x, y and angle (from the
    exported corners; a wrong turn or mirror puts discs outside), touching it, and moves with
    the model's velocity;
  * count: every particle of the model is a clump in final.csv (and in the trajectory's last
    step), no other id;
  * in the plane: every atom of LAMMPS (a dump the test appends to the deck) and every body
    centre has z = 0 and vz = 0;
  * at rest: the largest speed of a centre and the largest rim speed |omega| R (R the
    polygon's bounding radius) at the end below 1e-6 m/s;
  * mass and inertia: each body's mass (fix rigid/small's, compute rigid/local) is the model's
    mass, and its largest principal moment (z, for a planar body) the model's inertia, to 1e-12;
  * the floor carries the weight: sum of floor.csv's fn = sum(m g) of the clumps, within 1%;
  * no clump in the floor: each centre lies above the floor by at least its polygon's smallest
    inscribed distance (centroid to the nearest edge line, from the exported corners), less
    2 sum(m g)/kn (more than any one disc-floor overlap at rest); final.csv's radius column is
    the model's equal-area radius.
What it does not check: the heap's shape or profile against polydem's (polydem's hooke law has
no polygons; that comparison is issue 30's suite), restitution or friction of a clump contact,
deletion of clumps that leave the domain, spheres other than 12.
Usage: POLYDEM=path/to/polydem /usr/bin/python3 tests/scripts/test_lammps_clumps.py
(POLYDEM unset: build/polydem of this tree).  Needs `lmp` (Debian's lammps) on PATH; exits 77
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

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "validation"))
from translators import lammps  # noqa: E402
from clump_pour import (FORCE, VARIABLES, Checks, check_common_files, dump_snapshots,  # noqa: E402
                        export_pour)

def main():
    polydem = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem"))
    assert polydem.exists(), f"no polydem binary at {polydem} (set POLYDEM)"
    if shutil.which("lmp") is None:
        print("test_lammps_clumps: no lmp on PATH; skipped")
        return 77
    check = Checks("test_lammps_clumps")
    with tempfile.TemporaryDirectory(prefix="lammps_clumps_") as tmp:
        tmp = pathlib.Path(tmp)
        model = export_pour(polydem, tmp, FORCE, VARIABLES)
        parts = {int(p["id"]): p for p in model["particles"]}
        assert len(parts) == 20 and all(p["shape"] == "polygon" for p in parts.values())
        assert max(int(p["step"]) for p in parts.values()) < model["steps"]

        # placement: everyone at step 0, no step run
        start = json.loads(json.dumps(model))
        start["steps"] = 0
        for p in start["particles"]:
            p["step"] = 0
        run0 = tmp / "lammps_start"
        argv = lammps.write_deck(start, run0, 1, polygons="clump")
        with open(run0 / "in.lammps", "a") as fh:
            fh.write("write_dump all custom test_atoms.dump mol x y radius vx vy "
                     "modify format float %.17g\n")
        done = subprocess.run(argv, cwd=run0, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True)
        assert done.returncode == 0, f"lmp failed:\n{done.stdout[-3000:]}"
        _, cols, rows = dump_snapshots(run0 / "test_atoms.dump")[-1]
        ix = {c: i for i, c in enumerate(cols)}
        out_by, gap_by, dv = 0.0, {}, 0.0
        for a in rows:
            p = parts[int(a[ix["mol"]])]
            ca, sa = math.cos(p["angle"]), math.sin(p["angle"])
            P = [(p["x"] + ca * x - sa * y, p["y"] + sa * x + ca * y) for x, y in p["corners"]]
            # signed distance of the disc's rim inside the polygon: min over edges (inward > 0)
            area2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(P, P[1:] + P[:1]))
            sgn = 1.0 if area2 > 0 else -1.0
            inner = min(sgn * ((x1 - x0) * (a[ix["y"]] - y0) - (y1 - y0) * (a[ix["x"]] - x0))
                        / math.hypot(x1 - x0, y1 - y0) for (x0, y0), (x1, y1) in zip(P, P[1:] + P[:1]))
            rim = inner - a[ix["radius"]]
            out_by = max(out_by, -rim / p["radius"])
            gap_by[p["id"]] = min(gap_by.get(p["id"], math.inf), abs(rim) / p["radius"])
            dv = max(dv, math.hypot(a[ix["vx"]] - p["vx"], a[ix["vy"]] - p["vy"]))
        check(len({int(a[ix["mol"]]) for a in rows}) == len(parts) and out_by < 1e-9,
              f"placement: {len(rows)} discs of {len(parts)} clumps inside their polygons at the "
              f"model's x, y, angle (largest protrusion {out_by:.1e} r)")
        check(max(gap_by.values()) < 1e-9,
              f"placement: every clump touches its polygon (largest gap {max(gap_by.values()):.1e} r)")
        check(dv < 1e-12, f"placement: atoms move with the model's velocity (max error {dv:.1e} m/s)")

        run = tmp / "lammps"
        argv = lammps.write_deck(model, run, 1, polygons="clump")
        # the test's own view of LAMMPS's atoms at the end
        with open(run / "in.lammps", "a") as fh:
            fh.write("write_dump all custom test_atoms.dump mol x y z vz modify format float %.17g\n")
        done = subprocess.run(argv, cwd=run, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True)
        assert done.returncode == 0, f"lmp failed:\n{done.stdout[-3000:]}\n" + \
            (run / "log.lammps").read_text()[-3000:]
        lammps.read_results(run)

        check_common_files(check, model, run / "out")

        atoms = dump_snapshots(run / "test_atoms.dump")[-1]
        ax = {c: i for i, c in enumerate(atoms[1])}
        zmax = max(abs(a[ax["z"]]) for a in atoms[2])
        vzmax = max(abs(a[ax["vz"]]) for a in atoms[2])
        bodies = dump_snapshots(run / "dump" / "last.dump")[-1]
        cols = json.loads((run / "dump" / "meta.json").read_text())["columns"]
        bx = {c: i for i, c in enumerate(cols)}
        body = {int(b[bx["mol"]]): b for b in bodies[2]}
        bzmax = max(max(abs(b[bx["z"]]), abs(b[bx["vz"]])) for b in body.values())
        check(zmax < 1e-12 and vzmax < 1e-12 and bzmax < 1e-12,
              f"in the plane: {len(atoms[2])} atoms, max |z| {zmax:.1e} m, max |vz| {vzmax:.1e} m/s; "
              f"bodies max |z|, |vz| {bzmax:.1e}")

        dm = max(abs(body[i][bx["mass"]] / parts[i]["mass"] - 1) for i in body)
        di = max(abs(max(body[i][bx[k]] for k in ("inertiax", "inertiay", "inertiaz"))
                     / parts[i]["inertia"] - 1) for i in body)
        check(dm < 1e-12, f"mass: each body's mass vs the model's, max relative error {dm:.1e}")
        check(di < 1e-12, f"inertia: each body's z moment vs the model's, max relative error {di:.1e}")

    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
