"""McPherson strut (CarDyn's front suspension, seed 002 Fig. 1), template 'macpherson'.

Topology: the wheel carrier (knuckle with the damper tube) is a rigid body; the strut rod is
fixed to the body at the top mount and slides in the tube with all rotations free, i.e. the top
mount stays on the carrier's strut axis (2 constraints); the lower control arm is a massless
A-arm, i.e. the ball joint keeps its distance to both body pivots (2 constraints); the tie rod
is a massless link from the steering arm to the rack, or to the body on an axle that is not
steered (1 constraint). The carrier keeps 6 - 5 = 1 degree of freedom (wheel travel) for a
given rack position. The wheel turns on the carrier in a revolute joint. Spring and damper act
along the strut axis.
"""

from __future__ import annotations

from typing import Annotated, Literal

import exudyn as exu
from pydantic import Field

from ...core.assembly import add_distance, add_point_on_line, add_rigid_body, body_inertia
from ...units import Mass, Point, PrincipalInertia
from ..wheel import WheelParameters, add_wheel
from .elements import add_coil_spring, add_damper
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


class MacPhersonParameters(SuspensionParameters):
    """McPherson strut (left side): the wheel carrier slides along the strut axis through the
    top mount, a lower control arm (massless A-arm) holds the ball joint, the tie rod sets the
    steer angle."""

    template: Literal["macpherson"] = "macpherson"
    lower_ball_joint: Point
    lca_front_pivot: Point
    """lower control arm pivot on the body, front [m]"""
    lca_rear_pivot: Point
    top_mount: Point
    """strut top mount on the body; the strut axis runs from strut_lower to here [m]"""
    strut_lower: Point
    """point of the strut axis on the carrier (damper tube) [m]"""
    tie_rod_outer: Point
    tie_rod_inner: Point
    """tie-rod joint on the rack (on the body when the axle is not steered) [m]"""
    carrier_mass: Annotated[Mass, Field(gt=0.0)]
    """wheel carrier with strut tube, brake, half the lower arm [kg]"""
    carrier_inertia: PrincipalInertia
    """about the carrier's CG (at the wheel centre) [kg*m^2]"""


class MacPherson(IndependentSuspension):
    """The McPherson strut template."""

    tag = "macpherson"
    parameters = MacPhersonParameters
    steerable = True

    def build_side(self, axle: AxleContext, params: MacPhersonParameters, side: int) -> Corner:
        name = axle.corner_name(side)
        mbs, chassis = axle.mbs, axle.chassis
        p = side_points(params, side)
        carrier = add_rigid_body(mbs, f"carrier_{name}", p["wheel_centre"],
                                 body_inertia(params.carrier_mass, params.carrier_inertia),
                                 axle.gravity)
        wheel, bearing = add_wheel(mbs, name, carrier, p["wheel_centre"], axle.wheel,
                                   axle.gravity)
        strut_axis = p["top_mount"] - p["strut_lower"]
        rack = axle.rack or chassis
        mounts = {
            "top_mount": add_point_on_line(mbs, carrier, chassis, p["top_mount"], strut_axis,
                                           name=f"top_mount_{name}"),
            "lca_front": add_distance(mbs, chassis, carrier, p["lca_front_pivot"],
                                      p["lower_ball_joint"], name=f"lca_front_{name}"),
            "lca_rear": add_distance(mbs, chassis, carrier, p["lca_rear_pivot"],
                                     p["lower_ball_joint"], name=f"lca_rear_{name}"),
            "tie_rod": add_distance(mbs, rack, carrier, p["tie_rod_inner"], p["tie_rod_outer"],
                                    name=f"tie_rod_{name}"),
        }
        spring = add_coil_spring(mbs, carrier, chassis, p["strut_lower"], p["top_mount"],
                                 params.spring, axle.preloads[name], f"spring_{name}",
                                 axle.keep_alive)
        damper = add_damper(mbs, carrier, chassis, p["strut_lower"], p["top_mount"],
                            params.damper, f"damper_{name}", axle.keep_alive)
        return Corner(name, side, carrier, wheel, mounts, spring, damper, params.spring, p,
                      bearing)

    def side_mass_points(self, params: MacPhersonParameters,
                         wheel: WheelParameters) -> list[MassPoint]:
        return [MassPoint(params.carrier_mass, params.wheel_centre),
                MassPoint(wheel.mass, params.wheel_centre)]

    def mount_channels(self, corner: Corner) -> list[MountChannel]:
        # in a run Exudyn gives a distance constraint's force + in tension and a joint's
        # force as the force on its first body (here the carrier), in the joint frame (a
        # static solve gives both with the other sign)
        n, m = corner.name, corner.mounts
        return [
            MountChannel(f"tie_rod_{n}.force", "N", f"tie rod {n} force, tension +",
                         m["tie_rod"], OV.Force, None, 1.0),
            MountChannel(f"lca_front_{n}.force", "N", f"lower arm front link {n}, tension +",
                         m["lca_front"], OV.Force, None, 1.0),
            MountChannel(f"lca_rear_{n}.force", "N", f"lower arm rear link {n}, tension +",
                         m["lca_rear"], OV.Force, None, 1.0),
            MountChannel(f"top_mount_{n}.fy", "N", f"strut top mount {n} force on the car "
                         "body across the strut (joint y)", m["top_mount"], OV.ForceLocal, 1,
                         -1.0),
            MountChannel(f"top_mount_{n}.fz", "N", f"strut top mount {n} force on the car "
                         "body across the strut (joint z)", m["top_mount"], OV.ForceLocal, 2,
                         -1.0),
        ]
