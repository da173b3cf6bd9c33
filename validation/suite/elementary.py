"""Suite `elementary`: single contacts with exact answers, in every code.

  drop     a disc released at rest; the height of its first rebound, for two dampings
  head_on  a disc hits a smaller one at rest; both exit velocities
  roll     a disc set sliding without spin; the slip time v0/(3 mu g) and the final speed 2 v0/3
           (roll_wide: the same in a domain 12 m wide and 1.2 m tall, which every code must bin
           before its first particle exists: LIGGGHTS once refused such a domain)
  slope    a disc released on a slope below and above tan(theta) = 3 mu: rolling, a = 2/3 g sin,
           or sliding, a = g (sin - mu cos)

References are exact for the model (analytic.py); every code must be within 1e-3 relative.
"""
import math

from . import analytic
from .common import VALIDATION
from .runner import run_everywhere
from .trajectories import apex_after_bounce, by_particle, first_zero_crossing, mean_over, slope_fit

TOLERANCE = 1e-3
KN, MU, G, RADIUS, DENSITY = 1e6, 0.3, 9.81, 0.005, 2500.0


def cases():
    """(name, case file, variables, sample_every, measure(model, series) -> [(metric, value, reference)])."""
    mass = math.pi * RADIUS ** 2 * DENSITY
    out = []
    for gamma in (300, 1500):
        height = 0.025
        ref = analytic.drop_apex(height, RADIUS, KN, gamma, mass, G) - RADIUS

        def drop(model, s, ref=ref):
            p = s[1]
            return [("rebound_height", apex_after_bounce(p["t"], p["y"], p["vy"]) - RADIUS, ref)]
        out.append((f"drop_gamma{gamma}", "drop.case", {"gamma": gamma, "height": height}, 200, drop))

    m1, m2 = mass, math.pi * 0.004 ** 2 * DENSITY
    v1_ref, v2_ref = analytic.head_on(m1, 0.5, m2, 0.0, KN, 1200)

    def head_on(model, s):
        return [("v1_exit", s[1]["vx"][-1], v1_ref), ("v2_exit", s[2]["vx"][-1], v2_ref)]
    out.append(("head_on", "head_on.case", {"gamma": 1200}, 20, head_on))

    t_slip, v_final = analytic.slide_then_roll(1.0, MU, G)

    def roll(model, s):
        p = s[1]
        u = [vx + w * RADIUS for vx, w in zip(p["vx"], p["omega"])]
        return [("slip_time", first_zero_crossing(p["t"], u), t_slip),
                ("final_speed", mean_over(p["t"], p["vx"], p["t"][-1] - 0.05), v_final)]
    out.append(("roll", "roll.case", {"v0": 1.0}, 100, roll))
    out.append(("roll_wide", "roll.case", {"v0": 1.0, "xhi": 12, "yhi": 1.2}, 100, roll))

    for degrees in (10, 50):
        theta = math.radians(degrees)
        a_ref, rolling = analytic.slope_acceleration(theta, MU, G)

        def slope(model, s, a_ref=a_ref):
            p = s[1]
            return [("acceleration", slope_fit(p["t"], p["vx"], 0.02), a_ref)]
        name = f"slope_{degrees}deg_{'rolls' if rolling else 'slides'}"
        out.append((name, "slope.case", {"gx": repr(G * math.sin(theta)), "gy": repr(-G * math.cos(theta))}, 100, slope))
    return out


def run(directory, codes, processes, jobs, **_):
    """Returns (results, runs): the summary's result rows and per-run facts (wall times)."""
    results, runs = [], []
    for name, case, variables, every, measure in cases():
        model, outcome = run_everywhere(VALIDATION / "cases" / case, variables, directory / name, codes, processes,
                                        every, jobs, label=name)
        for code in codes:
            runs.append({"case": name, "code": code, **outcome[code]})
            if "error" in outcome[code]:
                results.append({"case": name, "code": code, "metric": "run", "value": None, "reference": None,
                                "tolerance": TOLERANCE, "pass": False, "error": outcome[code]["error"]})
                continue
            series = by_particle(directory / name / code / "out" / "trajectory.csv", model["timestep"])
            for metric, value, reference in measure(model, series):
                error = abs(value - reference) / abs(reference)
                results.append({"case": name, "code": code, "metric": metric, "value": value, "reference": reference,
                                "relative_error": error, "tolerance": TOLERANCE, "pass": bool(error <= TOLERANCE)})
    return results, runs
