"""YADE 2023.02a translator: polydem model JSON -> a YADE Python script, and YADE output -> out/*.csv.

Run: `yade -n -x -j1 deck.py` in the deck directory (-n: no GUI, -x: exit when the script ends,
-jN: N OpenMP threads); with 2 threads `env OMP_WAIT_POLICY=PASSIVE yade -n -x -j2 deck.py`
(busy-waiting OpenMP threads made a run 3x slower on shared cores). Threads are OpenMP
threads of one process (YADE's MPI mode is not used); with 2 threads the order of the force
sums changes, so a chaotic pour diverges from the 1-thread run at round-off level and grows.
The deck is one self-contained script (all data inline); it writes raw_trajectory.csv,
raw_final.csv and raw_floor.csv next to itself, and read_results turns them into
out/trajectory.csv, out/final.csv and out/floor.csv (MODEL.md).

Mapping, item by item
---------------------
Units. SI throughout. The model's 2D quantities (mass and inertia per unit depth, forces and
  stiffnesses per unit depth) are handed to YADE as plain 3D masses, inertias, forces and
  stiffnesses; the system is quasi-2D, so this is exact (YADE never sees a "depth").

Particles. Every particle is a YADE Sphere of the model radius (polygons: the equal-area disc
  radius, i.e. polygons are run as discs). YADE would give it the mass and inertia of a 3D
  sphere from the material density, so both are overwritten after creation: state.mass = the
  model mass, state.inertia = m r^2/2 on all three axes (the disc value; x and y rotations are
  blocked anyway). blockedDOFs = 'zXY': no z translation, no rotation about x or y, so discs move
  in the x-y plane and spin about z only. Initial velocity (vx, vy, 0), angular velocity
  (0, 0, omega). The polygon angle/corners are not used (but see polygons="clump" below).

Polygons as clumps (write_deck(..., polygons="clump", spheres=N), issue 30). Every polygon
  becomes a YADE clump of N spheres (default 12): the discs of clumps.clump(corners, N), i.e.
  maximal inscribed discs on the polygon's medial axis, as spheres centred in the plane z = 0,
  placed by the model's angle and position (centre_world = (x, y) + R(angle) centre_body);
  disc particles of the model stay single spheres as above. How YADE 2023.02a is driven:
    - O.bodies.appendClumped(spheres) (discretization 0) makes the clump body. Its centre, mass
      and inertia come from Clump::updateProperties, which weighs each sphere by
      material.density * 4/3 pi r^3 (probe: state.mass of the spheres is ignored) and sums the
      spheres' 3D inertias 2/5 m r^2 with no correction for their overlaps. So each sphere gets
      its own material whose density makes density * 4/3 pi r^3 = w_i, w = clumps.disc_masses
      (positive weights, sum = the model mass, centre at the body-frame origin = the polygon's
      centroid); the clump's centre then is the model's (x, y) to round-off (checked, then set
      exactly). The spheres' masses and inertias play no other part: NewtonIntegrator skips
      clump members (no gravity on them, their forces are summed onto the clump), and the
      explicit kn/cn path of the Ip2 never reads a mass.
    - After appendClumped: state.blockedDOFs = 'zXY', state.mass = the model mass (the clump's
      weight m g, since gravity acts on the clump's state.mass), state.inertia = the model
      inertia on all three axes, state.vel = (vx, vy, 0), state.angVel = (0, 0, omega)
      (appendClumped zeroes both). The inertia is stored in the clump's principal frame (its
      state.ori); for a planar clump global z is a principal axis, the largest moment, local
      axis 2 (the deck finds it from ori and refuses a clump with no local axis along z). With
      rotations blocked NewtonIntegrator uses its "spherical" integrator, which divides the
      global torque's components by inertia[0..2] (probe: inertia (1, 2, 4), torque (1, 1, 1),
      blockedDOFs 'zXY' -> angVel (0, 0, dt/4)), so inertia[2] is what acts on the z spin in
      either reading; all three are set to the model inertia.
    - Contacts: every sphere of a clump is a sphere of the disc deck's law: material kn_i = 2 kn,
      ks_i = 2 kt, cn_i = gamma_n * m (m the polygon's mass), so a sphere-sphere contact between
      clumps i and j gets kn, kt and gamma_n m_i m_j / (m_i + m_j), and a sphere-wall contact kn,
      kt and gamma_n m_i. Spheres of one clump never interact (the collider skips them).
    - Deletion: DomainLimiter skips clump members and erases a clump (with its spheres) when the
      clump's centre leaves the box (probe), i.e. the centre of mass, as polydem's drain.
    - Outputs: one row per clump (its centre of mass, velocity and z spin); final.csv's radius is
      the polygon's equal-area radius (the model's "radius"); floor.csv has one row per floor
      contact of a sphere (a clump lying on an edge gives several rows; the load is their sum).
  What differs from polydem's polygons:
    - The outline: the union of N discs inside the polygon (corners rounded off, edges
      scalloped): at N = 12 about 0.987 of the area and a largest outline deviation of 0.03
      equal-area radii (clumps.outline_error); the mass, centroid and inertia are the polygon's.
    - The contact law: polydem has one contact per polygon pair; a clump has one per touching
      sphere pair, each with the full kn, kt, cn and mu. Several of the medial-axis discs touch
      each edge, so a flat edge resting on the floor touches it with several spheres (12 spheres,
      20 heptagons at rest: 4 to 6 floor contacts for 14 of them, 1 or 2 for the others): several
      times polydem's normal stiffness and damping there; the contact normals are the spheres'
      centre lines, not the edge's normal. Clump restitution and stiffness need calibrating.
    - Everything listed below for discs (leapfrog, insertion one step ahead, contact point).

Normal contact law. Law2_ScGeom_ViscElPhys_Basic with ViscElMat materials whose kn, cn, ks, cs
  are given directly (so YADE derives nothing from Young's modulus). Its normal force is
  Fn = kn*delta + cn*v_n (v_n approach speed) and is set to 0 whenever it would be negative:
  the dashpot is clipped exactly as in polydem (checked by test 1: the restitution coefficient
  is the clipped-law value). Ip2_ViscElMat_ViscElMat_ViscElPhys combines each per-material
  parameter as a1*a2/(a1+a2), and a parameter that is 0 on one side is skipped (the other
  side's value is taken as is). Hence:
    - every particle i gets its own material with kn_i = 2*kn and cn_i = gamma_n*m_i:
      pair kn = kn, pair cn = gamma_n*m_i*m_j/(m_i+m_j) = gamma_n*m_eff, exactly;
    - the wall material has kn = 2*kn and cn = 0: wall pair kn = kn and cn = gamma_n*m_i
      (m_eff = m_i against a wall), exactly.

Tangential law. Same Law2: a history spring F_t += ks*v_t*dt, rotated with the contact frame
  (so it stays in the tangent line), |F_t| capped at mu*Fn with the spring scaled back to the
  cap on slip, which is polydem's Cundall-Strack spring. ks_i = 2*kt for particles and walls
  (pair ks = kt). Tangential dashpot cs = 0 everywhere (pair cs = 0: no tangential damping).
  If the model asks for tangential_damping, the deck still has none (YADE's cs would act only
  while sticking): write_deck refuses such a model rather than run a different law.
  Friction: frictionAngle = atan(mu) for every material; YADE takes the minimum of the two
  angles, so every pair gets tan(atan(mu)) = mu. No rolling resistance (mR = 0). YADE's only
  rolling term here (ViscElMat.mR) is a torque proportional to |Fn| times the relative angular
  velocity, not polydem's rolling friction, so rolling_friction > 0 is refused
  (NotImplementedError).

Walls. A wall whose normal is along +-x or +-y becomes a YADE Wall (an infinite plane, axis 0
  or 1, sense = sign of the normal, so it pushes particles to the normal's side). Any other
  wall becomes one large Facet (a triangle in the plane of the wall, standing across z, wide
  enough to cover the whole domain along the wall): also an infinite plane in practice. The
  model's "extent" is not used (MODEL.md allows infinite planes; the domain deletes). Walls
  are fixed, infinite mass, same contact parameters as above.

Insertion. Particles with step 0 are created before the run. The others are created by a
  PyRunner that is the first engine of every iteration: at the start of the iteration whose
  O.iter equals the particle's step (i.e. after exactly `step` steps), it appends the sphere
  with the model's position and velocity, before the collider and the forces of that step.
  The runner kills itself after the last insertion, so it costs nothing afterwards.

Deletion. A DomainLimiter (C++, every step, after the integrator) erases every sphere whose
  centre is outside [xlo,xhi] x [ylo,yhi] (z is unbounded). The deck keeps a Python reference
  to every body it made: otherwise the C++ erase frees the Python object without holding the
  GIL and YADE aborts (seen: "PyThreadState_Get: ... the GIL is released").

Time integration. O.dt = the model timestep, fixed (no time stepper); exactly model["steps"]
  iterations (O.run(steps, True)). NewtonIntegrator with damping = 0 (YADE's default numerical
  damping 0.2 would be an extra force) and the model's gravity. YADE integrates with the
  leapfrog (velocities at half steps): v(t+dt/2) = v(t-dt/2) + a(t) dt, x += v dt. polydem uses
  velocity Verlet; both are second order, and the initial velocity is taken as given.

Outputs. Sampled at the start of an iteration, so the row "step k" is the state after k steps
  (positions at k*dt, velocities at the half step for leapfrog). trajectory: every
  sample_every steps from step 0, plus the final state after the last step. final.csv: every
  particle still present. floor.csv: YADE's own contact forces: every real interaction of the
  wall named "floor" (else: the lowest wall with normal (0,1)) with positive overlap; x =
  contact point x, fn = |normal force| of the law (never negative since it is clipped). The
  force is the one computed in the last step (positions one step before the end).

Remaining differences from polydem
  - Leapfrog instead of velocity Verlet (O(dt) phase differences; reported velocities are
    half-step velocities).
  - In the step of its insertion, polydem inserts a particle after its position update, YADE
    before it: an inserted particle is one free-flight step (v*dt) ahead in YADE.
  - YADE's contact point is the middle of the overlap, and the tangential relative velocity
    and torque use the lever arm centre -> contact point (r - delta/2 for equal discs):
    a relative difference of order delta/r in the tangential kinematics.
  - Polygons are discs (by design of the comparison), unless polygons="clump" (see above).
  - Floor forces are from the last force evaluation (one step before the final positions).
  - Like polydem's law, nothing damps the tangential spring, so a rolling disc keeps a small
    undamped oscillation of vx and omega*r (test 3: +-0.3 % about the mean).
"""

from __future__ import annotations

import csv
import math
import pathlib

DECK_NAME = "deck.py"


def _floor_index(walls: list) -> int:
    """Index of the floor wall: the one named "floor", else the lowest wall facing +y."""
    for i, w in enumerate(walls):
        if w.get("name") == "floor":
            return i
    best = -1
    for i, w in enumerate(walls):
        nx, ny = w["normal"]
        if abs(nx) < 1e-12 and ny > 0 and (best < 0 or w["point"][1] < walls[best]["point"][1]):
            best = i
    return best


def _wall_spec(w: dict, size: float) -> tuple:
    """('wall', axis, sense, position) for an axis-aligned normal, else ('facet', v1, v2, v3)."""
    nx, ny = w["normal"]
    norm = math.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    px, py = w["point"]
    if abs(ny) < 1e-12:
        return ("wall", 0, 1 if nx > 0 else -1, px)
    if abs(nx) < 1e-12:
        return ("wall", 1, 1 if ny > 0 else -1, py)
    # A triangle in the wall's plane: its base runs along the wall at z = -size, its apex at
    # z = +size, so at z = 0 it covers the wall from -size to +size around the point.
    tx, ty = -ny, nx
    a = (px - 2 * size * tx, py - 2 * size * ty, -size)
    b = (px + 2 * size * tx, py + 2 * size * ty, -size)
    c = (px, py, size)
    return ("facet", a, b, c)


def _clump_members(p: dict, spheres: int) -> list:
    """[(cx, cy, r, w), ...] of polygon particle p: body-frame sphere centres and radii
    (clumps.clump) and weights w (clumps.disc_masses: sum p["mass"], centre at the origin, which
    is the polygon's centroid) that only place YADE's clump centre (see the docstring)."""
    try:
        from . import clumps
    except ImportError:           # imported as a plain module (validation/translators on the path)
        import clumps
    centres, radii = clumps.clump(p["corners"], spheres)
    try:
        w = clumps.disc_masses(centres, radii, p["mass"])
    except ValueError as e:
        raise ValueError(f"YADE deck: particle {p['id']}: no positive sphere weights put the clump's "
                         f"centre at the polygon's centroid with {spheres} spheres ({e}); use more spheres")
    return [(float(c[0]), float(c[1]), float(r), float(wi)) for c, r, wi in zip(centres, radii, w)]


def write_deck(model: dict, directory: pathlib.Path, processes: int = 1,
               rolling_friction: float = 0.0, polygons: str = "disc", spheres: int = 12) -> list[str]:
    """polygons: "disc" (a polygon runs as its equal-area disc) or "clump" (a clump of `spheres`
    spheres with the polygon's mass, centroid and inertia; see the module docstring)."""
    directory = pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    if polygons not in ("disc", "clump"):
        raise ValueError(f"YADE deck: polygons={polygons!r}; use 'disc' or 'clump'")
    if polygons == "clump" and int(spheres) < 2:
        raise ValueError("YADE deck: a clump needs at least 2 spheres (YADE treats a clump of one "
                         "sphere as that sphere, centred on the medial axis, not at the centroid)")
    if rolling_friction > 0:
        raise NotImplementedError("YADE deck: no rolling friction matching polydem's (see docstring)")
    c = model["contact"]
    if c.get("model", "hooke") != "hooke":
        raise ValueError("YADE deck: only the hooke contact model is translated")
    if c.get("tangential_damping", False):
        raise NotImplementedError("YADE deck: tangential_damping is not translated (see docstring)")

    dom = model["domain"]
    size = 10.0 * max(dom["xhi"] - dom["xlo"], dom["yhi"] - dom["ylo"], 1e-3)
    walls = model.get("walls", [])
    floor = _floor_index(walls)

    # One row per particle: (model id, step, radius, mass, x, y, vx, vy, omega).
    rows = [(p["id"], int(p["step"]), p["radius"], p["mass"], p["x"], p["y"],
             p.get("vx", 0.0), p.get("vy", 0.0), p.get("omega", 0.0))
            for p in model["particles"]]
    if polygons == "clump":
        # (..., omega, inertia, angle, members): members None for a disc, else _clump_members.
        rows = [r + ((p["inertia"], p.get("angle", 0.0), _clump_members(p, int(spheres)))
                     if p.get("shape") == "polygon" else (None, None, None))
                for r, p in zip(rows, model["particles"])]
    rows.sort(key=lambda r: r[1])  # stable: keeps insertion order within a step

    params = {
        "dt": float(model["timestep"]),
        "steps": int(model["steps"]),
        "gravity": [float(model["gravity"][0]), float(model["gravity"][1])],
        "kn": float(c["kn"]), "kt": float(c["kt"]), "gamma_n": float(c["gamma_n"]),
        "mu": float(c["friction"]),
        "lo": [dom["xlo"], dom["ylo"]], "hi": [dom["xhi"], dom["yhi"]],
        "sample_every": int(model.get("output", {}).get("sample_every", 0)),
        "walls": [_wall_spec(w, size) for w in walls],
        "floor": floor,
    }
    if polygons == "clump":
        fill = {"rows_comment": _CLUMP_ROWS_COMMENT, "clump_code": _CLUMP_CODE,
                "final_radius": "(radius_of[b.id] if b.id in radius_of else b.shape.radius)"}
    else:                          # the disc deck, unchanged
        fill = {"rows_comment": _DISC_ROWS_COMMENT, "clump_code": "", "final_radius": "b.shape.radius"}
    (directory / DECK_NAME).write_text(_DECK_TEMPLATE.format(params=repr(params), rows=repr(rows), **fill))
    threads = max(1, int(processes))
    argv = ["yade", "-n", "-x", "-j%d" % threads, DECK_NAME]
    if threads > 1:
        # On shared cores, spinning OpenMP threads wait for each other: 3x slower here.
        argv = ["env", "OMP_WAIT_POLICY=PASSIVE"] + argv
    return argv


# The deck. Runs inside YADE (its Python has yade's names preloaded); str.format fills in the
# two data literals and the three clump fields (empty or the disc text for polygons="disc", so
# that the disc deck is as before), so braces of the script itself are doubled.
_DISC_ROWS_COMMENT = "# (model id, insertion step, radius, mass, x, y, vx, vy, omega), sorted by step"
_CLUMP_ROWS_COMMENT = ("# (model id, insertion step, radius, mass, x, y, vx, vy, omega, inertia, angle, members),\n"
                       "# sorted by step; members: None for a disc, else [(cx, cy, r, w), ...]: the clump's\n"
                       "# spheres in the body frame (centre, radius) and the weights that place its centre")
_DECK_TEMPLATE = '''# YADE deck written by polydem validation/translators/yade.py; self-contained.
import math
P = {params}
{rows_comment}
ROWS = {rows}

kn, kt, gamma_n, mu = P["kn"], P["kt"], P["gamma_n"], P["mu"]
phi = math.atan(mu)

# Walls: kn = 2 kn and cn = 0, so that the pair gets exactly kn and cn = gamma_n m_i.
wall_mat = O.materials.append(ViscElMat(kn=2 * kn, cn=0.0, ks=2 * kt, cs=0.0,
                                        frictionAngle=phi, label="wall"))
floor_body = -1
for k, spec in enumerate(P["walls"]):
    if spec[0] == "wall":
        b = utils.wall(spec[3], axis=spec[1], sense=spec[2], material=wall_mat)
    else:
        b = utils.facet([Vector3(*spec[1]), Vector3(*spec[2]), Vector3(*spec[3])],
                        material=wall_mat, fixed=True)
    bid = O.bodies.append(b)
    if k == P["floor"]:
        floor_body = bid

model_id = {{}}          # YADE body id -> model particle id
# Every Python-made body stays referenced from Python: when DomainLimiter erases one (in C++,
# without the GIL), the last owner would otherwise be boost.python's deleter, whose Py_DECREF
# then frees the Python object without the GIL and YADE aborts ("PyThreadState_Get: ... GIL
# is released"). With this list the C++ erase only drops one of two references.
keep = []


def add_particle(row):
    pid, _, r, m, x, y, vx, vy, w = row
    # Own material: kn_i = 2 kn, cn_i = gamma_n m_i, so a1 a2/(a1+a2) gives kn and gamma_n m_eff.
    mat = O.materials.append(ViscElMat(kn=2 * kn, cn=gamma_n * m, ks=2 * kt, cs=0.0,
                                       frictionAngle=phi))
    b = utils.sphere(Vector3(x, y, 0.0), r, material=mat)
    b.state.blockedDOFs = "zXY"
    b.state.mass = m                      # not the 3D sphere mass
    I = 0.5 * m * r * r                   # disc inertia, not 2/5 m r^2
    b.state.inertia = Vector3(I, I, I)
    b.state.vel = Vector3(vx, vy, 0.0)
    b.state.angVel = Vector3(0.0, 0.0, w)
    model_id[O.bodies.append(b)] = pid
    keep.append(b)
{clump_code}

nxt = 0
while nxt < len(ROWS) and ROWS[nxt][1] <= 0:
    add_particle(ROWS[nxt])
    nxt += 1


def insert():
    global nxt
    while nxt < len(ROWS) and ROWS[nxt][1] == O.iter:
        add_particle(ROWS[nxt])
        nxt += 1
    if nxt >= len(ROWS):
        inserter.dead = True


traj = open("raw_trajectory.csv", "w")
traj.write("step,id,x,y,vx,vy,omega\\n")


def sample():
    for b in O.bodies:
        if b is None or b.id not in model_id:
            continue
        p, v = b.state.pos, b.state.vel
        traj.write("%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\\n"
                   % (O.iter, model_id[b.id], p[0], p[1], v[0], v[1], b.state.angVel[2]))


O.dt = P["dt"]
gx, gy = P["gravity"]
engines = []
if nxt < len(ROWS):
    engines.append(PyRunner(command="insert()", iterPeriod=1, label="inserter"))
if P["sample_every"] > 0:
    engines.append(PyRunner(command="sample()", iterPeriod=P["sample_every"]))
engines += [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
        [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
        [Law2_ScGeom_ViscElPhys_Basic()]),
    NewtonIntegrator(damping=0.0, gravity=Vector3(gx, gy, 0.0)),
    DomainLimiter(lo=Vector3(P["lo"][0], P["lo"][1], -1e30),
                  hi=Vector3(P["hi"][0], P["hi"][1], 1e30), iterPeriod=1),
]
O.engines = engines

if P["sample_every"] > 0:
    sample()                              # step 0
O.run(P["steps"], True)
if O.iter != P["steps"]:
    raise RuntimeError("ran %d steps instead of %d" % (O.iter, P["steps"]))
sample()                                  # the final state (always)
traj.close()

with open("raw_final.csv", "w") as f:
    f.write("id,x,y,radius,vx,vy\\n")
    for b in O.bodies:
        if b is not None and b.id in model_id:
            f.write("%d,%.17g,%.17g,%.17g,%.17g,%.17g\\n" % (model_id[b.id], b.state.pos[0], b.state.pos[1],
                                                           {final_radius}, b.state.vel[0], b.state.vel[1]))

with open("raw_floor.csv", "w") as f:
    f.write("x,fn\\n")
    if floor_body >= 0:
        for i in O.bodies[floor_body].intrs():
            if i.isReal and i.geom.penetrationDepth > 0:
                f.write("%.17g,%.17g\\n" % (i.geom.contactPoint[0], i.phys.normalForce.norm()))
'''


def _read_rows(path: pathlib.Path) -> tuple[list[str], list[list[str]]]:
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    return r[0], r[1:]


def _write_rows(path: pathlib.Path, header: list[str], rows: list[list[str]]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def read_results(directory: pathlib.Path) -> None:
    directory = pathlib.Path(directory)
    out = directory / "out"
    out.mkdir(parents=True, exist_ok=True)
    header, rows = _read_rows(directory / "raw_trajectory.csv")
    # The final state is always written; when the last step is also a sample step it may
    # appear twice (never with the current sampler, which runs only before iterations).
    seen, uniq = set(), []
    for r in rows:
        key = (int(r[0]), int(r[1]))
        if key not in seen:
            seen.add(key)
            uniq.append(r)
    uniq.sort(key=lambda r: (int(r[0]), int(r[1])))
    _write_rows(out / "trajectory.csv", header, uniq)
    header, rows = _read_rows(directory / "raw_final.csv")
    rows.sort(key=lambda r: int(r[0]))
    _write_rows(out / "final.csv", header, rows)
    header, rows = _read_rows(directory / "raw_floor.csv")
    rows.sort(key=lambda r: float(r[0]))
    _write_rows(out / "floor.csv", header, rows)


# polygons="clump": inserted into the deck after add_particle (plain text, not formatted).
_CLUMP_CODE = """

# Polygons as clumps (yade.py docstring, "Polygons as clumps").
radius_of = {}           # YADE clump id -> the polygon's equal-area radius (final.csv)
add_disc = add_particle


def add_clump(row):
    pid, _, req, m, x, y, vx, vy, w, I, angle, members = row
    c, s = math.cos(angle), math.sin(angle)
    balls = []
    for cx, cy, r, wi in members:
        # Contact values as for a disc of the polygon's mass. density only sets the sphere's
        # weight in appendClumped (density * 4/3 pi r^3 = wi), so that the clump's centre is the
        # polygon's centroid; the clump's mass and inertia are overwritten below.
        mat = O.materials.append(ViscElMat(kn=2 * kn, cn=gamma_n * m, ks=2 * kt, cs=0.0, frictionAngle=phi,
                                           density=wi / (4.0 / 3.0 * math.pi * r ** 3)))
        balls.append(utils.sphere(Vector3(x + c * cx - s * cy, y + s * cx + c * cy, 0.0), r, material=mat))
    cid, _ids = O.bodies.appendClumped(balls)    # discretization 0: sums the spheres
    b = O.bodies[cid]
    if (b.state.pos - Vector3(x, y, 0.0)).norm() > 1e-9 * req:
        raise RuntimeError("clump of particle %d: centre %s, not the polygon's (%g, %g)" % (pid, b.state.pos, x, y))
    R = b.state.ori.toRotationMatrix()          # columns: the principal axes in world coordinates
    k = max(range(3), key=lambda j: abs(R[2, j]))
    if abs(abs(R[2, k]) - 1.0) > 1e-9:
        raise RuntimeError("clump of particle %d: no principal axis along z" % pid)
    b.state.blockedDOFs = "zXY"                  # in the plane, spin about z only
    b.state.pos = Vector3(x, y, 0.0)
    b.state.mass = m                             # the polygon's, not the spheres' sum
    b.state.inertia = Vector3(I, I, I)           # inertia[k] is about z; see the docstring
    b.state.vel = Vector3(vx, vy, 0.0)           # appendClumped zeroed them
    b.state.angVel = Vector3(0.0, 0.0, w)
    model_id[cid] = pid
    radius_of[cid] = req
    keep.extend(balls)
    keep.append(b)


def add_particle(row):
    if row[11] is None:
        add_disc(row[:9])
    else:
        add_clump(row)"""
