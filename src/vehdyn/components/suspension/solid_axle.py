"""Solid (rigid) axle, template 'solid_axle': one beam carries both wheels.

Topology: the axle beam is a rigid body located on the car body by four massless links
(distance constraints): per side a lower link and an upper link, each from a body pivot to a
point on the beam. The upper links converge in plan view; when their beam points meet on the
centre line (y = 0) the pair is the triangular A-link of Project Chrono's SolidThreeLinkAxle
(a triangle on a revolute joint to the body and a ball joint on the beam constrains the beam
point exactly as two links do). The beam keeps 6 - 4 = 2 degrees of freedom: heave and roll;
the links hold its fore-aft and lateral position, its pitch (wind-up) and its yaw. A coil
spring and a damper per side act between beam and body.

Steered (the optional `knuckles` table): each wheel's knuckle turns on a kingpin, a revolute
joint on the beam end (1 DOF each); a tie rod joins the steering arms of the two knuckles
(1 constraint) and a drag link joins the left knuckle's drag-link arm to the steering rack
(1 constraint), or to the body when the axle is not steered: the knuckles keep 2 - 2 = 0 DOF
for a given rack position. The wheel bearings sit on the knuckles (the corners' carriers),
else on the beam. Steer, camber and travel of a wheel then follow from the beam's heave and
roll through the linkage (roll steer, bump steer of the drag link).

Units: SI; points in the design frame (ISO 8855), left side (y >= 0), mirrored for the right.
"""

from __future__ import annotations

from typing import Annotated, Literal

import exudyn as exu
import numpy as np
from pydantic import Field, ValidationInfo, model_validator

from ...config import Strict
from ...core.assembly import Body, add_distance, add_revolute, add_rigid_body, body_inertia
from ...units import Mass, Point, PrincipalInertia
from ..wheel import WheelParameters, add_wheel
from .elements import add_coil_spring, add_damper
from .template import (
    AxleContext,
    Corner,
    MassPoint,
    MountChannel,
    SuspensionParameters,
    mirror,
    side_points,
)

OV = exu.OutputVariableType
TENSION = 1.0
"""sign of a distance constraint's Force output in tension during a dynamic run (Exudyn's
multipliers: after a static solve the sign is the opposite)"""


class KnuckleParameters(Strict):
    """Steering knuckles on kingpins at the beam ends, their tie rod and the drag link (left
    side points; the drag link acts on the left knuckle)."""

    kingpin_lower: Point
    """lower kingpin bearing on the beam; the knuckle turns about the axis to kingpin_upper [m]"""
    kingpin_upper: Point
    tie_rod_arm: Point
    """tie-rod joint on the knuckle's steering arm; the tie rod joins it to its mirror [m]"""
    drag_link_arm: Point
    """drag-link joint on the left knuckle's steering arm [m]"""
    drag_link_inner: Point
    """drag-link joint on the steering rack (on the body when the axle is not steered) [m]"""
    mass: Annotated[Mass, Field(gt=0.0)]
    """one knuckle with hub carrier and brake [kg]"""
    cg: Point
    """CG of the left knuckle [m]"""
    inertia: PrincipalInertia
    """about the knuckle's CG [kg*m^2]"""

    def points(self, side: int) -> dict[str, np.ndarray]:
        """The knuckle's points on a side (+1 left, -1 right) [m]."""
        names = ("kingpin_lower", "kingpin_upper", "tie_rod_arm", "drag_link_arm",
                 "drag_link_inner", "cg")
        return {k: np.asarray(getattr(self, k) if side > 0 else mirror(getattr(self, k)))
                for k in names}


class SolidAxleParameters(SuspensionParameters):
    """Solid axle (left-side points): a beam on four links, a spring and a damper per side,
    optionally steering knuckles."""

    template: Literal["solid_axle"] = "solid_axle"
    lower_link_chassis: Point
    """lower link pivot on the body [m]"""
    lower_link_axle: Point
    """lower link joint on the beam [m]"""
    upper_link_chassis: Point
    """upper link pivot on the body [m]"""
    upper_link_axle: Point
    """upper link joint on the beam; y = 0: both upper links meet there (an A-link) [m]"""
    spring_lower: Point
    """spring seat on the beam [m]"""
    spring_upper: Point
    """spring seat on the body [m]"""
    damper_lower: Point
    damper_upper: Point
    beam_mass: Annotated[Mass, Field(gt=0.0)]
    """axle beam with the differential and the links' masses lumped in [kg]; its CG midway
    between the wheel centres"""
    beam_inertia: PrincipalInertia
    """about the beam's CG [kg*m^2]"""
    knuckles: KnuckleParameters | None = None
    """None: the wheel bearings sit on the beam (a rigid, unsteerable axle)"""

    @model_validator(mode="after")
    def _left_and_steerable(self, info: ValidationInfo):
        beam_points = ("lower_link_axle", "upper_link_axle", "spring_lower", "damper_lower")
        right = [k for k in beam_points if getattr(self, k)[1] < 0.0]
        if right:
            raise ValueError(f"{right[0]}: points are for the left side (y >= 0)")
        for link in ("lower_link", "upper_link"):
            if getattr(self, f"{link}_chassis")[1] <= 0.0:
                raise ValueError(f"{link}_chassis: the left link's body pivot must be left of "
                                 "the centre line (y > 0), else the two links coincide")
        if (info.context or {}).get("axle_steered") and self.knuckles is None:
            raise ValueError("knuckles: a steered solid axle needs its knuckles table "
                             "(kingpins, tie rod, drag link)")
        return self


class SolidAxle:
    """The solid axle template."""

    tag = "solid_axle"
    parameters = SolidAxleParameters
    steerable = True

    def rack_direction(self, params: SolidAxleParameters) -> int:
        """+1 when the rack moving left (+y) steers the wheels left, else -1: the sign of
        d_y (d . (k x r)), d the drag link's unit vector, k the kingpin axis and r the arm
        from the kingpin to the drag-link joint (first order in the steer angle)."""
        k = params.knuckles
        if k is None:
            return 1
        axis = np.subtract(k.kingpin_upper, k.kingpin_lower)
        arm = np.subtract(k.drag_link_arm, k.kingpin_lower)
        link = np.subtract(k.drag_link_arm, k.drag_link_inner)
        return 1 if link[1] * float(link @ np.cross(axis, arm)) >= 0.0 else -1

    def build(self, axle: AxleContext, params: SolidAxleParameters) -> list[Corner]:
        points = {side: side_points(params, side) for side in (1, -1)}
        centre = 0.5 * (points[1]["wheel_centre"] + points[-1]["wheel_centre"])
        beam = add_rigid_body(axle.mbs, f"axle_beam_{axle.label}", centre,
                              body_inertia(params.beam_mass, params.beam_inertia), axle.gravity)
        corners = [self._corner(axle, params, beam, side, points[side]) for side in (1, -1)]
        if params.knuckles is not None:
            self._steering_links(axle, params.knuckles, corners)
        return corners

    def _corner(self, axle: AxleContext, params: SolidAxleParameters, beam: Body, side: int,
                p: dict[str, np.ndarray]) -> Corner:
        name = axle.corner_name(side)
        mbs, chassis = axle.mbs, axle.chassis
        mounts = {link: add_distance(mbs, chassis, beam, p[f"{link}_chassis"], p[f"{link}_axle"],
                                     name=f"{link}_{name}")
                  for link in ("lower_link", "upper_link")}
        carrier = beam
        if params.knuckles is not None:
            carrier, mounts["kingpin"] = self._knuckle(axle, params.knuckles, beam, side)
            p = {**p, **{f"knuckle_{n}": v for n, v in params.knuckles.points(side).items()}}
        wheel, bearing = add_wheel(mbs, name, carrier, p["wheel_centre"], axle.wheel,
                                   axle.gravity)
        spring = add_coil_spring(mbs, beam, chassis, p["spring_lower"], p["spring_upper"],
                                 params.spring, axle.preloads[name], f"spring_{name}",
                                 axle.keep_alive)
        damper = add_damper(mbs, beam, chassis, p["damper_lower"], p["damper_upper"],
                            params.damper, f"damper_{name}", axle.keep_alive)
        return Corner(name, side, carrier, wheel, mounts, spring, damper, params.spring, p,
                      bearing, bodies=[] if carrier is beam else [beam])

    def _knuckle(self, axle: AxleContext, knuckles: KnuckleParameters, beam: Body,
                 side: int) -> tuple[Body, int]:
        """A knuckle on its kingpin (a revolute joint on the beam): the body and the joint."""
        k = knuckles.points(side)
        name = axle.corner_name(side)
        body = add_rigid_body(axle.mbs, f"knuckle_{name}", k["cg"],
                              body_inertia(knuckles.mass, knuckles.inertia), axle.gravity)
        kingpin = add_revolute(axle.mbs, beam, body, k["kingpin_lower"],
                               k["kingpin_upper"] - k["kingpin_lower"], name=f"kingpin_{name}")
        return body, kingpin

    def _steering_links(self, axle: AxleContext, knuckles: KnuckleParameters,
                        corners: list[Corner]) -> None:
        """The tie rod between the knuckles and the drag link from the rack (or the body) to
        the left knuckle, both kept in the left corner's mounts."""
        left, right = corners
        mbs = axle.mbs
        arms = [knuckles.points(side)["tie_rod_arm"] for side in (1, -1)]
        left.mounts["tie_rod"] = add_distance(mbs, left.carrier, right.carrier, *arms,
                                              name=f"tie_rod_{axle.label}")
        p = knuckles.points(1)
        left.mounts["drag_link"] = add_distance(mbs, axle.rack or axle.chassis, left.carrier,
                                                p["drag_link_inner"], p["drag_link_arm"],
                                                name=f"drag_link_{axle.label}")

    def mass_points(self, params: SolidAxleParameters,
                    wheel: WheelParameters) -> list[MassPoint]:
        left = np.asarray(params.wheel_centre, float)
        centre = [float(left[0]), 0.0, float(left[2])]
        out = [MassPoint(params.beam_mass, centre)]
        if params.knuckles is not None:
            k = params.knuckles
            out += [MassPoint(k.mass, list(k.cg)), MassPoint(k.mass, mirror(k.cg))]
        return out + [MassPoint(wheel.mass, list(params.wheel_centre)),
                      MassPoint(wheel.mass, mirror(params.wheel_centre))]

    def spring_preload_guess(self, params: SolidAxleParameters, wheel_load: float) -> float:
        # in heave each spring carries half the axle's sprung load, whatever its lateral
        # position on the beam; an inclined spring carries it through its vertical component
        axis = np.subtract(params.spring_upper, params.spring_lower)
        return wheel_load * float(np.linalg.norm(axis) / max(abs(axis[2]), 1e-3))

    def mount_channels(self, corner: Corner) -> list[MountChannel]:
        n, m = corner.name, corner.mounts
        out = [MountChannel(f"{link}_{n}.force", "N", f"{what} link {n}, tension +", m[link],
                            OV.Force, None, TENSION)
               for link, what in (("lower_link", "lower"), ("upper_link", "upper"))]
        axle = n[:-1]
        for link, what in (("tie_rod", "tie rod"), ("drag_link", "drag link")):
            if link in m:
                out.append(MountChannel(f"{link}_{axle}.force", "N",
                                        f"{what} of axle {axle}, tension +", m[link],
                                        OV.Force, None, TENSION))
        return out
