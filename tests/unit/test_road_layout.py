"""The scenario road (road.layout): heights, normals and friction of obstacles and zones, and
the polyline a road wheel rolls on."""

import numpy as np
import pytest

from vehdyn.config import validate
from vehdyn.errors import InputError
from vehdyn.road.layout import RoadSpec

X = np.linspace(-1.0, 12.0, 2601)


def road(**data):
    return validate(RoadSpec, data, "test").build()


def test_trapezoid_heights_slopes_and_band():
    r = road(obstacles=[{"shape": "trapezoid", "x": 8.0, "height": 0.3, "rise_length": 0.4,
                         "top_length": 1.0, "fall_length": 0.4, "y_max": 0.0}])
    z = r.height(X, -1.0)
    assert z.max() == pytest.approx(0.3)
    assert np.all(r.height(X, 1.0) == 0.0)  # the other side stays level
    assert r.height(8.2, -1.0) == pytest.approx(0.15)
    assert r.height(9.0, -1.0) == pytest.approx(0.3) and r.height(9.6, -1.0) == pytest.approx(0.15)
    n = r.normal(8.2, -1.0)
    assert n[0] == pytest.approx(-0.75 / np.hypot(0.75, 1.0)) and np.linalg.norm(n) == 1.0


def test_cosine_bump_integrates_to_half_its_height_times_length():
    r = road(obstacles=[{"shape": "cosine", "x": 2.0, "length": 0.457, "height": 0.0508}])
    z = r.height(X, 0.0)
    assert np.trapezoid(z, X) == pytest.approx(0.5 * 0.0508 * 0.457, rel=1e-4)
    # the slope in the normal is the derivative of the height
    x = np.array([2.1, 2.3])
    dz = (r.height(x + 1e-6, 0.0) - r.height(x - 1e-6, 0.0)) / 2e-6
    n = r.normal(x, 0.0)
    np.testing.assert_allclose(-n[:, 0] / n[:, 2], dz, rtol=1e-6)


def test_friction_zones_override_the_base_later_zones_win():
    r = road(mu=1.0, friction=[{"mu": 0.05, "x_min": 0.0, "y_max": 0.0},
                               {"mu": 0.5, "x_min": 10.0}])
    assert r.mu(-1.0, -1.0) == 1.0 and r.mu(1.0, -1.0) == 0.05 and r.mu(1.0, 1.0) == 1.0
    assert r.mu(11.0, -1.0) == 0.5


def test_the_polyline_under_a_track_stacks_obstacles_end_to_end():
    r = road(obstacles=[{"shape": "ramp", "x": 1.0, "height": 0.1, "rise_length": 1.0},
                        {"shape": "step", "x": 5.0, "height": 0.2}])
    line = r.profile_under(0.0)
    assert line.height(np.array([0.0, 1.5, 4.0, 6.0])) == pytest.approx([0.0, 0.05, 0.1, 0.3])
    assert r.height(6.0, 0.0) == pytest.approx(0.3)  # the surface agrees


def test_overlapping_obstacles_in_one_band_are_rejected():
    with pytest.raises(InputError, match="overlap"):
        road(obstacles=[{"shape": "cosine", "x": 1.0, "length": 1.0, "height": 0.1},
                        {"shape": "cosine", "x": 1.5, "length": 1.0, "height": 0.1}])
