"""The float-per-wheel tyre chain (tire.scalar) equals the vectorised reference (numpy) on
random wheel states: contact geometry, vertical force, combined slip with camber and bore,
trail, rolling resistance, tread dynamics and the resulting wheel loads."""

import exudyn as exu
import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from vehdyn.core import assembly as asm
from vehdyn.road.surface import CosineBumpRoad, FlatRoad, MuSplitRoad
from vehdyn.tire.exudyn_tires import TireSet
from vehdyn.tire.params import load_tire

TIRES = [load_tire("passenger_225_40_R18"), load_tire("passenger_255_35_R18")]
ROADS = [FlatRoad(mu0=1.0), MuSplitRoad(mu0=1.0, mu_left=1.0, mu_right=0.3, split_y=0.0,
                                        x_start=0.0),
         CosineBumpRoad(mu0=0.9, x_start=-0.3, length=0.8, bump_height=0.05)]


def _tire_set(road, dynamics, combination):
    mbs = exu.SystemContainer().AddSystem()
    ground = mbs.CreateGround()
    wheels = [asm.add_rigid_body(mbs, f"w{k}", (0.0, 0.0, 0.3), asm.body_inertia(20, [1, 1, 1]),
                                 (0.0, 0.0, -9.81))
              for k in range(4)]
    return TireSet(mbs, ground, wheels, (0, 1, 0), [TIRES[0], TIRES[0], TIRES[1], TIRES[1]],
                   road, dynamics, combination)


finite = st.floats(-1.0, 1.0)


@given(st.lists(st.tuples(finite, finite, finite, finite, finite, finite, finite, finite),
                min_size=4, max_size=4),
       st.sampled_from(range(len(ROADS))), st.booleans(), st.sampled_from(["normalized",
                                                                           "simple"]))
def test_scalar_chain_equals_the_numpy_chain(states, road_index, dynamics, combination):
    ts = _tire_set(ROADS[road_index], dynamics, combination)
    rng = np.array(states)
    pos = np.column_stack([0.4 * rng[:, 0], 0.8 * rng[:, 1], 0.30 + 0.02 * rng[:, 2]])
    rot = Rotation.from_rotvec(np.column_stack([0.1 * rng[:, 3], 0.05 * rng[:, 4],
                                                0.3 * rng[:, 5]]))
    axis = rot.apply([0.0, 1.0, 0.0])
    vel = np.column_stack([20.0 * (1 + rng[:, 6]), 3.0 * rng[:, 7], 0.5 * rng[:, 2]])
    spin = vel[:, 0] / 0.31 * (1.0 + 0.3 * rng[:, 3])
    omega = spin[:, None] * axis + np.column_stack([0.2 * rng[:, 4], 0.1 * rng[:, 5],
                                                    0.5 * rng[:, 6]])
    tread = 1e-3 * np.concatenate([rng[:, 6], rng[:, 7]])
    extra = 10.0 * rng[:, :3]
    kin = (pos, axis, vel, omega)
    a = ts._evaluate_numpy(kin, tread, extra)
    b = ts._evaluate_scalar(kin, tread, extra)
    for name, x, y in zip(a._fields, a, b, strict=True):
        assert np.allclose(x, y, rtol=1e-9, atol=1e-9 * (1.0 + np.abs(x).max())), name

