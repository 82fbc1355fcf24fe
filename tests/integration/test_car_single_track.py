"""Small steady steering: the sedan's yaw-rate gain against a linear single-track model built
here from the same parameters (cornering stiffness = TMeasy dF0y at the static axle loads).

Measured (model / single-track): 10 m/s -2.3 %, 15 m/s -3.7 %, 20 m/s -5.7 %: the multibody car
understeers more, growing with speed. Remaining differences: the TMeasy secant falls below dF0
already at small slip, lateral load transfer on a degressive characteristic, camber of the
rolled body, and the drive force of the speed controller at the rear tyres (combined slip).
Bump steer is included in the measured road-wheel angle.
"""

import numpy as np
import pytest

from vehdyn.simulation import open_scenario
from vehdyn.tire.params import load_tire
from vehdyn.tire.tmeasy import degressive
from vehdyn.vehicles.car.assembly import rigid_car_wheel_loads, whole_car_cg

pytestmark = pytest.mark.slow
SPEED = 15.0  # m/s


def single_track_gain(params, speed, gravity=9.81):
    """Steady yaw rate per front road-wheel angle r/delta = v / (l + K v^2) [1/s]."""
    m, cg = whole_car_cg(params)
    front, rear = params.axle("front"), params.axle("rear")
    lf = front.x - cg[0]
    lr = cg[0] - rear.x
    fz = rigid_car_wheel_loads(params, gravity)
    tf, tr = load_tire(front.wheel.tire), load_tire(rear.wheel.tire)
    cf = 2.0 * degressive(tuple(tf.lateral.dF0), fz[0] / tf.FzN)
    cr = 2.0 * degressive(tuple(tr.lateral.dF0), fz[2] / tr.FzN)
    k = m / (lf + lr) * (lr / cf - lf / cr)
    return speed / (lf + lr + k * speed**2)


def road_wheel_yaw_rate_gain(ds, window=0.5):
    """Yaw rate over the mean front road-wheel angle over the last `window` seconds [1/s]."""
    last = ds["time"].values >= ds["time"].values[-1] - window
    steer = 0.5 * (ds["wheel_FL.steer_angle"].values + ds["wheel_FR.steer_angle"].values)
    return float(np.mean(ds["chassis.yaw_rate"].values[last]) / np.mean(steer[last]))


def test_yaw_rate_gain_matches_the_single_track_model():
    sim = open_scenario("sedan_straight_step_steer", [
        f"initial_speed={SPEED}", f"speed_control.speed={SPEED}",
        "driver.steering.amplitude='10 deg'", "driver.steering.start=0.5",
        "solver.end_time=3.0"])
    res = sim.run()
    gain = road_wheel_yaw_rate_gain(res.data)
    assert abs(res.data["chassis.ay"].values[-1]) < 1.0  # small lateral acceleration
    assert gain == pytest.approx(single_track_gain(sim.model, SPEED), rel=0.05)
    assert np.isfinite(gain)
