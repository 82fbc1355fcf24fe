"""Ride modes of the PT-91: eigen-solution of the linearised Exudyn model against the hand
calculation of vehicles.tracked_modal, and against a free-vibration run.

The static wheel-load sum (= weight) is tested in test_pt91_static.py; here only the hand
calculation's loads are checked against the model's.

Tolerances: the refined hand calculation (wheel rate with the preload term, contact in series,
W'h and tan(theta) terms, 2-DOF bounce-pitch coupling, unsprung inertia) leaves out second-order
kinematics and the arm weight's line of action, each well below 1 % of a frequency; it agrees
to 0.3 %, so 2 % is tested. Exudyn's raw linearisation (no geometric stiffness of the joint
reactions) must agree with the same calculation without the preload terms, to 1 %.
"""

import exudyn as exu
import numpy as np
import pytest
from exudyn.utilities import MarkerBodyRigid, RigidBodyInertia, TorsionalSpringDamper

from vehdyn.analysis.modal import system_modes
from vehdyn.core.solver import static_settings
from vehdyn.simulation import open_model_at_rest
from vehdyn.vehicles.tracked.modal import (
    hand_calculation,
    station_rates,
    tracked_modes,
    wheel_hop_hz,
)

G = 9.81


def test_constraint_stiffness_gives_the_pendulum_its_gravity_stiffness():
    """A rigid body on a revolute joint with a torsional spring: omega^2 = (k + m g L) / I.
    Exudyn's own linearisation misses m g L (geometric stiffness of the joint reaction)."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    length, mass, k_t = 1.0, 2.0, 10.0
    body = mbs.CreateRigidBody(referencePosition=[0.0, 0.0, -length],
                               inertia=RigidBodyInertia(mass, np.diag([1e-4] * 3)),
                               gravity=[0.0, 0.0, -G], nodeType=exu.NodeType.RotationRotationVector,
                               returnDict=True)["bodyNumber"]
    ground = mbs.CreateGround()
    mbs.CreateRevoluteJoint(itemNumbers=[ground, body], position=[0.0, 0.0, 0.0],
                            axis=[0.0, 1.0, 0.0])
    # torsional spring about y: the connector acts about the markers' z axes, turned onto y
    turn = exu.HT(rotation=np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]]),
                  translation=[0.0, 0.0, 0.0])
    m0 = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localHT=turn))
    m1 = mbs.AddMarker(MarkerBodyRigid(bodyNumber=body, localHT=turn))
    mbs.AddObject(TorsionalSpringDamper(markerNumbers=[m0, m1], stiffness=k_t))
    mbs.Assemble()
    assert mbs.SolveStatic(static_settings())  # vehdyn's preset: no solution file
    inertia = mass * length**2 + 1e-4
    full = system_modes(mbs).frequencies
    raw = system_modes(mbs, constraint_stiffness=False).frequencies
    assert full == pytest.approx([np.sqrt((k_t + mass * G * length) / inertia) / (2 * np.pi)],
                                 rel=1e-6)
    assert raw == pytest.approx([np.sqrt(k_t / inertia) / (2 * np.pi)], rel=1e-6)


@pytest.fixture(scope="module")
def pt91():
    sim = open_model_at_rest("pt91")
    sim.solve_static()
    return sim


@pytest.mark.slow
def test_hand_calculation_uses_the_model_static_loads(pt91):
    rates = station_rates(pt91.model, G)
    np.testing.assert_allclose(rates.load, pt91.static_wheel_loads(), rtol=1e-3)


@pytest.mark.slow
def test_bounce_and_pitch_agree_with_the_hand_calculation(pt91):
    model = tracked_modes(pt91)
    hand = hand_calculation(pt91.model, G)
    assert model.bounce != model.pitch
    assert model.hull_fractions[2, model.bounce] > 0.8  # hull z
    assert model.hull_fractions[4, model.pitch] > 0.8  # hull pitch
    assert model.bounce_hz == pytest.approx(hand.bounce_hz, rel=0.02)
    assert model.pitch_hz == pytest.approx(hand.pitch_hz, rel=0.02)
    assert model.roll_hz == pytest.approx(hand.roll_hz, rel=0.02)
    # 15 DOF with the x/y/yaw restraint: 3 ride modes, then 12 wheel-hop modes far above
    f = model.modes.frequencies
    assert len(f) == 15 and np.all(f > 0.0)
    np.testing.assert_allclose(np.sort(f[3:]), np.sort(wheel_hop_hz(pt91.model, G)), rtol=0.01)


@pytest.mark.slow
def test_exudyn_raw_linearisation_lacks_exactly_the_preload_terms(pt91):
    """Without the joint-reaction stiffness the model matches the hand calculation without the
    preload terms; the textbook k_t / (L cos theta)^2 estimate is therefore 13-24 % high."""
    raw = tracked_modes(pt91, constraint_stiffness=False)
    elastic = hand_calculation(pt91.model, G, preload=False)
    assert raw.bounce_hz == pytest.approx(elastic.bounce_hz, rel=0.01)
    assert raw.pitch_hz == pytest.approx(elastic.pitch_hz, rel=0.01)
    np.testing.assert_allclose(raw.modes.frequencies[3:], wheel_hop_hz(pt91.model, G, False),
                               rtol=1e-3)


@pytest.mark.slow
def test_released_restraint_adds_three_rigid_body_modes(pt91):
    restrained = tracked_modes(pt91)
    free = tracked_modes(pt91, restrained=False)
    assert free.rigid_body_modes() == 3 and restrained.rigid_body_modes() == 0
    assert free.bounce_hz == pytest.approx(restrained.bounce_hz, rel=1e-3)
    assert free.pitch_hz == pytest.approx(restrained.pitch_hz, rel=1e-3)


def _fit_two_modes(t, signal, guess):
    """Frequencies [Hz] of a two-mode free decay fitted to a signal."""
    from scipy.optimize import curve_fit

    def decay(t, c, *p):
        out = c
        for f, zeta, a, b in zip(*[iter(p)] * 4, strict=True):
            w = 2 * np.pi * f
            out = out + np.exp(-zeta * w * t) * (a * np.cos(w * t) + b * np.sin(w * t))
        return out

    s = float(np.std(signal))
    p0 = [float(np.mean(signal))]
    for f in guess:
        p0 += [f, 0.0, 0.0, s]
    popt, _ = curve_fit(decay, t, signal, p0=p0, maxfev=20000)
    return popt[1::4]


@pytest.mark.slow
def test_free_vibration_run_oscillates_at_the_modal_frequencies():
    """Exudyn's integrator on the full nonlinear model (dampers, bar damping and track friction
    off, contact damping kept) after a vertical kick: the hull moves at the eigenfrequencies
    with the joint-reaction stiffness, not at Exudyn's raw linearisation (13-15 % higher)."""
    overrides = ["initial_vertical_velocity=0.05", "solver.end_time=12",
                 "model.dampers.damping='0 N*m*s/rad'", "model.torsion_bar.damping='0 N*m*s/rad'",
                 "model.contact.rolling_resistance=0", "model.contact.lateral_friction=0"]
    sim = open_model_at_rest("pt91", overrides)
    sim.solve_static()
    modes = tracked_modes(sim)
    raw = tracked_modes(sim, constraint_stiffness=False)
    result = sim.run()
    z = result["hull.z"]
    t = z[z.dims[0]].values
    fitted = _fit_two_modes(t, z.values, [modes.bounce_hz, modes.pitch_hz])
    assert fitted[0] == pytest.approx(modes.bounce_hz, rel=0.005)
    assert fitted[1] == pytest.approx(modes.pitch_hz, rel=0.005)
    assert fitted[0] < 0.9 * raw.bounce_hz and fitted[1] < 0.9 * raw.pitch_hz
