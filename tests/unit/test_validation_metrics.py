"""Validation metrics and the ISO/TS 18571 rating, on hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vehdyn.analysis.validation_metrics import (
    ISO18571,
    Iso18571Parameters,
    coefficient_of_determination,
    compare,
    correlation,
    corridor_score,
    dtw_warp,
    iso18571_grade,
    iso18571_rating,
    magnitude_error,
    normalised_rms_error,
    peak_and_time,
    peak_error,
    phase_alignment,
    phase_score,
    rms_error,
    slope_error,
    smoothed_derivative,
)

DT = 0.01  # sample interval [s]
T = np.arange(201) * DT  # 0 .. 2 s, N = 201


def _gaussian(t, centre, width=0.05):
    return np.exp(-0.5 * ((t - centre) / width) ** 2)


def _response(t):
    """A damped, non-periodic oscillation (no shift correlates like the unshifted signal)."""
    return np.exp(-1.5 * t) * np.sin(2.0 * np.pi * (1.0 + 0.8 * t) * t) + 0.3 * t


# ---------------------------------------------------------------------------------------------
# Elementary errors
# ---------------------------------------------------------------------------------------------


def test_peak_is_signed_value_of_largest_magnitude():
    assert peak_and_time(np.array([0.0, 1.0, 2.0]), np.array([1.0, -3.0, 2.0])) == (-3.0, 1.0)


def test_peak_error_relative_value_and_time():
    t = np.array([0.0, 0.1, 0.2, 0.3])
    err = peak_error(t, np.array([0.0, 2.0, 0.0, 0.0]), np.array([0.0, 0.0, 2.5, 0.0]))
    assert err.relative_value == pytest.approx(0.25)
    assert err.time == pytest.approx(0.1)
    assert math.isnan(peak_error(t, np.zeros(4), np.ones(4)).relative_value)


def test_rms_nrmse_correlation_r2_on_small_arrays():
    meas = np.array([0.0, 1.0, 2.0, 3.0])
    sim = np.array([1.0, 1.0, 3.0, 3.0])
    # differences 1, 0, 1, 0 -> mean square 0.5; measured range 3
    assert rms_error(meas, sim) == pytest.approx(math.sqrt(0.5))
    assert normalised_rms_error(meas, sim) == pytest.approx(math.sqrt(0.5) / 3.0)
    # deviations (-1.5, -0.5, 0.5, 1.5) and (-1, -1, 1, 1): 4 / sqrt(5 * 4)
    assert correlation(meas, sim) == pytest.approx(4.0 / math.sqrt(20.0))
    # SS_res = 2, SS_tot = 5
    assert coefficient_of_determination(meas, sim) == pytest.approx(0.6)


def test_undefined_normalisations_give_nan():
    flat = np.ones(4)
    sim = np.array([1.0, 2.0, 3.0, 4.0])
    assert math.isnan(normalised_rms_error(flat, sim))
    assert math.isnan(correlation(flat, sim))
    assert math.isnan(coefficient_of_determination(flat, sim))


def test_mismatched_inputs_are_rejected():
    with pytest.raises(ValueError):
        rms_error(np.zeros(3), np.zeros(4))
    with pytest.raises(ValueError):
        iso18571_rating(np.array([0.0, 0.1, 0.3]), np.zeros(3), np.zeros(3))


# ---------------------------------------------------------------------------------------------
# ISO/TS 18571 parts
# ---------------------------------------------------------------------------------------------


def test_identical_signals_rate_one_with_zero_errors():
    y = _response(T)
    rating = iso18571_rating(T, y, y)
    assert rating[:5] == pytest.approx((1.0, 1.0, 1.0, 1.0, 1.0))
    assert rating.grade == "excellent"
    assert rating.shift == 0.0
    table = compare(T, y, y)
    assert all(isinstance(v, float) for v in table.values())
    for key in ("rms_error", "nrmse", "peak_value_error", "peak_time_error", "iso_shift"):
        assert table[key] == 0.0
    assert table["correlation"] == pytest.approx(1.0)
    assert table["r2"] == 1.0
    assert table["iso_overall"] == pytest.approx(1.0)


@pytest.mark.parametrize(
    ("offset", "expected"),
    [
        (0.04, 1.0),  # inside the inner corridor (0.05 T_norm)
        (0.275, 0.25),  # ((0.5 - 0.275) / (0.5 - 0.05))^2
        (0.6, 0.0),  # outside the outer corridor (0.5 T_norm)
    ],
)
def test_corridor_score_of_a_constant_offset(offset, expected):
    y = _response(T)
    t_norm = np.max(np.abs(y))
    assert corridor_score(y, y + offset * t_norm) == pytest.approx(expected)
    assert iso18571_rating(T, y, y - offset * t_norm).corridor == pytest.approx(expected)


@pytest.mark.parametrize("lag", [10, -10])
def test_known_time_shift_is_found_and_scored(lag):
    meas = _gaussian(T, 0.8)
    sim = _gaussian(T, 0.8 + lag * DT)
    rating = iso18571_rating(T, meas, sim)
    assert abs(rating.shift - lag * DT) <= DT
    # E_P = (eps_P N - |n|) / (eps_P N), eps_P N = 0.2 * 201 = 40.2
    assert rating.phase == pytest.approx((40.2 - 10.0) / 40.2)
    # after the phase correction the curves coincide
    assert rating.magnitude == pytest.approx(1.0, abs=1e-6)
    assert rating.slope == pytest.approx(1.0, abs=1e-6)


def test_phase_search_keeps_zero_shift_for_a_periodic_signal():
    y = np.sin(2.0 * np.pi * 5.0 * T[:200])  # period 20 samples, shifts up to 40 tried
    assert phase_alignment(y, y).lag == 0


def test_phase_score_formula():
    assert phase_score(0, 100) == 1.0
    assert phase_score(10, 100) == pytest.approx(0.5)  # (20 - 10) / 20
    assert phase_score(-10, 100, kp=2.0) == pytest.approx(0.25)
    assert phase_score(20, 100) == 0.0
    assert phase_score(25, 100) == 0.0


def test_dtw_warps_a_repeated_sample_and_respects_the_band():
    meas = np.array([0.0, 1.0, 1.0, 2.0])
    sim = np.array([0.0, 0.0, 1.0, 2.0])
    # unique zero-cost path (0,0) (0,1) (1,2) (2,2) (3,3)
    meas_w, sim_w = dtw_warp(meas, sim, band=1.0)
    np.testing.assert_array_equal(meas_w, [0.0, 0.0, 1.0, 1.0, 2.0])
    np.testing.assert_array_equal(sim_w, [0.0, 0.0, 1.0, 1.0, 2.0])
    assert magnitude_error(meas, sim, band=1.0) == 0.0
    # a band radius of 1 sample (ceil(0.1 * 4)) leaves only the diagonal: |1 - 0| / 4
    meas_w, sim_w = dtw_warp(meas, sim, band=0.1)
    np.testing.assert_array_equal(meas_w, meas)
    assert magnitude_error(meas, sim, band=0.1) == pytest.approx(0.25)


def test_scaled_pulse_gives_hand_computed_scores():
    # a rectangular pulse of height 2 over 30 of 101 samples, simulated 20 % too high:
    # no warping can lower the squared cost, so the DTW path is the diagonal
    meas = np.zeros(101)
    meas[30:60] = 2.0
    sim = 1.2 * meas
    t = np.arange(101) * DT
    assert magnitude_error(meas, sim) == pytest.approx(0.2)
    assert slope_error(meas, sim, DT) == pytest.approx(0.2)
    rating = iso18571_rating(t, meas, sim)
    assert rating.shift == 0.0
    z = (71.0 + 30.0 * (0.6 / 0.9) ** 2) / 101.0  # |d| = 0.4 between 0.1 and 1.0
    assert rating.corridor == pytest.approx(z)
    assert rating.phase == 1.0
    assert rating.magnitude == pytest.approx((0.5 - 0.2) / 0.5)
    assert rating.slope == pytest.approx((2.0 - 0.2) / 2.0)
    assert rating.overall == pytest.approx(0.4 * z + 0.2 * (1.0 + 0.6 + 0.9))
    assert rating.grade == iso18571_grade(rating.overall) == "good"


def test_smoothed_derivative_window_shrinks_at_the_ends():
    ramp = 3.0 * np.arange(20) * 0.5
    np.testing.assert_allclose(smoothed_derivative(ramp, 0.5), 3.0)
    step = np.ones(20)
    step[0] = 0.0  # central differences: 1 at index 0 (one-sided), 0.5 at index 1
    d = smoothed_derivative(step, 1.0)
    expected = [1.0, 1.5 / 3, 1.5 / 5, 1.5 / 7, 1.5 / 9, 0.5 / 9, 0.0]
    np.testing.assert_allclose(d[:7], expected, atol=1e-15)


def test_parameters_change_the_weights():
    meas = np.zeros(101)
    meas[30:60] = 2.0
    t = np.arange(101) * DT
    only_corridor = Iso18571Parameters(weights=(1.0, 0.0, 0.0, 0.0))
    rating = iso18571_rating(t, meas, 1.2 * meas, only_corridor)
    assert rating.overall == pytest.approx(rating.corridor)
    assert ISO18571.weights == (0.4, 0.2, 0.2, 0.2)


@pytest.mark.parametrize(
    ("overall", "grade"),
    [
        (1.0, "excellent"),
        (0.95, "excellent"),
        (0.94, "good"),
        (0.81, "good"),
        (0.80, "fair"),
        (0.59, "fair"),
        (0.58, "poor"),
        (0.0, "poor"),
    ],
)
def test_grade_bands(overall, grade):
    assert iso18571_grade(overall) == grade
