"""Runs one case in every code: polydem from the case file, the peers from the model polydem
exports of it (so every code gets the same particles, walls, law, clock). Each code's run lives
in DIR/CODE/ and ends with the common files in DIR/CODE/out/."""
import concurrent.futures
import json
import pathlib
import re
import shutil
import sys
import time

from .common import ALL_CODES, RunFailed, load, polydem_binary, run_logged
from .polydem_side import convert, run_polydem


def export_model(case, variables, directory, sample_every=0):
    directory = pathlib.Path(directory)
    argv = [polydem_binary(), "export", "--to", "json", case, directory / "model", "--sample-every", sample_every]
    for k, v in variables.items():
        argv += ["-var", k, v]
    run_logged(argv, directory, "export.log")
    return json.loads((directory / "model" / "model.json").read_text())


# Set by `validation/run --analyse-only`: convert and measure the runs already on disk again
# (after a fix in a reader or a metric) instead of running them.
ANALYSE_ONLY = False

# Codes run through another code's translator with options: LAMMPS with real polygons.
VARIANTS = {"lammps_body": ("lammps", {"polygons": "body"})}
_CLUMPS = re.compile(r"(lammps|yade|liggghts)_clump(\d*)")


def variant(code):
    """(translator, its write_deck options) of a code name: VARIANTS, or CODE_clump[N], the
    code's deck with every polygon a rigid clump of N discs (12 if N is left out)."""
    if code in VARIANTS:
        return VARIANTS[code]
    m = _CLUMPS.fullmatch(code)
    if m:
        return m.group(1), {"polygons": "clump", "spheres": int(m.group(2) or 12)}
    return code, {}


def run_code(code, case, variables, model, directory, processes):
    """One code's run; returns its wall seconds (start-up and output included, as a user sees)."""
    where = pathlib.Path(directory) / code
    base, options = variant(code)
    if ANALYSE_ONLY:
        if not where.exists():
            raise RunFailed(f"--analyse-only: no earlier run in {where}")
        convert(where) if code == "polydem" else load(base).read_results(where)
        return float("nan")
    shutil.rmtree(where, ignore_errors=True)  # nothing of an earlier run may be read as this one's
    if code == "polydem":
        return run_polydem(case, variables, where, threads=processes)
    translator = load(base)
    where.mkdir(parents=True, exist_ok=True)
    argv = translator.write_deck(model, where, processes, **options)
    wall = run_logged(argv, where)
    translator.read_results(where)
    return wall


def run_everywhere(case, variables, directory, codes=ALL_CODES, processes=1, sample_every=0, jobs=2, label="",
                   export_case=None):
    """Returns the model and {code: {"wall": seconds} or {"error": message}}; never raises for
    one code's failure. `export_case`, if given, is what the peers get (polydem runs `case`)."""
    directory = pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    if ANALYSE_ONLY:
        model = json.loads((directory / "model" / "model.json").read_text())
    else:
        model = export_model(export_case or case, variables, directory, sample_every)
    results = {}

    def one(code):
        start = time.monotonic()
        try:
            wall = run_code(code, case, variables, model, directory, processes)
            return code, {"wall": wall}
        except (RunFailed, NotImplementedError, OSError, ValueError, KeyError) as e:
            return code, {"error": str(e), "wall": time.monotonic() - start}

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for code, result in pool.map(one, codes):
            results[code] = result
            state = f"{result['wall']:.1f} s" if "error" not in result else "FAILED: " + result["error"].splitlines()[0]
            print(f"  {label or pathlib.Path(case).stem} / {code}: {state}", file=sys.stderr, flush=True)
    return model, results
