"""Engine torque map and lag, open differentials: balance, splits, kinematics, power."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import ValidationError
from scipy.integrate import solve_ivp

from vehdyn.components.driveline import (
    DrivelineParameters,
    EngineParameters,
    engine_speed,
    engine_target_torque,
    engine_torque_rate,
    wheel_drive_torques,
)

RPM = 2.0 * math.pi / 60.0
ENGINE = EngineParameters(
    torque_curve=[["1000 rpm", "150 N*m"], ["3000 rpm", "250 N*m"], ["6000 rpm", "200 N*m"]],
    drag_torque="30 N*m", time_constant="0.2 s", idle_speed="800 rpm", max_speed="6500 rpm")


def _driveline(**kw):
    return DrivelineParameters(engine=ENGINE, gear_ratio=2.0, final_drive_ratio=3.5, **kw)


LAYOUTS = {"front": (0.5, 0.5, 0.0, 0.0), "rear": (0.0, 0.0, 0.5, 0.5),
           "all": (0.2, 0.2, 0.3, 0.3)}
"""wheel shares FL FR RL RR of the engine torque (an axle's drive_share, halved)"""


def test_table_reads_unit_strings():
    assert ENGINE.torque_curve[0] == pytest.approx((1000 * RPM, 150.0))
    assert ENGINE.max_speed == pytest.approx(6500 * RPM)


def test_full_load_is_interpolated_and_clamped():
    assert engine_target_torque(ENGINE, 1.0, 2000 * RPM) == pytest.approx(200.0)
    assert engine_target_torque(ENGINE, 1.0, 4500 * RPM) == pytest.approx(225.0)
    assert engine_target_torque(ENGINE, 1.0, 3000 * RPM) == pytest.approx(250.0)
    assert engine_target_torque(ENGINE, 1.0, 6200 * RPM) == pytest.approx(200.0)  # held
    # below idle the table is read at idle, which lies below the first row: held too
    assert engine_target_torque(ENGINE, 1.0, 0.0) == pytest.approx(150.0)
    assert engine_target_torque(ENGINE, 1.0, -50.0) == pytest.approx(150.0)


def test_below_idle_reads_the_table_at_idle():
    e = ENGINE.model_copy(update={"idle_speed": 2000 * RPM})
    assert engine_target_torque(e, 1.0, 500 * RPM) == pytest.approx(200.0)


def test_throttle_blends_full_load_and_drag_and_is_clipped():
    w = 3000 * RPM
    assert engine_target_torque(ENGINE, 0.0, w) == pytest.approx(-30.0)
    assert engine_target_torque(ENGINE, 0.5, w) == pytest.approx(0.5 * 250.0 - 0.5 * 30.0)
    assert engine_target_torque(ENGINE, 1.7, w) == pytest.approx(250.0)
    assert engine_target_torque(ENGINE, -0.3, w) == pytest.approx(-30.0)


def test_fuel_cut_above_max_speed():
    assert engine_target_torque(ENGINE, 1.0, 6600 * RPM) == pytest.approx(-30.0)
    no_drag = ENGINE.model_copy(update={"drag_torque": 0.0})
    assert engine_target_torque(no_drag, 1.0, 6600 * RPM) == 0.0
    assert engine_target_torque(ENGINE, 1.0, 6400 * RPM) == pytest.approx(200.0)


def test_first_order_lag_reaches_63_percent_after_one_time_constant():
    target, tau = 250.0, ENGINE.time_constant
    sol = solve_ivp(lambda t, y: [engine_torque_rate(y[0], target, tau)], (0.0, 5 * tau), [0.0],
                    rtol=1e-10, atol=1e-10, dense_output=True)
    assert sol.sol(tau)[0] / target == pytest.approx(1.0 - math.exp(-1.0), rel=1e-7)
    assert sol.sol(tau)[0] / target == pytest.approx(0.632, abs=1e-3)


@pytest.mark.parametrize("layout", ["front", "rear", "all"])
def test_torque_balance(layout):
    p = _driveline()
    t = wheel_drive_torques(p, 200.0, LAYOUTS[layout])
    assert sum(t) == pytest.approx(200.0 * 2.0 * 3.5 * 0.95, rel=1e-12)
    # overrun: no efficiency applied
    assert sum(wheel_drive_torques(p, -30.0, LAYOUTS[layout])) == pytest.approx(-30.0 * 7.0,
                                                                               rel=1e-12)


def test_open_differentials_split_equally_left_right():
    fl, fr, rl, rr = wheel_drive_torques(_driveline(), 100.0, LAYOUTS["front"])
    assert fl == fr > 0.0 and rl == rr == 0.0
    fl, fr, rl, rr = wheel_drive_torques(_driveline(), 100.0, LAYOUTS["rear"])
    assert rl == rr > 0.0 and fl == fr == 0.0


def test_all_wheel_split():
    fl, fr, rl, rr = wheel_drive_torques(_driveline(), 100.0, (0.15, 0.15, 0.35, 0.35))
    total = 100.0 * 7.0 * 0.95
    assert fl == fr == pytest.approx(0.15 * total)
    assert rl == rr == pytest.approx(0.35 * total)


def test_engine_speed_from_wheel_speeds():
    w = (10.0, 12.0, 20.0, 24.0)
    p = _driveline()
    assert engine_speed(p, w, LAYOUTS["front"]) == pytest.approx(7.0 * 11.0)
    assert engine_speed(p, w, LAYOUTS["rear"]) == pytest.approx(7.0 * 22.0)
    assert engine_speed(p, w, (0.25,) * 4) == pytest.approx(7.0 * 16.5)
    assert engine_speed(p, w, (0.2, 0.2, 0.3, 0.3)) == pytest.approx(
        7.0 * (0.4 * 11.0 + 0.6 * 22.0))


@given(share=st.floats(0.0, 1.0), te=st.floats(1.0, 400.0),
       w=st.tuples(*[st.floats(-50.0, 200.0)] * 6))
def test_power_at_the_wheels_is_engine_power_times_efficiency(share, te, w):
    """Kinematics and torque split are consistent: sum T_i w_i = eta T_e w_e (three axles)."""
    p = _driveline()
    shares = (share / 2, share / 2, (1 - share) / 4, (1 - share) / 4, (1 - share) / 4,
              (1 - share) / 4)
    wheels = sum(t * s for t, s in zip(wheel_drive_torques(p, te, shares), w, strict=True))
    assert wheels == pytest.approx(0.95 * te * engine_speed(p, w, shares), rel=1e-9, abs=1e-6)


def test_validation():
    rows = [[100.0, 150.0], [300.0, 250.0]]
    base = dict(time_constant=0.1, idle_speed=80.0, max_speed=600.0)
    EngineParameters(torque_curve=rows, **base)
    with pytest.raises(ValidationError, match="strictly increasing"):
        EngineParameters(torque_curve=[[100.0, 1.0], [100.0, 2.0]], **base)
    with pytest.raises(ValidationError):
        EngineParameters(torque_curve=[[100.0, 1.0]], **base)
    with pytest.raises(ValidationError):
        EngineParameters(torque_curve=[[100.0, 1.0, 3.0], [200.0, 1.0]], **base)
    with pytest.raises(ValidationError):
        EngineParameters(torque_curve=[["100 N*m", 1.0], [200.0, 1.0]], **base)
    with pytest.raises(ValidationError, match="max_speed"):
        EngineParameters(torque_curve=rows, time_constant=0.1, idle_speed=80.0, max_speed=50.0)
    with pytest.raises(ValidationError):
        _driveline(layout="rear")  # the axles hold the drive shares
    with pytest.raises(ValidationError):
        _driveline(efficiency=1.2)
    with pytest.raises(ValidationError):
        _driveline(clutch=True)
