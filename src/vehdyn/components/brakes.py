"""Friction brakes: pedal to torque capacity per wheel, and a regularised Coulomb brake torque.

The pedal sets a torque capacity per wheel from the axles' fixed brake_share (halved between an
axle's wheels) and per-side factors (for asymmetric braking experiments). The brake torque
opposes the spin of the wheel relative to its carrier:

    T = -C sat(omega_rel / omega_lock),   sat(x) = clip(x, -1, 1)

The linear band |omega_rel| < omega_lock stands in for static friction: a held wheel creeps
slowly instead of sticking, which keeps the torque a continuous function of the spin and lets the
caller linearise it (the derivative is returned for an implicit treatment of the stiff band).
No ABS.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from ..config import Strict
from ..units import AngularSpeed, Dimensionless, Torque


class BrakeParameters(Strict):
    """Brake system of all wheels (the axles' brake_share distribute the torque)."""

    max_total_torque: Annotated[Torque, Field(gt=0.0)]
    """sum of all brake torques at full pedal [N*m]"""
    left_factor: Annotated[Dimensionless, Field(ge=0.0)] = 1.0
    """multiplier on the left brakes [-]"""
    right_factor: Annotated[Dimensionless, Field(ge=0.0)] = 1.0
    """multiplier on the right brakes [-]"""
    lock_speed: Annotated[AngularSpeed, Field(gt=0.0)] = 0.5
    """relative spin below which the torque falls linearly to zero (static friction) [rad/s]"""


def brake_torque_capacities(params: BrakeParameters, pedal: float, shares,
                            sides) -> list[float]:
    """Brake torque capacity of each wheel [N*m] for a pedal position.

    Args:
        params: brake parameters
        pedal: pedal position, clipped to [0, 1] [-]
        shares: share of the total brake torque of each wheel (sum 1) [-]
        sides: +1 (left) or -1 (right) of each wheel
    """
    pedal = min(max(pedal, 0.0), 1.0)
    total = pedal * params.max_total_torque
    return [total * share * (params.left_factor if side > 0 else params.right_factor)
            for share, side in zip(shares, sides, strict=True)]


def brake_torque(capacity: float, relative_spin: float,
                 lock_speed: float) -> tuple[float, float]:
    """Brake torque on the wheel and its derivative with respect to the spin.

    Args:
        capacity: torque capacity of this brake, >= 0 [N*m]
        relative_spin: spin of the wheel relative to its carrier [rad/s]
        lock_speed: width of the linear band [rad/s]
    Returns:
        (torque [N*m], d torque / d relative_spin [N*m*s/rad]); the derivative is zero outside
        the band and -capacity/lock_speed inside it (edges included)
    """
    x = relative_spin / lock_speed
    if x > 1.0:
        return -capacity, 0.0
    if x < -1.0:
        return capacity, 0.0
    return -capacity * x, -capacity / lock_speed
