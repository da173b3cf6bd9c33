"""Errors carry what the command line prints, as data: a case error its file, line, column and
word; a blow-up its step and particle, with the run's outputs saying it failed."""
import json
import os

import pytest

import polydem

BOX = """timestep 5e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.6
source fill_region xlo 0.005 xhi 0.195 ylo 0.02 yhi 0.3 count 40 radii 0.005 density 2500 seed 1
force hooke kn 1e6 restitution 0.5 friction 0.5
run 200
"""


def test_case_error_names_file_line_and_word(tmp_path):
    text = BOX.replace("force hooke kn 1e6", "force hook kn 1e6")
    with pytest.raises(polydem.CaseError) as caught:
        polydem.Simulation.from_text(text, out=str(tmp_path / "o"), name="box.case")
    e = caught.value
    assert (e.file, e.line, e.column, e.word) == ("box.case", 5, 7, "hook")
    assert "unknown force law" in e.message and "hooke" in e.message
    assert isinstance(e, polydem.Error) and isinstance(e, RuntimeError)


def test_case_error_in_a_file_names_the_file(tmp_path):
    case = tmp_path / "bad.case"
    case.write_text(BOX.replace("count 40", "count forty"))
    with pytest.raises(polydem.CaseError) as caught:
        polydem.Simulation(str(case), out=str(tmp_path / "o"))
    assert caught.value.file == str(case) and caught.value.line == 4 and caught.value.word == "forty"


def test_blow_up_raises_run_error_and_the_outputs_say_failed(tmp_path):
    # A time step 200 times the stable one for these contacts: the run blows up.
    text = BOX.replace("timestep 5e-5", "timestep 1e-2").replace("run 200", "run 2000")
    out = tmp_path / "o"
    sim = polydem.Simulation.from_text(text, out=str(out), threads=1)
    with pytest.raises(polydem.RunError) as caught, pytest.warns(polydem.Warning, match="above the force law.s stable estimate"):
        sim.run_script()
    e = caught.value
    assert e.step > 0 and e.particle >= 0
    assert f"step {e.step}" in str(e) and f"particle {e.particle}" in str(e)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "failed" and summary["failed_at_step"] == e.step
    assert (out / "failed_state.csv").exists() and not (out / "final.csv").exists()
    with pytest.raises(ValueError, match="the run failed"):
        sim.run(10)


def test_second_simulation_on_one_output_directory_is_refused(tmp_path):
    out = str(tmp_path / "o")
    first = polydem.Simulation.from_text(BOX, out=out)
    with pytest.raises(polydem.OutputError, match=str(os.getpid())):
        polydem.Simulation.from_text(BOX, out=out)
    first.close()
    polydem.Simulation.from_text(BOX, out=out).close()  # the lock went with close()


def test_resume_without_checkpoint(tmp_path):
    with pytest.raises(polydem.CheckpointError, match="without resume=True"):
        polydem.Simulation.from_text(BOX, out=str(tmp_path / "o"), resume=True)


def test_unused_variable_warns(tmp_path):
    with pytest.warns(polydem.Warning, match="seeed"):
        polydem.Simulation.from_text(BOX, vars={"seeed": 3}, out=str(tmp_path / "o")).close()


def test_closed_simulation_cannot_be_read(tmp_path):
    sim = polydem.Simulation.from_text(BOX, out=str(tmp_path / "o"))
    sim.close()
    with pytest.raises(ValueError, match="closed"):
        sim.positions
