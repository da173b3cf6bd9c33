"""polydem from Python: drive runs of case files and read their state as numpy arrays.

    import polydem
    sim = polydem.Simulation("cases/heap_discs.case", vars={"seed": 2}, threads=2, out="out/py")
    sim.run_script()              # the case's own run lines
    x = sim.positions             # (n, 2), a copy in particle-id order
    sim.finish()                  # final.csv, summary.json and the probes' files, as polydem run

See docs/python.md. The module is built by the normal CMake build into build/python/polydem/:
put build/python on PYTHONPATH and use Debian's /usr/bin/python3.
"""
from ._polydem import (CaseError, CheckpointError, Error, OutputError, RunError, Simulation, Warning,
                       plugins)

__all__ = ["Simulation", "plugins", "Error", "CaseError", "RunError", "CheckpointError", "OutputError",
           "Warning"]
