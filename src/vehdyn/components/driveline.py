"""Engine and driveline: full-load torque table, first-order torque build-up, open differentials.

Engine (mean-value model):

    T_target = throttle T_full(max(omega_e, omega_idle)) - (1 - throttle) T_drag
    dT_e/dt  = (T_target - T_e) / tau

T_full is interpolated linearly in the table and held at its end values; above max_speed the
fuel is cut and only the drag torque is left. The engine torque T_e is a state integrated by the
caller. The clutch is not modelled: the engine is rigidly coupled to the wheels through the
engaged gear, so below idle speed the table is read at idle (a slipping clutch would hold the
engine there).

Driveline (Wong, Theory of Ground Vehicles, sec. 3.3; Rill, Road Vehicle Dynamics, ch. 9):
the total ratio is i = gear_ratio final_drive_ratio, the torque at the wheels is
T_e i eta while the engine drives (T_e > 0) and T_e i in overrun (losses in overrun neglected,
i.e. the drag torque is taken as seen through a lossless driveline). Open differentials send a
fixed share s_w of the torque to each wheel (an axle's drive_share, halved between its wheels:
open axle and centre differentials). Kinematics consistent with that split (power in = power out
for eta = 1):

    omega_e = i sum_w s_w omega_w,

so for one driven axle the engine turns with the mean of its wheels, and for two axles with
shares 0.5 (a bevel centre differential with equal ratios) with the mean of the axle means.
"""

from __future__ import annotations

from bisect import bisect_right
from operator import itemgetter
from typing import Annotated

from pydantic import BeforeValidator, Field, model_validator

from ..config import Strict
from ..units import AngularSpeed, Dimensionless, Time, Torque

_SPEED = itemgetter(0)

def _as_tuple(value):
    """TOML arrays are lists; the strict schema's tuples take them as tuples."""
    return tuple(value) if isinstance(value, list) else value


CurveRow = Annotated[tuple[Annotated[AngularSpeed, Field(ge=0.0)],
                           Annotated[Torque, Field(ge=0.0)]], BeforeValidator(_as_tuple)]


class EngineParameters(Strict):
    """Full-load curve and dynamics of the engine."""

    torque_curve: Annotated[tuple[CurveRow, ...], Field(min_length=2), BeforeValidator(_as_tuple)]
    """rows [engine speed [rad/s], full-load torque [N*m]], speeds strictly increasing"""
    drag_torque: Annotated[Torque, Field(ge=0.0)] = 0.0
    """engine braking torque at zero throttle [N*m]"""
    time_constant: Annotated[Time, Field(gt=0.0)]
    """first-order time constant of the torque build-up [s]"""
    idle_speed: Annotated[AngularSpeed, Field(gt=0.0)]
    """[rad/s]"""
    max_speed: Annotated[AngularSpeed, Field(gt=0.0)]
    """speed above which the fuel is cut [rad/s]"""

    @model_validator(mode="after")
    def _check(self):
        speeds = [row[0] for row in self.torque_curve]
        if any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
            raise ValueError("torque_curve speeds must be strictly increasing")
        if self.max_speed <= self.idle_speed:
            raise ValueError("max_speed must exceed idle_speed")
        return self

    def full_load_torque(self, speed: float) -> float:
        """Full-load torque [N*m] at engine speed [rad/s], linear in the table, held at the ends."""
        rows = self.torque_curve
        if speed <= rows[0][0]:
            return rows[0][1]
        if speed >= rows[-1][0]:
            return rows[-1][1]
        # no cached columns: a model_copy(update=...) would leave them stale
        i = bisect_right(rows, speed, key=_SPEED)
        (w0, t0), (w1, t1) = rows[i - 1], rows[i]
        return t0 + (speed - w0) / (w1 - w0) * (t1 - t0)


class DrivelineParameters(Strict):
    """Engine, engaged gear and the differentials (the axles' drive_share split the torque)."""

    engine: EngineParameters
    gear_ratio: Annotated[Dimensionless, Field(gt=0.0)]
    """ratio of the engaged gear, engine speed over gearbox output speed [-]"""
    final_drive_ratio: Annotated[Dimensionless, Field(gt=0.0)]
    """axle ratio [-]"""
    efficiency: Annotated[Dimensionless, Field(gt=0.0, le=1.0)] = 0.95
    """driveline efficiency while the engine drives [-]"""

    @property
    def total_ratio(self) -> float:
        """gear_ratio times final_drive_ratio [-]"""
        return self.gear_ratio * self.final_drive_ratio


def engine_target_torque(engine: EngineParameters, throttle: float, speed: float) -> float:
    """Steady engine torque the lag converges to [N*m].

    Args:
        engine: engine parameters
        throttle: pedal position, clipped to [0, 1] [-]
        speed: engine speed [rad/s]; below idle the table is read at idle (no clutch model)
    """
    throttle = min(max(throttle, 0.0), 1.0)
    if speed > engine.max_speed:
        return -engine.drag_torque  # fuel cut: the engine is only motored
    full = engine.full_load_torque(max(speed, engine.idle_speed))
    return throttle * full - (1.0 - throttle) * engine.drag_torque


def engine_torque_rate(torque: float, target: float, time_constant: float) -> float:
    """dT/dt of the first-order torque lag [N*m/s]; the caller integrates the engine torque.

    Args:
        torque: current engine torque state [N*m]
        target: engine_target_torque [N*m]
        time_constant: [s]
    """
    return (target - torque) / time_constant


def engine_speed(params: DrivelineParameters, wheel_speeds, shares) -> float:
    """Engine speed [rad/s] from the wheel spin rates through open differentials.

    Args:
        params: driveline parameters
        wheel_speeds: spin rate of each wheel [rad/s]
        shares: share of the engine torque of each wheel (sum 1) [-]
    """
    # weights equal to the torque shares: power is conserved
    return params.total_ratio * sum(s * w for s, w in zip(shares, wheel_speeds, strict=True))


def wheel_drive_torques(params: DrivelineParameters, engine_torque: float,
                        shares) -> list[float]:
    """Drive torque on each wheel [N*m], positive = driving forwards.

    Args:
        params: driveline parameters
        engine_torque: engine torque state [N*m]; eta applies only when it is positive
        shares: share of the engine torque of each wheel (sum 1) [-]
    """
    eta = params.efficiency if engine_torque > 0.0 else 1.0
    total = engine_torque * params.total_ratio * eta
    return [total * s for s in shares]
