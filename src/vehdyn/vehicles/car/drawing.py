"""What a car looks like in animations and the viewer (vehdyn.animation): a body box with a
cabin, seen through, and its wheels; the suspension parts are drawn as their skeleton.

The proportions below are for pictures only (the model has no body surface): the body box
spans the car's overall length and width from the ground clearance to the belt line, the cabin
sits on it. Heights scale with the tyre radius r0 so that a truck looks like a truck.
"""

from __future__ import annotations

from ...animation.shapes import WHEEL_COLOUR, Cylinder, Shape, box_between
from ...components.wheel import SPIN_AXIS

CLEARANCE = 0.55
"""underbody height over the tyre's unloaded radius [-]"""
BELT = 2.2
"""belt line above the underbody over the tyre radius [-]"""
CABIN_HEIGHT = 1.7
"""cabin height over the tyre radius [-]"""
CABIN_SPAN = (0.3, 0.85)
"""cabin from and to these shares of the overall length behind the front bumper [-]"""
CABIN_WIDTH = 0.9
"""cabin width over the overall width [-]"""
BODY_OPACITY, CABIN_OPACITY = 0.4, 0.25


def car_shapes(car, radii: list[float], widths: list[float]) -> list[Shape]:
    """Body, cabin and wheel shapes of a built car; radii, widths: each corner's tyre
    unloaded radius and tread width [m], corner order."""
    p = car.params
    c = p.chassis
    front = p.axles[0].x + c.front_overhang
    rear = front - c.overall_length
    r0 = max(radii)
    bottom = CLEARANCE * r0
    belt = bottom + BELT * r0
    half = c.overall_width / 2.0
    origin = car.chassis.position
    cabin_front = front - CABIN_SPAN[0] * c.overall_length
    cabin_rear = front - CABIN_SPAN[1] * c.overall_length
    cabin_half = CABIN_WIDTH * half
    shapes: list[Shape] = [
        box_between("chassis", origin, (rear, -half, bottom), (front, half, belt),
                    opacity=BODY_OPACITY),
        box_between("chassis", origin, (cabin_rear, -cabin_half, belt),
                    (cabin_front, cabin_half, belt + CABIN_HEIGHT * r0),
                    opacity=CABIN_OPACITY)]
    for wheel, radius, width in zip(car.wheels, radii, widths, strict=True):
        shapes.append(Cylinder(wheel.name, (0.0, 0.0, 0.0), SPIN_AXIS, float(radius),
                               float(width), WHEEL_COLOUR))
    return shapes
