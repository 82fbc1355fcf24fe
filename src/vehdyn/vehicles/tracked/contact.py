"""The road-wheel ground contact inside Exudyn's Newton iterations.

One ObjectGenericODE2 on all wheel nodes carries the disc contact (road.disc_contact, compiled
in road.disc_contact_compiled): Exudyn evaluates its force at every Newton residual, so the
contact is implicit (the converged step satisfies it at the step's end), and its Jacobian (the
contact's tangent stiffness and damping) when Newton updates its Jacobian. A contact evaluated
once per step and linearised about the step's start (core.ground_springs) lagged the force by
a step on the flanks: the hull's vertical acceleration, a KPI, was 1.7 % off at 5 ms.
"""

from __future__ import annotations

import exudyn as exu
import numpy as np
from exudyn.itemInterface import ObjectGenericODE2, VObjectGenericODE2

from ...road import disc_contact_compiled as C
from ...road.disc_contact import DiscGroundContact


class ImplicitDiscContact:
    """The contact of all road wheels as one Exudyn object (add before Assemble).

    Args:
        mbs: Exudyn MainSystem
        nodes: wheel-centre node of each wheel (the arm's node), station order
        reference: reference positions of those nodes (n, 3) [m]
        contact: the ground contact of all wheels, station order
    """

    def __init__(self, mbs, nodes: list[int], reference: np.ndarray,
                 contact: DiscGroundContact):
        self.contact = contact
        self.geometry, self.law, self.v_eps = C.pack(contact)
        self.reference = np.ascontiguousarray(reference, dtype=float)
        n = len(nodes)
        self.active = False
        """off in the static solve (vertical ground springs stand in for the contact)"""
        self._rows = np.zeros((n, C.OUT_SIZE))
        self._zeros = np.zeros(6 * n)
        self.object = mbs.AddObject(ObjectGenericODE2(
            nodeNumbers=list(nodes), massMatrix=_no_mass(6 * n),
            forceUserFunction=self._force, jacobianUserFunction=self._jacobian,
            visualization=VObjectGenericODE2(show=False)))

    def _force(self, mbs, t, item, q, q_t):
        """Exudyn's force function: the generalized contact forces at the iterate (q, q_t)."""
        if not self.active:
            return self._zeros
        return C.generalized_forces(np.asarray(q), np.asarray(q_t), self.reference,
                                    self.geometry, self.law, self.v_eps, self._rows)

    def _jacobian(self, mbs, t, item, q, q_t, factor_q, factor_v):
        """Exudyn's Jacobian function: factor_q d(-f)/dq + factor_v d(-f)/dq_t."""
        if not self.active:
            return np.zeros((self._zeros.size, self._zeros.size))
        return C.jacobian(np.asarray(q), np.asarray(q_t), self.reference, self.geometry,
                          self.law, self.v_eps, factor_q, factor_v, self._rows)

    def evaluate(self, centre: np.ndarray, velocity: np.ndarray) -> np.ndarray:
        """OUT rows of all wheels at centres and velocities (n, 3) [m, m/s] (a new array)."""
        out = np.zeros((len(centre), C.OUT_SIZE))
        return C.evaluate(np.ascontiguousarray(centre, dtype=float),
                          np.ascontiguousarray(velocity, dtype=float), self.geometry,
                          self.law, self.v_eps, out)


def _no_mass(size: int) -> exu.MatrixContainer:
    """An empty sparse mass matrix (size x size): the contact has no inertia, and a dense block
    of zeros would be added into the system's mass matrix at every step."""
    mass = exu.MatrixContainer()
    mass.SetWithSparseMatrixCSR(size, size, np.zeros((0, 3)), useDenseMatrix=False)
    return mass
