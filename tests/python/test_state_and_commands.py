"""Reading the state (contacts, corners, probes) against the files the command line writes, and
changing it (velocities, positions, a parameter) against formulas written here."""
import csv

import numpy as np
import pytest

import polydem

FREE = """timestep 1e-4
gravity 0 -9.81
source particle x 0.5 y 1 radius 0.01 density 2500
integrator velocity_verlet
run 1
"""


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}


def test_contacts_and_probes_are_the_files(repo, tmp_path, run_cli):
    case = tmp_path / "heptagons.case"
    case.write_text((repo / "cases" / "heptagons_in_box.case").read_text().replace(
        "run ${steps}", "probe base_pressure bin 0.02 every 100 window 5\noutput contacts_csv\nrun ${steps}"))
    variables = {"steps": 12000, "count": 120, "fill_top": 0.2}
    run_cli(case, tmp_path / "cli", variables=variables)
    sim = polydem.Simulation(str(case), vars=variables, threads=2, out=str(tmp_path / "py"))
    sim.run_script()
    c, ref = sim.contacts(), read_csv(tmp_path / "cli" / "contacts.csv")
    assert len(c) == len(ref["i"]) > 100
    assert np.array_equal(c["i"], ref["i"]) and np.array_equal(c["j"], ref["j"])
    for name, columns in [("point", ("x", "y")), ("normal", ("nx", "ny")), ("force", ("fx", "fy"))]:
        assert np.array_equal(c[name], np.column_stack([ref[columns[0]], ref[columns[1]]])), name
    assert np.array_equal(c["fn"], ref["fn"]) and np.array_equal(c["ft"], ref["ft"])
    assert set(sim.wall_ids) >= set(np.concatenate([c["i"], c["j"]])[np.concatenate([c["i"], c["j"]]) < 0])
    p, ref = sim.probe_results()["base_pressure"], read_csv(tmp_path / "cli" / "base_pressure.csv")
    assert all(np.array_equal(p[k], ref[k]) for k in ("x", "p", "contacts"))
    corners = sim.corners()
    assert len(corners) == sim.particle_count and all(k.shape == (7, 2) for k in corners)
    # Each polygon's corners average to its centroid, the particle's position (the shapes are
    # stored with the centroid at the origin); not exact for a non-regular heptagon's corners,
    # so only within its radius.
    centre = np.array([k.mean(axis=0) for k in corners])
    assert np.all(np.linalg.norm(centre - sim.positions, axis=1) < sim.radii)


def test_arrays_are_copies(tmp_path):
    sim = polydem.Simulation.from_text(FREE, out=str(tmp_path / "o"), threads=1)
    before = sim.positions
    before[0, 0] = 99.0
    assert sim.positions[0, 0] == 0.5  # writing a copy changes nothing
    kept = sim.positions
    sim.run(10)
    assert kept[0, 1] == 1.0 and sim.positions[0, 1] < 1.0  # and a copy stays as it was


def test_set_velocity_and_free_flight(tmp_path):
    """Velocity Verlet integrates a free flight exactly: x = x0 + v0 t, y = y0 + v0y t - g t^2 / 2."""
    sim = polydem.Simulation.from_text(FREE, out=str(tmp_path / "o"), threads=1)
    (pid,) = sim.ids
    sim.set_velocities([pid], np.array([[0.3, 2.0]]))
    sim.run(1000)
    t = 1000 * 1e-4
    assert sim.positions[0] == pytest.approx([0.5 + 0.3 * t, 1 + 2.0 * t - 0.5 * 9.81 * t * t], rel=1e-12)
    assert sim.velocities[0] == pytest.approx([0.3, 2.0 - 9.81 * t], rel=1e-12)
    sim.set_positions([pid], np.array([[2.0, 3.0]]))
    sim.set_angular_velocities([pid], np.array([5.0]))
    sim.run(100)
    assert sim.angles[0] == pytest.approx(5.0 * 100 * 1e-4, rel=1e-12)
    assert sim.positions[0][0] == pytest.approx(2.0 + 0.3 * 100 * 1e-4, rel=1e-12)
    with pytest.raises(KeyError, match="no particle with id 12345"):
        sim.set_velocities([12345], np.array([[0.0, 0.0]]))
    with pytest.raises(ValueError, match="shape"):
        sim.set_velocities([pid], np.array([0.0, 0.0]))
    with pytest.raises(ValueError, match="finite"):
        sim.set_velocities([pid], np.array([[np.nan, 0.0]]))


def test_command_changes_gravity_and_refuses_run(tmp_path):
    sim = polydem.Simulation.from_text(FREE, out=str(tmp_path / "o"), threads=1)
    sim.command("gravity 0 0")
    y = sim.positions[0, 1]
    sim.run(500)
    assert sim.positions[0, 1] == y and np.all(sim.velocities == 0)
    with pytest.raises(ValueError, match="run steps with run"):
        sim.command("run 10")
    with pytest.raises(polydem.CaseError) as caught:
        sim.command("gravity 0 down")
    assert caught.value.word == "down" and caught.value.file == "<command>"


def test_command_replaces_the_force_law(repo, tmp_path):
    """A stiffer law between runs: the settled discs sink less into each other (overlap ~ 1/kn)."""
    sim = polydem.Simulation(str(repo / "cases" / "discs_in_box.case"), vars={"steps": 0}, threads=2,
                             out=str(tmp_path / "o"), quiet=True)
    depth = {}
    for kn in (1e5, 4e5):
        sim.command(f"force hooke kn {kn} restitution 0.5 friction 0.5")
        sim.run_until_settled(40000, tolerance=1e-4)
        c = sim.contacts()
        depth[kn] = np.mean(c["fn"]) / kn  # mean overlap, m
    assert sim.pipeline[[k for k, _ in sim.pipeline].index("force")] == ("force", "hooke")
    assert depth[4e5] < 0.5 * depth[1e5]


def test_plugins_are_the_command_line_listing(polydem_binary):
    import subprocess
    listing = subprocess.run([str(polydem_binary), "plugins"], capture_output=True, text=True, check=True).stdout
    plugins = polydem.plugins()
    assert {(p["kind"], p["name"]) for p in plugins} == {
        (kind, line.split()[0]) for kind, line in _plugin_lines(listing)}
    hooke = next(p for p in plugins if p["name"] == "hooke")
    kn = next(q for q in hooke["params"] if q["name"] == "kn")
    assert kn["unit"] == "N/m^2" or kn["unit"]  # a unit is given
    assert kn["type"] == "real" and not kn["required"]


def _plugin_lines(listing):
    kind = None
    for line in listing.splitlines():
        if line and not line.startswith(" "):
            kind = line.strip()
        elif line.startswith("  ") and not line.startswith("    ") and "(none)" not in line:
            yield kind, line



MOVED = """timestep 1e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.3
source particle x 0.1 y 0.1 radius 0.01 density 2500
broadphase sweep_and_prune
force hooke kn 1e5 damping 0 friction 0.5
integrator velocity_verlet
run 1
"""


def test_a_moved_particle_is_where_it_was_put(tmp_path):
    """A disc moved into the floor by d before a run feels the floor in the run's first forces:
    one velocity-Verlet step from rest under kn d - m g, written out here. Had the run's setup
    pass not seen the move (a broadphase trusting its boxes of the old place), the first half
    kick would be -g dt / 2 and the velocity off by a third. (Passes with sweep_and_prune,
    cell_list and brute_force.)"""
    sim = polydem.Simulation.from_text(MOVED, out=str(tmp_path / "o"), threads=1)
    r, d, kn, g, dt = 0.01, 1e-4, 1e5, 9.81, 1e-5
    m = sim.masses[0]
    sim.set_positions(sim.ids, np.array([[0.1, r - d]]))  # the floor's top is y = 0
    sim.run(1)
    a0 = kn * d / m - g
    v_half = 0.5 * dt * a0
    a1 = kn * (d - dt * v_half) / m - g
    assert sim.velocities[0, 1] == pytest.approx(v_half + 0.5 * dt * a1, rel=1e-9)
    assert sim.positions[0, 1] == pytest.approx(r - d + dt * v_half, rel=1e-12)
