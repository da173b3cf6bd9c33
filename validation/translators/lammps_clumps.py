"""LAMMPS clumps for validation/translators/lammps.py (`polygons="clump"`): every particle a rigid
body of discs.

Clumps (`polygons="clump"`, `spheres=N`, default 12): every particle a rigid body of discs,
atom_style sphere + fix rigid/small molecule + fix enforce2d; the contact law is the disc decks'
(gran/hooke/history and the granular wall above, same kn, kt, gamma_n, friction, limit_damping).
  Shape.  validation/translators/clumps.py: clump(corners, N) gives N maximal inscribed discs on
  the polygon's medial axis (inside the polygon, touching its edges; union area 0.987 of the
  polygon's at N = 12, outline within 0.03 r); they are turned by the model angle and written
  as one molecule file per particle (dump/clump_<id>.mol: offsets from the centre of mass,
  diameters, masses).  A disc particle in a clump run is one disc (plus ballast, below).
  Mass and inertia.  fix rigid/small builds each body from its atoms: mass = sum of the atom
  masses, centre = their mass centre, inertia = sum w (|c|^2 + 2/5 r^2) (the 2/5 of a sphere,
  in 2D too).  The atom masses are clumps.disc_masses, which make these the model's mass,
  centroid and inertia exactly (measured: 4e-16, 6e-15 relative); gravity acts on the atoms,
  so the body gets m g and no torque.  Coarse clumps cannot reach the polygon's inertia with
  positive masses on their discs (all 20 heptagons of the test pour at N <= 6, one at N = 8, none
  at N >= 10): then ballast atoms (type 2, radius 0.1 r) are added at the polygon's corners,
  excluded from every pair (neigh_modify exclude type) and from the walls (they are not in
  group `contact`), and the masses are solved over discs and ballast (meta.json lists them).
  The explicit route (`infile`) is not used: it sets every body's velocity too, and the fix is
  redefined with bodies in motion (below).
  Insertion.  At each model insertion step (the schedule of the disc decks): `molecule`,
  `create_atoms 0 single X Y 0 mol ... rotate 0 0 0 1` (without rotate LAMMPS turns the molecule
  at random; X, Y = the model position + the plain mean of the offsets, which create_atoms puts
  at the point), `set` the molecule ID (= the model id: compute rigid/local's mol, read back as
  the id) and every atom's velocity v + omega x (r - r_cm) and spin omega (rigid/small finds the
  body's v and L = I omega from them).  fix rigid/small takes its bodies from the atoms present
  when it is defined, and a molecule created later does not join it, so after each insertion
  step it is unfixed and defined anew, then enforce2d after it (the bodies rebuilt from their
  atoms: same mass, centre, inertia; their velocities from the atoms', which the old fix set to
  the rigid motion; contact histories are the pair style's and survive).  LAMMPS's bulk
  inserters (fix pour, fix deposit with `mol` and `rigid`) were not used: they insert at random
  positions and random angles, at a fixed interval, not the model's schedule.  The `set` after
  the first definition warns "Changing a property of atoms in rigid bodies ..." with MPI; the
  rebuild that follows is what makes it take effect.
  Contacts.  A pair of discs of two bodies, and a disc on a wall, is one Hooke contact; m_eff
  is made of the bodies' masses (gran/hooke/history and wall/gran take fix rigid's body mass).
  neigh_modify exclude molecule/intra all (no contact inside a body); comm_modify cutoff above
  a body's diameter (rigid/small needs a body's atoms as ghosts); skin half the largest disc.
  Deletion.  LAMMPS would drop the atoms that leave its box one by one and fix rigid/small
  then aborts ("Rigid body atoms missing"): LAMMPS's box is the domain grown by 4 body extents
  (farthest atom rim from a centre of mass), and fix evaporate ... molecule yes deletes whole
  bodies with an atom beyond the domain grown by one extent (so whose centre is out of the
  domain; it may be up to two extents out by then), every so many steps that the fastest body
  cannot travel half an extent in between.
  What differs from polydem's polygons.  (1) The outline is a union of discs inside the polygon:
  corners cut (outline within 0.03 r at N = 12, 0.1 r at N = 5), edges wavy between the discs'
  tangent points.  (2) The contact law is on discs: an edge resting flat on the floor or on
  another edge touches through several discs (the 20-pour at rest: mostly 4-5 floor contacts a
  heptagon at N = 12, 6-9 at N = 20), i.e. that many springs and dashpots in parallel (k
  discs: k kn and k gamma_n m_eff, so a stiffer, more damped contact whose restitution is not
  that of one disc contact), each with its own Coulomb cap; a corner meets through one disc; polydem's overlap-area law (the case's own) is not reproduced, only the disc suite's
  Hooke law.  (3) Rolling: a clump rolls over its discs' rims, not over corners; coarse clumps
  are rounder and roll farther (20-pour, after 2.4 s: x spread 1.9 m at N = 3, 0.56 m at N = 12,
  0.45 m at N = 20, and N = 3, 5 still rolling).  (4) fix rigid/small integrates the body with its own
  Richardson quaternion scheme, not polydem's velocity Verlet.  The restitution of clump
  contacts is not calibrated against polydem.
  Output.  compute rigid/local (mol x y z vx vy vz omegaz mass inertiax..z): a local dump every
  sample_every steps, and a dump whose period is the run's length for the final state
  (write_dump refuses a compute between runs); read_results writes one row per body (its
  centre of mass, velocity and spin), final.csv's radius the model's equal-area radius, and
  floor.csv one row per disc touching the floor (contact point x, force on the disc along the
  normal, from the floor fix's `contacts`).
"""
from __future__ import annotations

import json
import math
import pathlib

from .lammps import (_DUMP, _FMT, _argv, _deck_head, _granular_walls, _insertion_schedule, _num, _read_dump, _write_final,
                     _write_floor, _write_trajectory)


# ---------------------------------------------------------------------------------------------
# polygons="clump": every particle a rigid clump of discs, fix rigid/small (see the docstring)

# atom types: 1 a contact disc, 2 a ballast atom (no contacts); 3 and 4 the same for the body
# being inserted, until its atoms have their velocities and molecule ID
_DISC, _BALLAST, _NEW_DISC, _NEW_BALLAST = 1, 2, 3, 4
_BALLAST_RADIUS = 0.1     # of a ballast atom, as a fraction of the particle's model radius
_CLUMP_COLS = ["mol", "x", "y", "z", "vx", "vy", "vz", "omegaz", "mass",
               "inertiax", "inertiay", "inertiaz"]      # compute rigid/local, in this order


def _clumps_module():
    try:
        from . import clumps
    except ImportError:                  # lammps.py loaded as a top-level module
        import clumps
    return clumps


def _clump_body(p: dict, spheres: int):
    """One particle as a clump: (offsets from the centre of mass in the space frame, i.e. turned
    by the model angle, (k,2); radii (k,); masses (k,); ballast flags (k,)).

    A polygon gets clumps.clump(corners, spheres); a disc one disc of its radius at its centre.
    The masses are clumps.disc_masses: they sum to the model mass, their centre is the centre of
    mass (the polygon's centroid, the origin of the body frame), and sum w (|c|^2 + 2/5 r^2), the
    inertia fix rigid/small computes from finite-size atoms, is the model inertia.  Where the
    discs cannot reach the inertia with positive masses (a polygon's inertia needs mass further
    out than the disc centres of a coarse clump: every heptagon of the 20-pour for n <= 6, one
    for n = 8, none for n >= 10; a lone disc has I = m r^2/2 > 2/5 m r^2), ballast atoms are
    added at the corners (a disc: 3 points on its rim), of radius 0.1 r, with no contact of any
    kind, and the masses are solved over discs and ballast together."""
    import numpy as np
    clumps = _clumps_module()
    if p["shape"] == "polygon":
        C, R = clumps.clump(p["corners"], spheres)
        B = np.asarray(p["corners"], dtype=float)
    else:
        C, R = np.zeros((1, 2)), np.array([float(p["radius"])])
        t = 2 * np.pi * np.arange(3) / 3
        B = p["radius"] * np.stack([np.cos(t), np.sin(t)], 1)
    ballast = np.zeros(len(R), dtype=bool)
    try:
        w = clumps.disc_masses(C, R, p["mass"], p["inertia"])
    except ValueError:
        C = np.vstack([C, B])
        R = np.concatenate([R, np.full(len(B), _BALLAST_RADIUS * p["radius"])])
        ballast = np.concatenate([ballast, np.ones(len(B), dtype=bool)])
        try:
            w = clumps.disc_masses(C, R, p["mass"], p["inertia"])
        except ValueError:
            raise ValueError(f"lammps translator (clump): particle {p['id']}: no positive atom "
                             "masses give its mass, centre of mass and inertia") from None
    a = p.get("angle", 0.0)
    ca, sa = math.cos(a), math.sin(a)
    C = C @ np.array([[ca, sa], [-sa, ca]])          # rows turned by +a: (ca x - sa y, sa x + ca y)
    return C, R, w, ballast


def _molecule_file(path: pathlib.Path, p: dict, C, R, w, ballast) -> None:
    k = len(R)
    L = [f"# polydem particle {p['id']}: {int((~ballast).sum())} discs, {int(ballast.sum())} "
         "ballast atoms; offsets from the centre of mass, space frame", "", f"{k} atoms", "",
         "Coords", ""]
    L += [f"{i + 1} {_num(x)} {_num(y)} 0" for i, (x, y) in enumerate(C)]
    L += ["", "Types", ""]
    L += [f"{i + 1} {_NEW_BALLAST if b else _NEW_DISC}" for i, b in enumerate(ballast)]
    L += ["", "Diameters", ""] + [f"{i + 1} {_num(2 * r)}" for i, r in enumerate(R)]
    L += ["", "Masses", ""] + [f"{i + 1} {_num(m)}" for i, m in enumerate(w)]
    path.write_text("\n".join(L) + "\n")


def write_clump_deck(model: dict, directory: pathlib.Path, processes: int,
                      spheres: int) -> list[str]:
    c = model["contact"]
    if c.get("model", "hooke") != "hooke":
        raise ValueError("lammps translator: only the hooke contact law is mapped")
    kn, kt, gn, mu = c["kn"], c["kt"], c["gamma_n"], c["friction"]
    tdamp = bool(c.get("tangential_damping", False))
    dom, parts = model["domain"], model["particles"]
    steps, dt = int(model["steps"]), model["timestep"]
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)
    dd = directory / _DUMP

    bodies = {}
    for p in parts:
        if int(p["step"]) > steps:
            continue
        bodies[int(p["id"])] = _clump_body(p, spheres)
    rdisc = max((float(max(b[1][~b[3]])) for b in bodies.values()), default=1.0)
    # a body's extent: the farthest atom surface from its centre of mass
    extent = max((float(max(((b[0] ** 2).sum(1)) ** 0.5 + b[1])) for b in bodies.values()),
                 default=1.0)
    skin = 0.5 * rdisc
    # Deletion: LAMMPS drops atoms that leave its box one by one, and fix rigid/small aborts
    # when a body misses some ("Rigid body atoms missing").  So LAMMPS's box is the domain grown
    # by 4 extents, and fix evaporate (molecule yes: the whole body) deletes every `every`
    # steps the bodies with an atom beyond the domain grown by one extent, i.e. whose centre of
    # mass is out of the domain.  `every` is the number of steps the fastest expected body
    # (initial speed, then free fall over the domain's height) needs to travel half an extent
    # (the other half for a spinning body's rim).
    gx, gy = model["gravity"]
    vmax = max((math.hypot(p.get("vx", 0.0), p.get("vy", 0.0)) for p in parts), default=0.0)
    vmax = math.sqrt(vmax ** 2 + 2 * math.hypot(gx, gy) * (dom["yhi"] - dom["ylo"])) + 1e-12
    every = max(1, min(1000, int(extent / (2 * vmax * dt))))
    grow = {"lo": -extent, "hi": extent}

    def box(margin):
        return " ".join(_num(dom[f"{a}{e}"] + margin * grow[e]) for a in "xy" for e in ("lo", "hi"))

    L = []
    add = L.append
    add(f"# written by polydem validation/translators/lammps.py (polygons=clump, spheres={spheres})")
    _deck_head(add, "atom_style sphere")
    # ghosts must hold every atom of a body a process touches: cutoff beyond a body's diameter
    add(f"comm_modify vel yes cutoff {_num(2 * extent + 2 * rdisc + skin)}")
    add(f"region box block {box(4)} {_num(-extent)} {_num(extent)}")
    add("create_box 4 box")
    add(f"region gone block {box(1)} INF INF side out")
    add("fix prop all property/atom mol ghost yes")     # molecule IDs (= model ids) for sphere
    add("group contact empty")                          # the contact discs: walls act on them
    add(f"neighbor {_num(skin)} bin")
    # no contacts inside a body, none with ballast
    add(f"neigh_modify delay 0 every 1 check yes exclude molecule/intra all "
        f"exclude type {_DISC} {_BALLAST} exclude type {_BALLAST} {_BALLAST}")
    add(f"timestep {_num(dt)}")
    gt, dflag = (gn, 1) if tdamp else (0.0, 0)
    # m_eff of a pair: gran/hooke/history takes the masses of the two bodies (fix rigid's)
    add(f"pair_style gran/hooke/history {_num(kn)} {_num(kt)} {_num(gn)} {_num(gt)} "
        f"{_num(mu)} {dflag} limit_damping")
    add("pair_coeff * *")
    gmag = math.hypot(gx, gy)
    if gmag > 0.0:
        # on every atom: the atoms' masses sum to the body's with their centre at its centre of
        # mass, so the body gets m g and no torque
        add(f"fix grav all gravity {_num(gmag)} vector {_num(gx / gmag)} {_num(gy / gmag)} 0")

    # the walls act on the contact discs only (group contact: no ballast atom)
    floor_fix = _granular_walls(model, add, "contact", kn, gn, kt, tdamp, mu)
    # after the walls: evaporate's deletion happens before the step's forces
    add(f"fix gone all evaporate {every} 1000000000 gone 30 molecule yes")
    add("thermo_style custom step atoms")   # no temperature: rigid bodies remove its dofs
    add("thermo_modify lost ignore")
    add("thermo 0")

    now, first = 0, True
    for s, run, group in _insertion_schedule(parts, steps):
        if run:
            add(f"run {run}")
        now = s
        for p in group:
            pid = int(p["id"])
            C, R, w, ballast = bodies[pid]
            _molecule_file(dd / f"clump_{pid}.mol", p, C, R, w, ballast)
            add(f"molecule c{pid} {_DUMP}/clump_{pid}.mol")
            # create_atoms puts the plain mean of the Coords at the point given; rotate 0 about
            # z keeps the Coords as written (else a random turn)
            gc = C.mean(0)
            add(f"create_atoms 0 single {_num(p['x'] + gc[0])} {_num(p['y'] + gc[1])} 0 "
                f"mol c{pid} {pid} rotate 0 0 0 1 units box")
            new = f"type {_NEW_DISC}*{_NEW_BALLAST}"
            add(f"set {new} mol {pid}")
            vx, vy, om = p.get("vx", 0.0), p.get("vy", 0.0), p.get("omega", 0.0)
            if om == 0.0:
                add(f"set {new} vx {_num(vx)} vy {_num(vy)} vz 0")
            else:
                # v + omega x (r - r_cm) on each atom, and its spin omega: fix rigid/small
                # then finds the body's v and L = I omega
                add(f"variable cvx atom {_num(vx)}-({_num(om)})*(y-({_num(p['y'])}))")
                add(f"variable cvy atom {_num(vy)}+({_num(om)})*(x-({_num(p['x'])}))")
                add(f"set {new} vx v_cvx vy v_cvy vz 0")
                add(f"set {new} omega 0 0 {_num(om)}")
                add("variable cvx delete")
                add("variable cvy delete")
            add(f"set type {_NEW_DISC} type {_DISC}")
            add(f"set type {_NEW_BALLAST} type {_BALLAST}")
        add(f"group contact type {_DISC}")
        # fix rigid/small makes its bodies from the atoms present when it is defined, and a
        # molecule created later does not join it: define it anew (every body rebuilt from its
        # atoms, which give its mass, centre and inertia; velocities from the atoms' own, which
        # the old fix set to the rigid motion), then enforce2d after it
        if not first:
            add("unfix twod")
            add("unfix rb")
        add("fix rb all rigid/small molecule")
        add("fix twod all enforce2d")
        if first:
            add("compute rl all rigid/local rb " + " ".join(_CLUMP_COLS))
            if sample > 0:
                add(f"dump traj all local {sample} {_DUMP}/traj.dump c_rl[*]")
                add(f"dump_modify traj format float {_FMT}")
            first = False
    if not first:
        # write_dump refuses a compute between runs ("not current"): the final state is a dump
        # whose period is the run's length, written at its last step (read_results takes the
        # last snapshot)
        add(f"dump last all local {max(steps, 1)} {_DUMP}/last.dump c_rl[*]")
        add(f"dump_modify last format float {_FMT}")
    if steps > now:
        add(f"run {steps - now}")
    else:
        add("run 0")                       # the bodies of the last fix rigid/small set up
    if not first:
        if floor_fix is not None:
            fid, w = floor_fix
            add(f"write_dump contact custom {_DUMP}/floor.dump mol f_{fid}[1] f_{fid}[2] "
                f"f_{fid}[3] f_{fid}[5] f_{fid}[6] modify format float {_FMT}")
    (directory / "in.lammps").write_text("\n".join(L) + "\n")
    meta = {"kind": "clump", "spheres": spheres, "columns": _CLUMP_COLS,
            "floor_normal": floor_fix[1]["normal"] if floor_fix else None, "steps": steps,
            "radius": {int(p["id"]): p["radius"] for p in parts},
            "ballast": sorted(pid for pid, b in bodies.items() if b[3].any())}
    (dd / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
    return _argv(processes)



def read_clump_results(dd: pathlib.Path, out: pathlib.Path, meta: dict) -> None:
    """The common files of a clump run: one row per body (fix rigid/small's centre of mass,
    velocity and spin, from compute rigid/local; the body ID is the molecule ID = the model id),
    and one floor row per disc touching the floor."""
    cols = meta["columns"]
    ix = {name: cols.index(name) for name in cols}
    meta["radius"] = {int(k): v for k, v in meta["radius"].items()}

    def rows(snapshots):
        for step, *_, rr in snapshots:
            for r in rr:
                yield step, int(float(r[ix["mol"]])), [r[ix[k]] for k in
                                                        ("x", "y", "vx", "vy", "omegaz")]

    last = dd / "last.dump"
    snaps = list(_read_dump(last)) if last.exists() else []
    end = [(snaps[-1][0], snaps[-1][2])] if snaps else []       # only the last snapshot
    traj: dict[tuple[int, int], list[str]] = {}
    if (dd / "traj.dump").exists():
        for step, pid, vals in rows(_read_dump(dd / "traj.dump")):
            traj[(step, pid)] = vals
    for step, pid, vals in rows(end):
        traj[(step, pid)] = vals
    _write_trajectory(out, traj)

    final = []
    if end:
        for _, pid, v in rows(end):
            # radius: the polygon's equal-area radius, as polydem's side writes it
            final.append((pid, v[0], v[1], repr(meta["radius"][pid]), v[2], v[3]))
    _write_final(out, final)

    floor = []
    if meta["floor_normal"] is not None and (dd / "floor.dump").exists():
        nx, ny = meta["floor_normal"]
        norm = math.hypot(nx, ny)
        nx, ny = nx / norm, ny / norm
        for _, _, rr in _read_dump(dd / "floor.dump"):
            for r in rr:
                # mol, contacts[1] flag, [2] fx, [3] fy on the disc, [5] contact point x
                flag, fx, fy, cx = float(r[1]), float(r[2]), float(r[3]), float(r[4])
                if flag != 0.0:
                    floor.append((cx, fx * nx + fy * ny))
        floor.sort()
    _write_floor(out, floor)
