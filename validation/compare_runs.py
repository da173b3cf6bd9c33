#!/usr/bin/python3
"""Heap runs side by side: validation/compare_runs.py RUN_DIR... [--labels a,b,...] [--plot FILE]

Each RUN_DIR is a polydem output directory of a heap case (summary.json, particles.csv,
contacts.csv). For each: particles, strays (not in the heap's contact network), settle time, the
heap's height H, half-width R and angle (validation/suite/floor.py), the floor's load over the
heap's weight, and the centre over the maximum of the base pressure in bins of 0.05, 0.1 and
0.2 m, one bin centred on the load centre, and in the dip study's folded bins of 0.1 R. One run
is one seed: these are single heaps, for a before-and-after look, not a verdict (validation/run
dip gives those). --plot draws each run's pressure against x - x_c in 0.05 m bins.
"""
import argparse
import json
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from suite import profiles  # noqa: E402
from suite import dip  # noqa: E402
from suite.floor import bin_floor_contacts  # noqa: E402

WIDTHS = (0.05, 0.1, 0.2)


def measure(run):
    """The dip study's measurement of one run (suite/dip.py), and the centre/max ratios."""
    run = pathlib.Path(run)
    m = dip.measure(run)
    floor, centre = m["floor"], m["load_centre"]
    ratios = {}
    for w in WIDTHS:
        # Bins from a multiple of w below the centre, so that one bin is centred on it.
        lo = -w * (math.ceil(3.0 / w) + 0.5)
        x, p = bin_floor_contacts([(x - centre, f) for x, f in floor], lo, -lo, w)
        middle = min(range(len(x)), key=lambda k: abs(x[k]))
        ratios[w] = p[middle] / max(p)
    return {**m, "summary": json.loads((run / "summary.json").read_text()), "ratios": ratios,
            "folded_dip": profiles.dip(m["profile"])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--labels")
    parser.add_argument("--plot")
    args = parser.parse_args()
    labels = args.labels.split(",") if args.labels else args.runs
    if len(labels) != len(args.runs):
        parser.error("--labels needs one label per run")
    print("| run | particles (strays) | settled at (s) | H (m) | R (m) | angle (deg) | floor / weight | "
          + " | ".join(f"centre/max, {w} m bins" for w in WIDTHS) + " | D, 0.1 R folded bins |")
    print("|---" * (8 + len(WIDTHS)) + "|")
    measured = []
    for label, run in zip(labels, args.runs):
        m = measure(run)
        measured.append((label, m))
        s = m["summary"]
        print(f"| {label} | {s['particles']} ({m['strays']}) | {s.get('settled_time') or float('nan'):.2f} | "
              f"{m['height']:.4f} | {m['half_width']:.4f} | {m['angle_deg']:.2f} | {m['floor_over_weight']:.4f} | "
              + " | ".join(f"{m['ratios'][w]:.2f}" for w in WIDTHS) + f" | {m['folded_dip']:.2f} |")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for label, m in measured:
            x, p = bin_floor_contacts([(x - m["load_centre"], f) for x, f in m["floor"]], -1.525, 1.525, 0.05)
            ax.step(x, p, where="mid", label=label)
        ax.set_xlabel("x - x_c (m)   (x_c: the load centre)")
        ax.set_ylabel("p (Pa), bins of 0.05 m")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
