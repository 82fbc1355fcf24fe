import math

import numpy as np
import pytest

from vehdyn.driver.inputs import VehicleState
from vehdyn.driver.path import PathSpec, ReferencePath
from vehdyn.driver.path_follower import PathFollower, PathFollowing
from vehdyn.driver.spec import DriverSpec
from vehdyn.driver.speed_control import PISpeedController, SpeedControl

FOOT = (2.1, 2.4, 1.8)


def test_projection_and_lateral_offset_on_a_circle():
    path = PathSpec(kind="circle", radius=50.0, laps=1).build(FOOT)
    assert path.length == pytest.approx(2 * math.pi * 50.0, rel=1e-4)
    # a point 1 m outside the circle a quarter lap on: offset -1 (right of the path)
    assert path.lateral_offset(51.0, 50.0) == pytest.approx(-1.0, abs=2e-3)
    assert path.project(51.0, 50.0) == pytest.approx(0.5 * math.pi * 50.0, rel=1e-3)


def test_points_beyond_the_ends_continue_straight():
    path = ReferencePath([0.0, 10.0], [0.0, 0.0])
    assert path.point(15.0) == pytest.approx((15.0, 0.0))
    assert path.point(-2.0) == pytest.approx((-2.0, 0.0))


def test_pure_pursuit_angle_of_a_car_beside_a_straight_path():
    # a car 1 m right of the line, aim point d = 10 m ahead: kappa = 2*1/(10^2 + 1)
    spec = PathFollowing(path=PathSpec(kind="straight", offset=1.0), preview_time=0.5,
                         min_preview=1.0, prediction_time=0.0, reaction_delay=0.0,
                         characteristic_speed=1e6, steering_ratio=16.0)
    follower = PathFollower(spec, 2.8, FOOT, 1e-3)
    state = VehicleState(0.0, 0.0, 0.0, 0.0, 20.0, 0.0, 0.0, 0.0)
    follower._start(state)
    expected = 16.0 * math.atan(2.8 * 2.0 * 1.0 / 101.0)
    assert follower.target(state) == pytest.approx(expected, rel=1e-3)


def test_a_path_planned_before_the_run_still_starts_at_the_car():
    spec = PathFollowing(path=PathSpec(kind="straight", offset=0.0), prediction_time=0.0,
                         reaction_delay=0.0)
    follower = PathFollower(spec, 2.8, FOOT, 1e-3)
    follower.prepare()  # as the simulation does before the run
    start = VehicleState(0.0, -1.4, 2.0, 0.3, 20.0, 0.0, 0.0, 0.05)
    follower(start, 1e-3)
    # the course frame is the car's start: origin and heading, the wheel angle it holds
    assert follower.origin == (-1.4, 2.0, 0.3) and follower.angle == pytest.approx(0.05)
    assert follower.course_frame(start) == pytest.approx((0.0, 0.0, 0.0))


def test_reaction_delay_and_rate_limit():
    spec = PathFollowing(path=PathSpec(kind="straight", offset=1.0), reaction_delay=0.05,
                         max_steering_rate=1.0, prediction_time=0.0)
    follower = PathFollower(spec, 2.8, FOOT, 0.01)
    state = VehicleState(0.0, 0.0, 0.0, 0.0, 20.0, 0.0, 0.0, 0.0)
    angles = [follower(state._replace(time=0.01 * k), 0.01) for k in range(10)]
    assert angles[:5] == [0.0] * 5  # the command reaches the wheel after 5 steps
    assert np.allclose(np.diff(angles[5:]), 0.01)  # at the rate limit 1 rad/s


def test_speed_controller_follows_a_profile_and_releases():
    spec = SpeedControl(speed=10.0, profile={"shape": "step", "value": 10.0, "amplitude": 5.0,
                                             "duration": 10.0})
    assert spec.target(5.0) == pytest.approx(12.5)
    throttle, brake = PISpeedController(spec)(5.0, 10.0, 0.01)
    assert throttle > 0.0 and brake == 0.0


def test_path_following_excludes_a_steering_signal():
    with pytest.raises(ValueError, match="either"):
        DriverSpec(steering={"shape": "step", "amplitude": 0.1}, path_following={})
