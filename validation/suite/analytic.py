"""Exact references for the elementary cases, from the contact law itself (no fitted numbers).

The normal law is F = max(0, kn d + c d'), c = gamma_n m_eff: between impact and the instant F
falls to zero it is a damped linear oscillator, solved in closed form; from that instant on the
bodies fly freely (the clipped dashpot never pulls), so the exit state is exact.
"""
import math


def clipped_restitution(zeta):
    """Restitution of the clipped linear dashpot for damping ratio zeta < 1 (no gravity)."""
    if zeta <= 0:
        return 1.0
    return math.exp(-zeta * (math.pi - 2 * math.asin(zeta)) / math.sqrt(1 - zeta * zeta))


def damping_ratio(gamma_n, kn, m_eff):
    return gamma_n * m_eff / (2 * math.sqrt(kn * m_eff))


def impact(v_in, kn, gamma_n, m_eff, g=0.0):
    """A body of reduced mass m_eff hits with approach speed v_in, pressed on by a constant
    acceleration g (gravity along the normal, into the contact). Returns (exit speed, overlap at
    exit, contact time): the state when the force falls to zero."""
    w = math.sqrt(kn / m_eff)
    z = damping_ratio(gamma_n, kn, m_eff)
    if z >= 1:
        raise ValueError("overdamped contact: no closed form used here")
    wd = w * math.sqrt(1 - z * z)
    d_static = g / (w * w)
    a, b = -d_static, (v_in - z * w * d_static) / wd   # x = d - d_static = e^{-zwt}(a cos + b sin)

    def state(t):
        e = math.exp(-z * w * t)
        c, s = math.cos(wd * t), math.sin(wd * t)
        x = e * (a * c + b * s)
        v = e * ((-z * w) * (a * c + b * s) + wd * (-a * s + b * c))
        return d_static + x, v

    def force(t):
        d, v = state(t)
        return kn * d + gamma_n * m_eff * v

    # The force starts at c v_in > 0 and first falls to zero within one damped period.
    period = 2 * math.pi / wd
    n = 20000
    t_prev = 0.0
    for k in range(1, n + 1):
        t = period * k / n
        if force(t) <= 0:
            lo, hi = t_prev, t
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                (lo, hi) = (mid, hi) if force(mid) > 0 else (lo, mid)
            d, v = state(hi)
            return -v, d, hi
        t_prev = t
    raise RuntimeError("no end of contact found")


def drop_apex(height, radius, kn, gamma_n, mass, g):
    """A disc released at rest with its centre at `height` above a floor at y = 0: the height of
    its centre at the top of the first rebound."""
    v_in = math.sqrt(2 * g * (height - radius))
    v_out, d_exit, _ = impact(v_in, kn, gamma_n, mass, g)
    return radius - d_exit + v_out * v_out / (2 * g)


def head_on(m1, v1, m2, v2, kn, gamma_n):
    """Exit velocities of two discs colliding head-on along x (v1 > v2), no gravity."""
    m_eff = m1 * m2 / (m1 + m2)
    e = clipped_restitution(damping_ratio(gamma_n, kn, m_eff))
    u = v1 - v2
    return v1 - (1 + e) * m2 * u / (m1 + m2), v2 + (1 + e) * m1 * u / (m1 + m2)


def slide_then_roll(v0, mu, g):
    """A disc (I = m r^2 / 2) set sliding at v0 without spin on a floor: slip time and final speed."""
    return v0 / (3 * mu * g), 2 * v0 / 3


def slope_acceleration(theta, mu, g):
    """A disc on a slope of angle theta, released at rest: rolls without slipping while
    tan(theta) <= 3 mu (a = 2/3 g sin theta), else slides (a = g (sin theta - mu cos theta)).
    Returns (acceleration down the slope, rolling?)."""
    if math.tan(theta) <= 3 * mu:
        return 2.0 / 3.0 * g * math.sin(theta), True
    return g * (math.sin(theta) - mu * math.cos(theta)), False
