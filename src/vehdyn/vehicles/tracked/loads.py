"""Per-step loads of a tracked vehicle: the drive force, and the road-wheel contact forces at
the step's start for the records.

The contact itself acts inside Exudyn's Newton iterations (tracked.contact); here it is only
evaluated once per step, at the state the step starts from, for the recorded wheel forces.
The drive force is the driver's demand (throttle minus brake) times the drive's largest force,
along the hull's x axis.
"""

from __future__ import annotations

import numpy as np

from ...core.assembly import TRANSLATION
from ...driver.inputs import DriverInputs
from ...road import disc_contact_compiled as C
from .assembly import TrackedVehicle
from .contact import ImplicitDiscContact


class TrackedLoads:
    """Contact forces and drive force of a step.

    Args:
        mbs: Exudyn MainSystem, already assembled (coordinate indices are read here)
        vehicle: the built vehicle
        contact: ground contact of all wheels, station order
    """

    def __init__(self, mbs, vehicle: TrackedVehicle, contact: ImplicitDiscContact):
        self.handles = vehicle
        self.contact = contact
        idx = np.array([mbs.GetNodeODE2Index(s.arm.node) for s in vehicle.stations])
        self._wheel_idx = (idx[:, None] + TRANSLATION).ravel()
        self._wheel_ref = np.array([s.arm.position for s in vehicle.stations])
        self.wheel_force = np.zeros((len(idx), 3))
        self.normal_force = np.zeros(len(idx))
        self.drive_force = 0.0

    def wheel_states(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Wheel-centre positions and velocities (n, 3) [m, m/s] from the ODE2 state."""
        n = len(self._wheel_ref)
        return self._wheel_ref + q[self._wheel_idx].reshape(n, 3), \
            v[self._wheel_idx].reshape(n, 3)

    def apply(self, mbs, q: np.ndarray, v: np.ndarray, inputs: DriverInputs) -> None:
        """Evaluate the contact at state (q, v) (records) and write the drive force."""
        rows = self.contact.evaluate(*self.wheel_states(q, v))
        self.wheel_force = rows[:, C.FORCE:C.FORCE + 3]
        self.normal_force = rows[:, C.NORMAL_FORCE]
        demand = inputs.throttle - inputs.brake
        self.drive_force = self.handles.params.drive.max_force * demand
        mbs.SetLoadParameter(self.handles.drive_load, "loadVector", [self.drive_force, 0.0, 0.0])
