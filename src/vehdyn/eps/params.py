"""Parameters of a column-assist electric power steering (EPS), seed 001 (Liao & Du 2001).

The paper gives the structure (steering wheel and column, torsion bar as torque sensor, motor
with reduction gear, pinion and rack; the ECU's base-assist, inertia- and friction-compensation
currents) and the driver's arms (20 N*m/rad, 2 N*m*s/rad). Its block diagrams survive only as
captions, so the numbers come from:
- Parmar & Hung, "A sensorless optimal control system for an automotive electric power assist
  steering system", IEEE Trans. Industrial Electronics 51(2), 2004 (steering-wheel inertia,
  column stiffness and damping, motor inertia, torque constant, resistance, inductance, rack
  mass, pinion radius, rack damping), marked [PH2004];
- or they are ASSUMED, with the reason beside each.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator

from ..config import Strict
from ..units import (
    AngularSpeed,
    Damping,
    Inertia,
    Length,
    Mass,
    Real,
    Speed,
    Time,
    Torque,
    TorsionalDamping,
    TorsionalStiffness,
)


class BoostCurve(Strict):
    """Base assist current over the torque-sensor signal, speed-sensitive (ASSUMED shape: the
    common straight-line boost with a dead band, a slope that falls with speed, and the
    motor's current limit)."""

    dead_band: Annotated[Torque, Field(ge=0.0)] = 0.5
    """sensor torque below which no assist is given [N*m] (ASSUMED: on-centre feel)"""
    slope_at_standstill: Annotated[Real, Field(ge=0.0)] = 12.0
    """assist current per sensor torque above the dead band at 0 km/h [A/(N*m)] (ASSUMED:
    with the gear and torque constant below, 90 % of a parking torque is assisted)"""
    speed_halving: Annotated[Speed, Field(gt=0.0)] = 10.0
    """speed at which the slope has halved [m/s] (ASSUMED: less assist at speed)"""
    max_current: Annotated[Real, Field(gt=0.0)] = 60.0
    """motor current limit [A] (ASSUMED: a 12 V column motor)"""

    def slope(self, speed: float) -> float:
        """Assist current per sensor torque at the vehicle speed [A/(N*m)]."""
        return self.slope_at_standstill / (1.0 + abs(speed) / self.speed_halving)

    def current(self, sensor_torque: float, speed: float) -> float:
        """Base assist current [A] for the sensor torque [N*m] at the speed [m/s]; it has the
        sign of the sensor torque."""
        excess = max(abs(sensor_torque) - self.dead_band, 0.0)
        magnitude = min(self.slope(speed) * excess, self.max_current)
        return magnitude if sensor_torque >= 0.0 else -magnitude


class EpsParameters(Strict):
    """Column EPS: steering wheel, torsion bar, column with motor and gear, pinion, rack."""

    enabled: bool = True
    """False: the ECU commands no current (the motor stays coupled, inertia and drag)"""
    steering_wheel_inertia: Annotated[Inertia, Field(gt=0.0)] = 0.04
    """[kg*m^2] [PH2004]"""
    torsion_bar_stiffness: Annotated[TorsionalStiffness, Field(gt=0.0)] = 172.0
    """the torque sensor's torsion bar [N*m/rad] [PH2004: column stiffness]"""
    torsion_bar_damping: Annotated[TorsionalDamping, Field(ge=0.0)] = 0.0225
    """[N*m*s/rad] [PH2004]"""
    column_inertia: Annotated[Inertia, Field(ge=0.0)] = 0.01
    """lower column, pinion and driven gear [kg*m^2] (ASSUMED: a steel shaft and worm wheel)"""
    column_damping: Annotated[TorsionalDamping, Field(ge=0.0)] = 0.1
    """viscous friction of column and gear [N*m*s/rad] (ASSUMED)"""
    column_friction: Annotated[Torque, Field(ge=0.0)] = 0.5
    """Coulomb friction of column and gear [N*m] (ASSUMED)"""
    friction_speed: Annotated[AngularSpeed, Field(gt=0.0)] = 0.02
    """column speed over which the friction builds up (tanh) [rad/s] (ASSUMED: smooth)"""
    motor_inertia: Annotated[Inertia, Field(gt=0.0)] = 4.52e-4
    """rotor and drive gear [kg*m^2] [PH2004]"""
    gear_ratio: Annotated[Real, Field(gt=0.0)] = 16.5
    """motor turns per column turn (worm gear) [-] (ASSUMED: typical column EPS)"""
    torque_constant: Annotated[Real, Field(gt=0.0)] = 0.0345
    """motor torque per current [N*m/A] [PH2004]"""
    current_time_constant: Annotated[Time, Field(gt=0.0)] = 0.001
    """time constant of the motor current under the ECU's current loop [s] (ASSUMED: a
    current loop of about 160 Hz; the open motor's L/R is 2.6 ms [PH2004])"""
    rack_mass: Annotated[Mass, Field(ge=0.0)] = 32.0
    """rack with tie rods and the wheels' steering inertia [kg] [PH2004]; co-simulated with a
    car, 0 (the car has its own rack, tie rods and wheels)"""
    rack_damping: Annotated[Damping, Field(ge=0.0)] = 3920.0
    """[N*s/m] [PH2004]; co-simulated with a car, 0 (the car's rack has its own)"""
    pinion_radius: Annotated[Length, Field(gt=0.0)] = 0.0071
    """rack travel per pinion angle [m/rad] [PH2004]; co-simulated with a car, the car's own
    pinion radius is used (its rack and pinion are the car's)"""
    driver_stiffness: Annotated[TorsionalStiffness, Field(ge=0.0)] = 20.0
    """arms and hands holding the target angle [N*m/rad] (seed 001)"""
    driver_damping: Annotated[TorsionalDamping, Field(ge=0.0)] = 2.0
    """[N*m*s/rad] (seed 001)"""
    inertia_compensation: Annotated[Real, Field(ge=0.0, le=1.0)] = 0.2
    """share of the motor's reflected inertia the ECU's inertia current compensates [-]
    (ASSUMED; it is positive feedback on the column's acceleration: with the default boost,
    0.5 at a 5 ms filter drives the column into a limit cycle against a held rack force)"""
    derivative_time_constant: Annotated[Time, Field(gt=0.0)] = 0.01
    """filter of the column acceleration estimate [s] (ASSUMED)"""
    friction_compensation: Annotated[Real, Field(ge=0.0, le=1.0)] = 0.8
    """share of the column friction the ECU's friction current compensates [-] (ASSUMED)"""
    boost: BoostCurve = BoostCurve()

    @model_validator(mode="after")
    def _positive_total(self):
        if self.total_inertia <= 0.0:
            raise ValueError("total inertia of the column side must be positive")
        return self

    @property
    def total_inertia(self) -> float:
        """I_sum of seed 001 about the column: column, motor and drive gear through the gear
        ratio squared, rack mass through the pinion radius squared [kg*m^2]."""
        return (self.column_inertia + self.gear_ratio ** 2 * self.motor_inertia
                + self.rack_mass * self.pinion_radius ** 2)
