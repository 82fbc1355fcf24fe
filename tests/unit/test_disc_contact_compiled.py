"""The compiled disc contact equals the numpy reference (road.disc_contact) formula by formula."""

import numpy as np

from vehdyn.road import disc_contact_compiled as C
from vehdyn.road import profile
from vehdyn.road.disc_contact import DiscContactParameters, DiscGroundContact

R = 0.435


def _contact() -> DiscGroundContact:
    """Two wheels on flat ground, one on a step, three on a trapezoid (flanks and corners)."""
    profiles = [profile.flat(), profile.flat(), profile.step(1.0, 0.2),
                *[profile.trapezoid(1.0, 0.3, 0.4, 1.0, 0.4)] * 3]
    n = len(profiles)
    p = DiscContactParameters(radius=np.full(n, R), stiffness=np.linspace(3e6, 5e6, n),
                              damping=np.full(n, 2e4), rolling_resistance=np.full(n, 0.05),
                              lateral_friction=np.full(n, 0.6), velocity_regularisation=0.02)
    return DiscGroundContact(profile.stacked_segments(profiles), p)


def _states(rng, n):
    """Centres around the profile features (some lifted off), random velocities."""
    centre = np.column_stack([rng.uniform(0.0, 3.5, n), rng.uniform(-1, 1, n),
                              rng.uniform(R - 0.05, R + 0.35, n)])
    velocity = rng.normal(0.0, [1.0, 0.05, 0.3], (n, 3))
    return centre, velocity


def test_compiled_contact_equals_the_numpy_reference_on_random_states():
    contact = _contact()
    geometry, law, v_eps = C.pack(contact)
    rng = np.random.default_rng(13)
    pressed = 0
    for _ in range(400):
        centre, velocity = _states(rng, len(law))
        ref = contact.forces(centre, velocity)
        out = C.evaluate(centre, velocity, geometry, law, v_eps, np.zeros((len(law), C.OUT_SIZE)))
        np.testing.assert_allclose(out[:, C.FORCE:C.FORCE + 3], ref.force, rtol=1e-12,
                                   atol=1e-6)
        np.testing.assert_allclose(out[:, C.NORMAL_FORCE], ref.normal_force, rtol=1e-12,
                                   atol=1e-6)
        np.testing.assert_allclose(out[:, C.PENETRATION], ref.penetration, rtol=1e-12)
        k, d = ref.tangent_stiffness, ref.tangent_damping
        for col, (a, b) in ((C.K_XX, (0, 0)), (C.K_XZ, (0, 2)), (C.K_ZZ, (2, 2))):
            np.testing.assert_allclose(out[:, col], k[:, a, b], rtol=1e-12, atol=1e-6)
        for col, (a, b) in ((C.D_XX, (0, 0)), (C.D_XZ, (0, 2)), (C.D_ZZ, (2, 2)),
                            (C.D_YY, (1, 1))):
            np.testing.assert_allclose(out[:, col], d[:, a, b], rtol=1e-12, atol=1e-9)
        pressed += int(np.count_nonzero(ref.normal_force))
    assert pressed > 600  # a third of the states touch the ground: real forces compared


def test_generalized_forces_put_the_force_on_the_node_translation():
    contact = _contact()
    geometry, law, v_eps = C.pack(contact)
    n = len(law)
    ref = np.column_stack([np.linspace(0.5, 2.5, n), np.zeros(n), np.full(n, R)])
    rng = np.random.default_rng(1)
    q, v = rng.normal(0.0, 0.02, 6 * n), rng.normal(0.0, 0.3, 6 * n)
    rows = np.zeros((n, C.OUT_SIZE))
    f = C.generalized_forces(q, v, ref, geometry, law, v_eps, rows).reshape(n, 6)
    expected = contact.forces(ref + q.reshape(n, 6)[:, :3], v.reshape(n, 6)[:, :3]).force
    np.testing.assert_allclose(f[:, :3], expected, rtol=1e-12, atol=1e-6)
    assert np.all(f[:, 3:] == 0.0)
    assert np.count_nonzero(expected[:, 2]) >= n // 2


def test_jacobian_is_the_derivative_of_minus_the_force_on_a_face():
    """On a flank interior the normal is fixed: d(-f)/dq is the tangent stiffness exactly."""
    contact = _contact()
    geometry, law, v_eps = C.pack(contact)
    n = len(law)
    # wheel 3 on the rise flank (slope 0.3 / 0.4), 4 mm deep; the others lifted off
    ref = np.column_stack([np.full(n, 10.0), np.zeros(n), np.full(n, 5.0)])
    normal = np.array([-0.3, 0.4]) / 0.5
    foot = np.array([1.2, 0.15])
    ref[3, [0, 2]] = foot + (R - 0.004) * normal
    q, v = np.zeros(6 * n), np.zeros(6 * n)
    rows = np.zeros((n, C.OUT_SIZE))
    jac = C.jacobian(q, v, ref, geometry, law, v_eps, 1.0, 0.0, rows)
    eps = 1e-7
    for coord in (18, 20):  # x and z of wheel 3
        dq = np.zeros(6 * n)
        dq[coord] = eps
        df = (C.generalized_forces(q + dq, v, ref, geometry, law, v_eps, rows)
              - C.generalized_forces(q - dq, v, ref, geometry, law, v_eps, rows)) / (2 * eps)
        np.testing.assert_allclose(jac[:, coord], -df, rtol=1e-6, atol=1.0)
    assert jac[18, 18] > 0.0 and jac[20, 20] > jac[18, 18]
