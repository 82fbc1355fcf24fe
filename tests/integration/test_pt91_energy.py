"""Without damping, friction or drive, on level ground, the PT-91 conserves energy."""


from vehdyn.scenario import scenario_at_rest
from vehdyn.simulation import Simulation

from .energy import mechanical_energy

UNDAMPED = ["model.torsion_bar.damping=0", "model.dampers.damping=0", "model.contact.damping=0",
            "model.contact.rolling_resistance=0", "model.contact.lateral_friction=0",
            "initial_vertical_velocity=0.1", "solver.spectral_radius=1.0", "solver.end_time=3"]


def _energy_variation(extra):
    scenario, model = scenario_at_rest("pt91", UNDAMPED + extra)
    sim = Simulation(scenario, model)
    result = sim.run()
    energy = mechanical_energy(sim, sim.recorder)
    oscillation = 0.5 * model.hull.mass_total * 0.1**2  # initial kinetic energy [J]
    return (energy.max() - energy.min()) / oscillation, result


def test_energy_is_conserved_with_tight_newton_tolerance():
    """Generalized-alpha with spectral radius 1 is the trapezoidal rule: it conserves the
    energy of a linear undamped system exactly; the contact acts inside Newton and the
    nonlinearity here is only the rigid-body kinematics. Tolerance: 0.1 % of the oscillation
    energy over 3 s (~3 bounce periods); measured 8e-5."""
    variation, result = _energy_variation(["solver.relative_tolerance=1e-8"])
    assert result.kpis["peak_hull_heave"] > 0.01  # it really oscillates
    assert variation < 1e-3


def test_energy_error_of_the_default_newton_tolerance_is_small():
    """The default Newton tolerance (1e-4) lets the energy wander by a few % of the oscillation
    energy: where Newton stops within its tolerance differs from step to step, and so does the
    wander with the Jacobian Newton uses (3.1 % with the tracked vehicle's Jacobian refreshed
    every 50 steps, 1.2 % with Exudyn's stale one, 2.3 % and 4.7 % refreshed every 100 and 250
    steps; 8e-5 at 1e-8 whatever the Jacobian). Bound it at 5 % so a regression shows up."""
    variation, _ = _energy_variation([])
    assert variation < 5e-2
