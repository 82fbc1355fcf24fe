"""Kinematics rig of the car model: the body held fixed, each wheel centre pushed to a height
by a stiff vertical spring, the steering wheel at an angle; Exudyn's static solver closes the
suspension loops. Gives toe, camber and the wheel-centre path over wheel travel and the
steering ratio, from the same multibody model the simulations use.
"""

from __future__ import annotations

from typing import NamedTuple

import exudyn as exu
import numpy as np
from scipy.spatial.transform import Rotation

from ..core.assembly import add_generic_joint
from ..core.ground_springs import GroundSprings
from ..core.solver import solve_static
from .car import CORNERS, build_car
from .car_params import CarParameters

ACTUATOR_STIFFNESS = 1e9  # vertical wheel-centre actuator [N/m]


class CornerGeometry(NamedTuple):
    """Per corner FL FR RL RR (last axis) at each rig setting (first axis).

    Attributes:
        wheel_centre: (k, 4, 3) [m]; toe: steer angle to the body, left + (k, 4) [rad];
        camber: top outwards + (k, 4) [rad]
    """

    wheel_centre: np.ndarray
    toe: np.ndarray
    camber: np.ndarray


class KinematicsRig:
    """The car on a kinematics rig (no gravity, no tyres)."""

    def __init__(self, params: CarParameters):
        self.params = params
        self._sc = exu.SystemContainer()
        self.mbs = mbs = self._sc.AddSystem()
        self.car = build_car(mbs, params, 0.0)
        add_generic_joint(mbs, self.car.ground, self.car.chassis, params.chassis.cg, [1] * 6)
        wheels = self.car.wheels
        self.design = np.array([w.position for w in wheels])
        self.actuators = GroundSprings(mbs, self.car.ground, [w.body for w in wheels],
                                       self.design)
        mbs.Assemble()
        self.car.set_static_mode(mbs, True)
        mbs.SetObjectParameter(self.car.restraint, "activeConnector", False)
        self.actuators.set_active(mbs, True)
        self._idx = [int(mbs.GetNodeODE2Index(w.node)) for w in wheels]

    def solve(self, travel=(0.0, 0.0, 0.0, 0.0), steering_wheel_angle: float = 0.0
              ) -> CornerGeometry:
        """Geometry with the wheel centres `travel` [m] above design (FL FR RL RR) and the
        steering wheel at an angle [rad]."""
        mbs = self.mbs
        k = np.zeros((4, 3, 3))
        k[:, 2, 2] = ACTUATOR_STIFFNESS
        target = self.design + np.column_stack([np.zeros((4, 2)), travel])
        self.actuators.stiffness[:] = np.nan
        self.actuators.update(mbs, k, np.zeros((4, 3, 3)), target)
        mbs.SetObjectParameter(self.car.steering.angle_constraint, "offset",
                               float(steering_wheel_angle))
        solve_static(mbs, "kinematics rig: travel beyond the mechanism?")
        q = mbs.systemData.GetODE2Coordinates()
        centre = np.array([self.design[j] + q[i:i + 3] for j, i in enumerate(self._idx)])
        axes = np.array([Rotation.from_rotvec(q[i + 3:i + 6]).apply([0.0, 1.0, 0.0])
                         for i in self._idx])
        side = np.array([1.0 if c.endswith("L") else -1.0 for c in CORNERS])
        toe = np.arctan2(-axes[:, 0], axes[:, 1])
        camber = -side * np.arcsin(np.clip(axes[:, 2], -1.0, 1.0))  # axis points outboard
        return CornerGeometry(centre[None], toe[None], camber[None])

    def travel_sweep(self, travels) -> CornerGeometry:
        """All four wheels moved together through `travels` [m] (parallel wheel travel)."""
        parts = [self.solve((t, t, t, t)) for t in travels]
        return CornerGeometry(*(np.concatenate(x) for x in zip(*parts, strict=True)))

    def steering_sweep(self, angles) -> CornerGeometry:
        """Steering-wheel angles [rad] at design height."""
        parts = [self.solve(steering_wheel_angle=a) for a in angles]
        return CornerGeometry(*(np.concatenate(x) for x in zip(*parts, strict=True)))

    def steering_ratio(self, angle: float = np.radians(10.0)) -> float:
        """Steering-wheel angle over the mean front road-wheel angle at a small angle [-]."""
        g = self.steering_sweep([-angle, angle])
        mean = 0.5 * (g.toe[:, 0] + g.toe[:, 1])
        return float(2.0 * angle / (mean[1] - mean[0]))
