"""Simulation facade: joins a vehicle, a scenario and the solver, returns a Result.

    sim = Simulation(scenario, model)      # validated objects, see scenario.load_scenario
    sim.build()                            # Exudyn system, inspectable (see core.dae)
    sim.solve_static()                     # static equilibrium (restraint + ground springs)
    result = sim.run()                     # dynamic run from that equilibrium
"""

from __future__ import annotations

import exudyn as exu
import numpy as np

from .analysis.tracked_kpis import KPI_UNITS, tracked_kpis
from .analysis.tracked_plots import plot_tracked
from .core.dae import DaeReport, inspect_dae
from .core.recorder import Recorder
from .core.solver import INTERRUPTED, progress_hook, run_stats, solve_dynamic, solve_static
from .errors import InputError, SimulationError
from .results import Result
from .road.disc_contact import DiscGroundContact
from .road.profile import stacked_segments
from .scenario import TrackedScenario
from .vehicles.tracked import (
    TrackedVehicle,
    build_tracked_vehicle,
    station_names,
    wheel_positions_xy,
)
from .vehicles.tracked_channels import tracked_channels
from .vehicles.tracked_info import model_info
from .vehicles.tracked_loads import TrackedLoads
from .vehicles.tracked_params import TrackedVehicleParameters


class Simulation:
    """A tracked-vehicle scenario on Exudyn.

    Args:
        scenario: validated scenario
        model: validated vehicle parameters
        progress: callable(fraction) reporting progress in [0, 1], or None
    """

    def __init__(self, scenario: TrackedScenario, model: TrackedVehicleParameters,
                 progress=None):
        self.scenario = scenario
        self.model = model
        self.progress = progress
        self.mbs = None
        self.vehicle: TrackedVehicle | None = None
        self.loads: TrackedLoads | None = None
        self.static_done = False

    # -- assembly -------------------------------------------------------------------------
    def build(self) -> TrackedVehicle:
        """Create the Exudyn system and assemble it (static mode: restraint and springs on)."""
        self._container = exu.SystemContainer()
        self.mbs = self._container.AddSystem()
        s = self.scenario
        profiles = [s.ground.for_station(n).build() for n in station_names(self.model)]
        x0 = wheel_positions_xy(self.model)[:, 0]
        heights = [float(p.height(x)[0]) for p, x in zip(profiles, x0, strict=True)]
        self.vehicle = build_tracked_vehicle(self.mbs, self.model, s.gravity, heights)
        contact = DiscGroundContact(stacked_segments(profiles), self.vehicle.contact_parameters())
        self.mbs.Assemble()  # coordinate indices exist only after assembly
        self.loads = TrackedLoads(self.mbs, self.vehicle, contact, s.speed_control, s.solver.step,
                                  gravity=s.gravity)
        return self.vehicle

    # -- static ---------------------------------------------------------------------------
    def solve_static(self) -> None:
        """Static equilibrium; afterwards the solution is the initial state of the run."""
        if self.mbs is None:
            self.build()
        mbs = self.mbs
        self.vehicle.set_static_mode(mbs, True)
        solve_static(mbs, "check that every wheel touches the ground at the start")
        q = mbs.systemData.GetODE2Coordinates()
        mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
        self.static_done = True

    def static_wheel_loads(self) -> np.ndarray:
        """Ground normal force of each station in the current state, from the contact law [N]."""
        q = self.mbs.systemData.GetODE2Coordinates()
        v = np.zeros_like(q)
        pos, vel = self.loads.wheel_states(q, v)
        return self.loads.contact.forces(pos, vel).normal_force

    def dae(self) -> DaeReport:
        """M, B, lambda, g, h' of the dynamic system at static equilibrium (seed eq. (7)).

        The static restraint and ground springs are switched off and the contact loads of the
        run are applied at the equilibrium state, so this is the DAE the integrator solves.
        """
        if not self.static_done:
            self.solve_static()
        mbs = self.mbs
        self.vehicle.set_static_mode(mbs, False)
        q = mbs.systemData.GetODE2Coordinates()
        mbs.systemData.SetODE2Coordinates_t(np.zeros_like(q))
        self.loads.apply(mbs, q, np.zeros_like(q), drive=False)
        return inspect_dae(mbs)

    def info(self) -> dict:
        """Bodies, joints, force elements, coordinates, constraints, DOF, mass and CG."""
        if self.mbs is None:
            self.build()
        return model_info(self.mbs, self.vehicle, self.dae())

    # -- dynamic --------------------------------------------------------------------------
    def _initial_velocities(self) -> None:
        mbs = self.mbs
        v = np.zeros(mbs.systemData.GetODE2Coordinates().shape)
        for body in self.vehicle.bodies:
            i = int(mbs.GetNodeODE2Index(body.node))
            v[i] = self.scenario.speed_control.speed
            v[i + 2] = self.scenario.initial_vertical_velocity
        mbs.systemData.SetODE2Coordinates_t(v, configuration=exu.ConfigurationType.Initial)

    def run(self) -> Result:
        """Static equilibrium (if the scenario asks for it), then the dynamic run."""
        if self.scenario.solver.stop is not None:
            raise InputError("a tracked run keeps its speed: stopping at standstill is for car "
                             "runs", source=self.scenario.name, key="solver.stop")
        if self.mbs is None:
            self.build()
        if self.scenario.solver.static_equilibrium and not self.static_done:
            self.solve_static()
        mbs, s = self.mbs, self.scenario
        self.vehicle.set_static_mode(mbs, False)
        self._initial_velocities()
        n = mbs.systemData.GetODE2Coordinates().size
        rec = Recorder(n, {"wheel_force": (len(self.vehicle.stations), 3), "drive_force": ()},
                       s.solver.output_period, s.solver.end_time)
        self.loads.recorder = rec
        self.loads.progress = progress_hook(self.progress, s.solver.end_time)
        mbs.SetPreStepUserFunction(self.loads)
        # loads of the first step: Exudyn calls the pre-step function only after it has begun
        q0 = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
        v0 = mbs.systemData.GetODE2Coordinates_t(configuration=exu.ConfigurationType.Initial)
        self.loads.apply(mbs, q0, v0, drive=True)
        error, wall = solve_dynamic(mbs, s.solver)
        self._record_final(rec, error is None)
        result = self._result(rec.trimmed(), wall, complete=error is None)
        if error is not None:
            t_fail = float(rec.time[-1]) if rec.count else 0.0
            if error == INTERRUPTED:
                raise SimulationError("", t_fail, result, interrupted=True)
            raise SimulationError(f"{error}; likely cause: step too large for the contact "
                                  "stiffness or a wheel leaving its profile", t_fail, result)
        return result

    def _record_final(self, rec: Recorder, finished: bool) -> None:
        if not finished:
            return
        mbs = self.mbs
        q = mbs.systemData.GetODE2Coordinates()
        v = mbs.systemData.GetODE2Coordinates_t()
        self.loads.apply(mbs, q, v, drive=None)
        t_end = float(mbs.systemData.GetTime())
        if rec.count and t_end > rec.time[rec.count - 1] + 1e-12 and rec.due(t_end):
            self.loads.record(mbs, t_end, q, v)

    def _result(self, rec: Recorder, wall: float, complete: bool) -> Result:
        ds = tracked_channels(self.mbs, self.vehicle, rec, self.scenario.points)
        ds.attrs.update(scenario=self.scenario.name, model=self.model.name)
        kpis, notes = tracked_kpis(ds)
        sim_time = float(rec.time[-1]) if rec.count else 0.0
        stats = run_stats(self.mbs, sim_time, wall, self.scenario.solver.step)
        return Result(ds, kpis, KPI_UNITS, stats, plot_tracked, complete, notes)
