"""The tracked vehicle's heading from its hull rotation (vehicles.tracked.vehicle)."""

import numpy as np
from scipy.spatial.transform import Rotation

from vehdyn.vehicles.tracked.vehicle import yaw_and_yaw_rate


def test_yaw_and_yaw_rate_equal_scipys_rotation():
    rng = np.random.default_rng(3)
    vectors = np.vstack([rng.normal(0.0, 0.3, (200, 3)), rng.normal(0.0, 1e-9, (5, 3)),
                         [[0.0, 0.0, 0.0], [0.0, 0.0, 3.0], [0.1, -0.05, -2.9]]])
    for rotvec in vectors:
        omega = rng.normal(0.0, 1.0, 3)
        r = Rotation.from_rotvec(rotvec)
        yaw, yaw_rate = yaw_and_yaw_rate(rotvec.tolist(), omega.tolist())
        assert np.isclose(yaw, r.as_euler("ZYX")[0], rtol=0, atol=1e-12)
        assert np.isclose(yaw_rate, r.apply(omega)[2], rtol=0, atol=1e-12)
