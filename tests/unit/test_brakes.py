"""Brakes: distribution, asymmetry, sign, continuity and derivative of the regularised torque."""

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import ValidationError

from vehdyn.components.brakes import BrakeParameters, brake_torque, brake_torque_capacities

P = BrakeParameters(max_total_torque="8 kN*m")
SIDES = (1, -1, 1, -1)


def shares(front: float) -> tuple[float, ...]:
    """Per-wheel shares of a two-axle car with `front` of the torque on the front axle."""
    return (front / 2, front / 2, (1 - front) / 2, (1 - front) / 2)


def test_distribution_sums_to_the_pedal_share_of_the_maximum():
    fl, fr, rl, rr = brake_torque_capacities(P, 0.5, shares(0.65), SIDES)
    assert fl + fr + rl + rr == pytest.approx(4000.0)
    assert fl + fr == pytest.approx(0.65 * 4000.0)
    assert fl == fr and rl == rr


def test_three_axles_share_as_given():
    caps = brake_torque_capacities(P, 1.0, (0.2, 0.2, 0.15, 0.15, 0.15, 0.15), (1, -1) * 3)
    assert sum(caps) == pytest.approx(8000.0) and caps[0] == pytest.approx(1600.0)


def test_pedal_is_clipped():
    assert sum(brake_torque_capacities(P, 1.5, shares(0.65), SIDES)) == pytest.approx(8000.0)
    assert brake_torque_capacities(P, -0.2, shares(0.65), SIDES) == [0.0, 0.0, 0.0, 0.0]


def test_asymmetric_side_factors():
    p = BrakeParameters(max_total_torque=8000.0, left_factor=0.5, right_factor=1.2)
    fl, fr, rl, rr = brake_torque_capacities(p, 1.0, shares(0.6), SIDES)
    assert fl == pytest.approx(0.5 * 2400.0) and fr == pytest.approx(1.2 * 2400.0)
    assert rl == pytest.approx(0.5 * 1600.0) and rr == pytest.approx(1.2 * 1600.0)


@given(spin=st.floats(-100.0, 100.0), cap=st.floats(0.0, 5000.0))
def test_torque_opposes_the_spin_and_is_bounded(spin, cap):
    t, _ = brake_torque(cap, spin, P.lock_speed)
    assert t * spin <= 0.0
    assert abs(t) <= cap


def test_full_capacity_outside_the_band():
    assert brake_torque(1000.0, 10.0, 0.5) == (-1000.0, 0.0)
    assert brake_torque(1000.0, -10.0, 0.5) == (1000.0, 0.0)
    assert brake_torque(1000.0, 0.0, 0.5) == (0.0, -2000.0)


@pytest.mark.parametrize("edge", [0.5, -0.5])
def test_continuous_at_the_band_edge(edge):
    inside, _ = brake_torque(1000.0, edge * (1 - 1e-9), 0.5)
    outside, _ = brake_torque(1000.0, edge * (1 + 1e-9), 0.5)
    assert inside == pytest.approx(outside, abs=1e-5)


@pytest.mark.parametrize("spin", [-3.0, -0.3, 0.0, 0.1, 0.49, 2.0])
def test_derivative_matches_a_finite_difference(spin):
    h = 1e-6
    _, d = brake_torque(1000.0, spin, 0.5)
    fd = (brake_torque(1000.0, spin + h, 0.5)[0] - brake_torque(1000.0, spin - h, 0.5)[0]) / (2 * h)
    assert d == pytest.approx(fd, rel=1e-6, abs=1e-6)


def test_validation():
    assert P.max_total_torque == 8000.0 and P.lock_speed == 0.5
    assert BrakeParameters(max_total_torque=1.0, lock_speed="60 rpm").lock_speed == pytest.approx(
        6.283185307, rel=1e-9)
    with pytest.raises(ValidationError):
        BrakeParameters(max_total_torque=0.0)
    with pytest.raises(ValidationError):
        BrakeParameters(max_total_torque=1.0, front_share=0.6)  # axles hold the shares
    with pytest.raises(ValidationError):
        BrakeParameters(max_total_torque=1.0, left_factor=-0.1)
    with pytest.raises(ValidationError):
        BrakeParameters(max_total_torque=1.0, abs=True)
