"""The road-wheel ('simple tire') contact: a disc against a polyline profile."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vehdyn.road import profile
from vehdyn.road.disc_contact import DiscContactParameters, DiscGroundContact

R, K, C = 0.435, 4e6, 1e4


def contact(prof, n=1, k=K, c=C, rr=0.0, mu=0.0):
    seg = np.repeat(profile.stacked_segments([prof]), n, axis=0)
    p = DiscContactParameters(radius=R, stiffness=k, damping=c, rolling_resistance=rr,
                              lateral_friction=mu)
    return DiscGroundContact(seg, p)


def at(x, z, vx=0.0, vz=0.0):
    x, z = np.atleast_1d(x).astype(float), np.atleast_1d(z).astype(float)
    pos = np.column_stack([x, 0 * x, z])
    vel = np.column_stack([np.full_like(x, vx), 0 * x, np.full_like(x, vz)])
    return pos, vel


def test_flat_ground_is_a_radial_spring():
    c = contact(profile.flat())
    res = c.forces(*at(1.0, R - 0.01))
    np.testing.assert_allclose(res.force[0], [0.0, 0.0, K * 0.01])
    assert res.penetration[0] == pytest.approx(0.01)


def test_lift_off_gives_zero_force_and_contact_never_pulls():
    c = contact(profile.flat())
    assert np.all(c.forces(*at(1.0, R + 0.01)).force == 0.0)
    # shallow penetration but moving up fast: damping would pull, the law clips at zero
    res = c.forces(*at(1.0, R - 0.001, vz=5.0))
    assert res.force[0, 2] == 0.0


def test_step_edge_pushes_up_and_back():
    h = 0.1
    c = contact(profile.step(0.0, h))
    # centre at wheel-radius height touching the edge from the front side, 5 mm deep
    x = -np.sqrt((R - 0.005) ** 2 - (R - h) ** 2)
    res = c.forces(*at(x, R))
    fx, fz = res.force[0, 0], res.force[0, 2]
    assert fx < 0.0 and fz > 0.0
    # force passes through the corner: direction from corner to centre
    direction = np.array([x, R - h]) / np.hypot(x, R - h)
    np.testing.assert_allclose([fx, fz] / np.hypot(fx, fz), direction, atol=1e-9)


def test_rolling_over_an_edge_has_no_force_jump():
    """At constant penetration around a convex corner the force magnitude is constant and its
    direction turns smoothly: face interior -> corner -> top interior, no jump in between."""
    h, depth = 1.0, 0.005  # a tall step: the ground below stays out of reach
    rho = R - depth
    angles = np.linspace(np.pi - 0.3, np.pi / 2, 1001)
    # the path a wheel centre takes at constant penetration: an arc round the corner, then level
    x = np.concatenate([rho * np.cos(angles), np.linspace(0.0, 0.5, 1001)[1:]])
    z = np.concatenate([h + rho * np.sin(angles), np.full(1000, h + rho)])
    c = contact(profile.step(0.0, h), n=len(x))
    res = c.forces(*at(x, z))
    magnitude = np.hypot(res.force[:, 0], res.force[:, 2])
    np.testing.assert_allclose(magnitude, K * depth, rtol=1e-9)
    step = np.max(np.abs(np.diff(res.force[:, [0, 2]], axis=0)))
    assert step < K * depth * 2.0 * abs(angles[1] - angles[0])  # |dF| ~ |F| d(angle)
    # the corner pushes up and back, the top straight up
    assert res.force[0, 0] < 0.0 and res.force[0, 2] > 0.0
    np.testing.assert_allclose(res.force[-1, [0, 2]] / (K * depth), [0.0, 1.0], atol=1e-9)


def test_tangent_stiffness_is_the_derivative_of_the_force():
    prof = profile.trapezoid(0.0, 0.3, 0.4, 1.0, 0.4)
    c = contact(prof, c=0.0)
    x0, z0 = 0.1, 0.3 + 0.0
    pos, vel = at(x0, z0)
    res = c.forces(pos, vel)
    assert res.normal_force[0] > 0.0
    eps = 1e-7
    jac = np.zeros((3, 3))
    for j in (0, 2):
        dp = pos.copy()
        dp[0, j] += eps
        jac[:, j] = -(c.forces(dp, vel).force[0] - res.force[0]) / eps
    np.testing.assert_allclose(res.tangent_stiffness[0][np.ix_([0, 2], [0, 2])],
                               jac[np.ix_([0, 2], [0, 2])], rtol=1e-5)


def test_friction_opposes_motion_and_scales_with_normal_force():
    c = contact(profile.flat(), rr=0.04, mu=0.6)
    pos, vel = at(1.0, R - 0.01, vx=1.0)
    vel[0, 1] = 1.0
    res = c.forces(pos, vel)
    fn = K * 0.01
    assert res.force[0, 0] == pytest.approx(-0.04 * fn * np.tanh(1.0 / 0.02))
    assert res.force[0, 1] == pytest.approx(-0.6 * fn * np.tanh(1.0 / 0.02))


finite = st.floats(-1e6, 1e6, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(finite, finite, finite, finite, finite, finite)
def test_no_nan_for_any_state(x, y, z, vx, vy, vz):
    c = contact(profile.trapezoid(0.0, 0.3, 0.0, 1.0, 0.4), rr=0.04, mu=0.6)
    res = c.forces(np.array([[x, y, z]]), np.array([[vx, vy, vz]]))
    assert np.all(np.isfinite(res.force)) and np.all(np.isfinite(res.tangent_stiffness))
    assert res.normal_force[0] >= 0.0


def test_profile_heights():
    prof = profile.trapezoid(1.0, 0.3, 0.4, 1.0, 0.4)
    np.testing.assert_allclose(prof.height([0.0, 1.2, 1.4, 2.0, 2.6, 3.0]),
                               [0.0, 0.15, 0.3, 0.3, 0.15, 0.0], atol=1e-12)
    assert profile.step(0.0, 0.2).height([0.0])[0] == pytest.approx(0.2)


def test_damping_grows_in_with_penetration_so_landing_has_no_force_jump():
    """A wheel landing at 1.5 m/s: the force rises continuously from zero at first touch (the
    damping's share grows over the first damping_ramp of penetration), to the full spring
    plus damper beyond it."""
    c = contact(profile.flat())
    ramp = c.parameters.damping_ramp
    touch = c.forces(*at(1.0, R - 1e-7, vz=-1.5)).force[0, 2]
    assert touch == pytest.approx(K * 1e-7 + C * 1.5 * 1e-7 / ramp)
    assert touch < 10.0  # against C * 1.5 = 15 kN without the ramp
    deep = c.forces(*at(1.0, R - 2 * ramp, vz=-1.5)).force[0, 2]
    assert deep == pytest.approx(K * 2 * ramp + C * 1.5)
