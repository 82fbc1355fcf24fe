"""Force elements of a suspension corner and their parameters: coil spring with stops, damper,
anti-roll bar, rubber bushing.

Sign convention of the line elements (core.assembly.add_spring_damper): force along the line,
positive in tension. A coil spring at design is compressed by its preload, so its force there is
-preload; bump and rebound stops are ramps of the force-deflection characteristic.
"""

from __future__ import annotations

from typing import Annotated

import exudyn as exu
import numpy as np
from exudyn.itemInterface import (
    MarkerBodyRigid,
    ObjectConnectorCoordinateSpringDamper,
    ObjectConnectorRigidBodySpringDamper,
)
from pydantic import Field, model_validator

from ...config import Strict
from ...core.assembly import (
    Body,
    Characteristic,
    add_spring_damper,
    frame_with_x,
    local_point,
    relative_translation_marker,
)
from ...units import Damping, Force, Length, Point, Real, Stiffness, Time, TorsionalStiffness

Positive = Field(gt=0.0)
NonNegative = Field(ge=0.0)
Table = Annotated[list[Annotated[list[Real], Field(min_length=2, max_length=2)]],
                  Field(min_length=2)]


class SpringParameters(Strict):
    """Coil spring with bump and rebound stops, along its line of action."""

    stiffness: Annotated[Stiffness, Positive]
    """spring rate [N/m]"""
    preload: Annotated[Force, NonNegative] | None = None
    """compression force at design ride height [N]; None: trimmed so that the design ride
    height is the static equilibrium at the design load"""
    bump_clearance: Annotated[Length, Positive] = 0.07
    """compression from design until the bump stop engages [m]"""
    rebound_clearance: Annotated[Length, Positive] = 0.09
    """extension from design until the rebound stop engages [m]"""
    stop_stiffness: Annotated[Stiffness, Positive] = 2.0e5
    """stiffness of the bump and rebound stops [N/m]"""


class DamperParameters(Strict):
    """Damper along its line of action: linear, or a force-velocity table."""

    damping: Annotated[Damping, NonNegative] = 0.0
    """linear damping coefficient [N*s/m] (used when no table is given)"""
    table: Table | None = None
    """rows (extension velocity [m/s], force in tension [N]) in SI; rebound v > 0"""

    @model_validator(mode="after")
    def _increasing(self):
        speeds = [row[0] for row in self.table or []]
        if any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
            raise ValueError("table: velocities must be strictly increasing")
        return self


class AntiRollBarParameters(Strict):
    """Anti-roll bar: a spring on the difference of left and right vertical travel of the
    drop-link points relative to the body."""

    stiffness: Annotated[Stiffness, NonNegative] = 0.0
    """force per metre of left-right travel difference at the drop-link points [N/m]"""
    link_point: Point | None = None
    """drop-link point on the left carrier or arm; None: the wheel centre [m]"""


class BushingParameters(Strict):
    """Rubber bushing of a pivot: linear stiffness and damping in the pivot's frame (x along
    the pivot axis); the rotation about the axis stays free."""

    radial_stiffness: Annotated[Stiffness, Positive]
    """across the axis [N/m]"""
    axial_stiffness: Annotated[Stiffness, Positive]
    """along the axis [N/m]"""
    conical_stiffness: Annotated[TorsionalStiffness, Positive]
    """tilting of the axis [N*m/rad]"""
    damping_time: Annotated[Time, NonNegative] = 1e-3
    """damping = stiffness * damping_time, for every direction [s]"""



def spring_characteristic(spring: SpringParameters, preload: float) -> Characteristic:
    """Force in tension [N] over the extension from design [m]: -preload + k x, plus stops."""
    base = Characteristic.linear(spring.stiffness, offset=-preload)
    return base.with_stops(-spring.bump_clearance, spring.rebound_clearance,
                           spring.stop_stiffness)


def damper_characteristic(damper: DamperParameters) -> Characteristic:
    """Force in tension [N] over the extension velocity [m/s]."""
    if damper.table is not None:
        return Characteristic.from_table(damper.table)
    return Characteristic.linear(damper.damping)


def add_coil_spring(mbs, body0: Body, body1: Body, point0, point1, spring: SpringParameters,
                    preload: float, name: str, keep_alive: list) -> list[int]:
    """Coil spring with bump and rebound stops between two global points [m]."""
    return add_spring_damper(mbs, body0, body1, point0, point1,
                             spring_characteristic(spring, preload), Characteristic.linear(0.0),
                             name=name, keep_alive=keep_alive)


def add_damper(mbs, body0: Body, body1: Body, point0, point1, damper: DamperParameters,
               name: str, keep_alive: list) -> list[int]:
    """Damper (linear or tabulated) between two global points [m]."""
    return add_spring_damper(mbs, body0, body1, point0, point1, Characteristic.linear(0.0),
                             damper_characteristic(damper), name=name, keep_alive=keep_alive)


def add_anti_roll_bar(mbs, chassis: Body, left: Body, right: Body, left_point, right_point,
                      bar: AntiRollBarParameters) -> int | None:
    """Anti-roll bar: force stiffness * (z_left - z_right) on the drop-link points, z the
    travel along the body's vertical axis relative to the body [N]; None without stiffness."""
    if bar.stiffness <= 0.0:
        return None
    up = [0.0, 0.0, 1.0]
    m_left = relative_translation_marker(mbs, chassis, left, left_point, left_point, up)
    m_right = relative_translation_marker(mbs, chassis, right, right_point, right_point, up)
    return mbs.AddObject(ObjectConnectorCoordinateSpringDamper(
        markerNumbers=[m_right, m_left], stiffness=bar.stiffness, damping=0.0))


def add_bushing(mbs, body0: Body, body1: Body, position, axis, bushing: BushingParameters,
                name: str = "") -> int:
    """Bushing at a global point [m] about a global axis: Exudyn's rigid-body spring-damper
    with diagonal stiffness (axial, radial, radial, 0 about the axis, conical, conical) in a
    frame fixed in body0 whose x is the axis; relative rotation about the axis is free."""
    b = bushing
    k = np.diag([b.axial_stiffness, b.radial_stiffness, b.radial_stiffness, 0.0,
                 b.conical_stiffness, b.conical_stiffness])
    frame = frame_with_x(axis)  # reference configuration: body frames are global
    # the markers carry the bushing frame (Exudyn >= 1.12.244; rotationMarker0/1 deprecated)
    markers = [mbs.AddMarker(MarkerBodyRigid(
        bodyNumber=body.body, localHT=exu.HT(rotation=frame,
                                             translation=local_point(body, position))))
               for body in (body0, body1)]
    return mbs.AddObject(ObjectConnectorRigidBodySpringDamper(
        name=name, markerNumbers=markers, stiffness=k, damping=k * b.damping_time))
