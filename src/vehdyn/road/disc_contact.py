"""Road-wheel ground contact: a rigid disc against a polyline profile ("simple tire").

Each wheel is a circle of radius r in the global x-z plane. Its contact with the profile is the
sum of contacts with the profile's features:

- a segment interior, when the centre projects inside the segment and lies within r above it;
  the normal is the segment's outward normal;
- a convex vertex (the top edge of a step), when the centre lies in the vertex's normal cone;
  the normal points from the vertex to the centre.

At the boundary between a segment and its convex end vertex both give the same point and normal,
so the force stays continuous as the wheel rolls over an edge: the edge pushes the wheel up and
back, with the direction turning smoothly. At a concave corner (foot of a step) both faces push.
At a shallow concave vertex (the segments turn by less than SHALLOW_CONCAVE, as along a sampled
random road) the disc's one contact patch spans both segments: where the centre projects onto
both, their forces are blended by how far the centre is past each one's end (weights summing
to one), so the force neither doubles nor jumps when the centre passes the vertex's normals.

Per feature the normal force is a radial spring-damper, never pulling:
``f_n = max(0, k * p + d * w(p) * dp/dt)`` with penetration p [m]; the damping grows in over
the first ``damping_ramp`` of penetration, ``w(p) = min(1, p / damping_ramp)``, so that the
force is continuous when contact is made (a wheel landing at speed would otherwise see the
full ``d * dp/dt`` at zero penetration: a force jump on which an implicit step's Newton
iteration can cycle without converging). Tangential forces (rolling resistance
along the profile, lateral grip across it) are proportional to f_n with a regularised sign
``tanh(v / v_eps)`` so that they vanish smoothly at rest.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

SHALLOW_CONCAVE = 0.5
"""sine of the largest turning angle (30 deg) of a concave vertex whose two segments share one
contact (blended); a sharper corner (the foot of a step or of a 37 deg flank) is two contacts"""


class ContactResult(NamedTuple):
    """Contact of all wheels at one state.

    Attributes:
        force: ground force on each wheel centre (n, 3) [N], global
        normal_force: sum of normal force magnitudes (n,) [N]
        penetration: largest penetration (n,) [m]
        tangent_stiffness: -d(force)/d(centre) in the x-z plane (n, 3, 3) [N/m], the normal
            directions held fixed
        tangent_damping: -d(force)/d(velocity) (n, 3, 3) at zero sliding
            [N*s/m]
    """

    force: np.ndarray
    normal_force: np.ndarray
    penetration: np.ndarray
    tangent_stiffness: np.ndarray
    tangent_damping: np.ndarray


@dataclass(frozen=True)
class DiscContactParameters:
    """Per-wheel contact parameters (arrays of shape (n_wheels,) or scalars).

    Attributes:
        radius: effective rolling radius of the disc [m]
        stiffness: radial contact stiffness [N/m]
        damping: radial contact damping [N*s/m]
        rolling_resistance: coefficient of motion resistance along the profile [-]
        lateral_friction: coefficient of lateral resistance across the profile [-]
        velocity_regularisation: sliding speed at which friction reaches 76 % (tanh(1)) [m/s]
        damping_ramp: penetration over which the damping grows to its full value [m]
    """

    radius: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    rolling_resistance: np.ndarray
    lateral_friction: np.ndarray
    velocity_regularisation: float = 0.02
    damping_ramp: float = 1e-3


class DiscGroundContact:
    """Contact of n discs, each with its own ground profile; geometry prepared once.

    Args:
        segments: ground segments under each wheel (n, s, 2, 2) in (x, z) [m]
        parameters: contact parameters
    """

    def __init__(self, segments: np.ndarray, parameters: DiscContactParameters):
        self.parameters = parameters
        a = segments[:, :, 0, :]
        d = segments[:, :, 1, :] - a
        length = np.hypot(d[..., 0], d[..., 1])
        length = np.where(length > 0.0, length, 1.0)
        self._a = a
        self._length = length
        self._tx, self._tz = d[..., 0] / length, d[..., 1] / length
        self._nx, self._nz = -self._tz, self._tx  # outward normals of the segments
        # outward normal (-tz, tx); vertex j joins segments j-1, j; convex if turning clockwise
        cross = self._tx[:, :-1] * self._tz[:, 1:] - self._tz[:, :-1] * self._tx[:, 1:]
        self._convex = cross < 0.0
        dot = self._tx[:, :-1] * self._tx[:, 1:] + self._tz[:, :-1] * self._tz[:, 1:]
        self._shallow = (cross > 0.0) & (cross < SHALLOW_CONCAVE) & (dot > 0.0)
        n = len(segments)
        p = parameters
        self._radius = np.broadcast_to(p.radius, (n,))[:, None]
        self._k = np.broadcast_to(p.stiffness, (n,))[:, None]
        self._c = np.broadcast_to(p.damping, (n,))[:, None]
        self._rr = np.broadcast_to(p.rolling_resistance, (n,))[:, None]
        self._mu_y = np.broadcast_to(p.lateral_friction, (n,))

    def forces(self, centre: np.ndarray, velocity: np.ndarray) -> ContactResult:
        """Ground force on each wheel centre (a disc's contact force passes through it).

        Args:
            centre: wheel-centre positions (n, 3) [m], global
            velocity: wheel-centre velocities (n, 3) [m/s], global
        """
        cx, cz = centre[:, 0:1], centre[:, 2:3]
        vx, vz = velocity[:, 0:1], velocity[:, 2:3]
        tx, tz = self._tx, self._tz
        rx, rz = cx - self._a[..., 0], cz - self._a[..., 1]
        along = rx * tx + rz * tz
        height = rz * tx - rx * tz
        inside = (along >= 0.0) & (along <= self._length) & (height > 0.0)
        pen_s = np.where(inside, self._radius - height, 0.0)
        rate_s = vx * tz - vz * tx
        weight_s = self._blend(along)

        # convex vertices: centre beyond the end of segment j-1 and before the start of j
        ux, uz = rx[:, 1:], rz[:, 1:]
        dist = np.hypot(ux, uz)
        cone = (along[:, :-1] > self._length[:, :-1]) & (along[:, 1:] < 0.0) & self._convex
        cone &= dist > 0.0
        safe = np.where(cone, dist, 1.0)
        nvx, nvz = ux / safe, uz / safe
        pen_v = np.where(cone, self._radius - dist, 0.0)
        rate_v = -(vx * nvx + vz * nvz)

        nx = np.concatenate([self._nx, nvx], axis=1)
        nz = np.concatenate([self._nz, nvz], axis=1)
        pen = np.concatenate([pen_s, pen_v], axis=1)
        rate = np.concatenate([np.broadcast_to(rate_s, pen_s.shape), rate_v], axis=1)
        ramp = np.clip(pen / self.parameters.damping_ramp, 0.0, 1.0)
        weight = np.concatenate([weight_s, np.ones_like(pen_v)], axis=1)
        fn = weight * np.maximum(0.0, self._k * pen + self._c * ramp * rate)
        fn[pen <= 0.0] = 0.0
        v_eps = self.parameters.velocity_regularisation

        # rolling resistance along each feature's tangent (nz, -nx), opposing the motion
        fr = self._rr * fn * np.tanh((vx * nz - vz * nx) / v_eps)
        fn_total = fn.sum(axis=1)
        slide = np.tanh(velocity[:, 1] / v_eps)
        n = len(centre)
        force = np.empty((n, 3))  # filled column-wise: np.stack costs more than the maths here
        force[:, 0] = (fn * nx - fr * nz).sum(axis=1)
        force[:, 1] = -self._mu_y * fn_total * slide
        force[:, 2] = (fn * nz + fr * nx).sum(axis=1)
        # tangent matrices: the sum of df_n/dp n n^T (resp. c w(p) n n^T) over the pressed
        # features; inside the ramp df_n/dp has the damping's growth too (not below zero)
        on = fn > 0.0
        growth = np.maximum(self._k + self._c * rate / self.parameters.damping_ramp, 0.0)
        k_eff = weight * np.where(pen < self.parameters.damping_ramp, growth, self._k) * on
        c_eff = weight * self._c * ramp * on
        stiffness = np.zeros((n, 3, 3))
        damping = np.zeros((n, 3, 3))
        for out, weight in ((stiffness, k_eff), (damping, c_eff)):
            out[:, 0, 0] = (weight * nx * nx).sum(axis=1)
            out[:, 0, 2] = out[:, 2, 0] = (weight * nx * nz).sum(axis=1)
            out[:, 2, 2] = (weight * nz * nz).sum(axis=1)
        damping[:, 1, 1] = self._mu_y * fn_total / v_eps
        return ContactResult(force, fn_total, pen.max(axis=1), stiffness, damping)

    def _blend(self, along: np.ndarray) -> np.ndarray:
        """Weight (n, s) [-] of each segment interior's force: at a shallow concave vertex
        where the centre projects onto both segments, the share of each grows with how far
        the centre still is from that segment's end (0 at the end, so the force is
        continuous); 1 elsewhere."""
        gap_before = self._length[:, :-1] - along[:, :-1]  # to the end of segment j-1
        gap_after = along[:, 1:]  # past the start of segment j
        both = self._shallow & (gap_before >= 0.0) & (gap_after >= 0.0)
        total = gap_before + gap_after
        share_after = np.where(total > 0.0, gap_after / np.where(total > 0.0, total, 1.0), 0.5)
        weight = np.ones_like(along)
        weight[:, 1:] *= np.where(both, share_after, 1.0)
        weight[:, :-1] *= np.where(both, 1.0 - share_after, 1.0)
        return weight
