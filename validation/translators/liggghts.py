"""polydem model -> LIGGGHTS 3.8.0 (Debian 12 `liggghts`) translator.

write_deck(model, directory, processes, rolling_friction) writes `in.liggghts` (plus
`model.json`, a copy of the model that read_results needs, and `wall_<name>.stl` for tilted
walls) and returns the argv; read_results(directory) turns the run's dumps into out/*.csv.

Mapping, item by item
---------------------
Units. `units si`, `dimension 2`, atom_style sphere. The model's per-unit-depth numbers
(kg/m, N/m, N/m per m) are given to LIGGGHTS as plain masses, forces and stiffnesses; the
equations of motion of a quasi-2D system are the same, so nothing is rescaled.

Mass and inertia. Each particle gets `set ... diameter 2r density m/(pi r^2) mass m`. In 2D
LIGGGHTS's `set diameter` recomputes the mass as pi r^2 * density (an area, not a volume), so
the mass is written last and is exactly the model's. `fix nve/sphere` uses I = 0.5 m r^2 when
`dimension 2` (LIGGGHTS src/fix_nve_sphere.cpp; 0.4 only in 3D), i.e. the disc inertia.
Polygons are run as discs of the model's equal-area `radius` with the model's mass and
I = m r^2/2; the model's own polygon inertia is not used (the sphere approximation).

Normal force. `pair_style gran model hooke/stiffness` with `absolute_damping off`:
F_n = kn*delta + gamman*m_eff*v_approach, with gamman = model gamma_n (LIGGGHTS multiplies
its per-mass gamman by m_eff itself, src/normal_model_hooke_stiffness.h), so c_n = gamma_n*m_eff
exactly as in the model; m_eff = m_i m_j/(m_i+m_j) between particles, m_i on a wall
(fix wall/gran sets meff = rmass). `limitForce on` clips F_n < 0 to 0 (no attractive dashpot).
kn, kt are `fix property/global ... peratomtypepair`, with units si (nktv2p = 1) they are taken
as given.

Tangential force. `tangential history`: shear += v_t dt, the shear vector is projected back
onto the current tangent plane every step (projection, not a rotation: its length can shrink
slightly when the normal turns), F_t = -kt*shear, and when |F_t| > mu*F_n the force is scaled to
the cap and the spring reset to F_t/kt (Cundall-Strack with cut-back). `tangential_damping off`
plus gammat = 0: no tangential dashpot. mu = `coefficientFriction`. Walls use the same law and
the same kt, gamma_n, mu (fix wall/gran takes the same model keywords).
If the model asks for tangential_damping = true, `tangential_damping on` with gammat = gamma_n
is used (LIGGGHTS then damps v_t with gamma_n*m_eff, i.e. c_t = c_n, but only while sticking).

Rolling resistance. None by default. rolling_friction > 0 switches on LIGGGHTS's
`rolling_friction cdt` (constant directional torque: |M_r| = mu_r * F_n * r_eff, opposing the
relative rotation, no spring) with coefficientRollingFriction = rolling_friction. This is
LIGGGHTS's law, not necessarily polydem's; it is not validated here.

Walls. A wall whose normal is along +-x or +-y is a `fix wall/gran ... primitive type 1
xplane|yplane c` (one fix per wall, so each wall's force can be read). Primitive planes are
infinite and act on both sides; the model's `extent` is ignored (the domain deletes particles
that would go past a slab's end). A tilted wall becomes an STL strip along its line, clipped
to the domain (LIGGGHTS drops mesh elements outside the box) and spanning z, in one `fix mesh/surface` per wall and a single
`fix wall/gran ... mesh` for all of them (LIGGGHTS allows only one mesh wall fix); if the
floor is tilted it must be the only tilted wall (its force would otherwise be mixed with the
others') and write_deck raises NotImplementedError otherwise.

Floor force (floor.csv). The floor fix has `store_force yes`: LIGGGHTS stores, per particle,
the force the wall exerted on it at the last force evaluation (its own contact force, normal +
tangential). fn = that force . wall normal (= the normal force the floor receives, pressing down
positive). A particle is listed when its disc overlaps the floor line at the end
((x - p).n < r); x is the centre projected onto the floor line.

Insertion. The model's convention is "exists, with the given state, after `step` steps". The
deck runs the steps in segments: `run` up to the next insertion step, then for each particle
`create_atoms 2 single x y 0` followed by `set type 2 ... type 1` (type 2 exists only for that
one line, so exactly the new atom is selected; both types have the same material). Splitting
the run barely changes the dynamics: the contact history (pair and wall shear springs) lives in
per-atom and per-contact stores that persist between runs, and the force pass of each run's
setup does not advance the springs. The one change: that setup recomputes the forces, and the
dashpot then sees the full-step velocity v(n) instead of the half-step v(n-1/2) it saw at the end
of the previous segment, for one half-kick (measured: a head-on pair cut mid-contact exits with
a velocity differing by 1.3e-7 relative; a rolling disc on the floor cut twice: bit-identical).
Before the first insertion there are no atoms, and LIGGGHTS refuses to run unless atom type 1 is
in use, so a type-1 plane (`w_anchor`) is put far outside the box, where nothing touches it. LIGGGHTS chooses the atom ID itself (max existing ID + 1), which differs from the
model id once a particle has been lost, so the model id is kept in a per-atom property
(`fix property/atom modelid`) and dumped. A dump written at an insertion step is written
before that step's particles are created; read_results adds them with their given state.

Deletion. The box is the model's domain with non-periodic `f` boundaries in x and y and
`thermo_modify lost ignore`: LIGGGHTS drops an atom whose centre is outside the box. This is
checked only when it rebuilds its neighbour lists (whenever some particle has moved half the
skin, skin = 0.5 * smallest radius), so a particle can live on outside the domain for a few
steps before it is dropped (polydem drops it at once); it is out of the domain, so it rarely
matters.

Time integration. Velocity Verlet (`fix nve/sphere`, run_style verlet), fixed dt = model
timestep, exactly model["steps"] steps. `fix enforce2d` zeroes z forces/velocities and the x, y
torques. Gravity: `fix gravity` with the model's vector.

Output: dumps with "%.17g" for every column (the default "%g" has 6 digits; the model-id
column is a double, "%d" would print garbage). Screen output goes to screen.liggghts, not
"none": the STL reader prints to the screen without checking it (NULL -> segfault).

Parallel runs: `mpirun -np 2 liggghts` (with --allow-run-as-root when run as root),
`processors * * 1`, `communicate single vel yes` (ghost velocities are needed by the dashpot).

Remaining differences from polydem's law
- Contact lever arm for torque and rolling velocity: LIGGGHTS uses r - delta/2 (also on walls,
  where the true arm is r - delta); relative size delta/(2r), ~1e-3 or less here.
- Shear-spring update on a turning normal: projection onto the new tangent (see above).
- Primitive walls are infinite and two-sided; tilted walls are strips that end at the domain's edge.
- Late deletion (see Deletion).
- Polygon shapes are discs (by design of the comparison).
"""

from __future__ import annotations

import json
import math
import os
import pathlib

DECK = "in.liggghts"
TRAJ_DUMP = "traj.dump"
FINAL_DUMP = "final.dump"
MODEL_COPY = "model.json"


def _g(v: float) -> str:
    """A float written so that LIGGGHTS reads back the same double."""
    return repr(float(v))


def _wall_kind(wall: dict) -> tuple[str, float] | None:
    """('xplane'|'yplane', coordinate) for an axis-aligned wall, else None."""
    nx, ny = wall["normal"]
    n = math.hypot(nx, ny)
    nx, ny = nx / n, ny / n
    if abs(abs(nx) - 1.0) < 1e-12 and abs(ny) < 1e-12:
        return "xplane", float(wall["point"][0])
    if abs(abs(ny) - 1.0) < 1e-12 and abs(nx) < 1e-12:
        return "yplane", float(wall["point"][1])
    return None


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in name) or "wall"


def _write_stl(path: pathlib.Path, wall: dict, dom: dict, zh: float) -> None:
    """The wall's line clipped to the domain, cut into pieces about 2*zh long, each a
    rectangle of two triangles spanning z in [-zh, zh]. LIGGGHTS drops mesh elements whose
    centre lies outside the box, so the strip must stay inside it."""
    px, py = wall["point"]
    nx, ny = wall["normal"]
    n = math.hypot(nx, ny)
    nx, ny = nx / n, ny / n
    tx, ty = -ny, nx
    # the parameter range [s0, s1] of p + s t inside the box (slab clipping)
    s0, s1 = -math.inf, math.inf
    for p0, d, lo, hi in ((px, tx, dom["xlo"], dom["xhi"]), (py, ty, dom["ylo"], dom["yhi"])):
        if abs(d) < 1e-15:
            continue  # never happens for a tilted wall
        a_, b_ = (lo - p0) / d, (hi - p0) / d
        s0, s1 = max(s0, min(a_, b_)), min(s1, max(a_, b_))
    if not s1 > s0:
        raise ValueError(f"wall {wall.get('name')!r} does not cross the domain")
    pieces = max(1, math.ceil((s1 - s0) / (2.0 * zh)))
    lines = ["solid wall"]
    for k in range(pieces):
        sa = s0 + (s1 - s0) * k / pieces
        sb = s0 + (s1 - s0) * (k + 1) / pieces
        a = (px + sa * tx, py + sa * ty)
        b = (px + sb * tx, py + sb * ty)
        quad = [(a[0], a[1], -zh), (b[0], b[1], -zh), (b[0], b[1], zh), (a[0], a[1], zh)]
        for tri in ((quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])):
            lines.append(f"  facet normal {_g(nx)} {_g(ny)} 0.0")
            lines.append("    outer loop")
            for v in tri:
                lines.append(f"      vertex {_g(v[0])} {_g(v[1])} {_g(v[2])}")
            lines.append("    endloop")
            lines.append("  endfacet")
    lines.append("endsolid wall")
    path.write_text("\n".join(lines) + "\n")


def _create_lines(p: dict) -> list[str]:
    r = float(p["radius"])
    m = float(p["mass"])
    rho = m / (math.pi * r * r)
    # diameter first (it recomputes the mass from density), the exact mass last
    return [
        f"create_atoms 2 single {_g(p['x'])} {_g(p['y'])} 0.0 units box",
        f"set type 2 diameter {_g(2 * r)} density {_g(rho)} mass {_g(m)} "
        f"vx {_g(p.get('vx', 0.0))} vy {_g(p.get('vy', 0.0))} omegaz {_g(p.get('omega', 0.0))}",
        # `property/atom` must be the last keyword of its set line
        f"set type 2 property/atom modelid {int(p['id'])}",
        "set type 2 type 1",
    ]


def write_deck(model: dict, directory: pathlib.Path, processes: int = 1,
               rolling_friction: float = 0.0, polygons: str = "disc",
               spheres: int = 12) -> list[str]:
    """polygons: "disc" (a polygon runs as its equal-area disc, this module's docstring) or
    "clump" (a rigid body of `spheres` spheres, liggghts_clumps.py)."""
    directory = pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    (directory / MODEL_COPY).write_text(json.dumps(model))
    from .liggghts_clumps import META, write_clump_deck
    if polygons == "clump":
        return write_clump_deck(model, directory, processes, rolling_friction, int(spheres))
    if polygons != "disc":
        raise ValueError(f"liggghts translator: polygons={polygons!r}; use 'disc' or 'clump'")
    (directory / META).unlink(missing_ok=True)  # a clump deck's, written here before

    c = model["contact"]
    if c.get("model", "hooke") != "hooke":
        raise NotImplementedError(f"contact model {c.get('model')!r}")
    dom = model["domain"]
    parts = model["particles"]
    steps = int(model["steps"])
    dt = float(model["timestep"])
    gx, gy = (float(v) for v in model.get("gravity", [0.0, 0.0]))
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)
    rmax = max((float(p["radius"]) for p in parts), default=0.01)
    rmin = min((float(p["radius"]) for p in parts), default=0.01)
    zh = 4.0 * rmax  # z extent of the (periodic, 2D) box; only matters for mesh strips
    skin = 0.5 * rmin
    tdamp = bool(c.get("tangential_damping", False))

    L = []
    a = L.append
    a("# written by validation/translators/liggghts.py from " + str(model.get("case", "?")))
    a("units si")
    a("dimension 2")
    a("atom_style sphere")
    a("atom_modify map array sort 0 0.0")  # no spatial re-sorting (its bin size fails with 0 atoms)
    a("boundary f f p")
    a("newton off")
    a("communicate single vel yes")
    if processes > 1:
        a("processors * * 1")
    a(f"region box block {_g(dom['xlo'])} {_g(dom['xhi'])} {_g(dom['ylo'])} {_g(dom['yhi'])} "
      f"{_g(-zh)} {_g(zh)} units box")
    a("create_box 2 box")  # type 1: particles, type 2: a particle being created
    a(f"neighbor {_g(skin)} bin")
    # The bin size LIGGGHTS picks once there are particles (half the neighbour cutoff, a diameter
    # plus the skin), given from the start: before the first insertion its cutoff is the skin
    # alone, and a wide domain (64 000 discs in rows) then needs more bins than it allows ("Cannot
    # use neighbor bins - box size << cutoff").
    a(f"neigh_modify delay 0 every 1 check yes binsize {_g(0.5 * (2.0 * rmax + skin))}")
    a("thermo_modify lost ignore norm no")
    a("thermo 100000000")

    # material: the same numbers for every pair of types (walls are type 1)
    def pp(name, v):
        a(f"fix m_{name} all property/global {name} peratomtypepair 2 " + " ".join([_g(v)] * 4))
    pp("kn", c["kn"])
    pp("kt", c["kt"])
    pp("gamman", c["gamma_n"])
    pp("gammat", c["gamma_n"] if tdamp else 0.0)
    pp("coefficientFriction", c["friction"])
    rolling = ""
    if rolling_friction > 0:
        pp("coefficientRollingFriction", rolling_friction)
        rolling = " rolling_friction cdt"
    law = (f"model hooke/stiffness tangential history{rolling}")
    opts = (f"limitForce on absolute_damping off tangential_damping {'on' if tdamp else 'off'}")
    a(f"pair_style gran {law} {opts}")
    a("pair_coeff * *")
    a(f"timestep {_g(dt)}")

    # the model id, kept with the atom wherever LIGGGHTS moves it
    a("fix pid all property/atom modelid scalar no no no 0")

    # walls
    walls = model.get("walls", [])
    floor_fix = None
    tilted = [w for w in walls if _wall_kind(w) is None]
    if len(tilted) > 1 and any(w.get("name") == "floor" for w in tilted):
        raise NotImplementedError("a tilted floor must be the only tilted wall "
                                  "(LIGGGHTS allows one mesh wall fix)")
    for w in walls:
        kind = _wall_kind(w)
        if kind is None:
            continue
        fid = "w_" + _safe(w.get("name", "wall"))
        if w.get("name") == "floor":
            floor_fix = fid
        a(f"fix {fid} all wall/gran {law} primitive type 1 {kind[0]} {_g(kind[1])} "
          f"store_force {'yes' if w.get('name') == 'floor' else 'no'} {opts}")
    if tilted:
        names = []
        for w in tilted:
            mid = "mesh_" + _safe(w.get("name", "wall"))
            stl = f"wall_{_safe(w.get('name', 'wall'))}.stl"
            _write_stl(directory / stl, w, dom, zh)
            a(f"fix {mid} all mesh/surface file {stl} type 1")
            names.append(mid)
        fid = "w_mesh"
        has_floor = any(w.get("name") == "floor" for w in tilted)
        if has_floor:
            floor_fix = fid
        a(f"fix {fid} all wall/gran {law} mesh n_meshes {len(names)} meshes {' '.join(names)} "
          f"store_force {'yes' if has_floor else 'no'} {opts}")

    # LIGGGHTS stops a run unless the smallest atom type in use (atoms or walls) is 1; before
    # the first insertion there are no atoms, so a type-1 plane far outside the box keeps it happy
    far = dom["xlo"] - 10.0 * (dom["xhi"] - dom["xlo"]) - 1.0
    a(f"fix w_anchor all wall/gran {law} primitive type 1 xplane {_g(far)} store_force no {opts}")

    if gx or gy:
        g = math.hypot(gx, gy)
        a(f"fix grav all gravity {_g(g)} vector {_g(gx / g)} {_g(gy / g)} 0.0")
    a("fix integ all nve/sphere")
    a("fix e2d all enforce2d")  # last, so it cleans the forces of all fixes before it

    # the property/atom fix must have been through one setup before `set` may write it
    a("run 0")

    # dumps: full precision, the model id first
    cols = "f_pid x y vx vy omegaz radius"
    fmt = " ".join(["%.17g"] * 7)  # f_pid is a double column: "%d" would print garbage
    if floor_fix:
        cols += f" f_force_{floor_fix}[1] f_force_{floor_fix}[2]"
        fmt += " %.17g %.17g"
    if sample > 0:
        a(f"dump traj all custom {sample} {TRAJ_DUMP} {cols}")
        a(f'dump_modify traj sort id format "{fmt}"')
    a(f"dump fin all custom {max(steps, 1)} {FINAL_DUMP} {cols}")
    a(f'dump_modify fin sort id format "{fmt}"')

    # insertion schedule: run up to each insertion step, create, go on
    by_step: dict[int, list[dict]] = {}
    for p in parts:
        by_step.setdefault(int(p.get("step", 0)), []).append(p)
    now = 0
    for s in sorted(by_step):
        if s > steps:
            break
        if s > now:
            a(f"run {s - now}")
            now = s
        for p in by_step[s]:
            L.extend(_create_lines(p))
    if steps > now or now == 0:
        a(f"run {steps - now}")

    (directory / DECK).write_text("\n".join(L) + "\n")

    # screen output to a file, not "none": the STL reader prints to it unconditionally (NULL -> crash)
    exe = ["liggghts", "-in", DECK, "-log", "log.liggghts", "-screen", "screen.liggghts"]
    if processes > 1:
        mpi = ["mpirun"]
        if os.geteuid() == 0:
            mpi.append("--allow-run-as-root")
        return mpi + ["-np", str(int(processes))] + exe
    return exe


def _read_dump(path: pathlib.Path) -> dict[int, list[dict]]:
    """{timestep: [row dict]} of a LAMMPS-style text dump (last block wins per step)."""
    out: dict[int, list[dict]] = {}
    if not path.exists():
        return out
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            cols = lines[i + 8].split()[2:]
            rows = []
            for ln in lines[i + 9:i + 9 + n]:
                vals = ln.split()
                rows.append({k: float(v) for k, v in zip(cols, vals)})
            out[step] = rows
            i += 9 + n
        else:
            i += 1
    return out


def _inside(p: dict, dom: dict) -> bool:
    return dom["xlo"] <= p["x"] < dom["xhi"] and dom["ylo"] <= p["y"] < dom["yhi"]


def read_results(directory: pathlib.Path) -> None:
    directory = pathlib.Path(directory)
    from .liggghts_clumps import META, read_clump_results
    if (directory / META).exists():
        return read_clump_results(directory)
    model = json.loads((directory / MODEL_COPY).read_text())
    steps = int(model["steps"])
    dom = model["domain"]
    sample = int(model.get("output", {}).get("sample_every", 0) or 0)
    born = {}  # step -> particles created then (after that step's dump was written)
    for p in model["particles"]:
        born.setdefault(int(p.get("step", 0)), []).append(p)

    final = _read_dump(directory / FINAL_DUMP)
    if steps not in final:
        raise RuntimeError(f"{directory}: no dump at the last step {steps} (see log.liggghts)")
    frames = _read_dump(directory / TRAJ_DUMP) if sample > 0 else {}
    frames = {s: f for s, f in frames.items() if s % sample == 0} if sample > 0 else {}
    frames[steps] = final[steps]

    def state(step: int) -> dict[int, tuple]:
        rows = {int(r["f_pid"]): (r["x"], r["y"], r["vx"], r["vy"], r["omegaz"], r["radius"])
                for r in frames[step]}
        # particles created at this very step are not in the dump yet: their state is the given one
        for p in born.get(step, []):
            if int(p["id"]) not in rows and _inside(p, dom):
                rows[int(p["id"])] = (p["x"], p["y"], p.get("vx", 0.0), p.get("vy", 0.0),
                                      p.get("omega", 0.0), p["radius"])
        return rows

    out = directory / "out"
    out.mkdir(exist_ok=True)
    with open(out / "trajectory.csv", "w") as f:
        f.write("step,id,x,y,vx,vy,omega\n")
        for s in sorted(frames):
            st = state(s)
            for pid in sorted(st):
                x, y, vx, vy, om, _ = st[pid]
                f.write(f"{s},{pid},{x!r},{y!r},{vx!r},{vy!r},{om!r}\n")

    last = state(steps)
    with open(out / "final.csv", "w") as f:
        f.write("id,x,y,radius,vx,vy\n")
        for pid in sorted(last):
            x, y, vx, vy, _, r = last[pid]
            f.write(f"{pid},{x!r},{y!r},{r!r},{vx!r},{vy!r}\n")

    floor = next((w for w in model.get("walls", []) if w.get("name") == "floor"), None)
    with open(out / "floor.csv", "w") as f:
        f.write("x,fn\n")
        if floor is not None:
            px, py = floor["point"]
            nx, ny = floor["normal"]
            n = math.hypot(nx, ny)
            nx, ny = nx / n, ny / n
            for r in sorted(final[steps], key=lambda r: r["f_pid"]):
                keys = [k for k in r if k.startswith("f_force_")]
                if len(keys) != 2:
                    break
                d = (r["x"] - px) * nx + (r["y"] - py) * ny
                if d < r["radius"]:
                    fx, fy = r[keys[0]], r[keys[1]]
                    fn = fx * nx + fy * ny  # floor pushes the disc along n; it receives -that
                    f.write(f"{r['x'] - d * nx!r},{fn!r}\n")
