"""ISO 8608 random road: the standard's PSD, the seeded profile, the road a tracked vehicle
drives, and the disc contact at its shallow concave vertices."""

import numpy as np
import pytest

from vehdyn.analysis.spectra import welch_psd
from vehdyn.errors import InputError
from vehdyn.road import disc_contact_compiled as C
from vehdyn.road import iso8608
from vehdyn.road.disc_contact import DiscContactParameters, DiscGroundContact
from vehdyn.road.layout import RoadSpec
from vehdyn.road.profile import GroundProfile, stacked_segments
from vehdyn.scenario import load_scenario


def test_class_c_psd_is_the_standards_geometric_mean_with_waviness_two():
    assert iso8608.displacement_psd(0.1, "C") == pytest.approx(256e-6)  # m^3 at n0
    assert iso8608.displacement_psd(1.0, "C") == pytest.approx(256e-6 / 100)  # (n/n0)^-2
    assert iso8608.displacement_psd(0.1, "D") == pytest.approx(4 * 256e-6)  # classes x4


def test_profile_variance_is_the_psd_integrated_over_the_band():
    length = 200.0
    x = np.arange(0.0, length, 0.05)
    z = iso8608.random_profile(x, length, seed=3)
    # the harmonics are periodic over the length: the sample variance is their mean squares
    assert np.var(z) == pytest.approx(iso8608.band_variance(length), rel=0.02)
    # analytic integral of Gd(n0) (n/n0)^-2 over the harmonics' cells, 3/L - 1/(2L) (the first
    # harmonic at or above 0.011 cycles/m) to 2.83 + 1/(2L) cycles/m
    n_lo, n_hi = 2.5 / length, 2.83 + 0.5 / length
    analytic = 256e-6 * 0.1 ** 2 * (1 / n_lo - 1 / n_hi)
    assert iso8608.band_variance(length) == pytest.approx(analytic, rel=0.02)


def test_welch_psd_of_a_long_profile_follows_class_c():
    length = 2000.0
    x = np.arange(0.0, length, 0.05)
    z = iso8608.random_profile(x, length, seed=11)
    n, g = welch_psd(x, z, 50.0)  # 'time' in m: spatial frequency [cycles/m], PSD [m^3]
    band = (n > 0.05) & (n < 2.0)
    ratio = g[band] / iso8608.displacement_psd(n[band])
    assert np.exp(np.mean(np.log(ratio))) == pytest.approx(1.0, abs=0.15)


def test_same_seed_same_road_other_seed_other_road():
    x = np.linspace(0.0, 50.0, 501)
    a = iso8608.random_profile(x, 50.0, seed=1)
    np.testing.assert_array_equal(a, iso8608.random_profile(x, 50.0, seed=1))
    assert abs(np.corrcoef(a, iso8608.random_profile(x, 50.0, seed=2))[0, 1]) < 0.5


def _two_tracks() -> RoadSpec:
    return RoadSpec.model_validate({"random": [
        {"seed": 1, "x_start": 6.0, "length": 40.0, "y_min": 0.0},
        {"seed": 2, "x_start": 6.0, "length": 40.0, "y_max": -0.001}]})


def test_each_track_has_its_own_profile_faded_to_level_ground():
    road = _two_tracks().build()
    left, right = road.profile_under(1.395), road.profile_under(-1.395)
    assert not np.allclose(left.points[:, 1], right.points[:, 1])
    assert left.height(6.0)[0] == 0.0 and left.height(46.0)[0] == 0.0
    assert left.height(3.0)[0] == 0.0 and left.height(60.0)[0] == 0.0
    x = np.linspace(10.0, 42.0, 200)
    np.testing.assert_allclose(road.height(x, np.full_like(x, 1.395)), left.height(x))
    assert 0.005 < float(np.std(left.height(x))) < 0.05  # class C: centimetres


def test_random_profile_cannot_share_its_band():
    with pytest.raises(ValueError, match="same lateral band"):
        RoadSpec.model_validate({"random": [{"seed": 1}], "obstacles": [
            {"shape": "step", "x": 1.0, "height": 0.1}]})


def test_a_car_on_a_random_road_is_bad_input():
    with pytest.raises(InputError, match="road.random: random road profiles are for tracked"):
        load_scenario("sedan_straight_step_steer", ["road.random=[{seed = 1}]"])


def _disc_on(profile: GroundProfile) -> DiscGroundContact:
    p = DiscContactParameters(radius=np.array([0.375]), stiffness=np.array([4e6]),
                              damping=np.array([1e4]), rolling_resistance=np.array([0.04]),
                              lateral_friction=np.array([0.6]))
    return DiscGroundContact(stacked_segments([profile]), p)


def test_a_disc_passing_a_shallow_concave_vertex_feels_no_force_jump():
    # a 3 % valley: before the blending the force doubled (+36 kN) over the vertex
    contact = _disc_on(GroundProfile(np.array([[0.0, 0.03], [1.0, 0.0], [2.0, 0.03]])))
    x = np.linspace(0.8, 1.2, 4001)
    z = 0.375 - 0.009 + 0.03 * np.abs(x - 1.0)  # 9 mm into the ground along the valley
    centre = np.column_stack([x, np.zeros_like(x), z])
    fz = np.array([contact.forces(c[None], np.zeros((1, 3))).force[0, 2] for c in centre])
    assert np.max(np.abs(np.diff(fz))) < 200.0  # N per 0.1 mm
    assert fz.max() < 1.05 * 4e6 * 0.009  # one contact of 9 mm, not two


def test_compiled_contact_equals_the_reference_on_a_random_road():
    road = _two_tracks().build()
    profiles = [road.profile_under(1.395), road.profile_under(-1.395)]
    p = DiscContactParameters(radius=np.full(2, 0.375), stiffness=np.full(2, 4e6),
                              damping=np.full(2, 1e4), rolling_resistance=np.full(2, 0.04),
                              lateral_friction=np.full(2, 0.6))
    contact = DiscGroundContact(stacked_segments(profiles), p)
    geometry, law, v_eps = C.pack(contact)
    rng = np.random.default_rng(5)
    for _ in range(200):
        x = rng.uniform(8.0, 44.0, 2)
        z = np.array([pr.height(xi)[0] for pr, xi in zip(profiles, x, strict=True)])
        centre = np.column_stack([x, [1.395, -1.395], z + 0.375 - rng.uniform(0, 0.02, 2)])
        velocity = rng.normal(0.0, [1.0, 0.05, 0.3], (2, 3))
        ref = contact.forces(centre, velocity)
        out = C.evaluate(centre, velocity, geometry, law, v_eps, np.zeros((2, C.OUT_SIZE)))
        np.testing.assert_allclose(out[:, C.FORCE:C.FORCE + 3], ref.force, rtol=1e-10,
                                   atol=1e-6)
        np.testing.assert_allclose(out[:, C.K_ZZ], ref.tangent_stiffness[:, 2, 2],
                                   rtol=1e-10, atol=1e-6)
