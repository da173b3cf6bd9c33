"""polydem's side of a validation run: run the case, then write the same common files as the
translators' read_results (out/trajectory.csv, out/final.csv, out/floor.csv)."""
import glob
import pathlib
import re

from .common import polydem_binary, read_csv, run_logged, write_csv


def run_polydem(case, variables, directory, threads=1):
    """Runs polydem on the case; returns wall seconds. Raw output in directory/raw."""
    directory = pathlib.Path(directory)
    argv = [polydem_binary(), "run", case, "--out", directory / "raw", "--threads", threads, "--quiet"]
    for k, v in variables.items():
        argv += ["-var", k, v]
    wall = run_logged(argv, directory)
    convert(directory)
    return wall


def convert(directory):
    directory = pathlib.Path(directory)
    raw, out = directory / "raw", directory / "out"
    # Trajectory: particles_csv's numbered snapshots, then the final state (final.csv).
    rows = []
    for path in sorted(glob.glob(str(raw / "particles_*.csv"))):
        step = int(re.search(r"particles_(\d+)\.csv$", path).group(1))
        for p in read_csv(path):
            rows.append((step, int(p["id"]) + 1, p["x"], p["y"], p["vx"], p["vy"], p["omega"]))
    summary_steps = None
    import json
    summary = json.loads((raw / "summary.json").read_text())
    if summary.get("status", "finished") != "finished":  # a failed or stopped run is not a result
        from .common import RunFailed
        raise RunFailed(f"{raw}: polydem's run is {summary['status']}: {summary.get('error', 'stopped by a signal')}")
    summary_steps = int(summary["steps"])
    final_rows = read_csv(raw / "particles.csv") if (raw / "particles.csv").exists() else []
    if not rows or rows[-1][0] != summary_steps:
        for p in final_rows:
            rows.append((summary_steps, int(p["id"]) + 1, p["x"], p["y"], p["vx"], p["vy"], p["omega"]))
    write_csv(out / "trajectory.csv", ["step", "id", "x", "y", "vx", "vy", "omega"], rows)
    # Final particles, with the radius of the equal-area disc (what the disc codes ran).
    import math
    write_csv(out / "final.csv", ["id", "x", "y", "radius", "vx", "vy"],
              [(int(p["id"]) + 1, p["x"], p["y"], math.sqrt(p["area"] / math.pi), p["vx"], p["vy"]) for p in final_rows])
    # Floor contacts: contacts with the floor body (id -1); the force the floor receives,
    # pressing down positive. contacts.csv gives the force on body j.
    floor = []
    if (raw / "contacts.csv").exists():
        for c in read_csv(raw / "contacts.csv"):
            if int(c["i"]) == -1:
                floor.append((c["x"], c["fy"]))      # force on j (the particle) is up: floor gets -f
            elif int(c["j"]) == -1:
                floor.append((c["x"], -c["fy"]))
    write_csv(out / "floor.csv", ["x", "fn"], floor)
