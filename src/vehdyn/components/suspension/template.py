"""What a suspension template is, and what it gets to build an axle.

A template holds the topology of one kind of suspension (McPherson strut, double wishbone,
solid axle, ...); the numbers come from the model file's `[axles.suspension]` table, whose
`template` tag picks the template from the registry (group 'templates'). A template module
defines:

- its parameter schema, a subclass of SuspensionParameters with `template: Literal["<tag>"]`
  and its left-side hardpoints (y > 0, mirrored for the right side), spring, damper and
  anti-roll bar;
- its template class (see SuspensionTemplate): build the axle's corners into Exudyn, the mass
  points of its bodies, a first guess of the spring preload, the body-mount force channels.

Independent suspensions subclass IndependentSuspension and describe one side only.
Units: SI; hardpoints in the design frame (ISO 8855: x forward, y left, z up, origin on the
ground below the front axle's centre, the vehicle at design ride height).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar, NamedTuple, Protocol

import numpy as np

from ...config import Strict
from ...core.assembly import Body
from ...units import Point
from ..wheel import WheelParameters
from .elements import AntiRollBarParameters, DamperParameters, SpringParameters


class SuspensionParameters(Strict):
    """What every suspension template's parameters have (subclass it; add the hardpoints)."""

    template: str
    """the template's registry tag, e.g. 'macpherson'"""
    wheel_centre: Point
    """wheel centre of the left side at design [m]"""
    spring: SpringParameters
    damper: DamperParameters
    anti_roll_bar: AntiRollBarParameters = AntiRollBarParameters()

    def hardpoints(self) -> dict[str, list[float]]:
        """Every point of the left side by name [m] (the fields holding 3 lengths)."""
        out = {}
        for name, value in self:
            if isinstance(value, list) and len(value) == 3 and all(
                    isinstance(v, float) for v in value):
                out[name] = value
        return out


def mirror(point: list[float] | np.ndarray) -> list[float]:
    """Right-side point of a left-side point [m]."""
    return [float(point[0]), -float(point[1]), float(point[2])]


def side_points(params: SuspensionParameters, side: int) -> dict[str, np.ndarray]:
    """Hardpoints of a side (+1 left, -1 right) as arrays [m]."""
    return {k: np.asarray(v if side > 0 else mirror(v), float)
            for k, v in params.hardpoints().items()}


class MassPoint(NamedTuple):
    """A body's mass [kg] and the position of its CG in the design frame [m]."""

    mass: float
    position: list[float]


class MountChannel(NamedTuple):
    """A body-mount force channel: name, unit, description, and how to read it from Exudyn
    (object, output variable, component or None for a scalar, sign)."""

    channel: str
    unit: str
    description: str
    item: int
    output: Any
    component: int | None
    sign: float


@dataclass
class Corner:
    """Handles of one corner (one wheel's side of an axle) in the Exudyn system.

    Attributes:
        name: corner name, axle label + side: 'FL', 'FR', '2L', ...
        side: +1 left, -1 right
        carrier: the body the wheel bearing sits on (knuckle, arm or axle beam)
        wheel: the wheel body
        mounts: body-mount joints and links by name (Exudyn object indices)
        spring, damper: connector indices (linear and nonlinear parts)
        spring_params: the corner's spring (for the preload trim)
        points: the side's hardpoints in the design frame [m]
        bearing: the wheel bearing joint
        bodies: other bodies of the suspension that move with the corner and are neither
          its carrier nor its wheel (control arms; the axle beam under steered knuckles; a
          body two corners share may be listed by both), for the initial state, body counts
          and masses
    """

    name: str
    side: int
    carrier: Body
    wheel: Body
    mounts: dict[str, int]
    spring: list[int]
    damper: list[int]
    spring_params: SpringParameters
    points: dict[str, np.ndarray]
    bearing: int = -1
    bodies: list[Body] = field(default_factory=list)


@dataclass
class AxleContext:
    """What a template gets to build one axle.

    Attributes:
        mbs: the Exudyn system; chassis: the car body
        label: the axle's short name, the corners are label + 'L' / 'R'
        wheel: the axle's wheels
        gravity: acceleration vector [m/s^2]
        preloads: spring force at design per corner name [N]
        rack: the steering rack when the axle is steered, else None
        steer_direction: rack travel sign per pinion angle (steering.tie_rod_direction)
        keep_alive: objects Exudyn's user functions need kept referenced
    """

    mbs: Any
    chassis: Body
    label: str
    wheel: WheelParameters
    gravity: tuple[float, float, float]
    preloads: dict[str, float]
    rack: Body | None = None
    steer_direction: int = 1
    keep_alive: list[Any] = field(default_factory=list)

    def corner_name(self, side: int) -> str:
        """'FL' for side +1 of axle 'F', 'FR' for side -1."""
        return f"{self.label}{'L' if side > 0 else 'R'}"


class SuspensionTemplate(Protocol):
    """A suspension template (registry group 'templates')."""

    tag: ClassVar[str]
    """the tag model files name it by"""
    parameters: ClassVar[type[SuspensionParameters]]
    """its parameter schema"""
    steerable: ClassVar[bool]
    """whether it has tie rods for a steering rack (an axle with steered = true); a template
    whose parameters decide it checks them in its schema, which sees `axle_steered` in the
    validation context"""

    def build(self, axle: AxleContext, params: Any) -> list[Corner]:
        """Add the axle's bodies, joints and force elements; its corners [left, right]."""
        ...

    def mass_points(self, params: Any, wheel: WheelParameters) -> list[MassPoint]:
        """Every body of the axle, wheels included, both sides (design frame)."""
        ...

    def spring_preload_guess(self, params: Any, wheel_load: float) -> float:
        """Spring force at design that carries `wheel_load` [N] of sprung load at the wheel
        (the static solve then trims it) [N]."""
        ...

    def mount_channels(self, corner: Corner) -> list[MountChannel]:
        """Body-mount force channels of a corner (springs and dampers are added for all)."""
        ...

    # optional: rack_direction(params) -> int, +1 when the rack moving left (+y) steers the
    # axle's wheels left, else -1 (without it: from the tie_rod_outer and lower_ball_joint
    # points, or +1)


class IndependentSuspension:
    """Base of a template whose two sides are mirror images and independent: write
    build_side and side_mass_points for the left side."""

    tag: ClassVar[str]
    parameters: ClassVar[type[SuspensionParameters]]
    steerable: ClassVar[bool] = False

    def build(self, axle: AxleContext, params: Any) -> list[Corner]:
        return [self.build_side(axle, params, side) for side in (1, -1)]

    def build_side(self, axle: AxleContext, params: Any, side: int) -> Corner:
        raise NotImplementedError

    def mass_points(self, params: Any, wheel: WheelParameters) -> list[MassPoint]:
        left = self.side_mass_points(params, wheel)
        return left + [MassPoint(m, mirror(p)) for m, p in left]

    def side_mass_points(self, params: Any, wheel: WheelParameters) -> list[MassPoint]:
        raise NotImplementedError

    def spring_preload_guess(self, params: Any, wheel_load: float) -> float:
        return wheel_load

    def mount_channels(self, corner: Corner) -> list[MountChannel]:
        return []
