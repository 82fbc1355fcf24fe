"""Simulation facade of a car: joins the car, a scenario and the solver, returns a Result.

    sim = CarSimulation(scenario, params)
    sim.build()            # Exudyn system, inspectable (core.dae)
    sim.solve_static()     # spring preloads trimmed to design ride height, static equilibrium
    result = sim.run()
"""

from __future__ import annotations

import math
import time

import exudyn as exu
import numpy as np

from .analysis.car_plots import plot_car
from .analysis.manoeuvre_kpis import manoeuvre_kpis
from .car_scenario import CarScenario
from .components.aero import aero_loads
from .components.driveline import engine_speed, engine_target_torque
from .core.dae import DaeReport, inspect_dae
from .core.recorder import Recorder
from .core.solver import (
    INTERRUPTED,
    StopMonitor,
    progress_hook,
    run_stats,
    solve_dynamic,
    solve_static,
)
from .driver.spec import DriverRun
from .errors import SimulationError
from .results import Result
from .tire.exudyn_tires import TireSet
from .tire.params import load_tire
from .vehicles.car import CORNERS, Car, build_car, corner_load_split
from .vehicles.car_channels import _mount_items, car_channels
from .vehicles.car_info import car_info
from .vehicles.car_loads import CarLoads
from .vehicles.car_params import CarParameters
from .vehicles.car_single_track import car_single_track

TRIM_TOLERANCE = 1e-4  # spring length off design after trimming [m]
BRAKE_APPLIED = 0.01  # brake pedal above which the brake counts as applied [-]


class CarSimulation:
    """A car scenario on Exudyn.

    Args:
        scenario: validated car scenario; params: validated car parameters
        progress: callable(fraction) of the simulated time, or None
        planning_progress: callable(fraction) while the driver plans its line through
            cones before the run (only when the line is not cached), or None
    """

    def __init__(self, scenario: CarScenario, params: CarParameters, progress=None,
                 planning_progress=None):
        self.scenario, self.params, self.progress = scenario, params, progress
        self.planning_progress = planning_progress
        self.planning_time: float | None = None
        self.mbs = None
        self.car: Car | None = None
        self.static_done = False
        self.preloads: dict[str, float] | None = None
        self.stop_monitor: StopMonitor | None = None

    def build(self) -> Car:
        """Create the Exudyn system and assemble it."""
        self._container = exu.SystemContainer()
        self.mbs = mbs = self._container.AddSystem()
        p, s = self.params, self.scenario
        self.car = build_car(mbs, p, s.gravity, self.preloads)
        tires = [load_tire(w.tire) for w in (p.front_wheels, p.front_wheels, p.rear_wheels,
                                             p.rear_wheels)]
        self.road = s.road.build()
        self.tire_params = tires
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
        solve_static(mbs, "check the suspension hardpoints (a mechanism that cannot "
                     "close) and the loads")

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
        self.stop_monitor = StopMonitor(s.solver.stop) if s.solver.stop else None
        mbs.SetPreStepUserFunction(self.loads if self.stop_monitor is None else
                                   _StopAtStandstill(self.loads, self.stop_monitor,
                                                     self.car.chassis.node, s.solver.step))
        self._prepare_driver(self.loads.driver)
        self._start_in_steady_drive(self.loads.driver)
        q0 = mbs.systemData.GetODE2Coordinates(configuration=exu.ConfigurationType.Initial)
        v0 = mbs.systemData.GetODE2Coordinates_t(configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetODE2Coordinates_t(v0)
        self.loads.apply(mbs, s.solver.step, q0, v0)  # loads of the first step
        error, wall = solve_dynamic(mbs, s.solver)
        if error is None:
            self._record_final(rec)
            if self.progress is not None:  # also when the stop condition ended it early
                self.progress(1.0)
        result = self._result(rec.trimmed(), wall, error is None)
        if error is not None:
            t_fail = float(rec.time[-1]) if rec.count else 0.0
            if error == INTERRUPTED:
                raise SimulationError("", t_fail, result, interrupted=True)
            raise SimulationError(f"{error}; likely cause: step too large for the tyre or a "
                                  "wheel lifting off", t_fail, result)
        return result

    def _prepare_driver(self, driver: DriverRun) -> None:
        """Let the driver plan its line before the run, timed (planning_time [s], None when
        it plans nothing) and reported to planning_progress."""
        self.planning_time = None
        if not driver.plans_line:
            return
        t0 = time.perf_counter()
        driver.prepare(self.planning_progress)
        self.planning_time = time.perf_counter() - t0

    def _start_in_steady_drive(self, driver: DriverRun) -> None:
        """Start the speed controller and the engine torque state in the steady state that
        holds the initial speed on a level road (see steady_drive), so that the car does not
        sag before the manoeuvre while the controller winds up from zero throttle."""
        s, mbs = self.scenario, self.mbs
        if s.initial_speed <= 0.0 or not driver.controls_speed_at_start:
            return
        drive = steady_drive(self.params, self.tire_params, s.initial_speed,
                             s.wind.velocity(0.0), s.gravity)
        if drive is None:
            return
        engine_torque, throttle = drive
        driver.start_speed_controller_at(throttle)
        i = int(mbs.GetNodeODE1Index(self.car.engine_node))
        for config in (exu.ConfigurationType.Initial, exu.ConfigurationType.Current):
            x = mbs.systemData.GetODE1Coordinates(configuration=config)
            x[i] = engine_torque
            mbs.systemData.SetODE1Coordinates(x, configuration=config)

    def _record_final(self, rec: Recorder) -> None:
        """Record the state at the end of the run (the pre-step function records a step's
        start only): the loads are evaluated as the next pre-step call would."""
        mbs = self.mbs
        t_end = float(mbs.systemData.GetTime())
        if rec.count and (t_end <= rec.time[rec.count - 1] + 1e-9 or rec.count == rec.time.size):
            return
        q = mbs.systemData.GetODE2Coordinates()
        v = mbs.systemData.GetODE2Coordinates_t()
        self.loads.apply(mbs, t_end + self.scenario.solver.step, q, v)
        self.loads.record(mbs, t_end, q, v)

    def _result(self, rec: Recorder, wall: float, complete: bool) -> Result:
        ds = car_channels(self.mbs, self.car, rec, self.scenario.driver.steering_mode)
        ds.attrs.update(scenario=self.scenario.name, model=self.params.name)
        self._course_attrs(ds)
        sim_time = float(rec.time[-1]) if rec.count else 0.0
        stats = run_stats(self.mbs, sim_time, wall, self.scenario.solver.step)
        if self.planning_time is not None:  # before the run, not in wall_time
            stats["planning_time"] = self.planning_time
        kpis, units, notes = manoeuvre_kpis(ds, self.scenario, self.params)
        if complete and self.stop_monitor is not None:
            notes.append(self.stop_monitor.note(sim_time, self.scenario.solver.end_time))
        return Result(ds, kpis, units, stats, plot_car, complete, notes)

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


def level_road_resistance(params: CarParameters, tires: list, speed: float, wind_xy,
                          gravity: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Steady straight driving on a level road at `speed` [m/s]: the drive force the tyres
    must give, aerodynamic drag plus rolling resistance fR Fz of each tyre [N], and each
    tyre's loaded and dynamic radius FL FR RL RR [m] (static loads less the aerodynamic lift,
    loaded radius r0 - Fz / cz, dynamic radius (2 r0 + rS) / 3).

    Args:
        params: the car; tires: tyre parameters FL FR RL RR; wind_xy: global wind [m/s]
        gravity: [m/s^2]
    """
    aero = aero_loads(params.aero, speed, 0.0, 0.0, wind_xy)
    lift = np.array([aero.fz_front, aero.fz_front, aero.fz_rear, aero.fz_rear]) / 2.0
    fz = corner_load_split(params, gravity) - lift
    rolling = sum(t.rolling_resistance * f for t, f in zip(tires, fz, strict=True))
    r0 = np.array([t.unloaded_radius for t in tires])
    loaded = r0 - fz / np.array([t.vertical_stiffness for t in tires])
    return -aero.fx + rolling, loaded, (2.0 * r0 + loaded) / 3.0


def steady_drive(params: CarParameters, tires: list, speed: float, wind_xy,
                 gravity: float) -> tuple[float, float] | None:
    """Engine torque [N*m] and throttle [-] that hold `speed` [m/s] on a level road, from the
    drive force of level_road_resistance through the driveline: the wheel torques (split
    by the differentials) over the loaded radii give the force (each tyre's contact force acts
    at its loaded radius, and its rolling-resistance torque fR Fz rS is carried in the force),
    the engine torque is their sum over ratio and efficiency, and the throttle the one whose
    steady engine torque that is at the engine speed of wheels rolling at the dynamic radius.
    None when the engine cannot hold the speed (above its cut-off speed).
    """
    d = params.driveline
    force, loaded, dynamic = level_road_resistance(params, tires, speed, wind_xy, gravity)
    share = np.array([d.axle_share, d.axle_share, 1.0 - d.axle_share, 1.0 - d.axle_share]) / 2
    wheel_torque = force / float(np.sum(share / loaded))
    engine_torque = wheel_torque / (d.total_ratio * (d.efficiency if wheel_torque > 0 else 1.0))
    omega = engine_speed(d, tuple(speed / dynamic))
    e = d.engine
    if omega > e.max_speed:
        return None
    full = e.full_load_torque(max(omega, e.idle_speed))
    throttle = min(1.0, max(0.0, (engine_torque + e.drag_torque) / (full + e.drag_torque)))
    return engine_target_torque(e, throttle, omega), throttle


class _StopAtStandstill:
    """Pre-step function of a run with a stop condition: the car's loads, then False (Exudyn
    ends the run after this step) once the car has stood still.

    Args:
        loads: the car's pre-step function; monitor: the stop condition's state
        chassis_node: node of the car body; step: time step [s]
    """

    def __init__(self, loads: CarLoads, monitor: StopMonitor, chassis_node: int, step: float):
        self.loads, self.monitor, self.node, self.step = loads, monitor, chassis_node, step

    def __call__(self, mbs, t: float) -> bool:
        self.loads(mbs, t)
        v = mbs.GetNodeOutput(self.node, exu.OutputVariableType.Velocity)  # step start
        braking = self.loads.inputs.brake > BRAKE_APPLIED
        return not self.monitor(t - self.step, math.hypot(v[0], v[1]), braking)
