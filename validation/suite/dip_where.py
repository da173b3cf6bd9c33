"""Suite dip_where: which choices turn the dip on or off. The dip suite's point-source heap
(validation/cases/dip_point.case) at a smaller N, one ensemble over seeds for each choice of the
grains, the law and the floor, each choice one or two case variables changed from the base.

For each choice: the dip D with its intervals and the cross-fitted verdict (profiles.py), the
heap's shape, and a comparison with the base ensemble (profiles.compare: the folded profile, the
half-width and the height, each by permutation at 0.01 / 3). Stated before the runs: a choice
turns the dip on where its verdict is "dip" and the base's is not (or off, the other way round);
a choice changes the heap where the comparison says "differ". Each run's floor must carry its
particles' weight within 2%, as in the dip suite.

Records in OUT/measured/CHOICE/point_seedN.json, runs in OUT/runs/CHOICE/point/seedN/: finished
runs are kept and skipped, as in the dip suite. Choices run in CHOICES' order, seed by seed, so a
study stopped early has whole choices; the ones not yet run are listed as such.
"""
import math
import statistics
import sys

from . import dip, profiles

# (name, the case variables it changes). The base is the dip suite's heap: 7-cornered roundish
# grains, aspect 1, friction 0.5 with the floor's the same, E = 1e7 N/m, damping 0.3, dt 2e-5 s.
# A stiffer modulus takes a shorter step, as 1/sqrt(E).
CHOICES = [
    ("base", {}),
    ("friction 0.3", {"friction": "0.3"}),
    ("friction 0.8", {"friction": "0.8"}),
    ("corners 5", {"corners": "5"}),
    ("corners 12", {"corners": "12"}),
    ("aspect 0.7", {"aspect": "0.7"}),
    ("floor friction 0.1", {"floor_friction": "0.1"}),
    ("floor friction 1.0", {"floor_friction": "1.0"}),
    ("damping 0.1", {"damping": "0.1"}),
    ("damping 0.6", {"damping": "0.6"}),
    ("modulus 1e6", {"modulus": "1e6"}),
    ("modulus 1e8", {"modulus": "1e8", "dt": "6e-6"}),
]
# Choices the study asks for that cannot be measured here, and why.
NOT_RUN = [
    ("discs", {"shape": "disc"},
     "never settles: the laws have no rolling resistance, so discs on the flat floor roll until they drain off its "
     "ends (200 grains, seed 1: at t = 80 s, 36 drained and the rest rolling at 0.02-0.03 m/s with omega r = v)"),
]
SOURCE = "point"


def slug(name):
    return name.replace(" ", "_")


def run(directory, codes, processes, jobs, seeds, particles, choices=None):
    """The suite; `choices`: the slugs of the choices to run (default all; the base is always run,
    as every comparison needs it)."""
    directory = directory.resolve()
    chosen = [(n, c) for n, c in CHOICES if choices is None or n == "base" or slug(n) in choices]
    tasks = {}
    for name, changes in chosen:
        for seed in range(1, seeds + 1):
            tasks[(name, f"seed {seed}")] = (SOURCE, dip.study_variables(particles, seed, changes),
                                             directory / slug(name) / SOURCE / f"seed{seed}",
                                             directory.parent / "measured" / slug(name) / f"{SOURCE}_seed{seed}.json")
    outcome = dip.execute(tasks, processes, jobs, directory, label="dip_where")
    results, runs, measured, stats = [], [], {}, {}
    for name, _ in chosen:
        measured[name] = []
        for seed in range(1, seeds + 1):
            dip.collect(f"{slug(name)}_seed{seed}", seed, outcome[(name, f"seed {seed}")], results, runs,
                        measured[name])
        if measured[name]:
            stats[name] = dip.ensemble_results(slug(name), measured[name], results)
    base = measured["base"]
    against_base = {}
    for name, ms in measured.items():
        if name == "base" or len(ms) < 2 or len(base) < 2:
            continue
        c = profiles.compare(base, ms)
        against_base[name] = c
        for test in ("profile", "half_width", "height"):
            results.append({"case": slug(name), "code": "polydem", "metric": f"differs_from_base_{test}_p",
                            "value": c[test]["p"], "reference": None, "tolerance": c["alpha"] / 3,
                            "verdict": "differ" if c[test]["rejects"] else "same", "pass": True, "reported": True})
    out = directory.parent
    extra = {"findings": [table(measured, stats, against_base, particles)], "plots": [plot(out, measured, stats)],
             "choices": [{"name": n, "variables": v} for n, v in CHOICES]}
    return results, runs, extra


def _mean_se(ms, key):
    v = [m[key] for m in ms]
    return f"{statistics.mean(v):.3g} +- {dip.standard_error(v):.1g}"


def table(measured, stats, against_base, particles):
    lines = [f"### dip_where: the dip for each choice ({SOURCE} source, {particles} grains)", "",
             "D = 1 - p(0)/max p of the mean folded profile (bins of "
             f"{profiles.BIN_U} R); the verdict is the cross-fitted D's 90% interval above 0. \"vs base\": "
             "which of the profile (P), half-width (R) and height (H) differ from the base ensemble's "
             "(permutation tests at 0.01 / 3). \"Finds a dip of\": the smallest central dip the verdict would call one "
             "on these seeds (the dip suite's report says how it is added); smaller ones go unseen.", "",
             "| choice | changes | seeds | D [90%] | D cross-fitted [90%] | verdict | finds a dip of | H (m) | R (m) | angle (deg) | vs base |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, changes in CHOICES:
        ms = measured.get(name, [])
        if not ms:
            lines.append(f"| {name} | {_changes(changes)} | 0 | not yet run | | | | | | | |")
            continue
        d = stats[name]
        c = against_base.get(name)
        differ = "-" if c is None else (", ".join(k for k, t in (("P", "profile"), ("R", "half_width"), ("H", "height"))
                                                  if c[t]["rejects"]) or "same")
        found = profiles.smallest_found_dip([m["profile"] for m in ms])  # nan below 4 seeds
        lines.append(f"| {name} | {_changes(changes)} | {len(ms)} | {d['D']:.3f} [{d['low']:.2f}, {d['high']:.2f}] | "
                     f"{d['D_x']:.3f} [{d['low_x']:.2f}, {d['high_x']:.2f}] | {d['verdict']} | {found:.2f} | "
                     f"{_mean_se(ms, 'height')} | {_mean_se(ms, 'half_width')} | {_mean_se(ms, 'angle_deg')} | {differ} |")
    for name, changes, reason in NOT_RUN:
        lines.append(f"| {name} | {_changes(changes)} | 0 | not run: {reason} | | | | | | | |")
    lines += ["", "(+- : standard error over seeds.)"]
    return "\n".join(lines)


def _changes(changes):
    return ", ".join(f"{k} {v}" for k, v in changes.items()) or "(the dip suite's case)"


def plot(out, measured, stats):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [(name, ms) for name, ms in measured.items() if ms]
    columns = 4
    rows = max(1, math.ceil(len(done) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.6 * rows), sharex=True, sharey=True,
                             squeeze=False)
    u = profiles.folded_bins()
    base = profiles.ensemble([m["profile"] for m in measured["base"]]) if measured.get("base") else None
    for ax, (name, ms) in zip(axes.flat, done):
        if base is not None and name != "base":
            ax.plot(u, base[0], color="0.6", lw=1, label="base")
        mean, se = profiles.ensemble([m["profile"] for m in ms])
        line, = ax.plot(u, mean, marker="o", ms=2, lw=1)
        ax.fill_between(u, mean - se, mean + se, color=line.get_color(), alpha=0.3)
        d = stats[name]
        ax.set_title(f"{name}: {d['verdict']} (D_x {d['D_x']:.2f})", fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(done):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("|x - x_c| / R", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("p R / W", fontsize=8)
    axes.flat[0].set_xlim(0, profiles.U_MAX)
    axes.flat[0].set_ylim(bottom=0)
    fig.suptitle("dip_where: mean +- standard error over seeds; grey: the base", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "profiles.png", dpi=110)
    plt.close(fig)
    return "profiles.png"


if __name__ == "__main__":
    sys.exit("run it as: validation/run dip_where")
