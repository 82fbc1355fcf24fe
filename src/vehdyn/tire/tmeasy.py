"""TMeasy tyre force law (G. Rill), pure vectorised numpy, no Exudyn.

References: W. Hirschberg, G. Rill, H. Weinfurter, "User-appropriate tyre-modelling for vehicle
dynamics in standard and limit situations", Vehicle System Dynamics 38(2), 2002, 103-125;
G. Rill, Road Vehicle Dynamics: Fundamentals and Modeling, CRC Press 2011, ch. 3 (sections
cited below as [R 3.x]). Cross-checked against the public TMeasy of Project Chrono
(ChTMeasyTire, 2022 and 2026 versions); the code here is our own.

The force-slip curve in one direction [R 3.3.4]: initial slope dF0, maximum FM at slip sM, sliding
force FS from slip sS on,

    F(s) = dF0 s / (1 + sigma (sigma + dF0 sM / FM - 2)),  sigma = s / sM,         0 <= s <= sM
    F(s) = FM - (FM - FS) sigma^2 (3 - 2 sigma),  sigma = (s - sM) / (sS - sM),   sM < s <= sS
    F(s) = FS,                                                                     s > sS

continuous in value and slope at sM and sS (Rill's first-edition cubic blend; Chrono uses two
parabolas in the transition instead), odd in s.

Load dependence [R 3.3.7]: dF0, FM, FS degressive, X(Fz) = (Fz/FzN) [2 X1 - X2/2 - (X1 - X2/2)
Fz/FzN] through X1 at FzN and X2 at 2 FzN; the slips sM, sS and the trail parameters linear
through their two values. Loads are capped at ``fz_max_ratio`` FzN (Chrono's default 3.5) so the
quadratic law never turns down.

Combined slip [R 3.3.8]: slips normalised by sxN = sMx/(sMx + sMy) + (FMx/dF0x)/(FMx/dF0x +
FMy/dF0y) (y alike); generalised slip s = |(sx/sxN, sy/syN, sB)| including the bore slip sB
("3-D" slip, as in Chrono 2022); direction cos = (sx/sxN)/s_p, sin = (sy/syN)/s_p of the planar
part s_p; generalised parameters dF0 = |(dF0x sxN cos, dF0y syN sin)|, FM = |(FMx cos, FMy sin)|,
sM = |(sMx/sxN cos, sMy/syN sin)|, sS and FS alike. With f = F(s)/s:
Fx = f sx/sxN, Fy = f sy/syN, bore torque TB = RB f sB. ``combination="simple"`` sets sxN = syN = 1
and drops sB from s (Chrono::Vehicle since 2023), for cross-comparison.

Slips [R 3.3.4-5]: sx = -(vx - rD Omega)/v*, sy = -vy/v*, v* = rD |Omega| + vN: positive sx
drives, positive sy (contact sliding right) pushes left. Camber [R 3.3.7]: camber slip
s_gamma = -(L/2) Omega sin(gamma)/v*, lateral camber force f s_gamma / 3. Bore [R 3.3.6]: bore
radius RB = (L + B)/6, bore slip sB = -RB omega_n / v* (omega_n: spin about the contact normal).

Friction: FM, FS, sM, sS (and the trail's sy0, syE, as in Chrono 2022) scale with mu/mu0;
dF0 does not (a tyre property).

Self-aligning torque [R 3.3.5]: TS = -L (n/L)(sy) Fy with the piecewise trail ratio
(pneumatic_trail_ratio); Mz = TS + TB. Rolling resistance [R 3.3.3]: Ty = -fR Fz rS times a
smooth sign of the wheel spin (rD Omega / (|rD Omega| + vN)).

Lift-off: Fz <= 0 gives zero forces and torques; no input gives NaN.
Units: forces [N], slips [-], torques [N*m], lengths [m], velocities [m/s], angles [rad].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np

Combination = Literal["normalized", "simple"]

#: a load below this fraction of FzN counts as lift-off
LIFT_OFF = 1e-9


@dataclass(frozen=True)
class DirectionCurve:
    """One direction, each value at the nominal load FzN and at 2 FzN.

    Attributes:
        dF0: initial slope [N]
        FM: maximum force [N]
        sM: slip at the maximum [-]
        FS: sliding force [N]
        sS: slip where full sliding starts [-]
    """

    dF0: tuple[float, float]
    FM: tuple[float, float]
    sM: tuple[float, float]
    FS: tuple[float, float]
    sS: tuple[float, float]


@dataclass(frozen=True)
class TMeasyParameters:
    """A TMeasy tyre (Rill's notation), SI units.

    Attributes:
        FzN: nominal vertical load [N]
        mu0: friction coefficient of the measured characteristics [-]
        longitudinal, lateral: the characteristics
        nL0: pneumatic trail over contact length at zero slip, at FzN and 2 FzN [-]
        sy0: lateral slip where the trail changes sign, at FzN and 2 FzN [-]
        syE: lateral slip from which the trail is zero, at FzN and 2 FzN [-]
        rolling_resistance: coefficient fR [-]
        vN: fictitious velocity regularising the slips at standstill [m/s]
        width: tread width B, for the bore radius [m]
        fz_max_ratio: loads above this multiple of FzN are evaluated at it [-]
    """

    FzN: float
    mu0: float
    longitudinal: DirectionCurve
    lateral: DirectionCurve
    nL0: tuple[float, float]
    sy0: tuple[float, float]
    syE: tuple[float, float]
    rolling_resistance: float = 0.01
    vN: float = 0.01
    width: float = 0.2
    fz_max_ratio: float = 3.5


class DirectionParameters(NamedTuple):
    """DirectionCurve parameters at the actual load and friction [N, -]."""

    dF0: np.ndarray
    FM: np.ndarray
    sM: np.ndarray
    FS: np.ndarray
    sS: np.ndarray


def degressive(values: tuple[float, float], fz_ratio) -> np.ndarray:
    """Quadratic load law through 0, X(FzN) and X(2 FzN) at Fz/FzN [-] (never negative)."""
    x_n, x_2n = values
    r = np.asarray(fz_ratio, dtype=float)
    return np.maximum(r * (2.0 * x_n - 0.5 * x_2n - (x_n - 0.5 * x_2n) * r), 0.0)


def linear(values: tuple[float, float], fz_ratio) -> np.ndarray:
    """Linear load law through X(FzN) and X(2 FzN) at Fz/FzN [-]."""
    x_n, x_2n = values
    return x_n + (x_2n - x_n) * (np.asarray(fz_ratio, dtype=float) - 1.0)


def at_load(c: DirectionCurve, fz_ratio, mu_ratio) -> DirectionParameters:
    """Parameters at load ratio Fz/FzN and friction ratio mu/mu0 [-]; slips kept positive
    and sS > sM."""
    dF0 = degressive(c.dF0, fz_ratio)
    FM = degressive(c.FM, fz_ratio) * mu_ratio
    FS = np.minimum(degressive(c.FS, fz_ratio) * mu_ratio, FM)
    sM = np.maximum(linear(c.sM, fz_ratio), 1e-6) * mu_ratio
    sS = np.maximum(np.maximum(linear(c.sS, fz_ratio), 1e-6) * mu_ratio, sM * (1.0 + 1e-6))
    return DirectionParameters(dF0, FM, sM, FS, sS)


def characteristic(s, p: DirectionParameters) -> tuple[np.ndarray, np.ndarray]:
    """Force F(s) [N] and secant f = F(s)/s [N] for slip s >= 0 [-].

    The secant equals dF0 at s = 0 (its limit); both are finite everywhere and zero where the
    parameters are (lift-off).
    """
    s = np.asarray(s, dtype=float)
    dF0, FM, sM, FS, sS = (np.asarray(x, dtype=float) for x in p)
    b = np.where(FM > 0.0, dF0 * sM / np.where(FM > 0.0, FM, 1.0), 0.0)
    sigma = s / sM
    secant_1 = dF0 / (1.0 + sigma * (sigma + b - 2.0))  # denominator >= 1 - (b - 2)^2/4 > 0
    blend = np.clip((s - sM) / (sS - sM), 0.0, 1.0)
    force_2 = FM - (FM - FS) * blend**2 * (3.0 - 2.0 * blend)
    adhesion = s <= sM
    force = np.where(adhesion, secant_1 * s, force_2)
    secant = np.where(adhesion, secant_1, force_2 / np.where(adhesion, 1.0, s))
    return force, secant


class CombinedResult(NamedTuple):
    """Steady forces under combined slip.

    Attributes:
        fx, fy: forces [N]
        s: generalised slip [-]
        secant: F(s)/s of the generalised characteristic [N]
        secant_x, secant_y: fx/sx and fy/sy [N] (the per-direction initial slopes at s = 0)
        fm: generalised maximum force in the slip direction [N] (friction limit)
    """

    fx: np.ndarray
    fy: np.ndarray
    s: np.ndarray
    secant: np.ndarray
    secant_x: np.ndarray
    secant_y: np.ndarray
    fm: np.ndarray


def normalisation(px: DirectionParameters, py: DirectionParameters,
                  combination: Combination) -> tuple[np.ndarray, np.ndarray]:
    """Slip normalisation factors (sxN, syN): Rill's, or (1, 1) for 'simple'."""
    if combination == "simple":
        one = np.ones(np.shape(px.sM))
        return one, one
    rx = px.FM / np.where(px.dF0 > 0.0, px.dF0, 1.0)
    ry = py.FM / np.where(py.dF0 > 0.0, py.dF0, 1.0)
    rsum = np.where(rx + ry > 0.0, rx + ry, 1.0)
    both = px.sM + py.sM
    return px.sM / both + rx / rsum, py.sM / both + ry / rsum


def combined(sx, sy, px: DirectionParameters, py: DirectionParameters,
             combination: Combination = "normalized", sb=0.0) -> CombinedResult:
    """Forces under combined longitudinal slip sx, lateral slip sy and bore slip sb [-]."""
    sx, sy = np.asarray(sx, dtype=float), np.asarray(sy, dtype=float)
    n_x, n_y = normalisation(px, py, combination)
    hx, hy = sx / n_x, sy / n_y
    planar = np.hypot(hx, hy)
    s = planar if combination == "simple" else np.hypot(planar, sb)
    safe = np.where(planar > 0.0, planar, 1.0)
    cos = np.where(planar > 0.0, hx / safe, 1.0)
    sin = np.where(planar > 0.0, hy / safe, 0.0)
    gen = DirectionParameters(
        dF0=np.hypot(px.dF0 * n_x * cos, py.dF0 * n_y * sin),
        FM=np.hypot(px.FM * cos, py.FM * sin),
        sM=np.hypot(px.sM / n_x * cos, py.sM / n_y * sin),
        FS=np.hypot(px.FS * cos, py.FS * sin),
        sS=np.hypot(px.sS / n_x * cos, py.sS / n_y * sin))
    force, secant = characteristic(s, gen)
    at_zero = s <= 0.0
    secant_x = np.where(at_zero, px.dF0, secant / n_x)
    secant_y = np.where(at_zero, py.dF0, secant / n_y)
    return CombinedResult(secant_x * sx, secant_y * sy, s, secant, secant_x, secant_y, gen.FM)


def pneumatic_trail_ratio(sy, nL0, sy0, syE) -> np.ndarray:
    """Pneumatic trail over contact length n/L [-] at lateral slip sy [R 3.3.5].

    With s = |sy|/sy0 and w = sy0/syE: (n/L)0 [(1 - w)(1 - s) + w (1 - (3 - 2 s) s^2)] up to sy0,
    -(n/L)0 (1 - w) (|sy| - sy0)/sy0 ((syE - |sy|)/(syE - sy0))^2 up to syE, 0 beyond. Zero
    at sy0, zero with zero slope at syE.
    """
    a = np.abs(np.asarray(sy, dtype=float))
    sy0 = np.asarray(sy0, dtype=float)
    syE = np.maximum(np.asarray(syE, dtype=float), sy0)
    w = sy0 / syE
    s = a / sy0
    inner = nL0 * ((1.0 - w) * (1.0 - s) + w * (1.0 - (3.0 - 2.0 * s) * s**2))
    span = np.where(syE > sy0, syE - sy0, 1.0)
    outer = np.where(syE > sy0, -nL0 * (1.0 - w) * (a - sy0) / sy0 * ((syE - a) / span) ** 2,
                     0.0)
    return np.where(a <= sy0, inner, np.where(a <= syE, outer, 0.0))


def contact_length(unloaded_radius, deflection) -> np.ndarray:
    """Contact patch length L = 2 sqrt(r0 dz) [m] from the radial deflection dz >= 0 [m]
    (Rill: about half of the deflection is in the belt) [R 3.2.5]."""
    return 2.0 * np.sqrt(unloaded_radius * np.maximum(np.asarray(deflection, float), 0.0))


def dynamic_rolling_radius(unloaded_radius, static_radius) -> np.ndarray:
    """rD = 2/3 r0 + 1/3 rS [m] [R 3.2.7]."""
    return 2.0 / 3.0 * unloaded_radius + 1.0 / 3.0 * np.asarray(static_radius, float)


class Slips(NamedTuple):
    """Slips of a wheel [-] and the transport velocity v* = rD |Omega| + vN [m/s]."""

    sx: np.ndarray
    sy: np.ndarray
    camber: np.ndarray
    bore: np.ndarray
    v_star: np.ndarray


def slips(vx, vy, omega, r_dyn, vN, camber=0.0, omega_normal=0.0, length=0.0,
          width=0.0) -> Slips:
    """Longitudinal, lateral, camber and bore slip [R 3.3].

    Args:
        vx, vy: contact-point velocity along the wheel heading and to its left [m/s]
        omega: wheel spin rate [rad/s]
        r_dyn: dynamic rolling radius [m]
        vN: regularising velocity [m/s]
        camber: camber angle [rad]
        omega_normal: angular velocity of the wheel about the contact normal [rad/s]
        length, width: contact length and tread width, for camber and bore slip [m]
    """
    v_star = r_dyn * np.abs(omega) + vN
    sx = -(np.asarray(vx, float) - r_dyn * omega) / v_star
    sy = -np.asarray(vy, float) / v_star
    s_camber = -0.5 * length * np.asarray(omega, float) * np.sin(camber) / v_star
    bore_radius = (np.asarray(length, float) + width) / 6.0
    s_bore = -bore_radius * np.asarray(omega_normal, float) / v_star
    return Slips(sx, sy, s_camber, s_bore, v_star)


class TireForces(NamedTuple):
    """Steady TMeasy forces and torques in the contact frame (x along the wheel heading, y to
    its left, z along the road normal) with the slips they came from.

    Attributes:
        fx, fy: longitudinal and lateral force [N]
        mz: self-aligning torque TS + TB about the contact normal [N*m]
        my: rolling resistance torque about the wheel axle [N*m]
        sx, sy: longitudinal and lateral slip [-]
        s: generalised slip [-]
        secant_x, secant_y: fx/sx and fy/sy of the characteristic (without camber) [N]
        fm: generalised maximum force in the slip direction [N]
        trail: pneumatic trail [m]
    """

    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    my: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    s: np.ndarray
    secant_x: np.ndarray
    secant_y: np.ndarray
    fm: np.ndarray
    trail: np.ndarray


def steady_forces(p: TMeasyParameters, fz, sx, sy, mu=None, length=0.0, camber_slip=0.0,
                  bore_slip=0.0, bore_radius=0.0, static_radius=0.0, spin_sign=0.0,
                  combination: Combination = "normalized") -> TireForces:
    """Steady-state TMeasy forces and torques; all arguments broadcast.

    Args:
        p: tyre parameters
        fz: vertical load [N]; Fz <= 0 is lift-off (zero output)
        sx, sy: longitudinal and lateral slip [-]
        mu: local road friction [-] (default: the tyre's mu0)
        length: contact length [m] (self-aligning torque; 0 gives none)
        camber_slip, bore_slip: camber and bore slip [-] (see slips())
        bore_radius: bore radius [m] for the bore torque
        static_radius: loaded radius rS [m] for the rolling resistance torque
        spin_sign: smooth sign of the wheel spin in [-1, 1] [-]
        combination: 'normalized' (Rill) or 'simple'
    """
    fz = np.asarray(fz, dtype=float)
    loaded = fz > LIFT_OFF * p.FzN
    ratio = np.clip(fz / p.FzN, LIFT_OFF, p.fz_max_ratio)
    mu_ratio = np.maximum(1.0 if mu is None else np.asarray(mu, float) / p.mu0, 1e-6)
    px, py = at_load(p.longitudinal, ratio, mu_ratio), at_load(p.lateral, ratio, mu_ratio)
    sb = np.asarray(bore_slip, dtype=float)
    res = combined(sx, sy, px, py, combination, sb=sb)
    # camber acts as a third of its slip added laterally (Rill: F_gamma = f s_gamma / 3)
    fy = res.fy + res.secant_y * np.asarray(camber_slip, float) / 3.0
    nl = pneumatic_trail_ratio(np.broadcast_to(sy, np.shape(res.fy)),
                               np.maximum(linear(p.nL0, ratio), 0.0),
                               np.maximum(linear(p.sy0, ratio) * mu_ratio, 1e-6),
                               np.maximum(linear(p.syE, ratio) * mu_ratio, 1e-6))
    trail = nl * length
    mz = -trail * res.fy + bore_radius * res.secant * sb
    my = -p.rolling_resistance * np.maximum(fz, 0.0) * static_radius * spin_sign

    def keep(x):
        return np.where(loaded, x, 0.0)

    shape = np.broadcast(fz, res.fx).shape
    sx_b = np.broadcast_to(np.asarray(sx, float), shape)
    sy_b = np.broadcast_to(np.asarray(sy, float), shape)
    return TireForces(keep(res.fx), keep(fy), keep(mz), keep(my), sx_b, sy_b,
                      np.broadcast_to(res.s, shape), keep(res.secant_x), keep(res.secant_y),
                      keep(res.fm), keep(trail))
