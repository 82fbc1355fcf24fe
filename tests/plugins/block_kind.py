"""A vehicle kind written outside vehdyn: a block on four vertical corner springs, pushed
along its x axis by a drive force (the driver's demand times max_force) against linear drag.

Static: the springs carry the weight, each compressed by m g / (4 k). Running straight at
speed v: the drive force balances the drag c v."""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
import pandas as pd
from exudyn.itemInterface import LoadForceVector, MarkerBodyRigid
from pydantic import Field

from vehdyn.config import Strict
from vehdyn.core.assembly import (
    ROTATION,
    TRANSLATION,
    add_generic_joint,
    add_rigid_body,
    body_inertia,
)
from vehdyn.driver.inputs import VehicleState
from vehdyn.driver.spec import DriverView
from vehdyn.units import Damping, Force, Length, Mass, PrincipalInertia, Stiffness
from vehdyn.vehicle_kind import BuildContext


class BlockParameters(Strict):
    kind: Literal["block"] = "block"
    name: str
    description: str = ""
    mass: Annotated[Mass, Field(gt=0.0)]
    inertia: PrincipalInertia
    half_length: Annotated[Length, Field(gt=0.0)]
    half_width: Annotated[Length, Field(gt=0.0)]
    height: Annotated[Length, Field(gt=0.0)]
    """CG above the ground with the springs unloaded [m]"""
    spring_stiffness: Annotated[Stiffness, Field(gt=0.0)]
    spring_damping: Annotated[Damping, Field(ge=0.0)]
    max_force: Annotated[Force, Field(gt=0.0)]
    drag: Annotated[Damping, Field(ge=0.0)]
    """linear drag coefficient [N*s/m]"""


class BlockVehicle:
    def __init__(self, context: BuildContext, p: BlockParameters):
        mbs = context.mbs
        self.params, self.gravity = p, context.gravity
        ground = mbs.CreateGround()
        self.body = add_rigid_body(mbs, "block", (0.0, 0.0, p.height),
                                   body_inertia(p.mass, p.inertia), (0, 0, -context.gravity))
        self.bodies = [self.body]
        self.corners = [(sx * p.half_length, sy * p.half_width) for sx in (1, -1)
                        for sy in (1, -1)]
        # vertical only (a Cartesian spring with z stiffness): the corners slide over the
        # ground without being held back
        self.springs = [mbs.CreateCartesianSpringDamper(
            itemNumbers=[ground, self.body.body], localPosition0=[x, y, 0.0],
            localPosition1=[x, y, 0.0], offset=[0.0, 0.0, p.height],
            stiffness=[0.0, 0.0, p.spring_stiffness], damping=[0.0, 0.0, p.spring_damping],
            show=False) for x, y in self.corners]
        self.restraint = add_generic_joint(mbs, ground, self.body, (0.0, 0.0, p.height),
                                           [1, 1, 0, 0, 0, 1])
        self.drive = mbs.AddLoad(LoadForceVector(markerNumber=mbs.AddMarker(
            MarkerBodyRigid(bodyNumber=self.body.body)), loadVector=[0.0, 0.0, 0.0],
            bodyFixed=True))
        self.record_shapes = {"drive.force": ()}
        self.force = 0.0

    def bind(self, mbs) -> None:
        self.i = int(mbs.GetNodeODE2Index(self.body.node))

    def set_static_mode(self, mbs, static: bool) -> None:
        mbs.SetObjectParameter(self.restraint, "activeConnector", static)

    def trim(self, mbs) -> bool:
        return False

    def set_initial_velocities(self, mbs, scenario) -> None:
        import exudyn as exu

        v = np.zeros(mbs.systemData.GetODE2Coordinates().size)
        v[self.i] = scenario.initial_speed
        mbs.systemData.SetODE2Coordinates_t(v, configuration=exu.ConfigurationType.Initial)

    def driver_view(self) -> DriverView:
        p = self.params
        return DriverView(2 * p.half_length, (p.half_length, p.half_length, 2 * p.half_width))

    def start_in_steady_drive(self, mbs, driver, scenario) -> None:
        if scenario.initial_speed > 0 and driver.controls_speed_at_start:
            driver.start_speed_controller_at(self.params.drag * scenario.initial_speed
                                             / self.params.max_force)

    def state(self, t, q, v) -> VehicleState:
        i = self.i
        vx, vy = float(v[i]), float(v[i + 1])
        pos = self.body.position + q[i + TRANSLATION]
        return VehicleState(t, float(pos[0]), float(pos[1]), 0.0, vx, vy, 0.0, 0.0,
                            math.hypot(vx, vy))

    def apply(self, mbs, t, q, v, inputs) -> None:
        p = self.params
        self.force = p.max_force * (inputs.throttle - inputs.brake) - p.drag * float(v[self.i])
        mbs.SetLoadParameter(self.drive, "loadVector", [self.force, 0.0, 0.0])

    def record(self, mbs) -> dict:
        return {"drive.force": self.force}

    def attributes(self, data) -> dict:
        return {}

    def channels(self, mbs, rec) -> dict:
        i = self.i
        return {"block.x": (self.body.position[0] + rec.q[:, i], "m", "block CG x"),
                "block.z": (self.body.position[2] + rec.q[:, i + 2], "m", "block CG height"),
                "block.vx": (rec.v[:, i], "m/s", "block speed along x"),
                "block.pitch": (rec.q[:, i + ROTATION[1]], "rad", "block pitch (rot. vector y)"),
                "drive.force": (rec.extras["drive.force"], "N", "net drive force")}

    def static_wheel_loads(self, mbs) -> np.ndarray:
        import exudyn as exu

        return np.array([-mbs.GetObjectOutput(s, exu.OutputVariableType.Force)[2]
                         for s in self.springs])

    def info(self, mbs, dae, static_wheel_loads) -> dict:
        from vehdyn.vehicles.structure import structure_info

        return structure_info(mbs, self.params.name, self.bodies, dae)


class BlockKind:
    tag = "block"
    parameters = BlockParameters

    def check(self, scenario, params) -> None:
        pass

    def build(self, context, params) -> BlockVehicle:
        return BlockVehicle(context, params)

    def kpis(self, data, scenario, params):
        v = data["block.vx"].values
        return pd.Series({"final_speed": float(v[-1])}), {"final_speed": "m/s"}, []

    def plot(self, result, path) -> None:
        from vehdyn.analysis.plot_style import label_axes, new_figure

        fig = new_figure(6, 4)
        ax = fig.subplots()
        ax.plot(result["time"], result["block.vx"])
        label_axes(ax, "block speed", "time [s]", "speed [m/s]")
        fig.savefig(path)
