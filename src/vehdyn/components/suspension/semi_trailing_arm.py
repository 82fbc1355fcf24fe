"""(Semi-)trailing arm (CarDyn's rear suspension, seed 002 Fig. 1), template
'semi_trailing_arm'.

The arm, with hub and brake, turns on the body about the axis through two pivots (1 DOF); a
pivot axis swept in plan view (semi-trailing arm) gives camber and toe change with travel.
The wheel turns on the arm in a revolute joint. Spring and damper act between their seats.
Optionally the pivot is a rubber bushing instead of a rigid revolute joint (elastokinematics).
"""

from __future__ import annotations

from typing import Annotated, Literal

import exudyn as exu
from pydantic import Field

from ...core.assembly import add_revolute, add_rigid_body, body_inertia
from ...units import Mass, Point, PrincipalInertia
from ..wheel import WheelParameters, add_wheel
from .elements import BushingParameters, add_bushing, add_coil_spring, add_damper
from .template import (
    AxleContext,
    Corner,
    IndependentSuspension,
    MassPoint,
    MountChannel,
    SuspensionParameters,
    side_points,
)

OV = exu.OutputVariableType


class SemiTrailingArmParameters(SuspensionParameters):
    """(Semi-)trailing arm (left side) on a revolute axis through two body points."""

    template: Literal["semi_trailing_arm"] = "semi_trailing_arm"
    pivot_inner: Point
    pivot_outer: Point
    spring_lower: Point
    """spring seat on the arm [m]"""
    spring_upper: Point
    """spring seat on the body [m]"""
    damper_lower: Point
    damper_upper: Point
    arm_mass: Annotated[Mass, Field(gt=0.0)]
    """arm with hub and brake [kg], its CG at arm_cg"""
    arm_cg: Point
    arm_inertia: PrincipalInertia
    """about the arm's CG [kg*m^2]"""
    pivot_bushing: BushingParameters | None = None
    """None: a rigid revolute joint; else a bushing with 5 compliant directions
    (elastokinematics of the arm: compliance steer and camber under tyre forces)"""


class SemiTrailingArm(IndependentSuspension):
    """The semi-trailing arm template."""

    tag = "semi_trailing_arm"
    parameters = SemiTrailingArmParameters
    steerable = False

    def build_side(self, axle: AxleContext, params: SemiTrailingArmParameters,
                   side: int) -> Corner:
        name = axle.corner_name(side)
        mbs, chassis = axle.mbs, axle.chassis
        p = side_points(params, side)
        arm = add_rigid_body(mbs, f"arm_{name}", p["arm_cg"],
                             body_inertia(params.arm_mass, params.arm_inertia), axle.gravity)
        wheel, bearing = add_wheel(mbs, name, arm, p["wheel_centre"], axle.wheel,
                                   axle.gravity)
        axis = p["pivot_outer"] - p["pivot_inner"]
        centre = 0.5 * (p["pivot_inner"] + p["pivot_outer"])
        if params.pivot_bushing is None:
            pivot = add_revolute(mbs, chassis, arm, centre, axis, name=f"pivot_{name}")
        else:
            pivot = add_bushing(mbs, chassis, arm, centre, axis, params.pivot_bushing,
                                name=f"pivot_{name}")
        spring = add_coil_spring(mbs, arm, chassis, p["spring_lower"], p["spring_upper"],
                                 params.spring, axle.preloads[name], f"spring_{name}",
                                 axle.keep_alive)
        damper = add_damper(mbs, arm, chassis, p["damper_lower"], p["damper_upper"],
                            params.damper, f"damper_{name}", axle.keep_alive)
        return Corner(name, side, arm, wheel, {"pivot": pivot}, spring, damper, params.spring,
                      p, bearing)

    def side_mass_points(self, params: SemiTrailingArmParameters,
                         wheel: WheelParameters) -> list[MassPoint]:
        return [MassPoint(params.arm_mass, params.arm_cg),
                MassPoint(wheel.mass, params.wheel_centre)]

    def spring_preload_guess(self, params: SemiTrailingArmParameters,
                             wheel_load: float) -> float:
        # the spring seat sits nearer the pivot than the wheel: the lever multiplies
        lever = (abs(params.wheel_centre[0] - params.pivot_inner[0])
                 / max(abs(params.spring_lower[0] - params.pivot_inner[0]), 1e-3))
        return wheel_load * lever

    def mount_channels(self, corner: Corner) -> list[MountChannel]:
        # in a run a joint's force is the force on its first body, here the car body
        n, pivot = corner.name, corner.mounts["pivot"]
        out = [MountChannel(f"pivot_{n}.f{axis}", "N",
                            f"trailing-arm pivot {n} force on the car body, joint {axis}",
                            pivot, OV.ForceLocal, k, 1.0) for k, axis in enumerate("xyz")]
        out += [MountChannel(f"pivot_{n}.m{axis}", "N*m",
                             f"trailing-arm pivot {n} moment, joint {axis}", pivot,
                             OV.TorqueLocal, k + 1, 1.0) for k, axis in enumerate("yz")]
        return out
