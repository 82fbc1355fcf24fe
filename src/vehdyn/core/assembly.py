"""Thin helpers that add bodies, joints and force elements to an Exudyn system.

Exudyn does the dynamics; these functions only fix our conventions: Lie-group rotation-vector
nodes (fast, no singularity for spinning parts), global positions and axes in the reference
configuration, SI units.
"""

from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np
from exudyn.advancedUtilities import CreateSymbolicUserFunction
from exudyn.itemInterface import (
    MarkerBodiesRelativeTranslationCoordinate,
)
from exudyn.rigidBodyUtilities import RigidBodyInertia

NODE_TYPE = exu.NodeType.RotationRotationVector

TRANSLATION = np.arange(3)
"""offsets of a rigid-body node's displacement x, y, z [m] in the ODE2 vector (its velocity:
the global velocity [m/s])"""
ROTATION = np.arange(3, 6)
"""offsets of its rotation vector [rad] (its velocity: the angular velocity in the body
frame [rad/s])"""


@dataclass(frozen=True)
class Body:
    """Handles of a rigid body in the Exudyn system."""

    name: str
    body: int
    node: int
    mass: float
    position: np.ndarray
    """reference position of the node [m]"""
    com_offset: np.ndarray
    """centre of mass relative to the node, body frame [m]"""


def body_inertia(mass: float, inertia_com, com_offset=(0.0, 0.0, 0.0)) -> RigidBodyInertia:
    """Inertia of a body about its node.

    Args:
        mass: body mass [kg]
        inertia_com: 3x3 tensor (or its diagonal) about the CG in body axes [kg*m^2]
        com_offset: CG relative to the node in body axes [m]
    """
    tensor = np.asarray(inertia_com, dtype=float)
    if tensor.ndim == 1:
        tensor = np.diag(tensor)
    return RigidBodyInertia(float(mass), tensor).Translated(list(map(float, com_offset)))


def add_rigid_body(mbs, name: str, position, inertia: RigidBodyInertia, gravity) -> Body:
    """Add a rigid body whose node sits at global `position` [m] (unrotated reference).

    Args:
        inertia: inertia about the node (see body_inertia) [kg, kg*m^2]
        gravity: gravitational acceleration vector [m/s^2]
    """
    d = mbs.CreateRigidBody(name=name, referencePosition=list(map(float, position)),
                            inertia=inertia, gravity=list(map(float, gravity)),
                            nodeType=NODE_TYPE, returnDict=True)
    return Body(name, d["bodyNumber"], d["nodeNumber"], float(inertia.Mass()),
                np.asarray(position, dtype=float), np.asarray(inertia.COM(), dtype=float))


def add_revolute(mbs, body0: Body, body1: Body, position, axis, name: str = "") -> int:
    """Revolute joint at global `position` [m] about global `axis` (reference configuration)."""
    return mbs.CreateRevoluteJoint(name=name, itemNumbers=[body0.body, body1.body],
                                   position=list(map(float, position)),
                                   axis=list(map(float, axis)), show=False)


def add_spherical(mbs, body0: Body, body1: Body, position, name: str = "") -> int:
    """Spherical joint at global `position` [m]."""
    return mbs.CreateSphericalJoint(name=name, itemNumbers=[body0.body, body1.body],
                                    position=list(map(float, position)), show=False)


def add_prismatic(mbs, body0: Body, body1: Body, position, axis, name: str = "") -> int:
    """Prismatic joint at global `position` [m] sliding along global `axis`."""
    return mbs.CreatePrismaticJoint(name=name, itemNumbers=[body0.body, body1.body],
                                    position=list(map(float, position)),
                                    axis=list(map(float, axis)), show=False)


def add_generic_joint(mbs, body0, body1: Body, position, constrained_axes,
                      name: str = "") -> int:
    """Generic joint locking the chosen of (x, y, z, rot x, rot y, rot z) in global axes.

    body0 may be a Body or the ground object index.
    """
    b0 = body0.body if isinstance(body0, Body) else body0
    return mbs.CreateGenericJoint(name=name, itemNumbers=[b0, body1.body],
                                  position=list(map(float, position)),
                                  constrainedAxes=list(constrained_axes), show=False)


@dataclass(frozen=True)
class Characteristic:
    """A nonlinear 1-D characteristic: a linear part plus ramps.

    value(x) = offset + slope * x + sum c * max(0, x - knot)  (ramps opening to the right)
                                  + sum c * max(0, knot - x)  (ramps opening to the left)

    The linear part maps onto Exudyn's native elements (with an analytic Jacobian); the ramps
    (table kinks, stops) onto a second element with a symbolic user function, which is zero near
    the design point so that a static solve keeps a correct Jacobian.

    Attributes:
        offset: value at x = 0 [unit of the output]
        slope: slope at x = 0 [output / input]
        ramps: (knot, coefficient, side) with side +1 (right) or -1 (left)
    """

    offset: float
    slope: float
    ramps: tuple[tuple[float, float, int], ...] = ()

    @classmethod
    def linear(cls, slope: float, offset: float = 0.0) -> Characteristic:
        """offset + slope * x."""
        return cls(float(offset), float(slope))

    @classmethod
    def from_table(cls, table) -> Characteristic:
        """Through the points (x, f) of a table [input, output], linear beyond its ends."""
        pts = np.asarray(table, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or np.any(np.diff(pts[:, 0]) <= 0):
            raise ValueError("table needs >= 2 rows (x, f) with strictly increasing x")
        slopes = np.diff(pts[:, 1]) / np.diff(pts[:, 0])
        knots = pts[1:-1, 0]
        j = int(np.searchsorted(knots, 0.0, side="right"))  # segment holding x = 0
        f0 = float(pts[j, 1] - slopes[j] * pts[j, 0])
        ramps = [(float(k), float(slopes[i + 1] - slopes[i]), 1)
                 for i, k in enumerate(knots) if i >= j]
        ramps += [(float(k), float(slopes[i + 1] - slopes[i]), -1)
                  for i, k in enumerate(knots) if i < j]
        return cls(f0, float(slopes[j]), tuple(ramps))

    def with_stops(self, lower: float, upper: float, stiffness: float) -> Characteristic:
        """Add elastic stops of stiffness [output/input] below `lower` and above `upper`."""
        return Characteristic(self.offset, self.slope,
                              (*self.ramps, (upper, stiffness, 1), (lower, -stiffness, -1)))

    def __call__(self, x):
        """Value at x (numpy), for tests and post-processing."""
        x = np.asarray(x, dtype=float)
        return self.offset + self.slope * x + _ramps(x, self.ramps, np.maximum)


def _ramps(x, ramps, maximum):
    """Sum of the ramp terms at x, with `maximum` from numpy or Exudyn's symbolic module."""
    out = 0.0
    for knot, c, side in ramps:
        out = out + c * maximum(0.0, side * (x - knot))
    return out


def _symbolic_ramps(variable, ramps):
    return _ramps(variable, ramps, exu.symbolic.max)


def add_rsda(mbs, body0: Body, body1: Body, position, axis, characteristic: Characteristic,
             damping: float = 0.0, name: str = "", keep_alive: list | None = None) -> list[int]:
    """Rotational spring-damper (RSDA) about a joint axis.

    The torque resisting the relative rotation phi [rad] of body1 against body0 about `axis` is
    ``characteristic(phi) + damping * dphi/dt`` [N*m]; phi = 0 in the reference configuration.

    Args:
        position: global point on the axis [m]
        axis: global axis direction
        characteristic: torque over rotation [N*m over rad]
        damping: viscous damping [N*m*s/rad]
        keep_alive: list that keeps symbolic function objects alive with the model
    Returns:
        the connector indices: [linear] or [linear, ramps]
    """
    common = dict(itemNumbers=[body0.body, body1.body], position=list(map(float, position)),
                  axis=list(map(float, axis)), unlimitedRotations=False, show=False)
    items = [mbs.CreateTorsionalSpringDamper(name=name, stiffness=characteristic.slope,
                                             damping=damping, torque=characteristic.offset,
                                             **common)]
    if characteristic.ramps:
        ramps = characteristic.ramps

        def torque(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, off):
            return _symbolic_ramps(rotation, ramps)

        fn = CreateSymbolicUserFunction(mbs, torque, "springTorqueUserFunction",
                                        itemTypeName="ObjectConnectorTorsionalSpringDamper")
        if keep_alive is not None:
            keep_alive.append(fn)
        items.append(mbs.CreateTorsionalSpringDamper(name=name + "_nonlinear",
                                                     springTorqueUserFunction=fn, **common))
    return items


def add_spring_damper(mbs, body0: Body, body1: Body, point0, point1,
                      force_deflection: Characteristic, force_velocity: Characteristic,
                      name: str = "", keep_alive: list | None = None) -> list[int]:
    """Translational spring-damper between two global points (reference configuration).

    The force along the line, positive in tension (pulling the points together), is
    ``force_deflection(L - L0) + force_velocity(dL/dt)`` [N], L0 the reference length [m].
    Tabulated characteristics add a second element with a symbolic user function.

    Returns:
        the connector indices: [linear] or [linear, nonlinear]
    """
    p0, p1 = np.asarray(point0, float), np.asarray(point1, float)
    common = dict(itemNumbers=[body0.body, body1.body], localPosition0=local_point(body0, p0),
                  localPosition1=local_point(body1, p1), show=False)
    length0 = float(np.linalg.norm(p1 - p0))
    offset = force_deflection.offset + force_velocity.offset
    items = [mbs.CreateSpringDamper(name=name, referenceLength=length0,
                                    stiffness=force_deflection.slope,
                                    damping=force_velocity.slope, force=offset, **common)]
    if force_deflection.ramps or force_velocity.ramps:
        fd, fv = force_deflection.ramps, force_velocity.ramps

        def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, f_add):
            return _symbolic_ramps(deltaL, fd) + _symbolic_ramps(deltaL_t, fv)

        fn = CreateSymbolicUserFunction(mbs, force, "springForceUserFunction",
                                        itemTypeName="ObjectConnectorSpringDamper")
        if keep_alive is not None:
            keep_alive.append(fn)
        items.append(mbs.CreateSpringDamper(name=name + "_nonlinear", referenceLength=length0,
                                            springForceUserFunction=fn, **common))
    return items


def local_point(body: Body, point) -> list[float]:
    """Body-frame position of a global point in the reference configuration (unrotated bodies)."""
    return list(map(float, np.asarray(point, float) - body.position))


def add_distance(mbs, body0: Body, body1: Body, point0, point1, name: str = "") -> int:
    """Massless rigid link: the distance of two global points [m] stays at its reference."""
    p0, p1 = np.asarray(point0, float), np.asarray(point1, float)
    return mbs.CreateDistanceConstraint(name=name, itemNumbers=[body0.body, body1.body],
                                        localPosition0=local_point(body0, p0),
                                        localPosition1=local_point(body1, p1),
                                        distance=float(np.linalg.norm(p1 - p0)), show=False)


def add_point_on_line(mbs, line_body: Body, point_body: Body, point, direction,
                      name: str = "") -> int:
    """A point of `point_body` stays on a line of `line_body` (a sliding joint that allows all
    rotations, e.g. a strut through its top mount): 2 constraints.

    Args:
        point: global position of the point in the reference configuration [m]
        direction: global direction of the line [-]
    """
    axes = frame_with_x(direction)
    return mbs.CreateGenericJoint(name=name, itemNumbers=[line_body.body, point_body.body],
                                  position=list(map(float, point)), rotationMatrixAxes=axes,
                                  constrainedAxes=[0, 1, 1, 0, 0, 0], show=False)


def frame_with_x(direction) -> np.ndarray:
    """Rotation matrix (columns = axes) whose x axis is the given direction."""
    x = np.asarray(direction, float) / np.linalg.norm(direction)
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def relative_translation_marker(mbs, body0, body1: Body, point0, point1, axis) -> int:
    """Coordinate marker measuring axis . (p1 - p0) [m], the unit axis fixed in body0 (given
    in global reference axes); body0 may be the ground object index (position 0)."""
    b0 = body0.body if isinstance(body0, Body) else body0
    loc0 = local_point(body0, point0) if isinstance(body0, Body) else list(map(float, point0))
    a = np.asarray(axis, float) / np.linalg.norm(axis)  # Exudyn needs a unit axis
    return mbs.AddMarker(MarkerBodiesRelativeTranslationCoordinate(
        bodyNumbers=[b0, body1.body], localPosition0=loc0,
        localPosition1=local_point(body1, point1), axis0=a.tolist()))

