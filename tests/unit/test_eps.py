"""The column EPS on its own: the steady torque split of the boost curve, EPS off as a plain
column, the current loop's first-order response and the driver's arms."""

import math

import pytest

from vehdyn.eps.model import EpsModel
from vehdyn.eps.params import EpsParameters
from vehdyn.eps.unit import EpsUnit

RACK_FORCE = -2000.0  # the vehicle's rack pushes back [N]; the column friction creeps for ~10 s
SPEED = 32 / 3.6


def settle(params, target=0.3, force=RACK_FORCE, time=12.0, step=0.005):
    unit = EpsUnit(params)
    unit.setup(0.0, {"wheel_angle_start": 0.0, "target_angle": target, "speed": SPEED,
                     "rack_force": force})
    t = 0.0
    while t < time - 1e-12:
        unit.do_step(t, step)
        t += step
    return unit.get_outputs()


def test_eps_off_is_a_column_the_driver_holds_against_the_rack():
    """Without assist the torsion bar carries the whole rack torque r F, and the driver's arms
    twist by that torque over their 20 N*m/rad."""
    p = EpsParameters(enabled=False)
    out = settle(p)
    load = -p.pinion_radius * RACK_FORCE  # the torque the rack puts on the column
    assert out["sensor_torque"] == pytest.approx(load, rel=1e-4)
    assert out["assist_torque"] == pytest.approx(0.0, abs=1e-9)
    assert out["driver_torque"] == pytest.approx(load, rel=1e-4)
    assert out["wheel_angle"] == pytest.approx(0.3 - load / p.driver_stiffness, rel=1e-4)


def test_eps_on_lowers_the_steady_torque_by_the_boost_curves_ratio():
    """At rest T_s + n K_m i = r F with i = slope (T_s - dead band): the sensor torque is
    (r F + n K_m slope T0) / (1 + n K_m slope)."""
    p = EpsParameters()
    out = settle(p)
    load = -p.pinion_radius * RACK_FORCE
    gain = p.gear_ratio * p.torque_constant * p.boost.slope(SPEED)
    expected = (load + gain * p.boost.dead_band) / (1.0 + gain)
    assert out["sensor_torque"] == pytest.approx(expected, rel=1e-4)
    assert out["sensor_torque"] + out["assist_torque"] == pytest.approx(load, rel=1e-4)
    assert out["sensor_torque"] < 0.5 * settle(EpsParameters(enabled=False))["sensor_torque"]


def test_the_motor_current_follows_its_command_with_the_current_loops_time_constant():
    p = EpsParameters()
    model = EpsModel(p)
    x = model.initial_state()
    x[0] = 0.05  # a twisted torsion bar: 8.6 N*m, a command far above the dead band
    from vehdyn.eps.model import EpsInputs
    u = EpsInputs(0.05, SPEED, 0.0)
    command = model.command_current(x, u)
    assert command > 0.0
    assert model.rates(x, u)[4] == pytest.approx(command / p.current_time_constant)


def test_the_boost_curve_has_a_dead_band_a_speed_falling_slope_and_a_limit():
    b = EpsParameters().boost
    assert b.current(0.4, 0.0) == 0.0
    assert b.current(-2.0, 0.0) == pytest.approx(-b.slope_at_standstill * 1.5)
    assert b.slope(b.speed_halving) == pytest.approx(0.5 * b.slope(0.0))
    assert b.current(1e3, 0.0) == b.max_current
    assert math.isclose(b.current(1.0, 20.0), -b.current(-1.0, 20.0))
