"""LAMMPS translator: polydem's neutral model (validation/MODEL.md) -> a LAMMPS input deck.

Target: the Debian 12 `lmp` (LAMMPS 29 Sep 2021, GRANULAR and BODY packages).  The deck is
`in.lammps` in the run directory; run it there with the argv write_deck returns
(`lmp -in in.lammps -log log.lammps`, or `mpirun [--allow-run-as-root] -np 2 lmp ...`).
read_results turns the dumps in `dump/` into the common files of `out/`.

Mapping (discs, the default `polygons="disc"`)
----------------------------------------------
Units and depth.  `units si`, `dimension 2`, `atom_style sphere`.  The model's numbers are per
unit depth (kg/m, N/m, kg m); LAMMPS is given them as plain masses, forces and stiffnesses,
which is exact for a quasi-2D system.  The box is `domain` with `boundary f f p` (z must be
periodic in 2D; its thickness is irrelevant).

Mass and inertia.  Every particle gets the model's mass directly with `set ... mass` (this
sets the per-atom rmass of atom_style sphere; `set density` would use the sphere volume
4/3 pi r^3 in this version).  `fix nve/sphere disc` makes the integrator use I = m r^2/2, the
disc inertia; without `disc` it would use the sphere's 2/5 m r^2 (test 3, the rolling speed
2/3 instead of 5/7, proves which one is used).  Polygons (shape "polygon") run as discs of the
model radius (equal area) with the model mass and inertia m r^2/2: the model's own polygon
inertia is NOT used, as the validation plan asks (polygons="body" runs real polygons, below).

Time integration.  `fix nve/sphere disc` is velocity Verlet (as polydem; its dashpot and
tangential increment see the half-step velocity v(t+dt/2), an O(dt) difference if polydem
evaluates them otherwise), `fix
enforce2d` keeps motion in x-y and rotation about z.  Fixed `timestep`, exactly
`model["steps"]` steps in all.  Gravity: `fix gravity` with the model's vector.

Particle-particle contact.  `pair_style gran/hooke/history kn kt gamma_n gamma_t mu dampflag
limit_damping`:
  F_n = kn*delta - m_eff*gamma_n*v_rel.n  with m_eff = m_i m_j/(m_i+m_j)  -> c_n = gamma_n m_eff
  exactly as polydem.  `limit_damping` (available in this version) sets F_n = 0 when the sum is
  negative, i.e. polydem's max(0, ...); without it the dashpot pulls at the end of a contact
  and the restitution becomes exp(-zeta pi/sqrt(1-zeta^2)) (test 1 tells them apart).
  Tangential: Cundall-Strack history spring xi += v_t dt, projected back into the tangent
  plane every step, F_t = -kt xi, |F_t| <= mu |F_n| (F_n the clipped total normal force
  including the dashpot, as polydem) with xi scaled back to the cap on slip.  gamma_t = 0 and
  dampflag 0 (no tangential damping); if the model asks for tangential_damping, dampflag 1 and
  gamma_t = gamma_n, i.e. c_t = c_n.
  Small differences: LAMMPS projects xi onto the tangent plane without restoring its length
  (polydem "keeps it in the tangent line"; the difference is second order in the contact
  rotation per step); if a slipping xi is rescaled the order of operations (increment,
  project, cap) is LAMMPS's own.
Walls.  Each model wall becomes `fix wall/gran granular hooke kn gamma_n damping mass_velocity
  tangential linear_history kt 0 mu limit_damping`, i.e. F_n = kn delta - gamma_n*m*v_n (m_eff =
  the particle's mass, the wall having infinite mass), clipped at zero by limit_damping, with the
  same history spring and Coulomb cap (`fix wall/gran hooke/history` takes no limit_damping in
  this version, so its dashpot would be attractive: test 2 checks the clipped restitution).
  Axis-aligned walls use `xplane`/`yplane` with the half-plane on the normal's side (lo or hi),
  other normals a `region plane` with `fix wall/gran/region`.  Walls are infinite planes: the
  model's `extent` is ignored (particles past the ends are deleted by the domain anyway).
  The granular wall projects xi into the tangent plane and restores its length, like polydem.
Floor force.  The floor's fix has the `contacts` keyword: a per-atom array (flag, force on
  the particle fx fy fz, contact point x y z, radius) filled during the last force evaluation.
  floor.csv has x = contact point x and fn = (force on the particle) . (floor normal), which is
  the normal force the floor receives, pressing down positive: the code's own contact force.
Rolling resistance.  Not supported by gran/hooke/history; rolling_friction > 0 is refused.

Insertion.  Particles inserted at step 0 are created before the first run; for each later
  insertion step s the deck runs up to step s (one `run` segment per distinct step), then creates
  them, i.e. they exist from the state after s steps on, as polydem's "at the start of step s".
  Splitting a run into segments keeps the contact history (fix NEIGH_HISTORY survives `run`;
  setup recomputes forces without incrementing the springs), but it is not bit-exact: LAMMPS's
  Verlet evaluates forces with the half-step velocity v(t+dt/2), while a segment's setup
  evaluates them once with the full-step v(t), so a dashpot force active at a segment boundary
  differs by O(dt) for one step (test 1 split at step 1000, mid-contact: exit speed changed by
  2e-7 relative; test 3 split mid-slip, no velocity-dependent force: identical to the digit).  Each new particle is created as type 2,
  given its radius, mass, velocity and spin with `set type 2 ...`, tagged with its model id in
  the integer per-atom property i_pid, and turned into type 1 (same contact law).  LAMMPS's own
  atom IDs are not used for output: after a loss `create_atoms` could reuse an ID.
  A particle whose insertion point is outside the box is silently not created by LAMMPS.
  The dump at an insertion step s (if s is a sample step) is written before the insertion.
Deletion.  Non-periodic `f` boundaries on the domain box with `thermo_modify lost ignore`:
  a particle whose centre left the box is deleted at the next neighbour-list rebuild (checked
  every step, rebuilt when some particle moved half the skin), so possibly some steps after
  it left; out there it touches nothing of the system but a wall it may still be near.
Neighbour lists.  Skin = half the largest model radius; the pair cutoff is recomputed from the
  present radii at every `run` segment, so later, larger particles are handled.

Real polygons (`polygons="body"`): atom_style body rounded/polygon, pair_style
body/rounded/polygon, fix nve/body, fix wall/body/polygon.  A much rougher mapping:
  Bodies.  Each particle is read with `read_data <file> add merge` at its insertion step (this
  keeps the model ids; create_atoms cannot make bodies).  Bodies section: `ID 1 Nd`,
  Nd = 6 + 3 Nv + 1: Nv, the inertia tensor (Ixx Iyy Izz Ixy Ixz Iyz of the lamina, scaled
  so Izz = the model inertia), the vertices relative to the centre (one a line: read_data
  truncates lines at 256 characters) and last the rounding *diameter*.  Velocities give the
  angular momentum L_z = I omega; read_results writes omega = L_z / I.  Discs in a body run
  become 16-gons of equal area.
  Rounding.  LAMMPS polygons are rounded by a radius rr = 0.05 r (model radius); the corners
  are moved inwards (every edge offset by rr) so that the rounded outline has the model's edges,
  only the corners are rounded.  Larger rr makes the crash below more frequent (0.2, 0.3 crash
  at once on the 20-heptagon pour), smaller rr makes walls easier to pass through.
  Normal law.  Per vertex-edge contact F = kn * overlap (pair_coeff k_n = kn, k_na = 0, no
  cohesion), plus a dashpot -c_n v_n with an absolute c_n (not scaled by mass): c_n =
  gamma_n * m_eff for two bodies of the mean mass.  The dashpot is not clipped (attractive at
  the end of a contact).  A flat edge on an edge or a wall has two vertex contacts, so twice
  the stiffness of a corner contact.  Vertex-vertex contacts get the spring only, no dashpot.
  Tangential law.  This version has no tangential spring and no Coulomb cap: the pair's `mu`
  multiplies the elastic normal force by (1+mu) (source of the version read), so mu = 0 is
  used; the only tangential force is viscous, -c_t v_t, with c_t = c_n (0 if friction = 0).
  There is no static friction: heaps creep and flatten, resting bodies slide slowly.
  Walls.  fix wall/body/polygon (axis-aligned walls only): per vertex F = k_w (rr - d), d the
  *unsigned* vertex-plane distance, so a vertex pushed past the plane by more than rr feels
  no force and the body falls through.  The wall is therefore stiffer: k_w chosen so that an
  impact at the fastest speed the domain allows (initial speed and the free fall over its
  height) on one vertex stays below rr/2, capped so a wall contact lasts >= 10 steps, never
  below kn; c_w = gamma_n m_mean sqrt(k_w/kn) keeps the damping ratio.  The rest height of a
  body on the floor is therefore off by mg/2 (1/kn - 1/k_w) (tens of nanometres here).
  Neighbour list.  The pair cutoff is the sum of the enclosing radii *without* the rounding:
  pairs closer than that plus both roundings are missed until the next rebuild (seen: contact
  onset 3-4e-4 m late, a 7x energy gain).  Skin = 0.5 r_max + 4 rr_max covers it.
  Floor force.  fix wall/body/polygon has no output, so at the end the deck runs `run 0` with
  and without the floor fix; floor.csv has x = the body centre (not the contact point) and fn =
  the difference of the two LAMMPS force evaluations along the normal (LAMMPS's own numbers).
  Known crash.  The pair style and the wall keep contacts in a fixed array of 4: a body pair
  with more than 4 vertex-edge contacts (deep edge-on-edge overlaps) overruns it and LAMMPS
  aborts with "stack smashing detected" (seen on a 20-heptagon pour with other roundings).
  No contact history at all; a data file would drop it anyway.
  Status: one heptagon dropped flat rests at apothem - mg/(2 k_w) and the floor carries its
  weight exactly; 20 poured heptagons stay above the floor, but body-body contacts let bodies
  sink up to ~0.1 r into each other (and two heptagons pressed together with 1 N in a probe
  kept interpenetrating), and without static friction the pour is not at rest after 1.2 s
  (floor force 90% of the weight).  Not fit for quantitative comparison; discs are.

Clumps (`polygons="clump"`, `spheres=N`, default 12): every particle a rigid body of discs
(fix rigid/small); written and read by lammps_clumps.py, whose docstring says how and what differs.

Output.  `dump` every output.sample_every steps (i_pid x y vx vy omegaz, %.17g), and at the
end `write_dump` of the state and of the floor contacts.  read_results writes out/trajectory.csv
(sorted by step then id, the last step always present), out/final.csv, out/floor.csv.
"""

from __future__ import annotations

import csv
import json
import math
import os
import pathlib

_DUMP = "dump"            # sub-directory of the run directory for LAMMPS's own dumps
_FMT = "%.17g"            # full double precision in every number written


def _num(v: float) -> str:
    return repr(float(v))


def _wall_side(wall: dict):
    """Return (style, lo, hi) for an axis-aligned wall, or None for an oblique one."""
    (px, py), (nx, ny) = wall["point"], wall["normal"]
    norm = math.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    tol = 1e-12
    if abs(ny) < tol and abs(abs(nx) - 1) < tol:
        # particles stay on the normal's side: +x normal is a lower bound ("lo")
        return ("xplane", _num(px), "NULL") if nx > 0 else ("xplane", "NULL", _num(px))
    if abs(nx) < tol and abs(abs(ny) - 1) < tol:
        return ("yplane", _num(py), "NULL") if ny > 0 else ("yplane", "NULL", _num(py))
    return None


def _deck_head(add, atom_style: str) -> None:
    """The first lines of every deck: SI units, 2D, the atom style, a plane of processors."""
    add("units si")
    add("dimension 2")
    add(atom_style)
    add("atom_modify map array")
    add("boundary f f p")
    add("processors * * 1")


def _granular_walls(model: dict, add, group: str, kn, gn, kt, tdamp, mu):
    """The model's walls as LAMMPS granular walls acting on `group`, each line given to `add`;
    returns (fix id, wall) of the floor, whose contacts are dumped, or None."""
    floor_fix = None
    # granular wall: tangential damping is given as a fraction of the normal dashpot
    wall_law = (f"granular hooke {_num(kn)} {_num(gn)} damping mass_velocity "
                f"tangential linear_history {_num(kt)} {1.0 if tdamp else 0.0} {_num(mu)} "
                "limit_damping")
    for k, w in enumerate(model.get("walls", [])):
        fid = f"wall{k}"
        side = _wall_side(w)
        extra = ""
        if w.get("name") == "floor" and floor_fix is None:
            floor_fix, extra = (fid, w), " contacts"
        if side is not None:
            add(f"fix {fid} {group} wall/gran {wall_law} {side[0]} {side[1]} {side[2]}{extra}")
        else:
            (px, py), (nx, ny) = w["point"], w["normal"]
            add(f"region {fid}r plane {_num(px)} {_num(py)} 0 {_num(nx)} {_num(ny)} 0 side in")
            add(f"fix {fid} {group} wall/gran/region {wall_law} region {fid}r{extra}")
    return floor_fix


def write_deck(model: dict, directory: pathlib.Path, processes: int = 1,
               rolling_friction: float = 0.0, polygons: str = "disc",
               spheres: int = 12) -> list[str]:
    directory = pathlib.Path(directory)
    if rolling_friction > 0.0:
        raise ValueError("lammps translator: rolling resistance is not supported "
                         "(pair_style gran/hooke/history has none)")
    (directory / _DUMP).mkdir(parents=True, exist_ok=True)
    (directory / "out").mkdir(parents=True, exist_ok=True)
    if polygons == "body":
        return _write_body_deck(model, directory, processes)
    if polygons == "clump":
        if int(spheres) < 1:
            raise ValueError("lammps translator: spheres must be >= 1")
        from .lammps_clumps import write_clump_deck
        return write_clump_deck(model, directory, processes, int(spheres))
    if polygons != "disc":
        raise ValueError(f"lammps translator: polygons={polygons!r} is not supported")

    c = model["contact"]
    if c.get("model", "hooke") != "hooke":
        raise ValueError("lammps translator: only the hooke contact law is mapped")
    kn, kt, gn, mu = c["kn"], c["kt"], c["gamma_n"], c["friction"]
    tdamp = bool(c.get("tangential_damping", False))
    dom = model["domain"]
    parts = model["particles"]
    rmax = max((p["radius"] for p in parts), default=1.0)
    steps = int(model["steps"])
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)

    L = []
    add = L.append
    add("# written by polydem validation/translators/lammps.py")
    _deck_head(add, "atom_style sphere")
    add("comm_modify vel yes")    # granular pair styles need ghost velocities
    add(f"region box block {_num(dom['xlo'])} {_num(dom['xhi'])} "
        f"{_num(dom['ylo'])} {_num(dom['yhi'])} {_num(-rmax)} {_num(rmax)}")
    add("create_box 2 box")       # type 2 only marks the particle being inserted
    add("fix pid all property/atom i_pid ghost no")
    add(f"neighbor {_num(0.5 * rmax)} bin")
    add("neigh_modify delay 0 every 1 check yes")
    add(f"timestep {_num(model['timestep'])}")
    add("thermo_modify lost ignore")
    # normal: kn, gamma_n (times m_eff inside LAMMPS); tangential: kt, gamma_t, mu, dampflag
    gt, dflag = (gn, 1) if tdamp else (0.0, 0)
    add(f"pair_style gran/hooke/history {_num(kn)} {_num(kt)} {_num(gn)} {_num(gt)} "
        f"{_num(mu)} {dflag} limit_damping")
    add("pair_coeff * *")
    gx, gy = model["gravity"]
    gmag = math.hypot(gx, gy)
    if gmag > 0.0:
        add(f"fix grav all gravity {_num(gmag)} vector {_num(gx / gmag)} {_num(gy / gmag)} 0")
    add("fix integ all nve/sphere disc")
    add("fix twod all enforce2d")

    floor_fix = _granular_walls(model, add, "all", kn, gn, kt, tdamp, mu)

    if sample > 0:
        add(f"dump traj all custom {sample} {_DUMP}/traj.dump i_pid x y vx vy omegaz")
        add(f"dump_modify traj format float {_FMT}")
    add("thermo 0")

    # insertion schedule: one run segment up to each distinct insertion step
    now = 0
    for s, run, group in _insertion_schedule(parts, steps):
        if run:
            add(f"run {run}")
        now = s
        for p in group:
            add(f"create_atoms 2 single {_num(p['x'])} {_num(p['y'])} 0 units box")
            add(f"set type 2 diameter {_num(2 * p['radius'])}")
            add(f"set type 2 mass {_num(p['mass'])}")
            add(f"set type 2 vx {_num(p.get('vx', 0.0))} vy {_num(p.get('vy', 0.0))} vz 0")
            add(f"set type 2 omega 0 0 {_num(p.get('omega', 0.0))}")
            add(f"set type 2 i_pid {int(p['id'])}")
            add("set type 2 type 1")
    if steps > now:
        add(f"run {steps - now}")
    elif steps == 0:
        add("run 0")

    add(f"write_dump all custom {_DUMP}/last.dump i_pid x y vx vy omegaz radius "
        f"modify format float {_FMT}")
    if floor_fix is not None:
        fid, w = floor_fix
        add(f"write_dump all custom {_DUMP}/floor.dump i_pid f_{fid}[1] f_{fid}[2] "
            f"f_{fid}[3] f_{fid}[5] f_{fid}[6] modify format float {_FMT}")
    (directory / "in.lammps").write_text("\n".join(L) + "\n")

    # the floor normal is needed by read_results to project the contact force
    meta = {"floor_normal": floor_fix[1]["normal"] if floor_fix else None,
            "steps": steps, "radius": {int(p["id"]): p["radius"] for p in parts}}
    (directory / _DUMP / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")

    return _argv(processes)


def _insertion_schedule(parts: list[dict], steps: int):
    """(step, steps to run before it, particles) for each distinct insertion step up to `steps`,
    in order: the deck runs up to the step, then creates its particles."""
    by_step: dict[int, list[dict]] = {}
    for p in parts:
        by_step.setdefault(int(p["step"]), []).append(p)
    now = 0
    for s in sorted(by_step):
        if s > steps:
            break
        yield s, s - now, by_step[s]
        now = s


def _argv(processes: int) -> list[str]:
    argv = ["lmp", "-in", "in.lammps", "-log", "log.lammps", "-screen", "none"]
    if processes > 1:
        mpi = ["mpirun"]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            mpi.append("--allow-run-as-root")
        argv = mpi + ["-np", str(int(processes))] + argv
    return argv



# ---------------------------------------------------------------------------------------------
# polygons="body": real polygons as LAMMPS rounded/polygon bodies (see the module docstring)

_ROUND = 0.05         # rounding radius of a body, as a fraction of its model radius


def _inset(corners, rr):
    """Move every edge of a convex polygon inwards by rr (the rounding adds rr back outside).

    Corners are counter-clockwise (made so here); each new corner is where the two shifted
    neighbouring edges meet."""
    area2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(corners, corners[1:] + corners[:1]))
    pts = corners if area2 > 0 else corners[::-1]
    n = len(pts)
    lines = []                                     # inward unit normal and offset of each edge
    for k in range(n):
        (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % n]
        ex, ey = x1 - x0, y1 - y0
        el = math.hypot(ex, ey)
        nx, ny = -ey / el, ex / el                 # left of a ccw edge = inside
        lines.append((nx, ny, nx * x0 + ny * y0 + rr))
    out = []
    for k in range(n):
        a1, b1, c1 = lines[k - 1]
        a2, b2, c2 = lines[k]
        det = a1 * b2 - a2 * b1
        out.append(((c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det))
    return out


def _second_moments(pts):
    """Area integrals of x^2, y^2, xy of a polygon about the origin (its centroid here)."""
    sxx = syy = sxy = 0.0
    n = len(pts)
    for k in range(n):
        (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % n]
        c = x0 * y1 - x1 * y0
        sxx += c * (x0 * x0 + x0 * x1 + x1 * x1) / 12.0
        syy += c * (y0 * y0 + y0 * y1 + y1 * y1) / 12.0
        sxy += c * (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) / 24.0
    sgn = 1.0 if sxx + syy > 0 else -1.0
    return sgn * sxx, sgn * syy, sgn * sxy


def _body_shape(p):
    """Space-frame corners (rotated by the model angle, inset by the rounding) and rounding."""
    rr = _ROUND * p["radius"]
    ca, sa = math.cos(p.get("angle", 0.0)), math.sin(p.get("angle", 0.0))
    if p["shape"] == "polygon":
        corners = [(ca * x - sa * y, sa * x + ca * y) for x, y in p["corners"]]
        return _inset(corners, rr), rr
    # a disc in a body run: a 16-gon of the same area
    n = 16
    big = p["radius"] * math.sqrt(2 * math.pi / (n * math.sin(2 * math.pi / n)))
    return _inset([(big * math.cos(2 * math.pi * k / n), big * math.sin(2 * math.pi * k / n))
                   for k in range(n)], rr), rr


def _body_data(parts, dom, path):
    """A data file with these particles, read by `read_data ... add merge` (keeps the ids)."""
    L = ["polydem particles", "", f"{len(parts)} atoms", "1 atom types", f"{len(parts)} bodies",
         "", f"{_num(dom['xlo'])} {_num(dom['xhi'])} xlo xhi",
         f"{_num(dom['ylo'])} {_num(dom['yhi'])} ylo yhi", "-0.5 0.5 zlo zhi", "",
         "Atoms # body", ""]
    L += [f"{p['id']} 1 1 {_num(p['mass'])} {_num(p['x'])} {_num(p['y'])} 0" for p in parts]
    L += ["", "Bodies", ""]
    for p in parts:
        pts, rr = _body_shape(p)
        sxx, syy, sxy = _second_moments(pts)
        # inertia tensor of the lamina (Ixx = int y^2, Iyy = int x^2, Izz = their sum), scaled
        # so that Izz is the model's inertia; LAMMPS takes the tensor in the space frame
        f = p["inertia"] / (sxx + syy)
        L.append(f"{p['id']} 1 {6 + 3 * len(pts) + 1}")
        L.append(str(len(pts)))
        L.append(f"{_num(f * syy)} {_num(f * sxx)} {_num(p['inertia'])} {_num(-f * sxy)} 0 0")
        L += [f"{_num(x)} {_num(y)} 0" for x, y in pts]      # one vertex a line (lines <256 chars)
        L.append(_num(2 * rr))                                # the rounded *diameter*
    L += ["", "Velocities", ""]
    # body style: vx vy vz and the angular momentum lx ly lz (lz = I omega in 2D)
    L += [f"{p['id']} {_num(p.get('vx', 0.0))} {_num(p.get('vy', 0.0))} 0 0 0 "
          f"{_num(p['inertia'] * p.get('omega', 0.0))}" for p in parts]
    path.write_text("\n".join(L) + "\n")


def _write_body_deck(model: dict, directory: pathlib.Path, processes: int) -> list[str]:
    c = model["contact"]
    kn, gn = c["kn"], c["gamma_n"]
    dom, parts = model["domain"], model["particles"]
    steps, dt = int(model["steps"]), model["timestep"]
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)
    masses = [p["mass"] for p in parts] or [1.0]
    mmean, mmin, mmax = sum(masses) / len(masses), min(masses), max(masses)
    rmax = max((p["bounding_radius"] for p in parts), default=1.0)
    rrmin = _ROUND * min((p["radius"] for p in parts), default=1.0)
    gx, gy = model["gravity"]
    gmag = math.hypot(gx, gy)

    # dashpots are absolute (force per velocity) in this pair style: c_n = gamma_n m_eff for
    # two particles of the mean mass
    cn = gn * mmean / 2
    ct = cn if c["friction"] > 0 else 0.0        # viscous stand-in for the missing Coulomb law
    # the wall sees only |vertex - plane|: a vertex pushed through the plane by more than the
    # rounding feels nothing. Stiffen the wall so that the fastest expected impact on one
    # vertex stays below half the rounding, but keep >= 10 steps per wall contact.
    vmax = max((math.hypot(p.get("vx", 0.0), p.get("vy", 0.0)) for p in parts), default=0.0)
    vmax = math.sqrt(vmax ** 2 + 2 * gmag * (dom["yhi"] - dom["ylo"]))
    kw = max(kn, mmax * (2 * vmax / rrmin) ** 2)
    kw = min(kw, mmin * (math.pi / (10 * dt)) ** 2)
    kw = max(kw, kn)
    cw = gn * mmean * math.sqrt(kw / kn)         # same damping ratio as kn with gamma_n m

    dd = directory / _DUMP
    L = []
    add = L.append
    add("# written by polydem validation/translators/lammps.py (polygons=body)")
    nmax = max((len(_body_shape(p)[0]) for p in parts), default=3)
    _deck_head(add, f"atom_style body rounded/polygon 3 {max(nmax, 3)}")
    add("comm_modify vel yes")
    add(f"region box block {_num(dom['xlo'])} {_num(dom['xhi'])} "
        f"{_num(dom['ylo'])} {_num(dom['yhi'])} -0.5 0.5")
    add("create_box 1 box")
    # the pair cutoff is the sum of the enclosing radii without the rounding: the skin
    # must cover both roundings or touching pairs are missing from the list
    add(f"neighbor {_num(4 * _ROUND * rmax + 0.5 * rmax)} bin")
    add("neigh_modify delay 0 every 1 check yes")
    add(f"timestep {_num(dt)}")
    add("thermo_modify lost ignore")
    # c_n c_t mu delta_ua cutoff: mu = 0 (this version multiplies the elastic normal force by
    # 1+mu instead of a tangential cap), delta_ua = 1 m (no contact-length scaling), no cohesion
    add(f"pair_style body/rounded/polygon {_num(cn)} {_num(ct)} 0 1 0")
    add(f"pair_coeff * * {_num(kn)} 0")
    if gmag > 0.0:
        add(f"fix grav all gravity {_num(gmag)} vector {_num(gx / gmag)} {_num(gy / gmag)} 0")
    add("fix integ all nve/body")
    add("fix twod all enforce2d")
    floor = None
    for k, w in enumerate(model.get("walls", [])):
        side = _wall_side(w)
        if side is None:
            raise ValueError("lammps translator (body): only axis-aligned walls are possible")
        add(f"fix wall{k} all wall/body/polygon {_num(kw)} {_num(cw)} {_num(ct)} "
            f"{side[0]} {side[1]} {side[2]}")
        if w.get("name") == "floor" and floor is None:
            floor = (f"wall{k}", w)
    if sample > 0:
        add(f"dump traj all custom {sample} {_DUMP}/traj.dump id x y vx vy angmomz")
        add(f"dump_modify traj format float {_FMT}")
    add("thermo 0")

    now = 0
    for s, run, group in _insertion_schedule(parts, steps):
        if run:
            add(f"run {run}")
        now = s
        _body_data(group, dom, dd / f"insert_{s}.data")
        add(f"read_data {_DUMP}/insert_{s}.data add merge")
    if steps > now:
        add(f"run {steps - now}")
    add(f"write_dump all custom {_DUMP}/last.dump id x y vx vy angmomz modify format float {_FMT}")
    if floor is not None:
        # the wall fix has no output: take the floor's share of each body's force as the
        # difference of two force evaluations (run 0) with and without the floor
        add("run 0")
        add(f"write_dump all custom {_DUMP}/f_with.dump id x fx fy modify format float {_FMT}")
        add(f"unfix {floor[0]}")
        add("run 0")
        add(f"write_dump all custom {_DUMP}/f_without.dump id fx fy modify format float {_FMT}")
    (directory / "in.lammps").write_text("\n".join(L) + "\n")
    meta = {"kind": "body", "floor_normal": floor[1]["normal"] if floor else None,
            "steps": steps, "radius": {int(p["id"]): p["radius"] for p in parts},
            "inertia": {int(p["id"]): p["inertia"] for p in parts},
            "wall_kn": kw, "wall_cn": cw, "pair_cn": cn, "pair_ct": ct}
    (dd / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
    return _argv(processes)


def _read_dump(path: pathlib.Path):
    """Yield (timestep, column names, rows) for each snapshot of a LAMMPS text dump."""
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(next(lines))
            next(lines)                       # ITEM: NUMBER OF ATOMS
            n = int(next(lines))
            for _ in range(4):                # box bounds header + 3 lines
                next(lines)
            cols = next(lines).split()[2:]
            rows = [next(lines).split() for _ in range(n)]
            yield step, cols, rows


def _write_trajectory(out: pathlib.Path, traj: dict) -> None:
    """out/trajectory.csv from {(step, id): [x, y, vx, vy, omega]}, sorted by step, then id."""
    with open(out / "trajectory.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["step", "id", "x", "y", "vx", "vy", "omega"])
        for (step, pid) in sorted(traj):
            wr.writerow([step, pid] + traj[(step, pid)])


def _write_final(out: pathlib.Path, final: list) -> None:
    """out/final.csv from (id, x, y, radius, vx, vy) rows, sorted by id."""
    final.sort()
    with open(out / "final.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["id", "x", "y", "radius", "vx", "vy"])
        wr.writerows(final)


def _write_floor(out: pathlib.Path, floor: list) -> None:
    """out/floor.csv from (x, fn) rows: where a contact touches the floor, the force it receives."""
    with open(out / "floor.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["x", "fn"])
        for cx, fn in floor:
            wr.writerow([_FMT % cx, _FMT % fn])


def read_results(directory: pathlib.Path) -> None:
    directory = pathlib.Path(directory)
    dd, out = directory / _DUMP, directory / "out"
    out.mkdir(parents=True, exist_ok=True)
    meta = json.loads((dd / "meta.json").read_text())
    for key in ("radius", "inertia"):  # JSON's keys are strings; the particle ids are ints
        if key in meta:
            meta[key] = {int(k): v for k, v in meta[key].items()}
    body = meta.get("kind") == "body"
    if meta.get("kind") == "clump":
        from .lammps_clumps import read_clump_results
        return read_clump_results(dd, out, meta)

    def state(cols, r):
        """(model id, [x, y, vx, vy, omega]) of one dump row."""
        ix = {name: cols.index(name) for name in cols}
        if body:
            # bodies carry angular momentum; in 2D omega = L_z / I with the model inertia
            pid = int(r[ix["id"]])
            om = float(r[ix["angmomz"]]) / meta["inertia"][pid]
            return pid, [r[ix["x"]], r[ix["y"]], r[ix["vx"]], r[ix["vy"]], _FMT % om]
        pid = int(r[ix["i_pid"]])
        return pid, [r[ix[k]] for k in ("x", "y", "vx", "vy", "omegaz")]

    # trajectory: periodic dump plus the final state; a (step, id) seen twice keeps the last
    traj: dict[tuple[int, int], list[str]] = {}
    sources = ([dd / "traj.dump"] if (dd / "traj.dump").exists() else []) + [dd / "last.dump"]
    for src in sources:
        for step, cols, rows in _read_dump(src):
            for r in rows:
                pid, vals = state(cols, r)
                traj[(step, pid)] = vals
    _write_trajectory(out, traj)

    final = []
    for _, cols, rows in _read_dump(dd / "last.dump"):
        for r in rows:
            pid, vals = state(cols, r)
            # the model radius (LAMMPS holds the same number for discs, printed rounded)
            final.append((pid, vals[0], vals[1], repr(meta["radius"][pid]), vals[2], vals[3]))
    _write_final(out, final)

    floor = []
    if meta["floor_normal"] is not None:
        nx, ny = meta["floor_normal"]
        norm = math.hypot(nx, ny)
        nx, ny = nx / norm, ny / norm
        if body and (dd / "f_without.dump").exists():
            without = {}
            for _, cols, rows in _read_dump(dd / "f_without.dump"):
                for r in rows:
                    without[int(r[0])] = (float(r[1]), float(r[2]))
            for _, cols, rows in _read_dump(dd / "f_with.dump"):
                for r in rows:
                    pid, x, fx, fy = int(r[0]), float(r[1]), float(r[2]), float(r[3])
                    wx, wy = without.get(pid, (0.0, 0.0))
                    fn = (fx - wx) * nx + (fy - wy) * ny
                    if fn != 0.0:          # bodies not touching the floor get exactly 0
                        floor.append((x, fn))
        elif not body and (dd / "floor.dump").exists():
            for _, cols, rows in _read_dump(dd / "floor.dump"):
                for r in rows:
                    # Columns: i_pid, contacts[1] flag, [2] fx, [3] fy, [5] contact x, [6] y.
                    flag, fx, fy, cx = float(r[1]), float(r[2]), float(r[3]), float(r[4])
                    if flag == 0.0:
                        continue           # not touching the floor at the last step
                    # force on the particle along the floor normal = what the floor
                    # receives, pressing down (against the normal) positive
                    floor.append((cx, fx * nx + fy * ny))
        floor.sort()
    _write_floor(out, floor)
