"""TMeasy tyres as a force element on Exudyn wheel bodies (all tyres in one pre-step call).

Per wheel: a global force load at the wheel centre and a torque load (the contact force acts at
the contact point, so its moment about the centre goes into the torque together with Mz and the
rolling resistance); the vertical tyre stiffness and damping are linearised implicitly with
core.ground_springs (the wheel-hop mode would otherwise limit the step); the tread deflections
xe, ye of the first-order dynamics (tire.dynamics) are Exudyn ODE1 coordinates of one
ObjectGenericODE1: d(xe)/dt = a xe + b with a = -1/tau and b frozen over the step, so Exudyn
integrates them; the tread forces c xe + d dxe/dt reach the wheel as loads set at the start of
each step (explicit coupling). ``post_newton`` turns this into an implicit evaluation (loads at
the end of the step, iterated to convergence) for comparison.

Wheel bodies must use Lie-group rotation-vector nodes (core.assembly) with an unrotated
reference; the spin axis is given in the body frame. Units: SI.
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np
from exudyn.itemInterface import (
    LoadForceVector,
    LoadTorqueVector,
    MarkerBodyPosition,
    MarkerBodyRigid,
    NodeGenericODE1,
    ObjectGenericODE1,
)

from ..core.assembly import Body
from ..core.ground_springs import GroundSprings
from ..core.vectors import rotate
from ..road.surface import Road
from . import scalar
from .contact import contact_state
from .dynamics import tread_rates
from .params import TireParameters
from .stacked import StackedTires
from .tmeasy import Combination
from .wheel_loads import force_and_torque, steady_tire


class TireOutputs(NamedTuple):
    """Last evaluation of all tyres (n,) arrays: forces in the contact frame [N], Mz [N*m],
    slips [-], tread deflections [m]."""

    fx: np.ndarray
    fy: np.ndarray
    fz: np.ndarray
    mz: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    xe: np.ndarray
    ye: np.ndarray


class _Evaluation(NamedTuple):
    """One evaluation of n tyres: global force and torque on each wheel (n, 3), road normals,
    contact-frame forces and slips, contact-point velocities, tread ODE coefficients (2n)."""

    force: np.ndarray
    torque: np.ndarray
    normal: np.ndarray
    fz: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    a: np.ndarray
    b: np.ndarray


class TireSet:
    """TMeasy tyres on wheel bodies.

    Args:
        mbs: Exudyn MainSystem (before Assemble)
        ground: ground object index
        wheels: wheel bodies, node at the wheel centre
        spin_axis: spin axis in the wheel body frame (e.g. (0, 1, 0))
        tire: tyre parameters, one set for all wheels or a list with one per wheel
        road: road surface
        dynamics: True for the first-order tread dynamics, False for the steady law
        combination: 'normalized' (Rill) or 'simple'
        evaluation: 'scalar' (floats per wheel, fast for a few wheels) or 'numpy' (the
            vectorised reference); both give the same loads
    """

    def __init__(self, mbs, ground: int, wheels: list[Body], spin_axis,
                 tire: TireParameters | list[TireParameters], road: Road, dynamics: bool = True,
                 combination: Combination = "normalized",
                 evaluation: Literal["scalar", "numpy"] = "scalar"):
        tires = list(tire) if isinstance(tire, list | tuple) else [tire] * len(wheels)
        self._laws = [scalar.WheelLaw.of(t) for t in tires]
        self.evaluation = evaluation
        if isinstance(tire, list | tuple):
            tire = StackedTires.of(tires)
        self.wheels, self.tire, self.road = wheels, tire, road
        self.law, self.tread = tire.law(), tire.tread()
        self.dynamics, self.combination = dynamics, combination
        self.axis_local = np.asarray(spin_axis, float) / np.linalg.norm(spin_axis)
        n = len(wheels)
        self.force_loads = [mbs.AddLoad(LoadForceVector(markerNumber=mbs.AddMarker(
            MarkerBodyPosition(bodyNumber=w.body)), loadVector=[0.0, 0.0, 0.0])) for w in wheels]
        self.torque_loads = [mbs.AddLoad(LoadTorqueVector(markerNumber=mbs.AddMarker(
            MarkerBodyRigid(bodyNumber=w.body)), loadVector=[0.0, 0.0, 0.0])) for w in wheels]
        self.springs = GroundSprings(mbs, ground, [w.body for w in wheels],
                                     [w.position for w in wheels])
        self.tread_node = mbs.AddNode(NodeGenericODE1(
            referenceCoordinates=[0.0] * 2 * n, initialCoordinates=[0.0] * 2 * n,
            numberOfODE1Coordinates=2 * n))
        self.tread_object = mbs.AddObject(ObjectGenericODE1(
            nodeNumbers=[self.tread_node], systemMatrix=np.zeros((2 * n, 2 * n)),
            rhsVector=[0.0] * 2 * n))
        self._cz = np.broadcast_to(np.asarray(tire.vertical_stiffness, float), (n,))[:, None, None]
        self._dz = np.broadcast_to(np.asarray(tire.vertical_damping, float), (n,))[:, None, None]
        self.outputs: TireOutputs | None = None
        self._idx = None

    @property
    def unloaded_radii(self) -> np.ndarray:
        """Unloaded radius r0 of each wheel's tyre [m]."""
        return np.broadcast_to(np.asarray(self.tire.unloaded_radius, float),
                               (len(self.wheels),)).copy()

    def bind(self, mbs) -> None:
        """Read coordinate indices (after Assemble) and switch the vertical springs on."""
        self._idx = np.array([mbs.GetNodeODE2Index(w.node) for w in self.wheels])
        self._tread_idx = int(mbs.GetNodeODE1Index(self.tread_node))
        self._ref = np.array([w.position for w in self.wheels])
        self.springs.set_active(mbs, True)

    def wheel_kinematics(self, q, v):
        """Centres, spin axes, velocities and angular velocities (n, 3) in global axes."""
        i = self._idx
        pos = self._ref + q[i[:, None] + np.arange(3)]
        rotvec = q[i[:, None] + np.arange(3, 6)]
        vel = v[i[:, None] + np.arange(3)]
        n = len(i)
        turned = rotate(np.concatenate([rotvec, rotvec]),  # one call for axes and omegas
                        np.concatenate([np.broadcast_to(self.axis_local, (n, 3)),
                                        v[i[:, None] + np.arange(3, 6)]]))
        return pos, turned[:n], vel, turned[n:]

    def set_static(self, mbs) -> None:
        """Tyres as vertical springs only, for a static solve: the native springs carry the
        radial stiffness along the road normal with the unloaded wheel centre as offset, the
        loads are zero and the tread states relax to zero (a well-posed static ODE1 part)."""
        p = self._ref
        n = self.road.normal(p[:, 0], p[:, 1])
        free = np.column_stack([p[:, 0], p[:, 1], self.road.height(p[:, 0], p[:, 1])]) \
            + n * np.broadcast_to(np.asarray(self.tire.unloaded_radius, float), (len(p),))[:, None]
        nn = np.einsum("ni,nj->nij", n, n)
        self.springs.invalidate()
        self.springs.update(mbs, self._cz * nn, 0.0 * nn, free)
        for load in self.force_loads + self.torque_loads:
            mbs.SetLoadParameter(load, "loadVector", [0.0, 0.0, 0.0])
        k = 2 * len(self.wheels)
        mbs.SetObjectParameter(self.tread_object, "systemMatrix", -np.eye(k))
        mbs.SetObjectParameter(self.tread_object, "rhsVector", [0.0] * k)

    def apply(self, mbs, q, v, tread, wheel_torque=None, kinematics=None) -> None:
        """Evaluate all tyres at the state (q, v, tread states) and write loads and ODE1 data.

        wheel_torque: further torque on each wheel (n, 3) [N*m], e.g. drive and brake, written
        into the same load vectors; kinematics: wheel_kinematics(q, v) if already computed.
        """
        kin = kinematics or self.wheel_kinematics(q, v)
        if self.evaluation == "scalar":
            ev = self._evaluate_scalar(kin, tread, wheel_torque)
        else:
            ev = self._evaluate_numpy(kin, tread, wheel_torque)
        pos, vel = kin[0], kin[2]
        on = (ev.fz > 0.0)[:, None, None]
        nn = np.einsum("ni,nj->nij", ev.normal, ev.normal) * on
        self.springs.update(mbs, self._cz * nn, self._dz * nn, pos)
        total = ev.force + self.springs.load_correction(pos, vel)
        for load, value in zip(self.force_loads, total.tolist(), strict=True):
            mbs.SetLoadParameter(load, "loadVector", value)
        for load, value in zip(self.torque_loads, ev.torque.tolist(), strict=True):
            mbs.SetLoadParameter(load, "loadVector", value)
        if self.dynamics:  # the step's linear tread ODE d(e)/dt = a e + b to Exudyn
            mbs.SetObjectParameter(self.tread_object, "systemMatrix", np.diag(ev.a))
            mbs.SetObjectParameter(self.tread_object, "rhsVector", ev.b.tolist())
        self.outputs = TireOutputs(ev.fx, ev.fy, ev.fz, ev.mz, ev.sx, ev.sy, tread[0::2],
                                   tread[1::2])
        self.last = ev
        self.applied = np.concatenate([total, ev.torque], axis=1)

    def _evaluate_numpy(self, kin, tread, wheel_torque) -> _Evaluation:
        """The vectorised chain: tire.contact, wheel_loads, dynamics (the reference)."""
        pos, axis, vel, omega = kin
        t = self.tire
        st = contact_state(pos, axis, vel, omega, t.unloaded_radius, self.road)
        fz, s, f = steady_tire(st, t, self.law, self.combination)
        xe, ye = tread[0::2], tread[1::2]
        a = b = np.zeros(2 * len(xe))
        if self.dynamics:
            # camber enters as a third of its slip on the lateral side (Rill); for frozen
            # inputs the rates are linear in the deflection: d(xe)/dt = a xe + b, a = -1/tau
            r = tread_rates(xe, ye, st.vx - st.dynamic_radius * st.spin,
                            st.vy - s.camber * s.v_star / 3.0, s.v_star, f.secant_x,
                            f.secant_y, self.tread)
            fx, fy = r.fx, r.fy
            a, b = np.empty(2 * len(xe)), np.empty(2 * len(xe))
            a[0::2], a[1::2] = -1.0 / r.tau_x, -1.0 / r.tau_y
            b[0::2], b[1::2] = r.dxe + xe / r.tau_x, r.dye + ye / r.tau_y
        else:
            fx, fy = f.fx, f.fy
        mz = -f.trail * fy + (f.mz + f.trail * f.fy)  # trail torque of the tread force + bore
        force, torque = force_and_torque(st, pos, axis, fx, fy, fz, mz, f.my)
        if wheel_torque is not None:
            torque = torque + wheel_torque
        return _Evaluation(force, torque, st.normal, fz, fx, fy, mz, s.sx, s.sy, st.vx, st.vy,
                           a, b)

    def _evaluate_scalar(self, kin, tread, wheel_torque) -> _Evaluation:
        """The same chain in floats per wheel (tire.scalar): about ten times less overhead."""
        pos, axis, vel, omega = (x.tolist() for x in kin)
        probes = [scalar.contact_probe(law, p, e) for law, p, e in zip(self._laws, pos, axis,
                                                                       strict=True)]
        px, py = np.array(probes).T
        heights = self.road.height(px, py).tolist()
        normals = np.atleast_2d(self.road.normal(px, py)).tolist()
        road = self.road

        def mu_of(x, y):
            return float(road.mu(x, y))

        e = tread.tolist()
        extra = wheel_torque.tolist() if wheel_torque is not None else [(0.0, 0.0, 0.0)] * len(pos)
        rows = [scalar.wheel(law, pos[k], axis[k], vel[k], omega[k], probes[k], heights[k],
                             tuple(normals[k]), mu_of, e[2 * k], e[2 * k + 1], self.dynamics,
                             self.combination == "simple", extra[k])
                for k, law in enumerate(self._laws)]
        col = {name: np.array(values, float)
               for name, values in zip(scalar.WheelResult._fields, zip(*rows, strict=True),
                                       strict=True)}
        a, b = np.empty(2 * len(rows)), np.empty(2 * len(rows))
        a[0::2], a[1::2], b[0::2], b[1::2] = col["a_x"], col["a_y"], col["b_x"], col["b_y"]
        return _Evaluation(force=col["force"], torque=col["torque"], normal=col["normal"],
                           fz=col["fz"], fx=col["fx"], fy=col["fy"], mz=col["mz"],
                           sx=col["sx"], sy=col["sy"], vx=col["vx"], vy=col["vy"], a=a, b=b)

    def __call__(self, mbs, q, v) -> None:
        """Pre-step use: evaluate at the system's current state."""
        self.apply(mbs, q, v, self.tread_states(mbs.systemData.GetODE1Coordinates()))

    def tread_states(self, ode1: np.ndarray) -> np.ndarray:
        """Tread deflections (xe, ye interleaved) [m] out of the system's ODE1 vector."""
        return ode1[self._tread_idx:self._tread_idx + 2 * len(self.wheels)]

    def post_newton(self, mbs, t: float) -> list[float]:
        """Implicit evaluation (Exudyn post-Newton user function): re-evaluate the tyres at the
        state the step has reached and ask Exudyn to repeat the step until the loads no longer
        change (its discontinuous iteration), i.e. loads at the end of the step, as a
        per-iteration evaluation would give. Returns [relative change, no step change]."""
        before = self.applied.copy()
        q, v = mbs.systemData.GetODE2Coordinates(), mbs.systemData.GetODE2Coordinates_t()
        self.apply(mbs, q, v, self.tread_states(mbs.systemData.GetODE1Coordinates()))
        scale = max(float(np.abs(self.applied).max()), 1.0)
        return [float(np.abs(self.applied - before).max()) / scale, -1.0]
