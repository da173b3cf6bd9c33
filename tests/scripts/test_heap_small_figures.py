#!/usr/bin/python3
"""End to end, as a user would: pour cases/heap_small.case until it settles, then check that the
floor carries the heap's weight, that the ParaView series is complete, and that
scripts/paper_figures.py makes every figure from the run. Usage: test_heap_small_figures.py
POLYDEM SOURCE_DIR [OUT_DIR]"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def main():
    polydem, source = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp(prefix="polydem-heap-small-")
    case = os.path.join(source, "cases", "heap_small.case")
    run = subprocess.run([polydem, "run", case, "--out", out, "--threads", "2", "--quiet"],
                         capture_output=True, text=True)
    check(run.returncode == 0, "heap_small runs (exit %d) %s" % (run.returncode, run.stderr[-2000:]))
    summary = json.load(open(os.path.join(out, "summary.json")))
    check(summary.get("settled") is True, "the heap settled (settled_time %s)" % summary.get("settled_time"))
    check(summary["particles"] > 300, "most of the 400 particles stayed on the floor (%d)" % summary["particles"])

    # The floor carries the heap: the bins add up to its weight (density 2500 kg/m^2, g 9.81).
    rows = list(csv.DictReader(open(os.path.join(out, "base_pressure.csv"))))
    width = float(rows[1]["x"]) - float(rows[0]["x"])
    floor = sum(float(r["p"]) for r in rows) * width
    weight = sum(2500 * float(r["area"]) * 9.81 for r in csv.DictReader(open(os.path.join(out, "particles.csv"))))
    check(abs(floor - weight) < 0.01 * weight, "floor force %.2f N/m vs heap weight %.2f N/m" % (floor, weight))

    # The ParaView series lists whole files only.
    for series in ("particles.pvd", "contacts.pvd"):
        text = open(os.path.join(out, series)).read()
        files = re.findall(r'file="([^"]+)"', text)
        check(len(files) >= 2 and all(os.path.getsize(os.path.join(out, f)) > 0 for f in files),
              "%s lists %d frames, all present" % (series, len(files)))
    check(not any(name.endswith(".tmp") for name in os.listdir(os.path.join(out, "vtk"))), "no half-written frame")

    figures = subprocess.run([os.path.join(source, "scripts", "paper_figures.py"), out], capture_output=True, text=True)
    check(figures.returncode == 0, "paper_figures.py runs (exit %d) %s" % (figures.returncode, figures.stderr[-2000:]))
    report = json.load(open(os.path.join(out, "figures", "figures.json")))
    for name in ("pile.png", "force_network.png", "stress_axes.png", "stress_angle_by_layer.png",
                 "base_pressure.png", "isobars.png", "force_angles.png", "area_histogram.png"):
        path = os.path.join(out, "figures", name)
        size = os.path.getsize(path) if os.path.exists(path) else 0
        check(size > 20000, "%s written, %d bytes" % (name, size))
    check(not report.get("skipped"), "no figure skipped %s" % report.get("skipped"))
    dip = report.get("dip_D")
    check(dip is not None and 0 <= dip < 1 and report.get("half_width", 0) > 0,
          "the study's dip D %s and half-width %s" % (dip, report.get("half_width")))
    # Given several runs, the ensemble's figure: the same run twice has the run's own D.
    ensemble_out = os.path.join(out, "figures_ensemble")
    figures = subprocess.run([os.path.join(source, "scripts", "paper_figures.py"), out, out, "--out", ensemble_out],
                             capture_output=True, text=True)
    check(figures.returncode == 0, "paper_figures.py with two runs (exit %d) %s" % (figures.returncode, figures.stderr[-2000:]))
    both = json.load(open(os.path.join(ensemble_out, "figures.json")))
    check(abs(both["dip"]["D"] - (dip or -1)) < 1e-12 and len(both["runs"]) == 2,
          "the ensemble of one run twice has its D (%s)" % both["dip"]["D"])
    check(os.path.getsize(os.path.join(ensemble_out, "base_pressure.png")) > 20000, "the ensemble's base_pressure.png")
    print("heap_small: %d particles, settled at t = %s s, %.1f s wall, dip D %.3f, output in %s"
          % (summary["particles"], summary.get("settled_time"), summary["wall_seconds"], dip or -1, out))
    print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
