"""Parameter schema of a passenger car after CarDyn (seed 002): McPherson front with steering,
(semi-)trailing-arm rear, four wheels on TMeasy tyres, drive train, brakes and aerodynamics.

Axes ISO 8855: x forward, y left, z up. Hardpoints are given in the *design frame*: origin on
the ground below the centre of the front axle, car at design ride height and load; only the
left side is given and mirrored (y -> -y) for the right.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator

from ..components.aero import AeroParameters
from ..components.brakes import BrakeParameters
from ..components.driveline import DrivelineParameters
from ..config import Strict
from ..units import (
    Damping,
    Force,
    Inertia,
    Length,
    Mass,
    PrincipalInertia,
    Real,
    Stiffness,
    Time,
    TorsionalDamping,
    TorsionalStiffness,
)

Positive = Field(gt=0.0)
NonNegative = Field(ge=0.0)
Point = Annotated[list[Length], Field(min_length=3, max_length=3)]
Inertia3 = PrincipalInertia
Table = Annotated[list[Annotated[list[Real], Field(min_length=2, max_length=2)]],
                  Field(min_length=2)]


class ChassisParameters(Strict):
    """The car body (sprung mass) with everything not listed as a suspension part."""

    mass: Annotated[Mass, Positive]
    """sprung mass [kg]"""
    cg: Point
    """centre of gravity of the car body in the design frame [m]"""
    inertia: Inertia3
    """roll, pitch and yaw moments of inertia about the body's CG [kg*m^2]"""
    overall_length: Annotated[Length, Positive] = 4.5
    """bumper to bumper, for cone courses and footprints [m]"""
    overall_width: Annotated[Length, Positive] = 1.8
    """without mirrors (the width ISO 3888 sizes its lanes by) [m]"""
    front_overhang: Annotated[Length, NonNegative] = 0.8
    """front bumper ahead of the front wheel centres [m]"""


class SpringParameters(Strict):
    """Coil spring with bump and rebound stops, along its line of action."""

    stiffness: Annotated[Stiffness, Positive]
    """spring rate [N/m]"""
    preload: Annotated[Force, NonNegative] | None = None
    """compression force at design ride height [N]; None: trimmed so that the design ride
    height is the static equilibrium at the design load"""
    bump_clearance: Annotated[Length, Positive] = 0.07
    """compression from design until the bump stop engages [m]"""
    rebound_clearance: Annotated[Length, Positive] = 0.09
    """extension from design until the rebound stop engages [m]"""
    stop_stiffness: Annotated[Stiffness, Positive] = 2.0e5
    """stiffness of the bump and rebound stops [N/m]"""


class DamperParameters(Strict):
    """Damper along its line of action: linear, or a force-velocity table."""

    damping: Annotated[Damping, NonNegative] = 0.0
    """linear damping coefficient [N*s/m] (used when no table is given)"""
    table: Table | None = None
    """rows (extension velocity [m/s], force in tension [N]) in SI; rebound v > 0"""

    @model_validator(mode="after")
    def _increasing(self):
        speeds = [row[0] for row in self.table or []]
        if any(b <= a for a, b in zip(speeds, speeds[1:], strict=False)):
            raise ValueError("table: velocities must be strictly increasing")
        return self


class AntiRollBarParameters(Strict):
    """Anti-roll bar: a spring on the difference of left and right vertical travel of the
    drop-link points relative to the body."""

    stiffness: Annotated[Stiffness, NonNegative] = 0.0
    """force per metre of left-right travel difference at the drop-link points [N/m]"""
    link_point: Point | None = None
    """drop-link point on the left carrier or arm; None: the wheel centre [m]"""


class McPhersonParameters(Strict):
    """McPherson strut (left side): the wheel carrier slides along the strut axis through the
    top mount, a lower control arm (massless A-arm) holds the ball joint, the tie rod sets the
    steer angle."""

    wheel_centre: Point
    lower_ball_joint: Point
    lca_front_pivot: Point
    """lower control arm pivot on the body, front [m]"""
    lca_rear_pivot: Point
    top_mount: Point
    """strut top mount on the body; the strut axis runs from strut_lower to here [m]"""
    strut_lower: Point
    """point of the strut axis on the carrier (damper tube) [m]"""
    tie_rod_outer: Point
    tie_rod_inner: Point
    """tie-rod joint on the rack [m]"""
    carrier_mass: Annotated[Mass, Positive]
    """wheel carrier with strut tube, brake, half the lower arm [kg]"""
    carrier_inertia: Inertia3
    spring: SpringParameters
    damper: DamperParameters
    anti_roll_bar: AntiRollBarParameters = AntiRollBarParameters()


class BushingParameters(Strict):
    """Rubber bushing of a pivot: linear stiffness and damping in the pivot's frame (x along
    the pivot axis); the rotation about the axis stays free."""

    radial_stiffness: Annotated[Stiffness, Positive]
    """across the axis [N/m]"""
    axial_stiffness: Annotated[Stiffness, Positive]
    """along the axis [N/m]"""
    conical_stiffness: Annotated[TorsionalStiffness, Positive]
    """tilting of the axis [N*m/rad]"""
    damping_time: Annotated[Time, NonNegative] = 1e-3
    """damping = stiffness * damping_time, for every direction [s]"""


class TrailingArmParameters(Strict):
    """(Semi-)trailing arm (left side) on a revolute axis through two body points."""

    wheel_centre: Point
    pivot_inner: Point
    pivot_outer: Point
    spring_lower: Point
    """spring seat on the arm [m]"""
    spring_upper: Point
    """spring seat on the body [m]"""
    damper_lower: Point
    damper_upper: Point
    arm_mass: Annotated[Mass, Positive]
    """arm with hub and brake [kg], its CG at arm_cg"""
    arm_cg: Point
    arm_inertia: Inertia3
    spring: SpringParameters
    damper: DamperParameters
    anti_roll_bar: AntiRollBarParameters = AntiRollBarParameters()
    pivot_bushing: BushingParameters | None = None
    """None: a rigid revolute joint; else a bushing with 5 compliant directions (elastokinematics
    of the arm: compliance steer and camber under tyre forces)"""


class WheelParameters(Strict):
    """Wheel (rim and tyre) rotating on its carrier."""

    mass: Annotated[Mass, Positive]
    spin_inertia: Annotated[Inertia, Positive]
    """about the spin axis [kg*m^2]"""
    diametral_inertia: Annotated[Inertia, Positive]
    """about a diameter [kg*m^2]"""
    tire: str
    """tyre parameter file: built-in name (models/tires) or path"""


class SteeringParameters(Strict):
    """Steering wheel, flexible steering shaft, rack and pinion, optional power assist."""

    pinion_radius: Annotated[Length, Positive]
    """rack travel per pinion angle [m/rad]"""
    rack_position: Point
    """a point on the rack axis (the rack slides along y) [m]"""
    rack_mass: Annotated[Mass, Positive] = 3.0
    steering_wheel_inertia: Annotated[Inertia, Positive] = 0.04
    """steering wheel with the upper column [kg*m^2]"""
    shaft_stiffness: Annotated[TorsionalStiffness, Positive] = 1500.0
    """torsional stiffness of the steering shaft incl. torsion bar of a power unit [N*m/rad]"""
    shaft_damping: Annotated[TorsionalDamping, NonNegative] = 2.0
    rack_damping: Annotated[Damping, NonNegative] = 500.0
    """viscous friction of the rack in its housing [N*s/m]"""
    power_assist_gain: Annotated[Real, NonNegative] = 0.0
    """assist torque at the pinion per shaft torque [-] (0: manual steering)"""


class CarParameters(Strict):
    """A CarDyn-style 9-body car: body, 2 McPherson carriers, 2 trailing arms, 4 wheels."""

    name: str
    description: str = ""
    chassis: ChassisParameters
    front: McPhersonParameters
    rear: TrailingArmParameters
    front_wheels: WheelParameters
    rear_wheels: WheelParameters
    steering: SteeringParameters
    driveline: DrivelineParameters
    brakes: BrakeParameters
    aero: AeroParameters

    def footprint(self) -> tuple[float, float, float]:
        """Body rectangle about the CG: length ahead, length behind, width [m]."""
        c = self.chassis
        front = self.front.wheel_centre[0] + c.front_overhang - c.cg[0]
        return front, c.overall_length - front, c.overall_width

    @model_validator(mode="after")
    def _left_side(self):
        for part in ("front", "rear"):
            y = getattr(self, part).wheel_centre[1]
            if not y > 0.0:
                raise ValueError(f"{part}.wheel_centre: hardpoints are for the left side (y > 0)")
        if not self.wheelbase > 0.0:
            raise ValueError("front.wheel_centre must lie ahead of rear.wheel_centre (x)")
        return self

    @property
    def wheelbase(self) -> float:
        """x distance of the front and rear wheel centres at design [m]."""
        return self.front.wheel_centre[0] - self.rear.wheel_centre[0]

    @property
    def total_mass(self) -> float:
        """body + 2 carriers + 2 arms + 4 wheels + rack [kg]."""
        return (self.chassis.mass + 2 * self.front.carrier_mass + 2 * self.rear.arm_mass
                + 2 * self.front_wheels.mass + 2 * self.rear_wheels.mass
                + self.steering.rack_mass)


def mirror(point) -> list[float]:
    """Right-side point of a left-side hardpoint [m]."""
    return [float(point[0]), -float(point[1]), float(point[2])]
