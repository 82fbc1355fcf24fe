"""Geometry of the body outline in the car figure's path panel."""

import numpy as np
import pytest

from vehdyn.vehicles.car.plots import closest_approach, footprint_outline, nearest_footprint_point

FOOTPRINT = (2.0, 1.0, 2.0)  # 2 m ahead of the CG, 1 m behind, 2 m wide


def test_the_outline_is_the_footprint_rectangle_turned_by_the_heading():
    outline = footprint_outline(10.0, 5.0, np.pi / 2, FOOTPRINT)  # heading +y
    np.testing.assert_allclose(outline[0], [9.0, 7.0], atol=1e-12)  # front left corner
    np.testing.assert_allclose(outline[2], [11.0, 4.0], atol=1e-12)  # rear right corner
    np.testing.assert_allclose(outline[-1], outline[0])


def test_the_nearest_outline_point_from_outside_and_from_inside():
    np.testing.assert_allclose(nearest_footprint_point([3.0, 0.5], 0.0, 0.0, 0.0, FOOTPRINT),
                               [2.0, 0.5])
    np.testing.assert_allclose(nearest_footprint_point([-3.0, 4.0], 0.0, 0.0, 0.0, FOOTPRINT),
                               [-1.0, 1.0])  # a corner
    np.testing.assert_allclose(nearest_footprint_point([1.8, 0.2], 0.0, 0.0, 0.0, FOOTPRINT),
                               [2.0, 0.2])  # inside: out through the nearest (front) edge
    np.testing.assert_allclose(nearest_footprint_point([0.0, 3.0], 0.0, 0.0, np.pi / 2,
                                                       FOOTPRINT), [0.0, 2.0], atol=1e-12)


def test_the_closest_approach_of_a_straight_pass_is_half_a_metre_at_the_cone():
    """Driving along y = 0 past cones at y = 1.5 m and 2.5 m: the 2 m wide body clears the
    nearer one by 0.5 m, along the whole of its length."""
    x = np.linspace(0.0, 40.0, 401)
    cones = np.array([[20.0, 1.5], [30.0, 2.5]])
    sample, cone, clearance = closest_approach(x, np.zeros_like(x), np.zeros_like(x), cones,
                                               FOOTPRINT)
    assert cone == 0 and clearance == pytest.approx(0.5)
    assert 20.0 - FOOTPRINT[0] <= x[sample] <= 20.0 + FOOTPRINT[1]
