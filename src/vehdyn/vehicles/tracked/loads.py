"""Per-step loads of a tracked vehicle: road-wheel contact and the drive force.

All wheel contacts are evaluated in one vectorised call per time step and linearised
implicitly about the state at the start of the step with core.ground_springs (tangent
stiffness 3x3, coupled in x-z on a flank). A purely explicit load limited the step to about
2 ms with the 20 Hz wheel-hop mode and, with only the diagonal of the stiffness, converged to
first order on the obstacle flanks; the full linearisation runs at 5 ms with the KPIs within
1 % of 2.5 ms. The drive force is the driver's demand (throttle minus brake) times the drive's
largest force, along the hull's x axis.
"""

from __future__ import annotations

import numpy as np

from ...core.assembly import TRANSLATION
from ...driver.inputs import DriverInputs
from ...road.disc_contact import DiscGroundContact
from .assembly import TrackedVehicle


class TrackedLoads:
    """Contact forces and drive force of a step.

    Args:
        mbs: Exudyn MainSystem, already assembled (coordinate indices are read here)
        vehicle: the built vehicle
        contact: ground contact of all wheels, station order
    """

    def __init__(self, mbs, vehicle: TrackedVehicle, contact: DiscGroundContact):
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
        """Evaluate contact and drive at state (q, v) and write the load vectors."""
        pos, vel = self.wheel_states(q, v)
        c = self.contact.forces(pos, vel)
        self.wheel_force, self.normal_force = c.force, c.normal_force
        springs = self.handles.contact_springs
        springs.update(mbs, c.tangent_stiffness, c.tangent_damping, pos)
        explicit = c.force + springs.load_correction(pos, vel)
        for load, f in zip(self.handles.wheel_loads, explicit.tolist(), strict=True):
            mbs.SetLoadParameter(load, "loadVector", f)
        demand = inputs.throttle - inputs.brake
        self.drive_force = self.handles.params.drive.max_force * demand
        mbs.SetLoadParameter(self.handles.drive_load, "loadVector", [self.drive_force, 0.0, 0.0])
