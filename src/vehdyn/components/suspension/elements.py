"""Force elements of a suspension corner: coil spring with stops, damper, anti-roll bar.

Sign convention of the line elements (core.assembly.add_spring_damper): force along the line,
positive in tension. A coil spring at design is compressed by its preload, so its force there is
-preload; bump and rebound stops are ramps of the force-deflection characteristic.
"""

from __future__ import annotations

import exudyn as exu
import numpy as np
from exudyn.itemInterface import (
    MarkerBodyRigid,
    ObjectConnectorCoordinateSpringDamper,
    ObjectConnectorRigidBodySpringDamper,
)

from ...core.assembly import (
    Body,
    Characteristic,
    add_spring_damper,
    frame_with_x,
    local_point,
    relative_translation_marker,
)
from ...vehicles.car_params import (
    AntiRollBarParameters,
    BushingParameters,
    DamperParameters,
    SpringParameters,
)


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
