"""Inspection of the constrained equations of motion (seed 003, eqs. (5)-(7)):

    M h' - B^T lambda = g,        B h' = gamma*

M: mass matrix (n x n), B: Jacobian of the active constraints (m x n), lambda: Lagrange
multipliers (m), g: generalized applied forces (n), h': accelerations (n). Exudyn writes the same
equations with B = C_q (rows of the active constraints), g = f (the ODE2 right-hand side) and
lambda = its algebraic coordinates; the sign convention was checked at a static equilibrium
(tests/integration/test_pt91_static.py).

Everything is read from Exudyn's own solver objects at the current state; nothing is
re-derived here.
"""

from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import numpy as np

from .exudyn_output import quiet_exudyn


@dataclass
class DaeReport:
    """Matrices and residuals of the DAE at one state (SI units of the coordinates)."""

    mass_matrix: np.ndarray
    constraint_jacobian: np.ndarray
    multipliers: np.ndarray
    generalized_forces: np.ndarray
    accelerations: np.ndarray
    gamma: np.ndarray
    residual_dynamics: float
    """||M h' - B^T lambda - g|| / ||g|| with Exudyn's multipliers"""
    residual_constraints: float
    """||B h' - gamma|| / (||B|| ||h'|| + ||gamma||), h' from eq. (7)"""
    rank: int
    first_order_states: int = 0
    """Exudyn's ODE1 coordinates besides the DAE, not in n or DOF (the engine lag; the tyre
    tread states with solver.coupling = 'explicit', else the tyre element's own states)"""

    @property
    def n(self) -> int:
        """Number of coordinates."""
        return self.mass_matrix.shape[0]

    @property
    def m(self) -> int:
        """Number of active constraint equations."""
        return self.constraint_jacobian.shape[0]

    @property
    def dof(self) -> int:
        """Degrees of freedom n - rank(B)."""
        return self.n - self.rank

    @property
    def redundant(self) -> int:
        """Redundant constraint equations m - rank(B)."""
        return self.m - self.rank

    def summary(self) -> dict:
        """Scalars for printing / JSON."""
        return {"n": self.n, "m": self.m, "rank_B": self.rank, "dof": self.dof,
                "first_order_states": self.first_order_states,
                "redundant_constraints": self.redundant,
                "residual_dynamics": self.residual_dynamics,
                "residual_constraints": self.residual_constraints,
                "max_abs_acceleration": float(np.max(np.abs(self.accelerations)))}

    def save(self, path) -> None:
        """All matrices and vectors to a .npz file (keys M, B, lambda, g, h_dot, gamma)."""
        np.savez(path, M=self.mass_matrix, B=self.constraint_jacobian, **{
            "lambda": self.multipliers}, g=self.generalized_forces, h_dot=self.accelerations,
            gamma=self.gamma)


def active_constraint_rows(mbs) -> np.ndarray:
    """Indices of the algebraic equations that belong to active constraints."""
    rows = []
    for i in range(mbs.systemData.NumberOfObjects()):
        idx = list(mbs.systemData.GetObjectLTGAE(i))
        if not idx:
            continue
        obj = mbs.GetObject(i)
        if obj.get("activeConnector", True):
            rows.extend(idx)
    return np.array(sorted(rows), dtype=int)


def inspect_dae(mbs, rank_tolerance: float = 1e-9) -> DaeReport:
    """M, B, lambda, g and h' at the current state of an assembled system.

    Call after a static solve whose multipliers are in the system's current AE coordinates; the
    current ODE2 coordinates and velocities are used as they are.
    """
    q = mbs.systemData.GetODE2Coordinates()
    v = mbs.systemData.GetODE2Coordinates_t()
    if np.any(v != 0.0):
        raise ValueError("inspect_dae needs a state at rest (gamma* has no velocity terms)")
    lam_all = mbs.systemData.GetAECoordinates()
    # the solver starts from the initial configuration: make it the current state
    initial = exu.ConfigurationType.Initial
    mbs.systemData.SetODE2Coordinates(q, configuration=initial)
    mbs.systemData.SetODE2Coordinates_t(v, configuration=initial)
    mbs.systemData.SetAECoordinates(lam_all, configuration=initial)
    settings = exu.SimulationSettings()
    settings.solution.file.write = False
    settings.linearSolver.solverType = exu.LinearSolverType.EigenDense
    settings.staticSolver.verboseMode = 0
    solver = exu.MainSolverStatic()
    with quiet_exudyn():  # it warns about the ODE1 (tyre, engine) states
        solver.InitializeSolver(mbs, settings)
    n = solver.GetODE2size()
    n_first_order = solver.GetODE1size()
    solver.ComputeMassMatrix(mbs)
    mass = np.array(solver.GetSystemMassMatrix())[:n, :n]
    solver.ComputeODE2RHS(mbs)
    g = np.array(solver.GetSystemResidual())[:n]
    # the ODE2 Jacobian must be computed before the AE part (Exudyn fills one matrix)
    solver.ComputeJacobianODE2RHS(mbs, scalarFactor_ODE2=-1.0, scalarFactor_ODE2_t=0.0,
                                  scalarFactor_ODE1=0.0)
    solver.ComputeJacobianAE(mbs, scalarFactor_ODE2=1.0, scalarFactor_ODE2_t=0.0,
                             scalarFactor_ODE1=0.0, velocityLevel=False)
    jac = np.array(solver.GetSystemJacobian())
    solver.FinalizeSolver(mbs, settings)

    rows = active_constraint_rows(mbs)
    ae_start = n + solver.GetODE1size()  # the system vector is [ODE2, ODE1, AE]
    b = jac[ae_start + rows][:, :n]
    # released axes of generic joints are equations lambda_i = 0 with an empty Jacobian row
    genuine = np.any(b != 0.0, axis=1)
    rows, b = rows[genuine], b[genuine]
    lam = np.asarray(lam_all)[rows]
    gamma = np.zeros(len(rows))  # scleronomic constraints at rest: no velocity terms
    h_dot = _solve_kkt(mass, b, g, gamma)
    res_dyn = np.linalg.norm(mass @ h_dot - b.T @ lam - g) / max(np.linalg.norm(g), 1e-300)
    scale = np.linalg.norm(b, 2) * np.linalg.norm(h_dot) + np.linalg.norm(gamma)
    res_con = np.linalg.norm(b @ h_dot - gamma) / scale if scale > 0 else 0.0
    rank = int(np.linalg.matrix_rank(b, tol=rank_tolerance * max(1.0, np.abs(b).max()))) \
        if b.size else 0  # a vehicle without joints
    return DaeReport(mass, b, lam, g, h_dot, gamma, float(res_dyn), float(res_con), rank,
                     n_first_order)


def _solve_kkt(mass, b, g, gamma) -> np.ndarray:
    """h' from eq. (7), with the constraint rows scaled to the mass matrix (conditioning);
    least squares handles redundant constraints."""
    m = b.shape[0]
    s = np.linalg.norm(mass, 2) / max(np.linalg.norm(b, 2), 1e-300)
    kkt = np.block([[mass, s * b.T], [s * b, np.zeros((m, m))]])
    rhs = np.concatenate([g, s * gamma])
    try:
        solve = lambda r: np.linalg.solve(kkt, r)  # noqa: E731
        sol = solve(rhs)
    except np.linalg.LinAlgError:
        solve = lambda r: np.linalg.lstsq(kkt, r, rcond=None)[0]  # noqa: E731
        sol = solve(rhs)
    sol = sol + solve(rhs - kkt @ sol)  # one step of iterative refinement
    return sol[: mass.shape[0]]
