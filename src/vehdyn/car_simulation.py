"""Simulation facade of a car: joins the car, a scenario and the solver, returns a Result.

    sim = CarSimulation(scenario, params)
    sim.build()            # Exudyn system, inspectable (core.dae)
    sim.solve_static()     # spring preloads trimmed to design ride height, static equilibrium
    result = sim.run()
"""

from __future__ import annotations

import exudyn as exu
import numpy as np

from .analysis.car_plots import plot_car
from .analysis.manoeuvre_kpis import manoeuvre_kpis
from .car_scenario import CarScenario
from .core.dae import DaeReport, inspect_dae
from .core.recorder import Recorder
from .core.solver import progress_hook, run_stats, solve_dynamic, static_settings
from .driver.spec import DriverRun
from .errors import SimulationError
from .results import Result
from .tire.exudyn_tires import TireSet
from .tire.params import load_tire
from .vehicles.car import CORNERS, Car, build_car
from .vehicles.car_channels import _mount_items, car_channels
from .vehicles.car_info import car_info
from .vehicles.car_loads import CarLoads
from .vehicles.car_params import CarParameters
from .vehicles.car_single_track import car_single_track

TRIM_TOLERANCE = 1e-4  # spring length off design after trimming [m]


class CarSimulation:
    """A car scenario on Exudyn.

    Args:
        scenario: validated car scenario; params: validated car parameters
        progress: callable(fraction) or None
    """

    def __init__(self, scenario: CarScenario, params: CarParameters, progress=None):
        self.scenario, self.params, self.progress = scenario, params, progress
        self.mbs = None
        self.car: Car | None = None
        self.static_done = False
        self.preloads: dict[str, float] | None = None

    def build(self) -> Car:
        """Create the Exudyn system and assemble it."""
        self._container = exu.SystemContainer()
        self.mbs = mbs = self._container.AddSystem()
        p, s = self.params, self.scenario
        self.car = build_car(mbs, p, s.gravity, self.preloads)
        tires = [load_tire(w.tire) for w in (p.front_wheels, p.front_wheels, p.rear_wheels,
                                             p.rear_wheels)]
        self.road = s.road.build()
        self.tires = TireSet(mbs, self.car.ground, self.car.wheels, (0.0, 1.0, 0.0), tires,
                             self.road)
        mbs.Assemble()
        self.tires.bind(mbs)
        self.loads = CarLoads(mbs, self.car, self.tires, self.new_driver(), s.wind,
                              s.solver.step)
        return self.car

    def new_driver(self) -> DriverRun:
        """A fresh driver state for a run of the scenario."""
        p = self.params
        return DriverRun(self.scenario.driver, p.front.wheel_centre[0] - p.rear.wheel_centre[0],
                         p.footprint(), self.scenario.solver.step,
                         car_single_track(p, self.scenario.gravity))

    # -- static ---------------------------------------------------------------------------
    def _static_solve(self) -> None:
        mbs = self.mbs
        self.car.set_static_mode(mbs, True)
        self.tires.set_static(mbs)
        mbs.SetObjectParameter(self.car.steering.angle_constraint, "activeConnector", True)
        mbs.SetObjectParameter(self.car.steering.angle_constraint, "offset", 0.0)
        exu.config.printToConsole = False  # Exudyn warns about the (relaxing) ODE1 tread states
        try:
            ok = mbs.SolveStatic(static_settings())
        except (exu.SolverError, RuntimeError) as exc:
            raise SimulationError(f"static equilibrium not found ({exc})", 0.0) from None
        finally:
            exu.config.printToConsole = True
        if not ok:
            raise SimulationError("static equilibrium not found", 0.0)

    def spring_extensions(self) -> dict[str, float]:
        """Spring length minus design length per corner in the current state [m]."""
        out = {}
        for n in CORNERS:
            item = self.car.corners[n].spring[0]
            length = self.mbs.GetObjectOutput(item, exu.OutputVariableType.Distance)
            out[n] = float(length - self.mbs.GetObjectParameter(item, "referenceLength"))
        return out

    def solve_static(self, trim: bool = True) -> None:
        """Static equilibrium; with trim, the spring preloads are first corrected until the
        springs sit at their design length (design ride height), at most 6 passes."""
        if self.mbs is None:
            self.build()
        self._static_solve()
        for _ in range(6 if trim else 0):
            ext = self.spring_extensions()
            if max(abs(x) for x in ext.values()) < TRIM_TOLERANCE:
                break
            springs = {"FL": self.params.front.spring, "FR": self.params.front.spring,
                       "RL": self.params.rear.spring, "RR": self.params.rear.spring}
            for n in CORNERS:  # extended (x > 0): the preload lifts the car too high
                self.car.preloads[n] -= springs[n].stiffness * ext[n]
                self.mbs.SetObjectParameter(self.car.corners[n].spring[0], "force",
                                            -self.car.preloads[n])
            self._static_solve()
        self.preloads = dict(self.car.preloads)
        q = self.mbs.systemData.GetODE2Coordinates()
        self.mbs.systemData.SetODE2Coordinates(q, configuration=exu.ConfigurationType.Initial)
        self.static_done = True

    def static_wheel_loads(self) -> np.ndarray:
        """Vertical tyre forces FL FR RL RR of the static tyre springs in the current state
        [N] (after solve_static)."""
        q = self.mbs.systemData.GetODE2Coordinates()
        pos = self.tires.wheel_kinematics(q, np.zeros_like(q))[0]
        return self.tires.springs.spring_forces(pos, np.zeros_like(pos))[:, 2]

    def dae(self) -> DaeReport:
        """M, B, lambda, g, h' at the static equilibrium (static restraint and locks off, the
        run's tyre loads at rest applied)."""
        if not self.static_done:
            self.solve_static()
        mbs = self.mbs
        self.car.set_static_mode(mbs, False)
        q = mbs.systemData.GetODE2Coordinates()
        v = np.zeros_like(q)
        mbs.systemData.SetODE2Coordinates_t(v)
        self.loads.apply(mbs, 0.0, q, v)
        return inspect_dae(mbs)

    def info(self) -> dict:
        """Bodies, joints, DOF, masses and derived figures of the car."""
        if not self.static_done:
            self.solve_static()
        wheel_loads = self.static_wheel_loads()
        return car_info(self, wheel_loads, self.dae())

    # -- dynamic --------------------------------------------------------------------------
    def _initial_velocities(self) -> None:
        mbs, v0 = self.mbs, self.scenario.initial_speed
        v = np.zeros(mbs.systemData.GetODE2Coordinates().shape)
        for body in self.car.bodies:
            v[int(mbs.GetNodeODE2Index(body.node))] = v0
        q = mbs.systemData.GetODE2Coordinates()
        for w in self.car.wheels:  # rolling at the dynamic radius
            i = int(mbs.GetNodeODE2Index(w.node))
            r_dyn = (2.0 * self.tires.tire.unloaded_radius[0] + w.position[2] + q[i + 2]) / 3.0
            v[i + 4] = v0 / r_dyn
        mbs.systemData.SetODE2Coordinates_t(v, configuration=exu.ConfigurationType.Initial)

    def run(self) -> Result:
        """Static equilibrium (if asked), then the dynamic run."""
        if self.mbs is None:
            self.build()
        s, mbs = self.scenario, self.mbs
        if s.solver.static_equilibrium and not self.static_done:
            self.solve_static()
        self.car.set_static_mode(mbs, False)
        self.tires.springs.stiffness[:] = np.nan  # rewrite the tyre springs for the run
        self._initial_velocities()
        rec = Recorder(mbs.systemData.GetODE2Coordinates().size,
                       {"tire": (7, 4), "drive": (12,), "steering": (4,),
                        "mounts": (len(_mount_items(self.car)),)},
                       s.solver.output_period, s.solver.end_time)
        self.loads = CarLoads(mbs, self.car, self.tires, self.new_driver(), s.wind,
                              s.solver.step, rec,
                              progress_hook(self.progress, s.solver.end_time))
        mbs.SetPreStepUserFunction(self.loads)
        q0 = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
        v0 = mbs.systemData.GetODE2Coordinates_t(configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetODE2Coordinates_t(v0)
        self.loads.apply(mbs, s.solver.step, q0, v0)  # loads of the first step
        error, wall = solve_dynamic(mbs, s.solver)
        result = self._result(rec.trimmed(), wall, error is None)
        if error is not None:
            t_fail = float(rec.time[-1]) if rec.count else 0.0
            raise SimulationError(f"{error}; likely cause: step too large for the tyre or a "
                                  "wheel lifting off", t_fail, result)
        return result

    def _result(self, rec: Recorder, wall: float, complete: bool) -> Result:
        ds = car_channels(self.mbs, self.car, rec, self.scenario.driver.steering_mode)
        ds.attrs.update(scenario=self.scenario.name, model=self.params.name)
        self._course_attrs(ds)
        sim_time = float(rec.time[-1]) if rec.count else 0.0
        stats = run_stats(self.mbs, sim_time, wall, self.scenario.solver.step)
        kpis, units = manoeuvre_kpis(ds, self.scenario, self.params)
        return Result(ds, kpis, units, stats, plot_car, complete)

    def _course_attrs(self, ds) -> None:
        """Cone positions of an ISO course, global [m], and the body footprint (reach ahead of
        and behind the CG, width [m]) as attributes (for plots)."""
        follow = self.scenario.driver.path_following
        course = follow.path.course(self.params.chassis.overall_width) if follow else None
        if course is None or ds.sizes.get("time", 0) == 0:
            return
        x0, y0 = float(ds["chassis.x"][0]), float(ds["chassis.y"][0])
        ds.attrs["course_cones_x"] = course.cones[:, 0] + follow.path.course_start + x0
        ds.attrs["course_cones_y"] = course.cones[:, 1] + y0
        ahead, behind, width = self.params.footprint()  # the body outline of the path plot
        ds.attrs.update(footprint_ahead=ahead, footprint_behind=behind, footprint_width=width)

