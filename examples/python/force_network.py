#!/usr/bin/python3
"""The force network of a settled heap, drawn from the contact array: a line between the centres
of every two touching particles, as thick as the normal force it carries, over the particles'
outlines. The heap is cases/heap_small.case, run from Python.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/force_network.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/force_network.py --count 120   # quick

Writes OUT/force_network.png (default OUT: out/force_network) and prints the floor's share of the
heap's weight, summed from the contacts with it.
"""
import argparse
import pathlib

import numpy as np

import polydem

REPO = pathlib.Path(__file__).resolve().parents[2]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=400, help="heptagons in the heap")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/force_network"))
    args = parser.parse_args(argv)
    with polydem.Simulation(str(REPO / "cases" / "heap_small.case"), threads=args.threads, quiet=True,
                            vars={"seed": args.seed, "count": args.count, "vtk": 1500000},
                            out=str(args.out / "run")) as sim:
        sim.run_script()
        contacts, ids, centres, corners = sim.contacts(), sim.ids, sim.positions, sim.corners()
        weight = sim.masses.sum() * 9.81
    # The floor is the box's first wall (id -1); walls have negative ids, so it is always i.
    floor = contacts[contacts["i"] == -1]
    carried = floor["force"][:, 1].sum()  # the floor pushes the particles (j) up
    print(f"{len(contacts)} contacts, {len(floor)} with the floor; it carries {carried:.4g} N/m of the heap's "
          f"weight {weight:.4g} N/m (ratio {carried / weight:.4f})")

    between = contacts[(contacts["i"] >= 0) & (contacts["j"] >= 0)]
    where = {pid: k for k, pid in enumerate(ids)}
    a = centres[[where[i] for i in between["i"]]]
    b = centres[[where[j] for j in between["j"]]]
    width = 0.2 + 2.5 * between["fn"] / between["fn"].max()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    lo, hi = centres.min(axis=0) - 0.01, centres.max(axis=0) + 0.01
    fig, ax = plt.subplots(figsize=(10, max(2.0, 10 * (hi[1] - lo[1]) / (hi[0] - lo[0]) + 1.0)))
    ax.add_collection(PolyCollection(corners, facecolors="0.9", edgecolors="0.6", linewidths=0.3))
    ax.add_collection(LineCollection(np.stack([a, b], axis=1), linewidths=width, colors="k"))
    ax.set_aspect("equal")
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(min(lo[1], 0.0), hi[1])
    ax.set_xlabel("x (m)")
    ax.set_title("normal contact forces (line width ∝ fn)")
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out / "force_network.png", dpi=150)
    print(f"wrote {args.out / 'force_network.png'}")
    return {"contacts": len(contacts), "carried": carried, "weight": weight}


if __name__ == "__main__":
    main()
