"""Longitudinal driver: a PI speed controller on throttle and brake."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from ..config import Strict
from ..units import Dimensionless, InverseLength, InverseSpeed, Length, Speed
from .signals import SpeedSignal


class SpeedControl(Strict):
    """PI speed controller acting on throttle (and brake when too fast)."""

    speed: Annotated[Speed, Field(ge=0.0)]
    """target speed [m/s]"""
    profile: SpeedSignal | None = None
    """target speed over time instead of the constant `speed` (e.g. a ramp, a table) [m/s]"""
    proportional_gain: Annotated[InverseSpeed, Field(ge=0.0)] = 0.5
    """demand (pedal) per speed error [s/m]"""
    integral_gain: Annotated[InverseLength, Field(ge=0.0)] = 0.2
    """demand (pedal) per integrated speed error [1/m]"""
    brake_below: Annotated[Dimensionless, Field(le=0.0)] = -0.05
    """controller outputs below this use the brake instead of the throttle [-]"""
    release_distance: Annotated[Length, Field(ge=0.0)] | None = None
    """distance travelled after which the driver lets go of both pedals and coasts (ISO
    3888-2: the throttle is released at the entry gate) [m]"""

    def target(self, t: float) -> float:
        """Target speed at time t [s] [m/s]."""
        return self.speed if self.profile is None else max(0.0, self.profile(t))


class PISpeedController:
    """State of a PI speed controller (integral of the speed error)."""

    def __init__(self, spec: SpeedControl):
        self.spec = spec
        self.integral = 0.0

    def start_at(self, throttle: float) -> None:
        """Start in the steady state whose output is `throttle` [-] at zero speed error (the
        integral that holds it); nothing to set without an integral term."""
        if self.spec.integral_gain > 0.0:
            self.integral = throttle / self.spec.integral_gain

    def __call__(self, t: float, speed: float, dt: float) -> tuple[float, float]:
        """(throttle, brake) [-] at time t [s] for the vehicle speed [m/s] over a step dt [s]."""
        s = self.spec
        error = s.target(t) - speed
        out = s.proportional_gain * error + s.integral_gain * self.integral
        # anti-windup: integrate only while the pedals are not at their stops (full
        # throttle, full brake), or when the error leads away from the stop
        if -1.0 < out < 1.0 or (out >= 1.0 and error < 0.0) or (out <= -1.0 and error > 0.0):
            self.integral += error * dt
        if out >= 0.0:
            return min(out, 1.0), 0.0
        return 0.0, (min(-out, 1.0) if out < s.brake_below else 0.0)
