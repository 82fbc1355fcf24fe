"""A car replaying measured inputs: steered by its mean road-wheel angle (the rack held by the
steering kinematics) and started from a measured state (speed, lateral velocity, yaw rate)."""

import numpy as np
import pytest

from vehdyn.simulation import open_scenario

pytestmark = pytest.mark.slow

SCENARIO = """kind = "car"
name = "replay_inputs"
model = "ferrari_250lm"
initial_speed = "{vx} m/s"
initial_lateral_velocity = "{vy} m/s"
initial_yaw_rate = "{r} rad/s"
[solver]
step = "5 ms"
end_time = "{end} s"
output_period = "10 ms"
[driver]
steering_mode = "road_wheel_angle"
steering = {{ shape = "constant", value = "{angle} rad" }}
[speed_control]
speed = "{vx} m/s"
"""


def _run(tmp_path, vx=2.0, vy=0.0, r=0.0, end=1.0, angle=0.0):
    path = tmp_path / "scenario.toml"
    path.write_text(SCENARIO.format(vx=vx, vy=vy, r=r, end=end, angle=angle))
    return open_scenario(str(path)).run()


def test_the_mean_steered_angle_is_the_commanded_road_wheel_angle(tmp_path):
    # a constant angle from the start at a walking pace: the mean of the front wheels'
    # angles is the kinematic one (the rack is held, the linkage is rigid)
    res = _run(tmp_path, angle=0.1)
    mean = 0.5 * (res["wheel_FL.steer_angle"].values + res["wheel_FR.steer_angle"].values)
    assert np.abs(mean[5:] - 0.1).max() < 2e-3
    # the outer (right) wheel steers less: the linkage's Ackermann difference
    assert (res["wheel_FL.steer_angle"].values[-1] - res["wheel_FR.steer_angle"].values[-1]
            ) > 0.002


def test_the_car_starts_turning_as_one_rigid_body(tmp_path):
    vx, vy, r = 25.0, 0.4, 0.3
    res = _run(tmp_path, vx, vy, r, end=0.02)
    first = {k: float(res[k].values[0]) for k in ("chassis.vx", "chassis.vy",
                                                  "chassis.yaw_rate")}
    assert first["chassis.yaw_rate"] == pytest.approx(r, abs=1e-9)
    assert first["chassis.vx"] == pytest.approx(vx, rel=1e-3)
    # the body's CG sits 0.4 m above the rigid car's and 6 mm behind it: its own vy differs
    # by the yaw rate times that lever only
    assert first["chassis.vy"] == pytest.approx(vy, abs=r * 0.01)
    # the wheels roll on their centres' forward speeds: in a left turn the left (inner)
    # wheel's centre moves at vx - r t/2, the right one's at vx + r t/2
    omega = {n: float(res[f"wheel_{n}.omega"].values[0]) for n in ("RL", "RR")}
    half_track = 0.675
    assert omega["RL"] / omega["RR"] == pytest.approx(
        (vx - r * half_track) / (vx + r * half_track), rel=1e-3)
