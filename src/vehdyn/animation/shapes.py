"""What a body looks like: boxes and cylinders fixed in its frame, for pictures only.

A vehicle kind may give its built vehicle a method ``shapes() -> list[Shape]``; bodies without
a shape are drawn as a skeleton, rods from their frame origin to every point where a joint,
link or spring holds them (vehdyn.animation.scene). Units: SI, body frame (the Exudyn node's
frame, ISO 8855 at design).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BODY_COLOUR = "#4a78b5"
WHEEL_COLOUR = "#303030"
PART_COLOUR = "#c8a03c"


@dataclass(frozen=True)
class Box:
    """A box in a body's frame.

    Attributes:
        body: the body's name; centre: box centre in the body frame [m]
        extent: edge lengths along the body's x, y, z [m]; colour: '#rrggbb'
        opacity: 1 opaque, less to see what is inside [-]
    """

    body: str
    centre: tuple[float, float, float]
    extent: tuple[float, float, float]
    colour: str = BODY_COLOUR
    opacity: float = 1.0


@dataclass(frozen=True)
class Cylinder:
    """A cylinder (a wheel) in a body's frame.

    Attributes:
        body: the body's name; centre: centre in the body frame [m]
        axis: unit axis in the body frame [-]; radius [m]; width: length along the axis [m]
        colour: '#rrggbb'
    """

    body: str
    centre: tuple[float, float, float]
    axis: tuple[float, float, float]
    radius: float
    width: float
    colour: str = WHEEL_COLOUR


Shape = Box | Cylinder


def box_between(body: str, origin, low, high, colour: str = BODY_COLOUR,
                opacity: float = 1.0) -> Box:
    """The box spanning the global design corners low and high [m], in the frame of a body
    whose origin sits at `origin` at design [m] (body frames are global at design)."""
    low, high, origin = (np.asarray(v, float) for v in (low, high, origin))
    centre = (low + high) / 2.0 - origin
    return Box(body, tuple(map(float, centre)), tuple(map(float, high - low)), colour, opacity)
