"""Ctrl-C stops a run after a whole step and raises KeyboardInterrupt; the state stays usable, and
the case goes on to the state an uninterrupted `polydem run` reaches, in the same Simulation or,
from its checkpoint, in a new one."""
import os
import signal
import threading

import pytest

import polydem

STEPS = {"steps": 30000}


def interrupt_soon(seconds=0.4):
    threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT)).start()


@pytest.fixture
def reference(repo, tmp_path, run_cli):
    return run_cli(repo / "cases" / "discs_in_box.case", tmp_path / "cli", variables=STEPS)["state_hash"]


def test_ctrl_c_stops_after_a_step_and_the_script_goes_on(repo, tmp_path, reference):
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars=STEPS, threads=1, out=str(tmp_path / "py"))
    interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        sim.run_script()
    assert 0 < sim.step < 30000 and not sim.script_done
    assert sim.positions.shape == (300, 2)  # readable
    with pytest.raises(ValueError, match="finish it with run_script"):
        sim.run(10)  # steps of one's own would change the stopped run's course
    sim.run_script()
    assert sim.script_done and sim.step == 30000
    assert sim.state_hash == reference


def test_checkpoint_then_resume_in_a_new_simulation(repo, tmp_path, reference):
    out = str(tmp_path / "py")
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars=STEPS, threads=1, out=out,
                             checkpoint_every=2000)
    interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        sim.run_script()
    stopped_at = sim.step
    sim.close()
    resumed = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars=STEPS, threads=2, out=out, resume=True)
    assert resumed.resumed_from_step == stopped_at == resumed.step  # a stop writes a checkpoint
    resumed.run_script()
    assert resumed.state_hash == reference
    resumed.finish()


def test_resume_of_another_case_is_refused(repo, tmp_path):
    out = str(tmp_path / "py")
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 2000}, threads=1, out=out,
                             checkpoint_every=1000)
    sim.run_script()
    sim.close()
    with pytest.raises(polydem.CheckpointError, match="another version of the case"):
        polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 2000, "seed": 2}, out=out,
                           resume=True)


def test_own_steps_end_the_checkpoints(repo, tmp_path):
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 1000}, threads=1,
                             out=str(tmp_path / "py"), checkpoint_every=500)
    sim.run_script()
    written = sorted(os.listdir(tmp_path / "py" / "checkpoint"))
    with pytest.warns(polydem.Warning, match="no more checkpoints"):
        sim.run(1000)
    assert sorted(os.listdir(tmp_path / "py" / "checkpoint")) == written
