"""Shared fixtures of the Python module's tests. CTest runs them with PYTHONPATH=build/python and
POLYDEM=build/polydem (tests/CMakeLists.txt); the reference each test checks against is the
command line, `polydem run`, on the same case."""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def polydem_binary():
    path = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem"))
    assert path.exists(), f"no polydem binary at {path}"
    return path


@pytest.fixture
def run_cli(polydem_binary):
    """Runs `polydem run CASE --out OUT [-var k v]... --threads N --quiet`; returns summary.json."""
    def run(case, out, threads=1, variables=None, extra=()):
        argv = [str(polydem_binary), "run", str(case), "--out", str(out), "--threads", str(threads), "--quiet"]
        for k, v in (variables or {}).items():
            argv += ["-var", k, str(v)]
        done = subprocess.run(argv + list(extra), capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return json.loads((pathlib.Path(out) / "summary.json").read_text())
    return run
