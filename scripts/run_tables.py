"""Reading a heap run's output directory for scripts/paper_figures.py: its CSV tables as
column arrays, its summary, and the errors and warnings of a bad input (exit status 2)."""
import csv
import json
import os
import sys

import numpy as np

PROG = "paper_figures.py"


def fail(message):
    print(f"{PROG}: error: {message}", file=sys.stderr)
    sys.exit(2)


def warn(message):
    print(f"{PROG}: warning: {message}", file=sys.stderr)


def read_csv(path, required, optional=()):
    """Columns by name -> float arrays (length 0 for a header-only table).

    Columns are found by name so that the writer may add or reorder columns freely.
    """
    name = os.path.basename(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            reader = csv.reader(f)
            header = [h.strip() for h in next(reader, [])]
            if not header:
                fail(f"{path}: empty file, expected the header {','.join(required)}")
            missing = [c for c in required if c not in header]
            if missing:
                fail(f"{path}: missing column(s) {','.join(missing)} "
                     f"(header is {','.join(header)})")
            wanted = list(required) + [c for c in optional if c in header]
            idx = [header.index(c) for c in wanted]
            rows = []
            for lineno, row in enumerate(reader, start=2):
                if not any(s.strip() for s in row):
                    continue  # tolerate blank lines, e.g. a trailing one
                try:
                    rows.append([float(row[i]) for i in idx])
                except (ValueError, IndexError):
                    fail(f"{path}:{lineno}: expected {len(header)} numbers, got {','.join(row)}")
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    data = np.array(rows, dtype=float).reshape(-1, len(wanted))
    table = {c: data[:, k] for k, c in enumerate(wanted)}
    table["_name"] = name
    table["_rows"] = data.shape[0]
    return table


def ids(column):
    return np.rint(column).astype(np.int64)


def read_summary(path):
    """summary.json only feeds the titles: a missing or broken one is a warning."""
    if not os.path.isfile(path):
        warn(f"{path} not found; titles will not show the run")
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
        return summary if isinstance(summary, dict) else {}
    except (OSError, ValueError) as e:
        warn(f"cannot read {path}: {e}; titles will not show the run")
        return {}


def run_label(summary, run_dir):
    parts = [os.path.basename(os.path.normpath(run_dir))]
    for key in ("particles", "steps", "state_hash"):
        if key in summary:
            parts.append(f"{key} {summary[key]}")
    return ",  ".join(parts)


def read_particles(path):
    # Only the columns the figures use are required; the others are checked if present.
    P = read_csv(path, ["id", "x", "y", "area", "radius", "corners", "pour_time"])
    keep = P["id"] >= 0  # fixed bodies (negative ids) are not grains
    if not keep.all():
        warn(f"particles.csv: {np.sum(~keep)} rows with negative ids (fixed bodies) ignored")
    P = {k: (v[keep] if isinstance(v, np.ndarray) else v) for k, v in P.items()}
    P["pid"], P["n"] = ids(P["id"]), int(keep.sum())
    return P


def read_contacts(path):
    return read_csv(path, ["i", "j", "x", "y", "nx", "ny", "fn"], ["ft", "fx", "fy"])


def run_paths(run_dir):
    if not os.path.isdir(run_dir):
        fail(f"run directory {run_dir} does not exist or is not a directory")
    return {n: os.path.join(run_dir, n + ".csv") for n in ("particles", "outlines", "contacts", "base_pressure", "stress")}


def write_json(out, result):
    json_path = os.path.join(out, "figures.json")
    with open(json_path + ".tmp", "w", encoding="utf-8") as f:  # never half-written
        json.dump(result, f, indent=2)
        f.write("\n")
    os.replace(json_path + ".tmp", json_path)


def make_out(out):
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        fail(f"cannot create the output directory {out}: {e.strerror}")
