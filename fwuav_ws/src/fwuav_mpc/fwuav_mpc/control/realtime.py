"""The real-time MPC: a nonlinear MPC on the boundary-to-boundary (Poincaré) map of the hover
orbit, solved every period by a fixed amount of work that fits in one period
(docs/mpc.md#the-real-time-mpc-rt-mpc). No ROS.

The problem (``BoundaryProblem``), at a boundary with tangent error dx_0 (poincare.py):

    minimize over c in R^k   J(c) = ||W e_1(c)||^2 + lam ||c||^2,    u = clip(V c, -bound, bound)

e_1(c): the tangent error at the next boundary after one period flown by the full model (the
simulator's variant and substeps) with the interior knots u; W: TANGENT_WEIGHTS, the first-order
equivalent of the weighted error ||W_x o (X - X_d)|| (docs/model.md §8); V (6 (n_s - 1), k): the
k right singular vectors of W B with the largest singular values, B the input Jacobian of the map
at the orbit. V is orthonormal, so ||c|| = ||u|| inside the box. W B has rank 12, so k = 12 spans
every direction in which Delta moves the next boundary to first order at the orbit; the other 42
directions only bend the flight inside the period, which the boundary cost does not see.

The solve (``solve``), a fixed budget of one-period rollouts, no clock (every answer is the same
on any machine at any load, with any number of kernel threads):
1. starts: c = V^T (-K dx_0) (the linear Poincaré feedback, K = least_squares_gain with this lam),
   half of it, and 0, flown as one batch; the lowest J is the first iterate;
2. Jacobian: M = B V, the orbit's (no rollouts; ``jacobian="difference"``: forward differences of
   e_1 along the k columns of V at the first iterate, one batch of k);
3. at most ``iterations`` Gauss-Newton steps d = -(M^T W^2 M + lam I)^-1 (M^T W^2 e_1 + lam c),
   each flying the step lengths STEP_LENGTHS as one batch; the best is taken if it lowers J and M
   is updated by Broyden's rank-one formula; a step that lowers nothing, or J by less than rtol,
   ends the solve.
At most 3 + len(STEP_LENGTHS) x iterations rollouts (+ k with differences): 12 with the defaults.

Why this and not the paper's two-period descent (control/solver.py): with its boundaries weighting
that cost sees almost only the boundary states, so one period of horizon loses little; the
derivative comes from the orbit and Broyden corrects it inside a solve, in the 12 directions that
matter; and lam sets the step to what one period can do without leaving the region where the map
is smooth (docs/mpc.md#the-real-time-mpc-rt-mpc: lam = 0.01 reaches lower errors from the paper's
state but stabilises fewer of the campaign's perturbations, lam = 0.1 the reverse).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import N_DELTA
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState

from fwuav_mpc.control.controller import Boundary, Command, Controller, ControlSetup, setup_for
from fwuav_mpc.control.poincare import (TANGENT_WEIGHTS, cached_jacobians, least_squares_gain, next_boundary,
                                        tangent_error)
from fwuav_mpc.control.solver import broyden

#: The step lengths flown as one batch at every Gauss-Newton iteration.
STEP_LENGTHS = (1.0, 0.5, 0.25)
#: Where the first Jacobian of a solve comes from (RealTimeOptions.jacobian): the first is the default.
JACOBIANS = ("orbit", "difference")


@dataclass(frozen=True)
class RealTimeOptions:
    """The real-time MPC's settings (module docstring); validated on construction.

    lam: weight of ||u||^2 [1/rad^2], in (0, 100]; directions: k, the number of input directions,
    in [1, 6 (n_s - 1)]; iterations: Gauss-Newton steps at most, in [0, 100]; jacobian: where the
    first Jacobian of a solve comes from, 'orbit' (B V, the map's at the orbit: no rollouts) or
    'difference' (forward differences at the first iterate: k rollouts); rtol: a step that lowers
    J by less than this fraction ends the solve (converged), in [0, 1); fd_step_rad: the
    'difference' step along each direction, in (0, 0.01] rad (also a smoothing scale: the lift's
    sign jumps make the map rugged below ~1e-5 rad, solver.py); bound_rad: |Delta| bound, in
    (0, 1.5] rad (the paper's 0.2).
    """

    lam: float = 0.03
    directions: int = 12
    iterations: int = 3
    jacobian: str = "orbit"
    rtol: float = 0.01
    fd_step_rad: float = 1e-3
    bound_rad: float = 0.2

    def __post_init__(self) -> None:
        if self.jacobian not in JACOBIANS:
            raise ParameterError(f"jacobian: must be one of {', '.join(JACOBIANS)}, got {self.jacobian!r}")
        if not (0.0 < self.lam <= 100.0):
            raise ParameterError(f"lam: must be in (0, 100], got {self.lam!r}")
        if not (isinstance(self.directions, int) and self.directions >= 1):
            raise ParameterError(f"directions: must be an integer >= 1, got {self.directions!r}")
        if not (isinstance(self.iterations, int) and 0 <= self.iterations <= 100):
            raise ParameterError(f"iterations: must be an integer in [0, 100], got {self.iterations!r}")
        if not (0.0 <= self.rtol < 1.0):
            raise ParameterError(f"rtol: must be in [0, 1), got {self.rtol!r}")
        if not (0.0 < self.fd_step_rad <= 0.01):
            raise ParameterError(f"fd_step_rad: must be in (0, 0.01] rad, got {self.fd_step_rad!r}")
        if not (0.0 < self.bound_rad <= 1.5):
            raise ParameterError(f"bound_rad: must be in (0, 1.5] rad, got {self.bound_rad!r}")

    @property
    def max_rollouts(self) -> int:
        """The most one-period rollouts one solve flies."""
        return 3 + (self.directions if self.jacobian == "difference" else 0) + len(STEP_LENGTHS) * self.iterations


@dataclass(frozen=True)
class BoundaryProblem:
    """The problem of the module docstring for one plant (``setup``), apart from the solver.

    V: (n_u, k) input directions; K: (n_u, 12) the linear feedback's gain (the first guess);
    M_orbit: (12, k) = B V, de_1/dc at the orbit;
    lam, bound_rad: from the options; W: the tangent weights.
    """

    setup: ControlSetup
    V: np.ndarray
    K: np.ndarray
    M_orbit: np.ndarray
    lam: float
    bound_rad: float

    @property
    def W(self) -> np.ndarray:
        """(12,) the tangent weights (poincare.TANGENT_WEIGHTS)."""
        return TANGENT_WEIGHTS

    def u_of(self, C: np.ndarray) -> np.ndarray:
        """Interior knots (B, n_u) [rad] of the decision vectors C (B, k), inside the box."""
        return np.clip(C @ self.V.T, -self.bound_rad, self.bound_rad)

    def errors(self, state: BodyState, t0_s: float, C: np.ndarray) -> np.ndarray:
        """e_1 (B, 12) for each row of C (B, k): one batch of one-period rollouts; NaN rows left the envelope."""
        return next_boundary(self.setup, state, t0_s, self.u_of(C))

    def cost(self, E: np.ndarray, C: np.ndarray) -> np.ndarray:
        """J (B,) of the errors E (B, 12) and decisions C (B, k); +inf where a flight left the envelope."""
        J = ((self.W * E) ** 2).sum(1) + self.lam * (C ** 2).sum(1)
        return np.where(np.isfinite(J), J, np.inf)


def boundary_problem(setup: ControlSetup, options: RealTimeOptions) -> BoundaryProblem:
    """The problem for ``setup``: V and K from the orbit's map Jacobians (poincare.cached_jacobians)."""
    n_u = N_DELTA * (setup.n_s - 1)
    if options.directions > n_u:
        raise ParameterError(f"directions: must be in [1, {n_u}] (6 (n_s - 1)), got {options.directions}")
    A, B = cached_jacobians(setup)
    _, _, Vt = np.linalg.svd(TANGENT_WEIGHTS[:, None] * B)
    V = Vt[: options.directions].T.copy()
    return BoundaryProblem(setup, V, least_squares_gain(A, B, options.lam), B @ V, options.lam,
                           min(options.bound_rad, setup.delta_bound_rad))


class Solution(NamedTuple):
    """What one solve found: c (k,); J and J at Delta = 0; e (12,) the predicted tangent error at the
    next boundary; steps taken; rollouts flown; why it stopped."""

    c: np.ndarray
    J: float
    J_zero: float
    e: np.ndarray
    steps: int
    rollouts: int
    why: str


def solve(problem: BoundaryProblem, options: RealTimeOptions, state: BodyState, t0_s: float) -> Solution:
    """The fixed-work solve of the module docstring from the boundary ``state`` at t0_s [s]."""
    pb, W2 = problem, problem.W ** 2
    dx = tangent_error(pb.setup, state)[0]
    c_lin = pb.V.T @ (-pb.K @ dx)
    C = np.stack([c_lin, 0.5 * c_lin, np.zeros_like(c_lin)])
    E = pb.errors(state, t0_s, C)
    J = pb.cost(E, C)
    rollouts, i = len(C), int(np.argmin(J))
    c, e, J_cur, J_zero = C[i], E[i], float(J[i]), float(J[2])
    if not np.isfinite(J_cur):
        return Solution(np.zeros_like(c), J_cur, J_zero, e, 0, rollouts, "every start leaves the envelope: Delta = 0")
    why, steps, M = f"iteration limit ({options.iterations})", 0, pb.M_orbit
    if options.jacobian == "difference" and options.iterations > 0:
        M = _difference_jacobian(pb, options, state, t0_s, c, e)
        rollouts += len(c)
    for _ in range(options.iterations):
        H = M.T @ (W2[:, None] * M) + pb.lam * np.eye(len(c))
        d = -np.linalg.solve(H, M.T @ (W2 * e) + pb.lam * c)
        C = c[None] + np.asarray(STEP_LENGTHS)[:, None] * d[None]
        E = pb.errors(state, t0_s, C)
        J = pb.cost(E, C)
        rollouts += len(C)
        i = int(np.argmin(J))
        if not J[i] < J_cur:
            why = "converged (no step length lowers J)"
            break
        dc, de = C[i] - c, E[i] - e
        M = broyden(M, dc, de)  # M dc = de
        decrease = (J_cur - float(J[i])) / J_cur
        c, e, J_cur, steps = C[i], E[i], float(J[i]), steps + 1
        if decrease < options.rtol:
            why = f"converged (J lowered by {decrease:.1e} < rtol {options.rtol:g})"
            break
    return Solution(c, J_cur, J_zero, e, steps, rollouts, why)


def _difference_jacobian(pb: BoundaryProblem, options: RealTimeOptions, state: BodyState, t0_s: float,
                         c: np.ndarray, e: np.ndarray) -> np.ndarray:
    """de_1/dc (12, k) by forward differences along the k directions, one batch; where a difference
    flight left the envelope, the orbit's B V instead."""
    h = options.fd_step_rad
    Ep = pb.errors(state, t0_s, c[None] + h * np.eye(len(c)))
    M = (Ep - e[None]).T / h
    return M if np.all(np.isfinite(M)) else pb.M_orbit


class RealTimeMpc(Controller):
    """The real-time MPC (module docstring) behind the controller interface: ``--controller rt-mpc``.
    Keeps nothing between periods, so any boundary is answered the same way whatever came before."""

    def __init__(self, setup: ControlSetup, options: RealTimeOptions | None = None, **fields) -> None:
        super().__init__(setup)
        self.options = options or RealTimeOptions(**fields)
        self.problem = boundary_problem(setup, self.options)
        self._problems = {setup.reference: self.problem}  # one per orbit tracked (a path's)

    def _problem(self, setup: ControlSetup) -> BoundaryProblem:
        if setup.reference not in self._problems:
            self._problems[setup.reference] = boundary_problem(setup, self.options)
        return self._problems[setup.reference]

    def prepare(self, orbits: list[str]) -> None:
        for orbit in orbits:
            self._problem(setup_for(self.setup, orbit))

    def compute(self, boundary: Boundary) -> Command:
        problem = self._problem(self.setup_of(boundary))
        s = solve(problem, self.options, boundary.state, boundary.t_s)
        u = problem.u_of(s.c[None])[0]
        e = float(np.linalg.norm(problem.W * s.e))
        message = f"rt-mpc: {s.why}; {s.steps} steps, {s.rollouts} rollouts, predicted error {e:.4g}"
        return Command(self.setup.knots_from_interior(u), s.J, s.J_zero, s.steps, bool(np.isfinite(s.J)), message)
