"""The narrow interface between a driver and a vehicle."""

from __future__ import annotations

from typing import NamedTuple, Protocol


class VehicleState(NamedTuple):
    """What a driver sees of the car (ISO 8855).

    Attributes:
        time [s]; x, y: CG position [m]; yaw [rad]; vx, vy: CG velocity in the vehicle frame
        [m/s]; yaw_rate [rad/s]; steering_wheel_angle [rad]; speed_over_ground: CG speed in
        the road plane (global x-y) [m/s]
    """

    time: float
    x: float
    y: float
    yaw: float
    vx: float
    vy: float
    yaw_rate: float
    steering_wheel_angle: float
    speed_over_ground: float = float("nan")


class DriverInputs(NamedTuple):
    """Driver commands. steering is the steering-wheel angle [rad] (angle mode) or torque
    [N*m] (torque mode), positive to the left; throttle and brake pedal in [0, 1]."""

    steering: float
    throttle: float
    brake: float


class Driver(Protocol):
    """Anything that maps the vehicle state to driver inputs, once per sample period."""

    steering_mode: str
    """'angle' or 'torque'"""
    period: float
    """time between two calls, the inputs held in between [s]"""

    def __call__(self, state: VehicleState, dt: float) -> DriverInputs:
        """Inputs held over the dt [s] that ends at state.time (the state is the one at the
        start of that interval)."""
