"""One module per peer code: write_deck(model, directory, processes) -> argv, read_results(directory).

Each writes the code's input from the neutral model of ../MODEL.md and converts what the code
wrote into the common files (out/trajectory.csv, out/final.csv, out/floor.csv).
"""
import importlib

CODES = ("liggghts", "lammps", "yade")


def load(code):
    if code not in CODES:
        raise ValueError(f"no translator for '{code}'; codes are {', '.join(CODES)}")
    return importlib.import_module(f"translators.{code}")
