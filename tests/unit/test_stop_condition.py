"""The stop condition of a run: when a vehicle counts as having stood still."""

import pytest

from vehdyn.config import validate
from vehdyn.core.solver import SolverParameters, StopCondition, StopMonitor
from vehdyn.errors import InputError


def feed(monitor, samples, dt=0.1):
    """Times [s] at which the monitor says stop, for (speed [m/s], braking) per step."""
    return [round(k * dt, 6) for k, (speed, braking) in enumerate(samples)
            if monitor(k * dt, speed, braking)]


def test_a_car_standing_before_the_brake_does_not_stop_the_run():
    m = StopMonitor(StopCondition(speed_below=0.1, after="brake", hold=0.2))
    assert feed(m, [(0.0, False)] * 10) == []
    assert m.note(5.0, 5.0) == ("the run ends at its time limit end_time = 5 s before the vehicle "
                           "stood still (below 0.1 m/s after the brake application)")


def test_the_run_stops_once_the_car_has_stood_for_the_hold_time_after_the_brake():
    m = StopMonitor(StopCondition(speed_below=0.1, after="brake", hold=0.2))
    samples = [(5.0, False), (3.0, True), (1.0, True), (0.05, True), (0.2, True),
               (0.05, True), (0.04, True), (0.03, True), (0.0, True)]
    # the speed rises again at 0.4 s: the standstill counts from 0.5 s on, 0.2 s later
    assert feed(m, samples)[0] == pytest.approx(0.7)
    assert m.note(0.7, 40.0) == ("the run ends at 0.7 s: the vehicle has stood still (below "
                            "0.1 m/s for 0.2 s after the brake application)")


def test_after_start_counts_from_the_first_step():
    m = StopMonitor(StopCondition(speed_below=0.5, after="start", hold=0.0))
    assert feed(m, [(1.0, False), (0.4, False)]) == [pytest.approx(0.1)]


def test_the_stop_is_read_from_the_solver_table_with_units():
    p = validate(SolverParameters, {"end_time": "40 s", "stop": {"speed_below": "1 km/h",
                                                                 "hold": "200 ms"}}, "x.toml")
    assert p.stop.speed_below == pytest.approx(1 / 3.6) and p.stop.hold == pytest.approx(0.2)
    assert p.stop.after == "brake"
    with pytest.raises(InputError, match="solver.stop|stop"):
        validate(SolverParameters, {"stop": {"speed_below": "-1 m/s"}}, "x.toml")
