"""The linear single-track model of a car from its parameter set (the driver's inner model):
mass and CG of all bodies, yaw inertia of the body plus every body as a point mass about the
CG, axle cornering stiffness = the tyres' initial cornering stiffness at the static loads
(both wheels). With more than two axles, the steered axles make the front axle and the others
the rear, each at its stiffness-weighted distance from the CG."""

from __future__ import annotations

from ...driver.single_track import SingleTrack
from ...tire.model import load_tires
from .assembly import rigid_car_wheel_loads, whole_car_cg
from .params import CarParameters, mass_points


def car_single_track(params: CarParameters, gravity: float) -> SingleTrack:
    """Single-track model of the car on level ground at its static loads; gravity [m/s^2]."""
    mass, cg = whole_car_cg(params)
    # the body's own yaw inertia, then every body as a point mass about the total CG
    yaw_inertia = params.chassis.inertia[2]
    for m, p in mass_points(params):
        yaw_inertia += m * ((p[0] - cg[0]) ** 2 + (p[1] - cg[1]) ** 2)
    loads = rigid_car_wheel_loads(params, gravity)
    model, tires = load_tires([a.wheel.tire for a in params.axles],
                              [a.wheel.tire_scaling for a in params.axles])
    front, rear = [0.0, 0.0], [0.0, 0.0]  # [stiffness N/rad, stiffness * distance N*m/rad]
    for k, (axle, tire) in enumerate(zip(params.axles, tires, strict=True)):
        stiffness = 2.0 * model.cornering_stiffness(tire, float(loads[2 * k]))
        group = front if axle.steered else rear
        group[0] += stiffness
        group[1] += stiffness * abs(axle.x - cg[0])
    return SingleTrack(mass, float(yaw_inertia), front[1] / front[0], rear[1] / rear[0],
                       front[0], rear[0])
