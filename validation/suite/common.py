"""Paths, the polydem binary, running a command with its log and wall time, the common files."""
import csv
import os
import pathlib
import subprocess
import sys
import time

VALIDATION = pathlib.Path(__file__).resolve().parent.parent
REPO = VALIDATION.parent
sys.path.insert(0, str(VALIDATION))

from translators import CODES, load  # noqa: E402,F401

ALL_CODES = ("polydem",) + CODES


def polydem_binary():
    """$POLYDEM, else build/polydem of this tree."""
    path = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem"))
    if not path.exists():
        sys.exit(f"validation: no polydem binary at {path}; build it (README) or set POLYDEM")
    return path


class RunFailed(RuntimeError):
    pass


def run_logged(argv, cwd, log_name="run.log", env=None, timeout=None):
    """Runs argv in cwd, output to cwd/log_name; returns wall seconds; raises RunFailed with the log's tail."""
    cwd = pathlib.Path(cwd)
    cwd.mkdir(parents=True, exist_ok=True)
    full_env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE", OMPI_MCA_rmaps_base_oversubscribe="1")
    if env:
        full_env.update(env)
    start = time.monotonic()
    with open(cwd / log_name, "w") as log:
        try:
            status = subprocess.run([str(a) for a in argv], cwd=cwd, stdout=log, stderr=subprocess.STDOUT,
                                    env=full_env, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            status = "timeout"
    wall = time.monotonic() - start
    if status != 0:
        tail = (cwd / log_name).read_text(errors="replace").splitlines()[-15:]
        raise RunFailed(f"{' '.join(map(str, argv))} in {cwd} failed ({status}):\n    " + "\n    ".join(tail))
    return wall


def read_csv(path):
    """Rows of a CSV file as dicts of floats (non-numbers kept as text)."""
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            out = {}
            for k, v in row.items():
                try:
                    out[k] = float(v)
                except (TypeError, ValueError):
                    out[k] = v
            rows.append(out)
    return rows


def write_csv(path, header, rows):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([repr(v) if isinstance(v, float) else v for v in r])
    tmp.replace(path)
