"""The examples in examples/python/ run, on small heaps, and what they print holds: a heap at rest
puts its weight on its floor (sum of masses times g), whether summed from the base-pressure
profile or from the contacts with the floor. A sign or unit slip in either array fails this."""
import importlib.util

import pytest


def load(repo, name):
    spec = importlib.util.spec_from_file_location(name, repo / "examples" / "python" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_heap_ensemble(repo, tmp_path):
    result = load(repo, "heap_ensemble").main(["--seeds", "2", "--count", "200", "--threads", "2", "--out",
                                               str(tmp_path)])
    assert result["load"] == pytest.approx(result["weight"], rel=0.02)
    assert (result["se"] > 0).any()
    assert (tmp_path / "profile.png").stat().st_size > 10000


def test_force_network(repo, tmp_path):
    result = load(repo, "force_network").main(["--count", "200", "--threads", "2", "--out", str(tmp_path)])
    assert result["carried"] == pytest.approx(result["weight"], rel=0.02)
    assert result["contacts"] > 200
    assert (tmp_path / "force_network.png").stat().st_size > 10000
