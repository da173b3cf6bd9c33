#!/usr/bin/python3
"""An ensemble of small heaps, one per seed, and their mean ground-pressure profile with its
standard error, plotted. Each heap is cases/heap_small.case (roundish heptagons poured from a
point source until at rest), run from Python; no file is parsed.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/heap_ensemble.py --seeds 4
    PYTHONPATH=build/python /usr/bin/python3 examples/python/heap_ensemble.py --seeds 2 --count 120   # quick

Writes OUT/profile.png (default OUT: out/heap_ensemble) and prints the mean profile's total load
against the heaps' weight, which a heap at rest puts on its floor.
"""
import argparse
import pathlib

import numpy as np

import polydem

REPO = pathlib.Path(__file__).resolve().parents[2]
BIN = 0.02  # m: about two diameters of the case's heptagons


def pour(seed, count, out, threads):
    """One heap: the base pressure (x, p), its particles' weight on the floor, the settle time."""
    # One ParaView frame at most (vtk every `steps`): an ensemble needs none.
    sim = polydem.Simulation(str(REPO / "cases" / "heap_small.case"), threads=threads, quiet=True,
                             vars={"seed": seed, "count": count, "vtk": 1500000}, out=str(out / f"seed{seed}"))
    with sim:
        # The case's own probe bins by the mean diameter of the first grains poured, which differs
        # from seed to seed; this one has the same bins in every heap, so that they can be averaged.
        sim.command(f"probe base_pressure bin {BIN} every 100 window 100 file profile.csv")
        sim.run_script()
        profile = sim.probe_results()["base_pressure:profile.csv"]
        weight = sim.masses.sum() * 9.81
        settled = sim.settled_time
        sim.finish()
    return profile["x"], profile["p"], weight, settled


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--count", type=int, default=400, help="heptagons per heap")
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/heap_ensemble"))
    args = parser.parse_args(argv)
    runs = [pour(seed, args.count, args.out, args.threads) for seed in range(1, args.seeds + 1)]
    x = runs[0][0]  # the bins are the floor's: the same in every run
    p = np.array([r[1] for r in runs])
    mean = p.mean(axis=0)
    se = p.std(axis=0, ddof=1) / np.sqrt(len(runs)) if len(runs) > 1 else np.zeros_like(mean)
    load = mean.sum() * (x[1] - x[0])
    weight = np.mean([r[2] for r in runs])
    print(f"{len(runs)} heaps of {args.count}: settled at t = {', '.join(f'{r[3]:.2f}' for r in runs)} s; "
          f"mean load on the floor {load:.4g} N/m, weight {weight:.4g} N/m (ratio {load / weight:.4f})")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.fill_between(x, mean - se, mean + se, alpha=0.3, label="± standard error")
    ax.plot(x, mean, label=f"mean of {len(runs)} seeds")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("ground pressure (Pa)")
    ax.legend()
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out / "profile.png", dpi=120)
    print(f"wrote {args.out / 'profile.png'}")
    return {"x": x, "mean": mean, "se": se, "load": load, "weight": weight}


if __name__ == "__main__":
    main()
