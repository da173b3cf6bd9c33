"""A case run from Python ends in the state `polydem run` reaches with it, bit for bit, on any
thread count, whether the script runs in one call or in parts. Reference: the command line's
state_hash (an FNV-1a over every particle's exact bytes) and its final.csv."""
import csv

import numpy as np
import pytest

import polydem

CASES = [("discs_in_box.case", {"steps": 4000}), ("heptagons_in_box.case", {"steps": 3000, "count": 120})]


@pytest.mark.parametrize("case,variables", CASES, ids=[c for c, _ in CASES])
def test_python_run_is_the_command_line_run(repo, tmp_path, run_cli, case, variables):
    cli = run_cli(repo / "cases" / case, tmp_path / "cli", threads=1, variables=variables)
    for threads in (1, 2):
        with polydem.Simulation(str(repo / "cases" / case), vars=variables, threads=threads,
                                out=str(tmp_path / f"py{threads}")) as sim:
            sim.run_script()
            assert sim.script_done
            assert sim.state_hash == cli["state_hash"], f"{threads} threads"
            assert sim.step == cli["steps"]
            sim.finish()
        assert (tmp_path / f"py{threads}" / "final.csv").read_bytes() == (tmp_path / "cli" / "final.csv").read_bytes()


def test_arrays_are_final_csv(repo, tmp_path, run_cli):
    """positions, angles, velocities, angular velocities and ids are final.csv's columns, exactly."""
    run_cli(repo / "cases" / "discs_in_box.case", tmp_path / "cli", variables={"steps": 2000})
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 2000}, threads=2,
                             out=str(tmp_path / "py"))
    sim.run_script()
    with open(tmp_path / "cli" / "final.csv") as f:
        rows = list(csv.DictReader(f))
    col = lambda k: np.array([float(r[k]) for r in rows])
    assert np.array_equal(sim.ids, col("id").astype(np.int64))
    assert np.array_equal(sim.positions, np.column_stack([col("x"), col("y")]))
    assert np.array_equal(sim.angles, col("angle"))
    assert np.array_equal(sim.velocities, np.column_stack([col("vx"), col("vy")]))
    assert np.array_equal(sim.angular_velocities, col("omega"))


def test_setup_then_own_steps_equal_the_script(repo, tmp_path, run_cli):
    """The case's setup at construction, then run(N) of one's own, reaches the state of the case's
    own `run N` (the same steps, the same first forces)."""
    cli = run_cli(repo / "cases" / "discs_in_box.case", tmp_path / "cli", variables={"steps": 1500})
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 1500}, threads=2,
                             out=str(tmp_path / "py"))
    assert sim.step == 0 and sim.particle_count == 300  # the sources placed them already
    sim.run(1500)
    assert sim.state_hash == cli["state_hash"]
