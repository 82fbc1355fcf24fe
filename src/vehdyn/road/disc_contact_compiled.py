"""The disc contact of road.disc_contact for all wheels in one compiled call (numba).

Why compiled: the contact runs inside Exudyn's Newton iterations (one ObjectGenericODE2 on the
wheel nodes, vehicles.tracked.contact) at every residual; the numpy version costs about
170 us a call for twelve wheels, this one a few microseconds. It follows
DiscGroundContact.forces formula by formula (same features, same order of the sums) and
tests/unit/test_disc_contact_compiled.py holds the two equal on random states; the numpy class
stays the reference and the documented model.

Arrays by name: GEOMETRY holds per wheel and segment the start point, length, unit tangent
and whether the vertex at the segment's start is convex (pack); one row of OUT per wheel.
Units: SI.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .disc_contact import DiscGroundContact

# -- GEOMETRY: one segment (n_wheels, n_segments, GEOMETRY_SIZE) --------------------------------
G_AX, G_AZ, G_LENGTH, G_TX, G_TZ, G_CONVEX, G_SHALLOW = range(7)
"""segment start (x, z) [m], length [m], unit tangent (x, z) [-], 1.0 when the vertex joining
this segment to the one before is convex (the first segment: 0.0), 1.0 when that vertex is a
shallow concave one (blended, road.disc_contact)"""
GEOMETRY_SIZE = 7

# -- LAW: one wheel's contact parameters -------------------------------------------------------
L_RADIUS, L_K, L_C, L_RR, L_MU_Y, L_RAMP = range(6)
LAW_SIZE = 6

# -- OUT: one wheel's evaluation -------------------------------------------------------------
FORCE, NORMAL_FORCE, PENETRATION = 0, 3, 4
"""ground force on the wheel centre (3 columns) [N], sum of normal forces [N], largest
penetration [m]"""
K_XX, K_XZ, K_ZZ = 5, 6, 7
"""tangent stiffness -dF/dx in the x-z plane [N/m] (the sum of df_n/dp n n^T)"""
D_XX, D_XZ, D_ZZ, D_YY = 8, 9, 10, 11
"""tangent damping -dF/dv [N*s/m] (c w(p) times the sum of n n^T; lateral friction at zero
slip)"""
OUT_SIZE = 12

jit = numba.njit(cache=True, nogil=True)


def pack(contact: DiscGroundContact) -> tuple[np.ndarray, np.ndarray, float]:
    """The contact's prepared geometry and parameters as the kernel's arrays:
    (GEOMETRY (n, s, 6), LAW (n, 5), velocity regularisation [m/s])."""
    c = contact
    n, s = c._length.shape
    geometry = np.zeros((n, s, GEOMETRY_SIZE))
    geometry[..., G_AX], geometry[..., G_AZ] = c._a[..., 0], c._a[..., 1]
    geometry[..., G_LENGTH], geometry[..., G_TX], geometry[..., G_TZ] = c._length, c._tx, c._tz
    geometry[:, 1:, G_CONVEX] = c._convex
    geometry[:, 1:, G_SHALLOW] = c._shallow
    law = np.zeros((n, LAW_SIZE))
    law[:, L_RADIUS], law[:, L_K], law[:, L_C] = c._radius[:, 0], c._k[:, 0], c._c[:, 0]
    law[:, L_RR], law[:, L_MU_Y] = c._rr[:, 0], c._mu_y
    law[:, L_RAMP] = c.parameters.damping_ramp
    return geometry, law, float(c.parameters.velocity_regularisation)


@jit
def _feature(row, weight, k, c, rr, v_eps, ramp, nx, nz, pen, rate, vx, vz):
    """Add one feature's normal and rolling-resistance force (times its blending weight)
    and its tangents to `row`."""
    w = min(max(pen / ramp, 0.0), 1.0)
    fn = k * pen + c * w * rate
    if pen <= 0.0 or fn <= 0.0:
        return
    # df_n/dp: the spring, and inside the ramp the damping's growth (not below zero)
    stiffness = weight * (max(k + c * rate / ramp, 0.0) if pen < ramp else k)
    damping = weight * c * w
    fn = weight * fn
    fr = rr * fn * math.tanh((vx * nz - vz * nx) / v_eps)
    row[FORCE] += fn * nx - fr * nz
    row[FORCE + 2] += fn * nz + fr * nx
    row[NORMAL_FORCE] += fn
    row[K_XX] += stiffness * nx * nx
    row[K_XZ] += stiffness * nx * nz
    row[K_ZZ] += stiffness * nz * nz
    row[D_XX] += damping * nx * nx
    row[D_XZ] += damping * nx * nz
    row[D_ZZ] += damping * nz * nz


@jit
def _along(g, cx, cz):
    """Distance [m] of the centre's projection from the start of segment g."""
    return (cx - g[G_AX]) * g[G_TX] + (cz - g[G_AZ]) * g[G_TZ]


@jit
def _blend(geometry, j, cx, cz, along):
    """Weight [-] of segment j's interior force, the centre (cx, cz) [m] projecting `along`
    [m] from its start (road.disc_contact.DiscGroundContact._blend)."""
    weight = 1.0
    n_seg = geometry.shape[0]
    if j > 0 and geometry[j, G_SHALLOW] > 0.0:  # the vertex at this segment's start
        before = geometry[j - 1]
        gap_before = before[G_LENGTH] - _along(before, cx, cz)
        if gap_before >= 0.0 and along >= 0.0:
            total = gap_before + along
            weight *= along / total if total > 0.0 else 0.5
    if j + 1 < n_seg and geometry[j + 1, G_SHALLOW] > 0.0:  # the vertex at its end
        gap_before = geometry[j, G_LENGTH] - along
        gap_after = _along(geometry[j + 1], cx, cz)
        if gap_before >= 0.0 and gap_after >= 0.0:
            total = gap_before + gap_after
            weight *= 1.0 - (gap_after / total if total > 0.0 else 0.5)
    return weight


@jit
def wheel(geometry, law, v_eps, cx, cz, vx, vy, vz, row):
    """One wheel's contact (row of OUT) at centre (cx, cz) [m] with velocity (vx, vy, vz)
    [m/s]."""
    row[:] = 0.0
    radius, k, c, rr, ramp = law[L_RADIUS], law[L_K], law[L_C], law[L_RR], law[L_RAMP]
    pen_max = -np.inf
    n_seg = geometry.shape[0]
    for j in range(n_seg):  # segment interiors
        g = geometry[j]
        rx, rz = cx - g[G_AX], cz - g[G_AZ]
        along = rx * g[G_TX] + rz * g[G_TZ]
        height = rz * g[G_TX] - rx * g[G_TZ]
        pen = 0.0
        if along >= 0.0 and along <= g[G_LENGTH] and height > 0.0:
            pen = radius - height
        pen_max = max(pen_max, pen)
        if pen > 0.0:
            _feature(row, _blend(geometry, j, cx, cz, along), k, c, rr, v_eps, ramp, -g[G_TZ],
                     g[G_TX], pen, vx * g[G_TZ] - vz * g[G_TX], vx, vz)
    for j in range(1, n_seg):  # convex vertices, the start of segment j
        g, before = geometry[j], geometry[j - 1]
        ux, uz = cx - g[G_AX], cz - g[G_AZ]
        dist = math.hypot(ux, uz)
        along_before = (cx - before[G_AX]) * before[G_TX] + (cz - before[G_AZ]) * before[G_TZ]
        along = ux * g[G_TX] + uz * g[G_TZ]
        pen = 0.0
        if along_before > before[G_LENGTH] and along < 0.0 and g[G_CONVEX] > 0.0 \
                and dist > 0.0:
            pen = radius - dist
            nx, nz = ux / dist, uz / dist
            _feature(row, 1.0, k, c, rr, v_eps, ramp, nx, nz, pen, -(vx * nx + vz * nz), vx,
                     vz)
        pen_max = max(pen_max, pen)
    row[FORCE + 1] = -law[L_MU_Y] * row[NORMAL_FORCE] * math.tanh(vy / v_eps)
    row[PENETRATION] = pen_max
    row[D_YY] = law[L_MU_Y] * row[NORMAL_FORCE] / v_eps


@jit
def evaluate(centre, velocity, geometry, law, v_eps, out):
    """All wheels (n rows of OUT) at centres (n, 3) [m] and velocities (n, 3) [m/s]."""
    for i in range(centre.shape[0]):
        wheel(geometry[i], law[i], v_eps, centre[i, 0], centre[i, 2], velocity[i, 0],
              velocity[i, 1], velocity[i, 2], out[i])
    return out


@jit
def generalized_forces(q, v, ref, geometry, law, v_eps, out):
    """The contact forces as ObjectGenericODE2's generalized force vector on the wheel nodes
    (6 coordinates each: displacement from `ref` (n, 3) [m], rotation; force, torque): the
    force on the translation, no torque (the force passes through the wheel centre)."""
    n = ref.shape[0]
    f = np.zeros(6 * n)
    for i in range(n):
        j = 6 * i
        wheel(geometry[i], law[i], v_eps, ref[i, 0] + q[j], ref[i, 2] + q[j + 2], v[j],
              v[j + 1], v[j + 2], out[i])
        f[j], f[j + 1], f[j + 2] = out[i, FORCE], out[i, FORCE + 1], out[i, FORCE + 2]
    return f


@jit
def jacobian(q, v, ref, geometry, law, v_eps, factor_q, factor_v, out):
    """ObjectGenericODE2's Jacobian: factor_q d(-f)/dq + factor_v d(-f)/dq_t (6n, 6n), from the
    contact's tangent stiffness and damping (the normal directions held fixed)."""
    generalized_forces(q, v, ref, geometry, law, v_eps, out)
    n = ref.shape[0]
    jac = np.zeros((6 * n, 6 * n))
    for i in range(n):
        j, r = 6 * i, out[i]
        jac[j, j] = factor_q * r[K_XX] + factor_v * r[D_XX]
        jac[j, j + 2] = jac[j + 2, j] = factor_q * r[K_XZ] + factor_v * r[D_XZ]
        jac[j + 2, j + 2] = factor_q * r[K_ZZ] + factor_v * r[D_ZZ]
        jac[j + 1, j + 1] = factor_v * r[D_YY]
    return jac
