#!/usr/bin/python3
"""Calibrates the clumps' damping: which gamma_n (1/s) makes a multi-sphere clump's impact on the
floor dissipate like polydem's heptagon under the overlap-area law of heap_polygons.

The heap_polygons suite pours polydem's roundish heptagons (validation/cases/heap_polygons.case:
overlap_area, modulus 1e7, damping 0.3, friction 0.5) and the peers pour the same heptagons as
rigid clumps of N medial-axis discs (translators/clumps.py) under the Hooke law of
suite/heap_polygons.py's CLUMP_LAW (kn 5e5, kt 2/7 kn, no tangential dashpot, friction 0.5,
damping GAMMA). This script drops ONE heptagon on the floor, in polydem and as a LAMMPS clump
(translators/lammps_clumps.py's deck, unchanged), and measures the normal coefficient of
restitution of its centre of mass.

The particle. `source particle ... shape roundish corners 7 radius 0.005 seed 1` with the case's
density: the case's heptagon (its corner jitter), corners on a circle of 0.005 m, the middle of
the case's radii 0.004, 0.006. Its outline and mass properties come from `polydem export` of the
same one-particle case (the clump translator reads them from that model). Two impacts:
  * flat: the longest edge facing straight down (its outward normal along -y);
  * corner: the sharpest corner straight below the centroid (it is also the farthest corner).
The bounding circle starts CLEARANCE above the floor (the polygon's lowest point 0.05 mm above it
on a corner, 0.9 mm on the flat edge) with the vertical speed that gives the impact speed v exactly
at the polygon's lowest point (gravity on all the time, as in the heap). Speeds 0.3, 1 and 3 m/s
(the heap's spot is 0.4 m up and pours at vy -1.5 m/s: the first grains reach the floor at
sqrt(1.5^2 + 2 g 0.4) = 3.2 m/s, later ones a pile of height h at sqrt(1.5^2 + 2 g (0.4 - h)));
friction 0.5 and 0.

Measurement, from the centre of mass's velocity. LAMMPS and YADE: sampled every step; a step
is "in contact" when the velocity change over it is not free fall's (dvy != -g dt, or dvx,
domega != 0, beyond round-off). polydem: the steps with a floor force (probe wall_force every
step) and the particle table every POLYDEM_SAMPLE steps, carried to the contact's ends by free
fall, which velocity Verlet integrates exactly (on a run sampled every step both ways give the
same steps and e to 1e-15). v_in is vy just before the first contact step, v_out vy just after
the last (all contact intervals of the run are one impact: a clump or a polygon that rocks onto
another corner or edge touches again, and the rebound is measured after that); e = -v_out/v_in.
The duration counts the steps with a contact force (resolution one step, 2e-5 s); the tables
also list how many separate contacts there were, the spin and horizontal speed after the
impact, and the energy kept (translational and rotational kinetic energy out over in). The run
goes on AFTER steps past the first contact; a contact within the last QUIET_END steps is
marked (no rebound: e is then vy at the end over v_in, about 0).
LAMMPS's floor is fix wall/gran yplane, whose contact vector is the signed distance from the
plane: a disc whose overlap exceeds its radius (its centre below the floor) is pulled down
through it. The small corner discs of fine clumps do that at these speeds with kn 5e5 (the
corner disc of the 20-disc clump has r = 0.29 mm, of the 12-disc clump 0.66 mm); the deck logs
the largest overlap/radius of every step and such runs are marked, their e is not the law's.

LAMMPS: translators/lammps.py write_deck(model, polygons="clump", spheres=N), with the model's
sample_every = 1 (compute rigid/local every step) and, appended before its run, a per-step log of
the discs touching the floor (the floor fix's `contacts` flags summed) and of the largest disc
overlap over radius; the deck is otherwise the suite's.
For each N (8, 12, 20) a scan of gamma_n, then regula falsi on the flat impact at 1 m/s, friction
0.5, for the gamma_n whose e matches polydem's flat e; then at the rounded gamma_n: the corner, the
other speeds, friction 0, and grains of radius 0.004 and 0.006 (whose polydem e is measured too).
YADE (translators/yade.py, polygons="clump"): the control at the chosen gamma_n (same outline, same
law, another code), flat and corner at the three speeds, if `yade` is on PATH and --no-yade is not
given.

Rows of summary.json (each can fail): polydem's flat e against the clipped spring-dashpot formula
of docs/physics.md (within 0.02); the chosen gamma_n's flat e against polydem's, within TOLERANCE,
for every N, in LAMMPS and YADE; YADE's flat e against LAMMPS's (YADE_LAMMPS_TOLERANCE). The other numbers (the corner, the speeds, friction 0,
the other radii) are reported rows, not judged: a clump of discs is not polydem's polygon, and
what they show is how far one gamma_n carries.

Usage: validation/calibrate_clumps.py [--out DIR] [--no-yade]
(POLYDEM=path/to/polydem, default build/polydem; needs `lmp`). polydem and its engine library are
copied into a scratch directory and run from there (a rebuild rewrites build/ in place). Every run
is one particle, serial, well under a minute; the whole takes a few minutes.
"""
import argparse
import csv
import datetime
import glob
import json
import math
import os
import pathlib
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

VALIDATION = pathlib.Path(__file__).resolve().parent
REPO = VALIDATION.parent
sys.path.insert(0, str(VALIDATION))
from translators import lammps, yade  # noqa: E402
from suite import heap_polygons  # noqa: E402

CASE = VALIDATION / "cases" / "heap_polygons.case"
OUT = VALIDATION / "results" / "clump_calibration"

RADIUS = 0.005            # m: circle of the corners (the case's radii: 0.004, 0.006)
SHAPE_SEED = 1            # the roundish outline
OTHER_RADII = (0.004, 0.006)
CLEARANCE = 5e-5          # m: the bounding circle above the floor at the start (polydem's source
                          # refuses a particle whose bounding circle touches a wall)
SPEEDS = (0.3, 1.0, 3.0)  # m/s at the floor
SPEED = 1.0               # the calibration's
POLYDEM_SAMPLE = 100      # polydem's particle table every this many steps (the floor force every step)
AFTER = 1500              # steps run past the (expected) first contact
QUIET_END = 100           # a contact within the run's last steps: the impact was not over
SPHERES = (8, 12, 20)
MAIN_SPHERES = 12
GAMMA_SCAN = (0.0, 50.0, 100.0, 150.0, 200.0, 300.0, 500.0, 1000.0, 1500.0)
TOLERANCE = 0.05          # |e_clump - e_polydem|, flat, at the chosen gamma_n
YADE_LAMMPS_TOLERANCE = 0.02  # the same clump and law in two codes, flat at 1 m/s
E_TOL_SEARCH = 0.002      # regula falsi stops when e is this close to polydem's


# ---------------------------------------------------------------------------------------------
# the case's numbers

def case_numbers():
    """timestep, gravity, density, corners, the floor's force line and the box's thickness, from
    heap_polygons.case (variables substituted)."""
    text = CASE.read_text()
    var = {m.group(1): m.group(2) for m in re.finditer(r"(?m)^variable\s+(\w+)\s+(\S+)", text)}

    def sub(s):
        return re.sub(r"\$\{(\w+)\}", lambda m: var[m.group(1)], s)

    def line(word):
        m = re.search(rf"(?m)^{word}\s+(.*?)\s*(#.*)?$", text)
        if not m:
            raise SystemExit(f"calibrate_clumps: no '{word}' line in {CASE}")
        return sub(m.group(1))

    source = line("source")
    num = {k: re.search(rf"\b{k}\s+(\S+)", source) for k in ("density", "corners")}
    if not all(num.values()) or "shape roundish" not in source:
        raise SystemExit(f"calibrate_clumps: {CASE}'s source is not a roundish polygon source")
    gx, gy = (float(v) for v in line("gravity").split()[:2])
    force = "force " + line("force")
    mu = re.search(r"\bfriction\s+(\S+)", force)
    law = heap_polygons.CLUMP_LAW
    return {"dt": float(line("timestep")), "g": math.hypot(gx, gy), "density": float(num["density"].group(1)),
            "corners": int(num["corners"].group(1)), "force": force, "friction": float(mu.group(1)),
            "clump_law": law,
            "narrowphase": "narrowphase " + line("narrowphase"), "integrator": "integrator " + line("integrator")}


def with_friction(force_line, mu):
    return re.sub(r"\bfriction\s+\S+", f"friction {mu!r}", force_line)


def case_text(nums, force, radius, angle, y, vy, steps, every=1):
    return "\n".join([
        "# calibrate_clumps.py: one heptagon dropped on the floor",
        f"timestep {nums['dt']!r}",
        f"gravity 0 {-nums['g']!r}",
        "boundary box xlo -0.1 xhi 0.1 ylo 0 yhi 0.2 thickness 0.02 side_walls no",
        f"source particle x 0 y {y!r} angle {angle!r} vy {vy!r} radius {radius!r} shape roundish "
        f"corners {nums['corners']} density {nums['density']!r} seed {SHAPE_SEED}",
        "broadphase sweep_and_prune skin 0.0004",
        nums["narrowphase"],
        force,
        nums["integrator"],
        f"output particles_csv every {every}",
        "probe wall_force every 1",
        f"run {steps}",
        ""])


# ---------------------------------------------------------------------------------------------
# geometry: which edge, which corner, the angle that puts it down

def edges(C):
    n = len(C)
    return [(C[k], C[(k + 1) % n]) for k in range(n)]


def pick(C):
    """(longest edge's index k: from corner k to k+1; sharpest corner's index)."""
    lengths = [math.dist(a, b) for a, b in edges(C)]
    n = len(C)

    def interior(k):
        a, p, q = C[k], C[k - 1], C[(k + 1) % n]
        u, v = (p[0] - a[0], p[1] - a[1]), (q[0] - a[0], q[1] - a[1])
        return math.acos((u[0] * v[0] + u[1] * v[1]) / (math.hypot(*u) * math.hypot(*v)))

    return max(range(n), key=lambda k: lengths[k]), min(range(n), key=interior), interior


def down_angle(C, impact, k):
    """The angle that turns the body frame so that edge k's outward normal (flat) or corner k's
    direction from the centroid (corner) points along -y."""
    if impact == "flat":
        (ax, ay), (bx, by) = edges(C)[k]
        phi = math.atan2(-(bx - ax), by - ay)     # outward normal (ey, -ex) of a CCW edge
    else:
        phi = math.atan2(C[k][1], C[k][0])
    return -math.pi / 2 - phi


def lowest(C, angle):
    ca, sa = math.cos(angle), math.sin(angle)
    return min(sa * x + ca * y for x, y in C)


def ccw(C):
    a2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(C, C[1:] + C[:1]))
    return C if a2 > 0 else C[::-1]


# ---------------------------------------------------------------------------------------------
# the measurement

def impact(rows, dt, g, m, inertia, leapfrog=False):
    """rows: [(step, vx, vy, omega)] every step. See the docstring."""
    rows = sorted(rows)
    tol_v = 1e-9 * max(1.0, max(abs(r[2]) for r in rows))
    hits = []
    for (s0, vx0, vy0, w0), (s1, vx1, vy1, w1) in zip(rows, rows[1:]):
        if s1 != s0 + 1:
            raise RuntimeError(f"trajectory not sampled every step ({s0} -> {s1})")
        if abs(vy1 - vy0 + g * dt) > tol_v or abs(vx1 - vx0) > tol_v or abs(w1 - w0) > 1e-6:
            hits.append(s1)
    if not hits:
        return None
    intervals, start = [], hits[0]
    for a, b in zip(hits, hits[1:] + [None]):
        if b != a + 1:
            intervals.append((start, a))
            start = b
    by = {r[0]: r for r in rows}
    first, last = hits[0], hits[-1]
    _, vxi, vyi, wi = by[first - 1]
    _, vxo, vyo, wo = by[last]
    # velocity Verlet: the transitions s-1 -> s with a contact force at s-1 or s: one more than
    # the steps with a force; leapfrog (YADE): one per force step
    extra = 0 if leapfrog else 1
    duration = sum(b - a + 1 - extra for a, b in intervals) * dt
    span = (last - first + 1 - extra) * dt
    ke_in = 0.5 * m * (vxi ** 2 + vyi ** 2) + 0.5 * inertia * wi ** 2
    ke_out = 0.5 * m * (vxo ** 2 + vyo ** 2) + 0.5 * inertia * wo ** 2
    return {"e": -vyo / vyi, "v_in": vyi, "v_out": vyo, "vx_out": vxo, "omega_out": wo,
            "energy_kept": ke_out / ke_in, "contacts": len(intervals), "duration": duration,
            "span": span, "first_step": first, "last_step": last,
            "ended": last <= rows[-1][0] - QUIET_END}


def impact_from_forces(forced, samples, steps, dt, g, m, inertia):
    """polydem: the same numbers as impact(), from the steps with a floor force (probe wall_force
    every step) and the particle's state sampled every POLYDEM_SAMPLE steps. In free flight
    velocity Verlet is exact: vy(s) = vy(s0) - g dt (s - s0), vx and omega constant; so v_in is
    the state at step first-1 and v_out at step last+1 (first, last: the first and last step with
    a force), each carried from the nearest free-flight sample. On a run sampled every step the
    velocity-jump detector of impact() gives the same steps (first, last + 1)."""
    if not forced:
        return None
    intervals, start = [], forced[0]
    for a, b in zip(forced, forced[1:] + [None]):
        if b != a + 1:
            intervals.append((start, a))
            start = b
    first, last = forced[0], forced[-1]
    before = max(s for s in samples if s <= first - 1)
    after = [s for s in samples if s >= last + 1]
    if not after:
        raise RuntimeError("no particle sample after the last contact: run longer")
    after = min(after)
    vxi, vyi, wi = samples[before]
    vyi -= g * dt * (first - 1 - before)
    vxo, vyo, wo = samples[after]
    vyo += g * dt * (after - (last + 1))
    ke_in = 0.5 * m * (vxi ** 2 + vyi ** 2) + 0.5 * inertia * wi ** 2
    ke_out = 0.5 * m * (vxo ** 2 + vyo ** 2) + 0.5 * inertia * wo ** 2
    return {"e": -vyo / vyi, "v_in": vyi, "v_out": vyo, "vx_out": vxo, "omega_out": wo,
            "energy_kept": ke_out / ke_in, "contacts": len(intervals),
            "duration": sum(b - a + 1 for a, b in intervals) * dt, "span": (last - first + 1) * dt,
            "first_step": first, "last_step": last + 1, "ended": last + 1 <= steps - QUIET_END}


# ---------------------------------------------------------------------------------------------
# the codes

class Runner:
    def __init__(self, scratch, polydem, nums, use_yade):
        self.scratch, self.nums, self.use_yade = scratch, nums, use_yade
        self.bin = scratch / "bin"
        self.bin.mkdir()
        # a private copy of polydem and its engine (a rebuild may rewrite build/ in place)
        shutil.copy2(polydem, self.bin / "polydem")
        lib = polydem.parent / "engine" / "libpolydem_engine.so"
        if lib.exists():
            shutil.copy2(lib, self.bin / lib.name)
        self.env = dict(os.environ, LD_LIBRARY_PATH=str(self.bin) + ":" + os.environ.get("LD_LIBRARY_PATH", ""))
        self.count = 0
        self.walls = {"polydem": 0.0, "lammps": 0.0, "yade": 0.0}
        self.runs = {"polydem": 0, "lammps": 0, "yade": 0}
        self.models = {}

    def _dir(self, tag):
        self.count += 1
        d = self.scratch / f"{self.count:03d}_{tag}"
        d.mkdir()
        return d

    def _call(self, code, argv, cwd, env=None):
        t = time.perf_counter()
        done = subprocess.run(argv, cwd=cwd, env=env or self.env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
        self.walls[code] += time.perf_counter() - t
        self.runs[code] += 1
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(map(str, argv))} in {cwd} failed ({done.returncode}):\n"
                               f"{done.stdout[-3000:]}")
        return done.stdout

    def placement(self, radius, impact_kind, speed):
        """(angle, y, vy, steps, model) of a drop: the model exported from the one-particle case
        (the clump's law; gamma_n and friction are set per run), cached."""
        key = (radius, impact_kind, speed)
        if key in self.models:
            return self.models[key]
        base = self.base(radius)
        C = base["corners"]
        k_edge, k_corner, _ = pick(C)
        angle = down_angle(C, impact_kind, k_edge if impact_kind == "flat" else k_corner)
        y = base["bounding_radius"] + CLEARANCE
        gap = y + lowest(C, angle)                     # the polygon's lowest point above the floor
        vy = -math.sqrt(speed ** 2 - 2 * self.nums["g"] * gap)
        steps = int(gap / speed / self.nums["dt"]) + AFTER
        model = self.export(radius, angle, y, vy, steps, f"model_{impact_kind}_r{radius}_v{speed}")
        self.models[key] = (angle, y, vy, steps, model)
        return self.models[key]

    def base(self, radius):
        key = ("base", radius)
        if key not in self.models:
            self.models[key] = self.export(radius, 0.0, 0.05, 0.0, 0, f"model_base_r{radius}")["particles"][0]
        return self.models[key]

    def export(self, radius, angle, y, vy, steps, tag):
        d = self._dir(tag)
        law = self.nums["clump_law"].format(gamma=0)
        (d / "drop.case").write_text(case_text(self.nums, law, radius, angle, y, vy, steps))
        self._call("polydem", [str(self.bin / "polydem"), "export", "--to", "json", "drop.case", "model"], d)
        model = json.loads((d / "model" / "model.json").read_text())
        p = model["particles"][0]
        p["corners"] = ccw(p["corners"])
        return model

    def polydem(self, radius, impact_kind, speed, mu):
        angle, y, vy, steps, model = self.placement(radius, impact_kind, speed)
        p = model["particles"][0]
        d = self._dir(f"polydem_{impact_kind}_r{radius}_v{speed}_mu{mu}")
        force = with_friction(self.nums["force"], mu)
        (d / "drop.case").write_text(case_text(self.nums, force, radius, angle, y, vy, steps,
                                               every=POLYDEM_SAMPLE))
        self._call("polydem", [str(self.bin / "polydem"), "run", "drop.case", "--threads", "1",
                               "--out", "out", "--quiet"], d)
        samples = {}
        for f in glob.glob(str(d / "out" / "particles_*.csv")):
            with open(f, newline="") as fh:
                r = next(csv.DictReader(fh))
            samples[int(re.search(r"_(\d+)\.csv$", f).group(1))] = (float(r["vx"]), float(r["vy"]),
                                                                     float(r["omega"]))
        with open(d / "out" / "wall_force.csv", newline="") as fh:
            forced = [int(r["step"]) for r in csv.DictReader(fh)
                      if any(float(r[k]) != 0.0 for k in ("fx", "fy", "torque"))]
        return impact_from_forces(forced, samples, steps, self.nums["dt"], self.nums["g"], p["mass"],
                                  p["inertia"])

    def clump_model(self, radius, impact_kind, speed, gamma, mu):
        angle, y, vy, steps, model = self.placement(radius, impact_kind, speed)
        m = json.loads(json.dumps(model))
        m["contact"]["gamma_n"] = float(gamma)
        m["contact"]["friction"] = float(mu)
        m["output"]["sample_every"] = 1
        m["domain"]["yhi"] = max(m["domain"]["yhi"], 0.2)     # room for the rebound
        return m

    def lammps(self, radius, impact_kind, speed, gamma, mu, spheres):
        m = self.clump_model(radius, impact_kind, speed, gamma, mu)
        p = m["particles"][0]
        d = self._dir(f"lammps{spheres}_{impact_kind}_r{radius}_v{speed}_g{gamma:g}_mu{mu}")
        argv = lammps.write_deck(m, d, 1, polygons="clump", spheres=spheres)
        deck = (d / "in.lammps").read_text().splitlines()
        fid = next(re.match(r"fix (\S+) contact wall/gran", ln).group(1) for ln in deck
                   if re.match(r"fix \S+ contact wall/gran", ln))
        at = max(i for i, ln in enumerate(deck) if ln.startswith("run "))
        floor = next(w for w in m["walls"] if w["name"] == "floor")
        if list(floor["normal"]) != [0, 1]:
            raise RuntimeError("calibrate_clumps: the floor is expected to face +y")
        yf = float(floor["point"][1])
        # per step: the discs touching the floor (the fix's contact flags) and the largest
        # overlap of a disc over its radius (> 1: the disc's centre is below the floor, where
        # the yplane wall's normal turns over and pulls it down)
        deck[at:at] = [f"compute ncalib contact reduce sum f_{fid}[1]",
                       "compute radcalib contact property/atom radius",
                       f"variable calov atom (c_radcalib-(y-({yf!r})))/c_radcalib",
                       "compute ovcalib contact reduce max v_calov",
                       "variable calstep equal step",
                       "variable calnc equal c_ncalib",
                       "variable calovm equal c_ovcalib",
                       'fix calprint all print 1 "${calstep} ${calnc} ${calovm}" file floor_count.txt screen no']
        (d / "in.lammps").write_text("\n".join(deck) + "\n")
        self._call("lammps", argv, d)
        lammps.read_results(d)
        with open(d / "out" / "trajectory.csv", newline="") as fh:
            rows = [(int(r["step"]), float(r["vx"]), float(r["vy"]), float(r["omega"]))
                    for r in csv.DictReader(fh)]
        res = impact(rows, m["timestep"], self.nums["g"], p["mass"], p["inertia"])
        table = [ln.split() for ln in (d / "floor_count.txt").read_text().splitlines()
                 if ln and not ln.startswith("#")]
        if res is not None:
            res["max_discs_on_floor"] = int(max((float(t[1]) for t in table), default=0))
            res["max_overlap_over_radius"] = max((float(t[2]) for t in table), default=0.0)
            res["centre_crossed_floor"] = res["max_overlap_over_radius"] > 1.0
        shutil.rmtree(d / "dump")
        return res

    def yade(self, radius, impact_kind, speed, gamma, mu, spheres):
        m = self.clump_model(radius, impact_kind, speed, gamma, mu)
        p = m["particles"][0]
        d = self._dir(f"yade{spheres}_{impact_kind}_r{radius}_v{speed}_g{gamma:g}_mu{mu}")
        argv = yade.write_deck(m, d, 1, polygons="clump", spheres=spheres)
        self._call("yade", argv, d, env=dict(os.environ, OMP_NUM_THREADS="1"))
        yade.read_results(d)
        with open(d / "out" / "trajectory.csv", newline="") as fh:
            rows = [(int(r["step"]), float(r["vx"]), float(r["vy"]), float(r["omega"]))
                    for r in csv.DictReader(fh)]
        # the final state is sampled twice at the last step in some versions: keep one per step
        rows = sorted({r[0]: r for r in rows}.values())
        return impact(rows, m["timestep"], self.nums["g"], p["mass"], p["inertia"], leapfrog=True)


# ---------------------------------------------------------------------------------------------
# the calibration

def predicted(nums, base, k_edge, gamma_law_kn):
    """What the documented laws say for the flat impact (docs/physics.md): polydem's face is a
    spring k = E s / L_c with zeta = damping/2 sqrt(s/L_c), L_c = 4 r_i (r_i: centroid to the
    face's middle, the overlap strip's centroid); n discs of kn and gamma_n m in parallel have
    zeta = gamma_n/2 sqrt(n m / kn), so matching zeta needs gamma_n = 2 zeta sqrt(kn / (n m))."""
    E = float(re.search(r"\bmodulus\s+(\S+)", nums["force"]).group(1))
    damping = float(re.search(r"\bdamping\s+(\S+)", nums["force"]).group(1))
    (ax, ay), (bx, by) = edges(base["corners"])[k_edge]
    s = math.dist((ax, ay), (bx, by))
    r_i = math.hypot((ax + bx) / 2, (ay + by) / 2)
    Lc = 4 * r_i
    zeta = damping / 2 * math.sqrt(s / Lc)
    e = math.exp(-zeta * (math.pi - 2 * math.asin(zeta)) / math.sqrt(1 - zeta ** 2))
    m = base["mass"]
    kn = gamma_law_kn
    return {"edge_length": s, "L_c": Lc, "k_face": E * s / Lc, "zeta": zeta, "e_clipped": e,
            "t_contact_undamped_half_period": math.pi * math.sqrt(m / (E * s / Lc)),
            "gamma_n_single_contact_of_k_face": 2 * zeta * math.sqrt(E * s / Lc / m),
            "gamma_n_for_n_discs": {n: 2 * zeta * math.sqrt(kn / (n * m)) for n in range(1, 9)}}


def search_gamma(f, target, scan):
    """gamma_n with f(gamma) = target, e decreasing in gamma: bracket from the scan [(gamma, e)],
    then regula falsi (Illinois). Returns (gamma, e, evaluations)."""
    scan = sorted(scan)
    evals = []
    lo = hi = None
    for (g0, e0), (g1, e1) in zip(scan, scan[1:]):
        if (e0 - target) * (e1 - target) <= 0:
            lo, hi = (g0, e0), (g1, e1)
            break
    if lo is None:
        return None, None, evals
    side = 0
    best = min((lo, hi), key=lambda t: abs(t[1] - target))
    for _ in range(12):
        if abs(best[1] - target) < E_TOL_SEARCH:
            break
        (g0, e0), (g1, e1) = lo, hi
        g = g1 - (e1 - target) * (g1 - g0) / (e1 - e0)
        e = f(g)
        evals.append((g, e))
        if abs(e - target) < abs(best[1] - target):
            best = (g, e)
        if (e - target) * (e0 - target) <= 0:
            hi = (g, e)
            if side == -1:
                lo = (g0, target + (e0 - target) / 2)
            side = -1
        else:
            lo = (g, e)
            if side == 1:
                hi = (g1, target + (e1 - target) / 2)
            side = 1
    return best[0], best[1], evals


def round_gamma(g):
    """To the nearest 5 1/s (e moves by about 0.006 per 5 1/s here)."""
    return float(5 * round(g / 5))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--no-yade", action="store_true")
    ap.add_argument("--keep", help="keep the runs in this directory (default: a scratch dir, removed)")
    args = ap.parse_args()
    polydem = pathlib.Path(os.environ.get("POLYDEM", REPO / "build" / "polydem")).resolve()
    if not polydem.exists():
        raise SystemExit(f"calibrate_clumps: no polydem at {polydem} (set POLYDEM)")
    if shutil.which("lmp") is None:
        raise SystemExit("calibrate_clumps: no lmp on PATH")
    use_yade = not args.no_yade and shutil.which("yade") is not None
    nums = case_numbers()
    t0 = time.perf_counter()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.keep:
        scratch = pathlib.Path(args.keep).resolve()
        shutil.rmtree(scratch, ignore_errors=True)
        scratch.mkdir(parents=True)
    else:
        scratch = pathlib.Path(tempfile.mkdtemp(prefix="clump_calibration_"))
    R = Runner(scratch, polydem, nums, use_yade)
    mu0 = nums["friction"]
    rows = []       # every measured impact: dict(code, spheres, impact, radius, speed, friction, gamma, ...)

    def log(*a):
        print(f"[{time.perf_counter() - t0:6.1f} s]", *a, flush=True)

    def add(code, spheres, kind, radius, speed, mu, gamma, res):
        rows.append({"code": code, "spheres": spheres, "impact": kind, "radius": radius, "speed": speed,
                     "friction": mu, "gamma_n": gamma, **(res or {"e": None})})
        e = res["e"] if res else None
        log(f"{code:8s} N={spheres!s:4s} {kind:6s} r={radius} v={speed} mu={mu} gamma={gamma!s:8s} "
            f"e={'none' if e is None else f'{e:.4f}'}")
        return res

    base = R.base(RADIUS)
    k_edge, k_corner, interior = pick(base["corners"])
    law_kn = float(re.search(r"\bkn\s+(\S+)", nums["clump_law"]).group(1))
    pred = predicted(nums, base, k_edge, law_kn)

    # 1. polydem
    pd = {}
    for kind in ("flat", "corner"):
        for speed in SPEEDS:
            pd[(kind, RADIUS, speed, mu0)] = add("polydem", None, kind, RADIUS, speed, mu0, None,
                                                 R.polydem(RADIUS, kind, speed, mu0))
        pd[(kind, RADIUS, SPEED, 0.0)] = add("polydem", None, kind, RADIUS, SPEED, 0.0, None,
                                             R.polydem(RADIUS, kind, SPEED, 0.0))
        for r in OTHER_RADII:
            pd[(kind, r, SPEED, mu0)] = add("polydem", None, kind, r, SPEED, mu0, None,
                                            R.polydem(r, kind, SPEED, mu0))
    target = pd[("flat", RADIUS, SPEED, mu0)]["e"]

    # 2. LAMMPS clumps: scan, search, checks at the chosen gamma_n
    chosen = {}
    for n in SPHERES:
        scan = {"flat": [], "corner": []}
        for g in GAMMA_SCAN:
            for kind in ("flat", "corner"):
                res = add("lammps", n, kind, RADIUS, SPEED, mu0, g, R.lammps(RADIUS, kind, SPEED, g, mu0, n))
                scan[kind].append((g, res["e"]))

        def f(g, n=n):
            return add("lammps", n, "flat", RADIUS, SPEED, mu0, g, R.lammps(RADIUS, "flat", SPEED, g, mu0, n))["e"]

        g_star, e_star, _ = search_gamma(f, target, scan["flat"])
        if g_star is None:
            chosen[n] = {"gamma_exact": None}
            continue
        g_r = round_gamma(g_star)
        chosen[n] = {"gamma_exact": g_star, "e_exact": e_star, "gamma": g_r}
        for kind in ("flat", "corner"):
            for speed in SPEEDS:
                chosen[n][(kind, RADIUS, speed, mu0)] = add("lammps", n, kind, RADIUS, speed, mu0, g_r,
                                                            R.lammps(RADIUS, kind, speed, g_r, mu0, n))
            chosen[n][(kind, RADIUS, SPEED, 0.0)] = add("lammps", n, kind, RADIUS, SPEED, 0.0, g_r,
                                                        R.lammps(RADIUS, kind, SPEED, g_r, 0.0, n))
            for r in OTHER_RADII:
                chosen[n][(kind, r, SPEED, mu0)] = add("lammps", n, kind, r, SPEED, mu0, g_r,
                                                       R.lammps(r, kind, SPEED, g_r, mu0, n))

    # 3. YADE: the control at the chosen gamma_n
    ya = {}
    if use_yade:
        for n in SPHERES:
            if chosen[n].get("gamma") is None:
                continue
            g_r = chosen[n]["gamma"]
            for kind in ("flat", "corner"):
                for speed in SPEEDS:
                    ya[(n, kind, speed)] = add("yade", n, kind, RADIUS, speed, mu0, g_r,
                                               R.yade(RADIUS, kind, speed, g_r, mu0, n))

    wall = time.perf_counter() - t0
    if not args.keep:
        shutil.rmtree(scratch, ignore_errors=True)
    write(out, nums, base, k_edge, k_corner, interior, pred, pd, chosen, ya, rows, target, wall, R, use_yade)
    return 0


# ---------------------------------------------------------------------------------------------
# summary.json and report.md

def write(out, nums, base, k_edge, k_corner, interior, pred, pd, chosen, ya, rows, target, wall, R, use_yade):
    mu0 = nums["friction"]
    results = []

    def row(case, code, metric, value, reference=None, tolerance=None, judged=False, **extra):
        ok = True
        if judged:
            ok = value is not None and reference is not None and abs(value - reference) <= tolerance
        results.append({"case": case, "code": code, "metric": metric, "value": value, "reference": reference,
                        "tolerance": tolerance, "pass": ok, **({} if judged else {"reported": True}), **extra})

    for (kind, r, v, mu), res in sorted(pd.items()):
        tag = f"{kind}_r{r}_v{v}_mu{mu}"
        row(tag, "polydem", "restitution", res and res["e"])
        row(tag, "polydem", "contact_duration_s", res and res["duration"])
    row(f"flat_r{RADIUS}_v{SPEED}_mu{mu0}", "polydem", "restitution_vs_documented_formula",
        pd[("flat", RADIUS, SPEED, mu0)]["e"], pred["e_clipped"], 0.02, judged=True,
        note="docs/physics.md: zeta = damping/2 sqrt(s/L_c), clipped spring-dashpot e; gravity and the "
             "face's small tilt make the difference")
    for n, c in chosen.items():
        if c.get("gamma") is None:
            row(f"flat_r{RADIUS}_v{SPEED}_mu{mu0}", f"lammps_clump{n}", "gamma_n_match", None, target,
                TOLERANCE, judged=True, error="no gamma_n of the scan brackets polydem's e")
            continue
        g = c["gamma"]
        row(f"spheres{n}", f"lammps_clump{n}", "gamma_n_chosen", g, note=f"exact match {c['gamma_exact']:.1f}")
        for key, res in c.items():
            if not isinstance(key, tuple):
                continue
            kind, r, v, mu = key
            tag = f"{kind}_r{r}_v{v}_mu{mu}_gamma{g:g}"
            ref = pd.get(key)
            judged = key == ("flat", RADIUS, SPEED, mu0)
            row(tag, f"lammps_clump{n}", "restitution", res and res["e"], ref and ref["e"],
                TOLERANCE if judged else None, judged=judged)
            row(tag, f"lammps_clump{n}", "contact_duration_s", res and res["duration"], ref and ref["duration"])
        for kind in ("flat", "corner"):
            for speed in SPEEDS:
                if not use_yade:
                    continue
                res = ya.get((n, kind, speed))
                ref = c.get((kind, RADIUS, speed, mu0))
                tag = f"{kind}_r{RADIUS}_v{speed}_mu{mu0}_gamma{g:g}"
                judged = kind == "flat" and speed == SPEED
                row(tag, f"yade_clump{n}", "restitution", res and res["e"], pd[(kind, RADIUS, speed, mu0)]["e"],
                    TOLERANCE if judged else None, judged=judged)
                row(tag, f"yade_clump{n}", "restitution_vs_lammps_clump", res and res["e"], ref and ref["e"],
                    YADE_LAMMPS_TOLERANCE if judged else None, judged=judged,
                    **({"lammps_disc_centre_crossed_floor": True} if ref and ref.get("centre_crossed_floor") else {}))

    summary = {
        "suite": "clump_calibration",
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {"cores": os.cpu_count(), "system": platform.platform()},
        "command": "validation/calibrate_clumps.py" + ("" if use_yade else " --no-yade"),
        "wall_seconds": wall,
        "runs": {k: {"count": R.runs[k], "wall_seconds": R.walls[k]} for k in R.runs},
        "passed": all(r["pass"] for r in results),
        "particle": {"shape": f"roundish corners {nums['corners']} radius {RADIUS} seed {SHAPE_SEED}",
                     "density": nums["density"], "mass": base["mass"], "inertia": base["inertia"],
                     "corners": base["corners"], "flat_edge": k_edge, "corner": k_corner,
                     "corner_interior_angle_deg": math.degrees(interior(k_corner))},
        "law": {"polydem": nums["force"], "clumps": nums["clump_law"]},
        "predicted_flat": {k: (v if not isinstance(v, dict) else {str(a): b for a, b in v.items()})
                           for k, v in pred.items()},
        "polydem_flat_e": target,
        "chosen_gamma_n": {str(n): c.get("gamma") for n, c in chosen.items()},
        "tolerance": TOLERANCE,
        "results": results,
        "impacts": rows,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    (out / "report.md").write_text(report(summary, nums, pd, chosen, ya, rows, pred, target))
    print(f"wrote {out / 'summary.json'} and {out / 'report.md'} ({wall:.0f} s)")


def fmt(v, f="{:.3f}"):
    return "-" if v is None else f.format(v)


def e_cell(res):
    """e, marked: * still on the floor at the end of the run (no rebound: the number is vy at the
    end over v_in); ! a LAMMPS disc's centre crossed the floor during the impact."""
    if res is None:
        return "-"
    mark = ("" if res.get("ended", True) else "*") + ("!" if res.get("centre_crossed_floor") else "")
    return f"{res['e']:.3f}{mark}"


def report(S, nums, pd, chosen, ya, rows, pred, target):
    mu0 = nums["friction"]
    P = S["particle"]
    L = ["# Clump calibration: the restitution of one heptagon on the floor", "",
         f"Written by `validation/calibrate_clumps.py` ({S['date']}, {S['wall_seconds']:.0f} s; runs: "
         + ", ".join(f"{k} {v['count']} in {v['wall_seconds']:.0f} s" for k, v in S["runs"].items()) + "). "
         "The method is in the script's docstring; every impact's numbers are in summary.json (`impacts`).", "",
         f"Particle: `{P['shape']}`, density {nums['density']:g} kg/m^2: mass {P['mass']:.6g} kg/m, inertia "
         f"{P['inertia']:.6g} kg m. Flat: its longest edge (corners {P['flat_edge']}-"
         f"{(P['flat_edge'] + 1) % nums['corners']}, {pred['edge_length'] * 1e3:.2f} mm) facing down; corner: its "
         f"sharpest corner ({P['corner_interior_angle_deg']:.0f} deg) straight below the centroid.",
         f"polydem: `{nums['force']}`. Clumps: `{nums['clump_law'].format(gamma='GAMMA')}` "
         "(LAMMPS fix rigid/small, translators/lammps_clumps.py; YADE clumps, translators/yade.py).", "",
         "e = -vy_out/vy_in of the centre of mass. duration: steps with a floor force. contacts: separate "
         "contact intervals. omega, vx: after the impact. kept: kinetic energy (with rotation) out/in. discs: "
         "most clump discs on the floor at once. Marks: `*` no rebound within the run (still on the floor, "
         "e is vy at the end over v_in); `!` a disc's overlap exceeded its radius in LAMMPS (its centre "
         "went below the floor, where LAMMPS's yplane wall pulls it down: that run's e is not the law's).", "",
         "## polydem (overlap_area)", "",
         "| impact | radius (m) | speed (m/s) | friction | e | duration (ms) | contacts | omega out (1/s) | vx out (m/s) | kept |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for (kind, r, v, mu), res in sorted(pd.items(), key=lambda t: (t[0][0] != "flat", t[0][1:])):
        L.append(f"| {kind} | {r} | {v} | {mu} | {e_cell(res)} | {res['duration'] * 1e3:.2f} | "
                 f"{res['contacts']} | {res['omega_out']:.2f} | {res['vx_out']:.4f} | {res['energy_kept']:.3f} |")
    L += ["", f"The documented law for a flat face (docs/physics.md): s = {pred['edge_length'] * 1e3:.3f} mm, "
          f"L_c = 4 r_i = {pred['L_c'] * 1e3:.3f} mm, k = E s/L_c = {pred['k_face']:.4g} N/m^2, "
          f"zeta = 0.3/2 sqrt(s/L_c) = {pred['zeta']:.4f}, clipped e = {pred['e_clipped']:.4f} "
          f"(measured {target:.4f}); undamped half period {pred['t_contact_undamped_half_period'] * 1e3:.3f} ms. "
          f"As one Hooke contact of that k, damping 0.3 is gamma_n = {pred['gamma_n_single_contact_of_k_face']:.0f} 1/s.",
          "The same zeta from n clump discs (kn, gamma_n m each) in parallel needs gamma_n = 2 zeta sqrt(kn/(n m)): "
          + ", ".join(f"n={n}: {g:.0f}" for n, g in pred["gamma_n_for_n_discs"].items()) + " 1/s.", "",
          f"## LAMMPS clumps: e against gamma_n (radius {RADIUS}, {SPEED} m/s, friction {mu0})", "",
          "| spheres | gamma_n (1/s) | impact | e | duration (ms) | contacts | discs | max overlap/r | omega out (1/s) | kept |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    scan = [r for r in rows if r["code"] == "lammps" and r["radius"] == RADIUS and r["speed"] == SPEED
            and r["friction"] == mu0 and r["e"] is not None]
    seen = set()
    for r in sorted(scan, key=lambda r: (r["spheres"], r["gamma_n"], r["impact"])):
        k = (r["spheres"], r["gamma_n"], r["impact"])
        if k in seen:
            continue
        seen.add(k)
        L.append(f"| {r['spheres']} | {r['gamma_n']:.1f} | {r['impact']} | {e_cell(r)} | {r['duration'] * 1e3:.2f} | "
                 f"{r['contacts']} | {r.get('max_discs_on_floor', '-')} | {r.get('max_overlap_over_radius', 0):.2f} | "
                 f"{r['omega_out']:.2f} | {r['energy_kept']:.3f} |")
    L += ["", f"polydem: flat e = {target:.3f}, corner e = {pd[('corner', RADIUS, SPEED, mu0)]['e']:.3f}.", "",
          "## The chosen gamma_n", "",
          f"The gamma_n whose flat e matches polydem's {target:.3f} (regula falsi, to {E_TOL_SEARCH}), rounded "
          "(to 5 1/s); every row below is a run at the rounded value. YADE: the same clump and law at the "
          "same gamma_n.", "",
          "| spheres | gamma_n | impact | radius | speed | friction | e LAMMPS | e YADE | e polydem | duration LAMMPS / polydem (ms) | discs |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for n, c in chosen.items():
        if c.get("gamma") is None:
            L.append(f"| {n} | no gamma_n of the scan brackets polydem's e | | | | | | | | | |")
            continue
        for key in sorted((k for k in c if isinstance(k, tuple)), key=lambda k: (k[0] != "flat", k[1:])):
            kind, r, v, mu = key
            res, ref = c[key], pd.get(key)
            y = ya.get((n, kind, v)) if (r, mu) == (RADIUS, mu0) else None
            L.append(f"| {n} | {c['gamma']:g} | {kind} | {r} | {v} | {mu} | {e_cell(res)} | {e_cell(y)} | "
                     f"{e_cell(ref)} | {res['duration'] * 1e3:.2f} / {ref['duration'] * 1e3:.2f} | "
                     f"{res.get('max_discs_on_floor', '-')} |")
    L += ["", "## Judged rows", "", "| case | code | metric | value | reference | tolerance | pass |",
          "|---|---|---|---|---|---|---|"]
    for r in S["results"]:
        if r.get("reported"):
            continue
        L.append(f"| {r['case']} | {r['code']} | {r['metric']} | {fmt(r['value'], '{:.4f}')} | "
                 f"{fmt(r['reference'], '{:.4f}')} | {r['tolerance']} | {'yes' if r['pass'] else 'NO'} |")
    L.append("")
    return "\n".join(L)


if __name__ == "__main__":
    sys.exit(main())
