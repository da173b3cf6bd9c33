"""Paths, the polydem binary, running a command with its log and wall time, the common files."""
import csv
import json
import os
import pathlib
import shutil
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


_frozen = None


def freeze_polydem(directory):
    """Copies the polydem binary and the polydem libraries it loads (libpolydem_engine.so) into
    `directory`, each under a new inode, and points every later run at the copies (POLYDEM and
    LD_LIBRARY_PATH, which the dynamic loader searches before the binary's RUNPATH into the build
    tree). A rebuild during a study of hours then cannot reach its runs: on this kernel (6.18) a
    file a running process maps can be rewritten beneath it, and a 1000-grain run whose build was
    relinked died with SIGSEGV as it finished (2026-12-22). Copying the binary alone was not
    enough: it still loaded the engine from build/engine/. Once per process; returns the copy."""
    global _frozen
    if _frozen:
        return _frozen
    directory = pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    binary = polydem_binary()
    libraries = []
    for line in subprocess.run(["ldd", str(binary)], capture_output=True, text=True, check=True).stdout.splitlines():
        words = line.split()
        if len(words) >= 3 and words[0].startswith("libpolydem") and words[1] == "=>":
            libraries.append(pathlib.Path(words[2]))
    for source in [binary] + libraries:
        tmp = directory / f"{source.name}.{os.getpid()}.tmp"
        shutil.copy2(source, tmp)
        os.replace(tmp, directory / source.name)  # a run of an earlier study still holds the old inode
    os.environ["POLYDEM"] = str(directory / binary.name)
    os.environ["LD_LIBRARY_PATH"] = ":".join(filter(None, [str(directory), os.environ.get("LD_LIBRARY_PATH")]))
    _frozen = directory / binary.name
    return _frozen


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


def write_record(path, record):
    """One run's record as JSON, whole or not at all (a stopped study leaves no half record)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(record) + "\n")
    tmp.replace(path)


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
