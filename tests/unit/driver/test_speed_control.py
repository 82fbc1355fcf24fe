"""The PI speed controller started in its steady state."""

import pytest

from vehdyn.driver.speed_control import PISpeedController, SpeedControl


def test_a_controller_started_at_a_throttle_holds_it_at_zero_error():
    c = PISpeedController(SpeedControl(speed=20.0, proportional_gain=0.5, integral_gain=0.2))
    c.start_at(0.14)
    throttle, brake = c(0.0, 20.0, 1e-3)
    assert throttle == pytest.approx(0.14) and brake == 0.0


def test_a_controller_started_from_zero_gives_no_throttle_at_zero_error():
    c = PISpeedController(SpeedControl(speed=20.0))
    assert c(0.0, 20.0, 1e-3) == (0.0, 0.0)
