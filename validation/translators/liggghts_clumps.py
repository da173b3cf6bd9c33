"""LIGGGHTS clumps for validation/translators/liggghts.py (`polygons="clump"`): every particle a
multi-sphere body (fix multisphere).

Clumps (`polygons="clump"`, `spheres=N`, default 12): every particle is one rigid body of spheres
centred in the plane z = 0, integrated by fix multisphere; the contact law is the disc deck's
(pair_style gran model hooke/stiffness tangential history with the same kn, kt, gamma_n, mu,
limitForce on, absolute_damping off, tangential_damping as the model says; the same fix wall/gran
primitive planes, or STL strips through liggghts._write_stl, for the walls).
  Box.  particletemplate/multisphere refuses `dimension 2` ("only supports 3D simulations") and
  fix multisphere requires dimension 3 and newton off (its doc), so the deck is 3D: boundary
  f f p, the box the model's domain grown by `reach` (Deletion, below) in x and y and [-zh, zh]
  in z, zh = 4 x the largest bounding radius (a sphere's periodic image is 8 R away).  There is
  no fix enforce2d (it needs dimension 2): every template has `fflag on on off` (the body's z
  force is never applied) and `tflag off off on` (nor its x and y torques), and every body starts
  at z = 0 (within 1e-15 m), vz = 0, with its principal axes x, y, z (below), so it stays in the
  plane exactly (angular momentum along z, the quaternion of the form (w, 0, 0, z)).
  Shape.  validation/translators/clumps.py: clump(corners, N) gives N maximal inscribed discs on
  the polygon's medial axis (inside the polygon, touching its edges; union area 0.987 of the
  polygon's at N = 12, outline within 0.03 r); each is a sphere `x y 0 r` of the template, in the
  body frame (angle 0, the polygon's centroid at the origin).  A disc particle is a body of two
  spheres (a template needs at least 2): its own at its centre and one of 0.001 r inside it, which
  touches nothing the first does not already overlap by 0.999 r.  N must be >= 2.
  Mass and inertia.  Each template gives the body explicitly: `mass m inertia_tensor I/2 0 0 I/2 0
  I use_density`, m and I the model's (the Monte-Carlo values LIGGGHTS would compute from the
  union of spheres are another mass and inertia, and their off-diagonal noise tilts the principal
  axes, which leaks the z spin into x and y).  I/2, I/2 are a planar body's (Ixx + Iyy = Izz);
  tflag keeps them from acting, and they keep the tensor diagonal, so that its principal axes are
  x, y, z exactly (LIGGGHTS's Jacobi returns at once for a diagonal tensor) and the principal
  moments I/2, I/2, I.  With use_density LIGGGHTS skips its Monte-Carlo centre of mass and takes
  the template's coordinates as offsets from the centre of mass (src/fix_template_multisphere.cpp,
  post_create), so the body's centre is the polygon's centroid; density = m / (pi r^2), the disc
  deck's, only sets the volume LIGGGHTS books (no part in the dynamics: CAddRhoFluid is 0).
  Gravity: fix gravity skips the atoms of a body and fix multisphere adds masstotal g at its
  centre of mass (src/fix_gravity.cpp, src/fix_multisphere.cpp): the body gets m g, no torque.
  Insertion.  Each particle gets its own template (types 1..k within a step, consecutive as
  LIGGGHTS requires), a particledistribution/discrete of that template alone and a fix insert/pack
  `insert_every once start S overlapcheck no particles_in_region 1` into a block region around
  the model's x, y, 0 that is 1e-15 m wide (8 ulp if that is more; `volume_limit 1e-300`:
  LIGGGHTS measures the region by Monte Carlo and refuses a volume below 1e-10 by default), so
  that the centre of mass lands within 1e-15 m of the model's; `vel constant vx vy 0`, `omega
  constant 0 0 omega` (the body's angular momentum is I omega) and `orientation constant` the
  quaternion (cos(a/2), 0, 0, sin(a/2)) of the model angle a (LIGGGHTS turns the template's axes
  and offsets by q v q*, i.e. by +a about z, as the model turns its corners).  fix insert inserts
  in the pre_exchange of step S, after that step's position update and before its forces and
  final half kick, as polydem inserts (Simulation::step: predict, sources, forces, correct; a
  particle of model step s is poured in the s-th step, engine/export/model_export.cpp), so a
  particle of step s >= 1 gets S = s and its given state.  `start` must lie after the current
  step, so nothing can be inserted before the first step: a particle of step 0 is inserted in
  step 1 with the state that step's free flight gives it (x + v dt + g dt^2/2, v + g dt/2 before
  the half kick, angle + omega dt), exactly where it would be had it existed at step 0, if it
  touches nothing in step 1; the trajectory's step-0 row of such a particle is its given state.
  The run is cut at every insertion step S (run up to S, the insertion in its last step, then the
  step's fixes unfixed and regions deleted: templates never pile up, and LIGGGHTS's check of the
  template types is cubic in their number); as in the disc deck, each new run's setup recomputes
  the forces once (contact histories survive).  fix insert's `set_property` does nothing for
  multi-sphere particles (ParticleToInsertMultisphere::insert sets no property), so the model id
  is not stored: LIGGGHTS numbers the bodies 1, 2, ... in the order they are inserted, never
  reusing a number (Multisphere::id_extend_body_extend), and clumps.json lists the model id of
  each; read_results checks the numbering (every sphere's mass is its body's model mass).
  Contacts.  A pair of spheres of two bodies, and a sphere on a wall, is one hooke/stiffness
  contact.  m_eff is made of the bodies' masses: fix insert gives every sphere of a body rmass =
  the body's mass (src/particleToInsert_multisphere.cpp), pair gran takes m_eff = m_i m_j/(m_i +
  m_j) from rmass (its rigid-body mass lookup finds fix rigid only, which fix multisphere is not)
  and fix wall/gran m_eff = rmass; so c_n = gamma_n m_eff with the model's masses, as in the disc
  deck.  fix multisphere excludes the pairs of one body from the neighbour lists (its doc): no
  contact inside a body.  A sphere's contact forces and torques are summed onto its body (the
  force at the sphere's centre, its moment about the centre of mass, plus the sphere's torque).
  neighbor skin: half the largest sphere radius.
  Deletion.  fix multisphere removes a whole body when one of its spheres is lost, and LIGGGHTS
  loses a sphere whose centre is out of the box (checked when it rebuilds its neighbour lists).
  The box is the domain grown by `reach`, the largest distance of a sphere's centre from its
  body's centre of mass: a body is never deleted while its centre of mass is in the domain, and is
  deleted by the time that centre is 2 reach out (polydem deletes it when the centre leaves).
  Time integration.  fix multisphere: velocity Verlet for the centre of mass (half kick, drift,
  half kick), half kicks of the angular momentum and a Richardson quaternion step for the
  orientation (as LAMMPS's fix rigid), dt the model's, exactly model["steps"] steps.
  What differs from polydem's polygons.  (1) The outline is a union of spheres inside the polygon:
  corners cut (outline within 0.03 r at N = 12), edges wavy between the tangent points.  (2) The
  contact law is on spheres: an edge resting flat on the floor or on another edge touches through
  several spheres (the 20-heptagon pour at rest: 47 to 63 sphere-floor contacts for 20 clumps),
  i.e. several springs and dashpots in parallel (k spheres: k kn and k gamma_n m_eff, a stiffer,
  more damped contact whose restitution is not that of one contact), each with its own Coulomb
  cap; a corner meets through one sphere; polydem's overlap-area law is not reproduced, only the
  disc suite's Hooke law; the restitution of clump contacts is not calibrated against polydem.
  (3) Rolling: a clump rolls over its spheres' rims, not over corners.  (4) The contact lever arm
  on each sphere is LIGGGHTS's r - delta/2, and its tangential damping acts only while a contact
  sticks (the disc deck's docstring).  (5) The orientation by the Richardson quaternion step, not
  polydem's velocity Verlet on the angle.  (6) A particle of step 0 enters in step 1, at its
  free-flight state.  (7) Deletion as above (late by up to 2 reach of travel); the walls are
  infinite planes (tilted ones strips to the domain's edge), as in the disc deck.  (8) Serial
  only: LIGGGHTS-PUBLIC's own multisphere example (examples/LIGGGHTS/Tutorials_public/
  multisphere_stone_restitution/in.multisphere) says "PUBLIC version only supports serial
  execution", so write_deck refuses processes > 1.  (9) No rolling friction (refused).
  Output.  compute multisphere (properties id_multisphere, xcm, vcm, omega, masstotal, inertia,
  ez_space: LIGGGHTS's own body state) in a local dump every sample_every steps and at the last
  step, and a custom dump of every sphere at the last step (body id, position, z, vz, radius, mass,
  the floor's stored force).  read_results writes one row per body (its centre of mass, velocity
  and z spin), final.csv's radius the model's equal-area radius, and floor.csv one row per sphere
  touching the floor ((x - p).n < radius at the end; x its centre projected onto the floor, fn the
  floor's force on it along the normal, the disc deck's reading).  LIGGGHTS warns "ntry is very
  low" (the template's Monte Carlo then only weighs the spheres' volumes for CFD coupling) and
  "Energy calculated for multisphere particles is currently not correct" (no energy is used).
"""
from __future__ import annotations

import json
import math
import pathlib

from .liggghts import DECK, MODEL_COPY, _g, _read_dump, _safe, _wall_kind, _write_stl

META = "clumps.json"                 # read_results dispatches on it
BODY_TRAJ = "bodies_traj.dump"
BODY_FINAL, ATOMS_FINAL = "bodies_final.dump", "atoms_final.dump"
# seeds (primes above 10000) of each template, distribution and insertion; LIGGGHTS wants the
# three of one insertion different
_SEEDS = (15485863, 15485867, 32452843)
_WIDTH = 1e-15                       # m, the insertion region's width (at least 8 ulp of the coordinate)
_INNER = 1e-3                        # a disc's second sphere, as a fraction of its radius
# compute multisphere properties dumped per body, and their columns
_BODY = (("b_id", "id_multisphere", 1), ("b_x", "xcm", 3), ("b_v", "vcm", 3), ("b_w", "omega", 3),
         ("b_m", "masstotal", 1), ("b_i", "inertia", 3), ("b_ez", "ez_space", 3))


def _body_columns() -> list[str]:
    return [f"c_{c}" if n == 1 else f"c_{c}[{k}]" for c, _, n in _BODY for k in range(1, n + 1)]


def _spheres(p: dict, spheres: int) -> list[tuple[float, float, float]]:
    """(x, y, r) of the body's spheres in the body frame, the centre of mass at the origin."""
    from . import clumps             # numpy: not needed for the disc decks, which import this module
    if p["shape"] == "polygon":
        C, R = clumps.clump(p["corners"], spheres)
        return [(float(c[0]), float(c[1]), float(r)) for c, r in zip(C, R)]
    r = float(p["radius"])
    return [(0.0, 0.0, r), (0.0, 0.0, _INNER * r)]


def _entry(p: dict, dt: float, gravity) -> tuple[int, dict]:
    """(insertion step, state) of a particle: as given from step 1 on; a step-0 particle one
    free-flight step on, inserted in step 1 (see the docstring)."""
    s = int(p.get("step", 0))
    st = {k: float(p.get(k, 0.0)) for k in ("x", "y", "vx", "vy", "omega", "angle")}
    if s >= 1:
        return s, st
    gx, gy = gravity
    st["x"] += st["vx"] * dt + 0.5 * gx * dt * dt
    st["y"] += st["vy"] * dt + 0.5 * gy * dt * dt
    st["vx"] += 0.5 * gx * dt
    st["vy"] += 0.5 * gy * dt
    st["angle"] += st["omega"] * dt
    return 1, st


def _insertion(a, k: int, p: dict, balls, st: dict, step: int) -> list[str]:
    """The template, distribution, region and insert fix of one particle (template type k);
    returns the ids to unfix after its insertion."""
    m, inertia, r = float(p["mass"]), float(p["inertia"]), float(p["radius"])
    coords = " ".join(f"{_g(x)} {_g(y)} 0.0 {_g(rs)}" for x, y, rs in balls)
    t, d, g, i = f"ct{k}", f"cd{k}", f"cr{k}", f"ci{k}"
    a(f"fix {t} all particletemplate/multisphere {_SEEDS[0]} atom_type 1 density constant "
      f"{_g(m / (math.pi * r * r))} nspheres {len(balls)} ntry 1000 spheres {coords} type {k} "
      f"mass {_g(m)} inertia_tensor {_g(inertia / 2)} 0.0 0.0 {_g(inertia / 2)} 0.0 {_g(inertia)} "
      "use_density fflag on on off tflag off off on")
    a(f"fix {d} all particledistribution/discrete {_SEEDS[1]} 1 {t} 1.0")
    centre = (st["x"], st["y"], 0.0)
    half = [0.5 * max(_WIDTH, 8 * math.ulp(c)) for c in centre]
    a(f"region {g} block " + " ".join(f"{_g(c - w)} {_g(c + w)}" for c, w in zip(centre, half))
      + " units box volume_limit 1e-300")
    h = 0.5 * st["angle"]
    a(f"fix {i} all insert/pack seed {_SEEDS[2]} distributiontemplate {d} verbose no "
      f"insert_every once start {step} overlapcheck no all_in no "
      f"vel constant {_g(st['vx'])} {_g(st['vy'])} 0.0 omega constant 0.0 0.0 {_g(st['omega'])} "
      f"orientation constant {_g(math.cos(h))} 0.0 0.0 {_g(math.sin(h))} "
      f"region {g} particles_in_region 1 ntry_mc 1000")
    return [i, d, t]


def write_clump_deck(model: dict, directory: pathlib.Path, processes: int, rolling_friction: float,
                     spheres: int) -> list[str]:
    if int(spheres) < 2:
        raise ValueError("liggghts translator (clump): spheres must be >= 2 (a multi-sphere "
                         "template needs 2)")
    if int(processes) != 1:
        raise ValueError("liggghts translator (clump): LIGGGHTS-PUBLIC runs multisphere serially; "
                         "use processes=1")
    if rolling_friction > 0:
        raise ValueError("liggghts translator (clump): no rolling friction for clumps")
    c = model["contact"]
    if c.get("model", "hooke") != "hooke":
        raise NotImplementedError(f"contact model {c.get('model')!r}")
    dom, parts = model["domain"], model["particles"]
    steps, dt = int(model["steps"]), float(model["timestep"])
    gravity = [float(v) for v in model.get("gravity", [0.0, 0.0])]
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)
    tdamp = bool(c.get("tangential_damping", False))

    todo = [p for p in parts if int(p.get("step", 0)) <= steps]
    balls = {int(p["id"]): _spheres(p, int(spheres)) for p in todo}
    every = [b for bb in balls.values() for b in bb] or [(0.0, 0.0, 0.01)]
    rsph = max(b[2] for b in every)
    reach = max(math.hypot(b[0], b[1]) for b in every)
    zh = 4.0 * max([float(p.get("bounding_radius", p["radius"])) for p in todo] or [rsph])
    skin = 0.5 * rsph

    L = []
    a = L.append
    a(f"# written by validation/translators/liggghts.py (polygons=clump, spheres={int(spheres)}) "
      f"from {model.get('case', '?')}")
    a("units si")
    a("atom_style sphere")
    a("atom_modify map array sort 0 0.0")
    a("boundary f f p")
    a("newton off")
    a("communicate single vel yes")
    a(f"region box block {_g(dom['xlo'] - reach)} {_g(dom['xhi'] + reach)} "
      f"{_g(dom['ylo'] - reach)} {_g(dom['yhi'] + reach)} {_g(-zh)} {_g(zh)} units box")
    a("create_box 1 box")
    a(f"neighbor {_g(skin)} bin")
    a(f"neigh_modify delay 0 every 1 check yes binsize {_g(0.5 * (2.0 * rsph + skin))}")
    a("thermo_modify lost ignore norm no")
    a("thermo 100000000")
    values = {"kn": c["kn"], "kt": c["kt"], "gamman": c["gamma_n"],
              "gammat": c["gamma_n"] if tdamp else 0.0, "coefficientFriction": c["friction"]}
    for name, v in values.items():
        a(f"fix m_{name} all property/global {name} peratomtypepair 1 {_g(v)}")
    law = "model hooke/stiffness tangential history"
    opts = f"limitForce on absolute_damping off tangential_damping {'on' if tdamp else 'off'}"
    a(f"pair_style gran {law} {opts}")
    a("pair_coeff * *")
    a(f"timestep {_g(dt)}")

    # walls: primitive planes, or STL strips in one mesh wall fix; the floor stores its force
    walls = model.get("walls", [])
    floor = next((w for w in walls if w.get("name") == "floor"), None)
    floor_fix, meshes = None, []
    for w in walls:
        fid = "w_" + _safe(w.get("name", "wall"))
        kind = _wall_kind(w)
        if kind is None:
            stl = f"wall_{_safe(w.get('name', 'wall'))}.stl"
            _write_stl(directory / stl, w, dom, zh)
            a(f"fix mesh_{fid} all mesh/surface file {stl} type 1")
            meshes.append((f"mesh_{fid}", w is floor))
            continue
        floor_fix = fid if w is floor else floor_fix
        a(f"fix {fid} all wall/gran {law} primitive type 1 {kind[0]} {_g(kind[1])} "
          f"store_force {'yes' if w is floor else 'no'} {opts}")
    if meshes:
        if any(f for _, f in meshes) and len(meshes) > 1:
            raise NotImplementedError("a tilted floor must be the only tilted wall "
                                      "(LIGGGHTS allows one mesh wall fix)")
        floor_fix = "w_mesh" if meshes[0][1] else floor_fix
        a(f"fix w_mesh all wall/gran {law} mesh n_meshes {len(meshes)} meshes "
          f"{' '.join(m for m, _ in meshes)} store_force {'yes' if meshes[0][1] else 'no'} {opts}")
    # LIGGGHTS runs only if atom type 1 is in use; there are no atoms before the first insertion
    far = dom["xlo"] - 10.0 * (dom["xhi"] - dom["xlo"]) - 1.0
    a(f"fix w_anchor all wall/gran {law} primitive type 1 xplane {_g(far)} store_force no {opts}")
    if any(gravity):
        g = math.hypot(*gravity)
        a(f"fix grav all gravity {_g(g)} vector {_g(gravity[0] / g)} {_g(gravity[1] / g)} 0.0")
    a("fix ms all multisphere")

    # outputs: body states (local), each sphere's body and model id
    for cid, prop, _ in _BODY:
        a(f"compute {cid} all multisphere property {prop}")
    bcols = _body_columns()
    bfmt = " ".join(["%.17g"] * len(bcols))
    acols = "id_multisphere x y z vz radius mass"
    afmt = "%d " + " ".join(["%.17g"] * 6)
    if floor_fix:
        acols += f" f_force_{floor_fix}[1] f_force_{floor_fix}[2]"
        afmt += " %.17g %.17g"
    if sample > 0:
        a(f"dump traj all local {sample} {BODY_TRAJ} {' '.join(bcols)}")
        a(f'dump_modify traj format "{bfmt}"')
    a(f"dump fin all local {max(steps, 1)} {BODY_FINAL} {' '.join(bcols)}")
    a(f'dump_modify fin format "{bfmt}"')
    a(f"dump finatoms all custom {max(steps, 1)} {ATOMS_FINAL} {acols}")
    a(f'dump_modify finatoms sort id format "{afmt}"')

    # insertion: run up to each insertion step S, the particles inserted in its last step
    by_step: dict[int, list] = {}
    for p in todo:
        s, st = _entry(p, dt, gravity)
        by_step.setdefault(s, []).append((p, st))
    now, order = 0, []
    for s in sorted(by_step):
        if s > steps:
            break
        done = []
        for k, (p, st) in enumerate(by_step[s], 1):
            order.append(int(p["id"]))
            done += _insertion(a, k, p, balls[int(p["id"])], st, s)
        a(f"run {s - now}")
        now = s
        for fid in done:
            a(f"unfix {fid}")
        for k in range(1, len(by_step[s]) + 1):
            a(f"region cr{k} delete")
    if steps > now or now == 0:
        a(f"run {steps - now}")
    (directory / DECK).write_text("\n".join(L) + "\n")
    # LIGGGHTS numbers the bodies 1, 2, ... in the order they are inserted (the deck's), never
    # reusing a number (src/multisphere.cpp, id_extend_body_extend)
    meta = {"kind": "clump", "spheres": int(spheres), "floor_fix": floor_fix, "reach": reach,
            "body_columns": bcols, "model_id_of_body": order}
    (directory / META).write_text(json.dumps(meta, indent=1) + "\n")
    # screen output on stdout, unbuffered: an error's message is lost in MPI_Abort otherwise
    return ["stdbuf", "-o0", "liggghts", "-in", DECK, "-log", "log.liggghts"]


def read_clump_results(directory: pathlib.Path) -> None:
    """The common files of a clump run: one row per body (compute multisphere's centre of mass,
    velocity and z spin; body k is the k-th particle the deck inserts), one floor row per sphere
    touching the floor."""
    directory = pathlib.Path(directory)
    model = json.loads((directory / MODEL_COPY).read_text())
    meta = json.loads((directory / META).read_text())
    steps = int(model["steps"])
    parts = {int(p["id"]): p for p in model["particles"]}
    final = _read_dump(directory / BODY_FINAL)
    atoms = _read_dump(directory / ATOMS_FINAL)
    if steps not in final or steps not in atoms:
        raise RuntimeError(f"{directory}: no dump at the last step {steps} (see log.liggghts)")
    body_of = dict(enumerate(meta["model_id_of_body"], 1))          # body id -> model id
    # the numbering checked: every sphere left has its body's model mass (fix insert's rmass)
    for r in atoms[steps]:
        m = float(parts[body_of[int(r["id_multisphere"])]]["mass"])
        if abs(r["mass"] - m) > 1e-12 * m:
            raise RuntimeError(f"{directory}: body {int(r['id_multisphere'])}'s spheres weigh "
                               f"{r['mass']!r}, not the mass of particle {body_of[int(r['id_multisphere'])]}")
    frames = _read_dump(directory / BODY_TRAJ)
    frames[steps] = final[steps]

    def rows(step):
        """(model id, x, y, vx, vy, omega) of every body in the dump of that step, by id; at step
        0 the particles of step 0 as given (LIGGGHTS inserts them in step 1)."""
        got = [(body_of[int(r["c_b_id"])], r["c_b_x[1]"], r["c_b_x[2]"], r["c_b_v[1]"],
                r["c_b_v[2]"], r["c_b_w[3]"]) for r in frames[step]]
        if step == 0:
            got += [(pid, *(float(p.get(k, 0.0)) for k in ("x", "y", "vx", "vy", "omega")))
                    for pid, p in parts.items() if int(p.get("step", 0)) == 0]
        return sorted(got)

    out = directory / "out"
    out.mkdir(exist_ok=True)
    with open(out / "trajectory.csv", "w") as f:
        f.write("step,id,x,y,vx,vy,omega\n")
        for s in sorted(frames):
            for pid, *v in rows(s):
                f.write(f"{s},{pid}," + ",".join(repr(x) for x in v) + "\n")
    with open(out / "final.csv", "w") as f:
        f.write("id,x,y,radius,vx,vy\n")
        for pid, x, y, vx, vy, _ in rows(steps):
            f.write(f"{pid},{x!r},{y!r},{float(parts[pid]['radius'])!r},{vx!r},{vy!r}\n")
    floor = next((w for w in model.get("walls", []) if w.get("name") == "floor"), None)
    fix, contacts = meta["floor_fix"], []
    if floor is not None and fix:
        (px, py), (nx, ny) = floor["point"], floor["normal"]
        n = math.hypot(nx, ny)
        nx, ny = nx / n, ny / n
        for r in atoms[steps]:
            d = (r["x"] - px) * nx + (r["y"] - py) * ny
            if d < r["radius"]:
                contacts.append((r["x"] - d * nx, r[f"f_force_{fix}[1]"] * nx + r[f"f_force_{fix}[2]"] * ny))
    with open(out / "floor.csv", "w") as f:
        f.write("x,fn\n")
        for x, fn in sorted(contacts):
            f.write(f"{x!r},{fn!r}\n")
