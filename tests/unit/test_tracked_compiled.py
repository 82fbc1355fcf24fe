"""Compiled helpers of the tracked vehicle's pre-step (vehicles.tracked.compiled)."""

import numpy as np
from scipy.spatial.transform import Rotation

from vehdyn.vehicles.tracked import compiled


def test_arm_rotation_is_the_turn_about_the_hulls_y_axis():
    """Arms turned by phi about the y axis of a hull in any attitude: the rotation vectors of
    both (as Exudyn's nodes hold them, 6 coordinates per body) give phi back."""
    rng = np.random.default_rng(5)
    for _ in range(50):
        hull = Rotation.from_rotvec(rng.normal(0.0, 0.4, 3))
        phi = rng.uniform(-1.0, 1.0, 4)
        q = np.zeros(6 * 5)
        q[3:6] = hull.as_rotvec()
        for k, p in enumerate(phi):
            arm = hull * Rotation.from_rotvec([0.0, p, 0.0])
            q[6 * (k + 1) + 3:6 * (k + 1) + 6] = arm.as_rotvec()
        out = compiled.arm_rotations(q, 0, np.array([6, 12, 18, 24]), np.zeros(4))
        np.testing.assert_allclose(out, phi, rtol=0, atol=1e-12)
    # at the reference configuration (all rotation vectors zero) every arm is at 0
    assert np.all(compiled.arm_rotations(np.zeros(12), 0, np.array([6]), np.ones(1)) == 0.0)


def test_a_stop_is_near_within_the_margin_plus_three_times_the_last_step():
    lower, upper = np.array([-0.3, -0.3, -0.3]), np.array([0.5, 0.5, 0.5])
    previous = np.array([0.0, 0.40, 0.0])
    rotation = np.array([0.0, 0.42, -0.26])  # free; 0.08 from bump, moving 0.02; near rebound
    near = compiled.stops_near(rotation, previous, lower, upper, 0.05, False, np.zeros(3, bool))
    assert near.tolist() == [False, True, True]  # 0.08 < 0.05 + 3 * 0.02; 0.04 < 0.05 + 0.78
    assert compiled.stops_near(rotation, previous, lower, upper, 0.05, True,
                               np.zeros(3, bool)).all()  # first update: all on
