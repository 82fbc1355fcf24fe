"""The tyre chain of TireSet for one wheel in plain Python floats: contact geometry
(tire.contact), vertical force, slips and the steady TMeasy law (tire.tmeasy), the tread
dynamics (tire.dynamics) and the loads on the wheel (tire.wheel_loads).

Why a second implementation: for the four wheels of a car the vectorised numpy chain spends
about 0.5 ms a step on numpy's per-call overhead, several times the arithmetic; this module
does the same arithmetic in about a tenth of that. It follows the numpy functions formula by
formula (same names, same order) and tests/unit/test_tire_scalar.py holds the two equal on
random states; the numpy functions stay the reference and the documented model.
Units: SI.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from .params import TireParameters
from .tmeasy import LIFT_OFF


@dataclass(frozen=True, slots=True)
class WheelLaw:
    """One tyre's parameters as floats (pairs at FzN and 2 FzN as tuples)."""

    r0: float
    cz: float
    dz: float
    FzN: float
    mu0: float
    lon: tuple
    lat: tuple
    nL0: tuple
    sy0: tuple
    syE: tuple
    fR: float
    vN: float
    width: float
    fz_max: float
    cx: float
    cy: float
    dx: float
    dy: float

    @classmethod
    def of(cls, tire: TireParameters) -> WheelLaw:
        law, tread = tire.law(), tire.tread()

        def direction(c):
            return tuple(tuple(float(v) for v in getattr(c, k))
                         for k in ("dF0", "FM", "sM", "FS", "sS"))

        return cls(tire.unloaded_radius, tire.vertical_stiffness, tire.vertical_damping,
                   law.FzN, law.mu0, direction(law.longitudinal), direction(law.lateral),
                   tuple(law.nL0), tuple(law.sy0), tuple(law.syE), law.rolling_resistance,
                   law.vN, law.width, law.fz_max_ratio, tread.cx, tread.cy, tread.dx, tread.dy)


class WheelResult(NamedTuple):
    """Everything TireSet writes or records for one wheel (global vectors as 3-tuples)."""

    force: tuple
    torque: tuple
    normal: tuple
    fz: float
    fx: float
    fy: float
    mz: float
    sx: float
    sy: float
    vx: float
    vy: float
    a_x: float
    a_y: float
    b_x: float
    b_y: float


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a):
    n = math.sqrt(_dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n)


def _degressive(pair, r):
    x_n, x_2n = pair
    return max(r * (2.0 * x_n - 0.5 * x_2n - (x_n - 0.5 * x_2n) * r), 0.0)


def _linear(pair, r):
    return pair[0] + (pair[1] - pair[0]) * (r - 1.0)


def _at_load(c, r, mu_ratio):
    """tmeasy.at_load: (dF0, FM, sM, FS, sS) at the load and friction ratios."""
    dF0 = _degressive(c[0], r)
    FM = _degressive(c[1], r) * mu_ratio
    FS = min(_degressive(c[3], r) * mu_ratio, FM)
    sM = max(_linear(c[2], r), 1e-6) * mu_ratio
    sS = max(max(_linear(c[4], r), 1e-6) * mu_ratio, sM * (1.0 + 1e-6))
    return dF0, FM, sM, FS, sS


def _characteristic(s, dF0, FM, sM, FS, sS):
    """tmeasy.characteristic: (F(s), F(s)/s) for s >= 0."""
    b = dF0 * sM / FM if FM > 0.0 else 0.0
    sigma = s / sM
    secant_1 = dF0 / (1.0 + sigma * (sigma + b - 2.0))
    if s <= sM:
        return secant_1 * s, secant_1
    blend = min(max((s - sM) / (sS - sM), 0.0), 1.0) if sS > sM else 1.0
    force_2 = FM - (FM - FS) * blend * blend * (3.0 - 2.0 * blend)
    return force_2, force_2 / s


def _combined(sx, sy, px, py, simple, sb):
    """tmeasy.combined: fx, fy, s, secant, secant_x, secant_y, fm."""
    if simple:
        n_x = n_y = 1.0
    else:
        rx = px[1] / (px[0] if px[0] > 0.0 else 1.0)
        ry = py[1] / (py[0] if py[0] > 0.0 else 1.0)
        rsum = rx + ry if rx + ry > 0.0 else 1.0
        both = px[2] + py[2]
        n_x, n_y = px[2] / both + rx / rsum, py[2] / both + ry / rsum
    hx, hy = sx / n_x, sy / n_y
    planar = math.hypot(hx, hy)
    s = planar if simple else math.hypot(planar, sb)
    cos, sin = (hx / planar, hy / planar) if planar > 0.0 else (1.0, 0.0)
    gen = (math.hypot(px[0] * n_x * cos, py[0] * n_y * sin),
           math.hypot(px[1] * cos, py[1] * sin),
           math.hypot(px[2] / n_x * cos, py[2] / n_y * sin),
           math.hypot(px[3] * cos, py[3] * sin),
           math.hypot(px[4] / n_x * cos, py[4] / n_y * sin))
    _, secant = _characteristic(s, *gen)
    if s <= 0.0:
        secant_x, secant_y = px[0], py[0]
    else:
        secant_x, secant_y = secant / n_x, secant / n_y
    return secant_x * sx, secant_y * sy, secant, secant_x, secant_y


def _trail_ratio(sy, nL0, sy0, syE):
    """tmeasy.pneumatic_trail_ratio."""
    a = abs(sy)
    syE = max(syE, sy0)
    w = sy0 / syE
    s = a / sy0
    if a <= sy0:
        return nL0 * ((1.0 - w) * (1.0 - s) + w * (1.0 - (3.0 - 2.0 * s) * s * s))
    if a <= syE and syE > sy0:
        return -nL0 * (1.0 - w) * (a - sy0) / sy0 * ((syE - a) / (syE - sy0)) ** 2
    return 0.0


def contact_probe(law: WheelLaw, centre, axis):
    """First guess P0 of the contact point (tire.contact step 1): the road is queried there."""
    ez0 = _unit((-axis[2] * axis[0], -axis[2] * axis[1], 1.0 - axis[2] * axis[2]))
    return (centre[0] - law.r0 * ez0[0], centre[1] - law.r0 * ez0[1])


def wheel(law: WheelLaw, centre, axis, vel, omega, probe_xy, road_z, n, mu_of, xe, ye,
          dynamics: bool, simple: bool, extra_torque=(0.0, 0.0, 0.0)) -> WheelResult:
    """One wheel: loads, outputs and the tread ODE coefficients d(e)/dt = a e + b.

    Args:
        centre, axis, vel, omega: wheel centre [m], unit spin axis, velocity [m/s] and angular
            velocity [rad/s] as 3-tuples (global)
        probe_xy, road_z, n: contact_probe's point, road height there [m] and road normal
        mu_of: callable(x, y) -> road friction at the contact point [-]
        xe, ye: tread deflections [m]; extra_torque: further torque on the wheel [N*m]
    """
    # contact geometry (tire.contact.contact_state)
    q = (probe_xy[0], probe_xy[1], road_z)
    ex = _unit(_cross(axis, n))
    el = _cross(n, ex)
    er = _cross(ex, axis)
    cos_r = _dot(er, n)
    r_s = _dot(_sub(centre, q), n) / cos_r
    point = (centre[0] - r_s * er[0], centre[1] - r_s * er[1], centre[2] - r_s * er[2])
    spin = _dot(omega, axis)
    lever = _sub(point, centre)
    w_carrier = (omega[0] - spin * axis[0], omega[1] - spin * axis[1], omega[2] - spin * axis[2])
    turn = _cross(w_carrier, lever)
    v_point = (vel[0] + turn[0], vel[1] + turn[1], vel[2] + turn[2])
    deflection_rate = -_dot(vel, n) / cos_r
    deflection = law.r0 - r_s
    r_dyn = 2.0 / 3.0 * law.r0 + 1.0 / 3.0 * min(r_s, law.r0)
    vx, vy = _dot(v_point, ex), _dot(v_point, el)
    camber = math.asin(min(max(_dot(axis, n), -1.0), 1.0))
    omega_normal = _dot(omega, n)
    mu = mu_of(point[0], point[1])
    # vertical force, contact length, slips (tire.wheel_loads.steady_tire)
    fz = law.cz * deflection + law.dz * deflection_rate
    fz = max(fz, 0.0) if deflection > 0.0 else 0.0
    length = 2.0 * math.sqrt(law.r0 * max(deflection, 0.0))
    v_star = r_dyn * abs(spin) + law.vN
    sx = -(vx - r_dyn * spin) / v_star
    sy = -vy / v_star
    s_camber = -0.5 * length * spin * math.sin(camber) / v_star
    bore_radius = (length + law.width) / 6.0
    s_bore = -bore_radius * omega_normal / v_star
    spin_sign = r_dyn * spin / (abs(r_dyn * spin) + law.vN)
    # steady TMeasy forces (tire.tmeasy.steady_forces)
    loaded = fz > LIFT_OFF * law.FzN
    ratio = min(max(fz / law.FzN, LIFT_OFF), law.fz_max)
    mu_ratio = max(mu / law.mu0, 1e-6)
    px, py = _at_load(law.lon, ratio, mu_ratio), _at_load(law.lat, ratio, mu_ratio)
    fx_s, fy_s, secant, sec_x, sec_y = _combined(sx, sy, px, py, simple, s_bore)
    trail = _trail_ratio(sy, max(_linear(law.nL0, ratio), 0.0),
                         max(_linear(law.sy0, ratio) * mu_ratio, 1e-6),
                         max(_linear(law.syE, ratio) * mu_ratio, 1e-6)) * length
    bore_mz = bore_radius * secant * s_bore
    my = -law.fR * max(fz, 0.0) * r_s * spin_sign
    if not loaded:
        fx_s = fy_s = sec_x = sec_y = trail = bore_mz = my = 0.0
    fy_s_camber = fy_s + sec_y * s_camber / 3.0
    # tread dynamics (tire.dynamics.tread_rates) or the steady force
    if dynamics:
        den_x = v_star * law.dx + sec_x
        den_y = v_star * law.dy + sec_y
        slip_vx = vx - r_dyn * spin
        slip_vy = vy - s_camber * v_star / 3.0
        dxe = -(v_star * law.cx * xe + sec_x * slip_vx) / den_x
        dye = -(v_star * law.cy * ye + sec_y * slip_vy) / den_y
        fx, fy = law.cx * xe + law.dx * dxe, law.cy * ye + law.dy * dye
        tau_x, tau_y = den_x / (v_star * law.cx), den_y / (v_star * law.cy)
        a_x, a_y = -1.0 / tau_x, -1.0 / tau_y
        b_x, b_y = dxe + xe / tau_x, dye + ye / tau_y
    else:
        fx, fy = fx_s, fy_s_camber
        a_x = a_y = b_x = b_y = 0.0
    # trail torque of the force applied + bore torque, as TireSet's numpy path composes it
    mz = -trail * fy + bore_mz + trail * (fy_s_camber - fy_s)
    force = tuple(fx * ex[k] + fy * el[k] + fz * n[k] for k in range(3))
    moment = _cross(lever, force)
    torque = tuple(moment[k] + mz * n[k] + my * axis[k] + extra_torque[k] for k in range(3))
    return WheelResult(force, torque, n, fz, fx, fy, mz, sx, sy, vx, vy, a_x, a_y, b_x, b_y)
