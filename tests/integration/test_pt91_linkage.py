"""The optional lever-and-rod damper linkage of seed 003, Fig. 7, as a constrained loop."""

import numpy as np
import pytest

import vehdyn
from vehdyn.scenario import load_scenario
from vehdyn.simulation import Simulation

LINKAGE = ["model.dampers.linkage.lever_length='0.2 m'",
           "model.dampers.linkage.lever_height='0.25 m'",
           "model.dampers.linkage.lever_mass='8 kg'"]
SHORT = ["solver.end_time=9"]


def test_linkage_closes_loops_without_adding_freedom():
    """Per damper a lever body (6 coordinates), a revolute joint (5) and a rod (1 distance
    equation): n grows by 36 and m by 36 for the 6 dampers, DOF stays 18, nothing redundant."""
    scenario, model = load_scenario("pt91_obstacle_right", LINKAGE)
    sim = Simulation(scenario, model)
    info = sim.info()
    assert info["n_coordinates"] == 78 + 6 * 6
    assert info["n_constraint_equations"] == 60 + 6 * 6
    assert info["dof"] == 18 and info["redundant_constraints"] == 0
    assert info["total_mass"] == pytest.approx(46220.0)
    np.testing.assert_allclose(info["cg_vehicle_frame"], [2.654, 0.005, 0.270], atol=1e-9)
    report = sim.dae()
    assert report.residual_dynamics < 1e-6 and np.abs(report.accelerations).max() < 1e-6


@pytest.mark.slow
def test_parallelogram_linkage_acts_like_the_direct_damper():
    """With a ratio-1 parallelogram the lever turns exactly as the arm: the same damper torque
    and the same motion, up to the small lever inertia."""
    direct = vehdyn.run("pt91_obstacle_right", SHORT)
    linked = vehdyn.run("pt91_obstacle_right", SHORT + LINKAGE)
    for name in ("peak_pitch", "peak_roll", "peak_wheel_travel"):
        assert linked.kpis[name] == pytest.approx(direct.kpis[name], rel=1e-3), name
    # the same torque history: the RMS difference is 1.3 % of the RMS torque (the impacts on
    # the obstacle's edges shift by a sample or two with the lever's inertia)
    a, b = direct["damper_R1.torque"].values, linked["damper_R1.torque"].values
    assert np.sqrt(np.mean((a - b) ** 2)) < 0.03 * np.sqrt(np.mean(a**2))
