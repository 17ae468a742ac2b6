"""Solver of the MPC problem (problem.py): Gauss-Newton on the knot residuals with iteratively
reweighted norms, box bounds, Levenberg-Marquardt damping and a batched line search. No ROS.

The cost J = sum_i W_i ||r_i(z)|| is a sum of norms. At an iterate z with residuals r_i and
Jacobians A_i = dr_i/dz, the step d minimizes the reweighted Gauss-Newton model
    sum_i c_i ||r_i + A_i d||^2 + lambda ||d||^2,   c_i = W_i / sqrt(||r_i||^2 + mu^2),
subject to the bounds; with mu = 0 its gradient at d = 0 is twice the gradient of J, and mu (1e-3,
below the residuals reached) only bounds the pull of a knot whose residual vanishes (step_weights,
docs/model.md §8.2). The box-constrained step is found by an active-set method on
the 108 x 108 normal equations (box_qp), or, with the per-interval Delta limit of the 'authors'
formulation (problem.py), by a primal active-set method on general inequalities (ineq_qp). The
Jacobian comes from forward differences, batched: the perturbation of the knot g only acts from
knot g - 1 on, so its trajectory starts there from the nominal state (causality), which saves
almost half of the work of a full-horizon difference. A solve is the best of several such descents
(MpcSolver.solve, start_points): J has many local minima of very different quality.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cho_factor, cho_solve
from scipy.optimize import lsq_linear

from fwuav_sim.model.kinematics import N_DELTA, FlappingKinematics
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState
from fwuav_sim.model.simulate import simulate

from fwuav_mpc.control.problem import MpcProblem, cost, knot_states, knots_of, residuals


@dataclass(frozen=True)
class SolverOptions:
    """The budget of one solve is work, not time, so the answer does not depend on how busy the
    machine is (docs/model.md §8):

    max_iterations: Gauss-Newton iterations (each flies one batch of damping candidates);
    max_jacobians: difference Jacobians (each flies the 108 perturbed trajectories);
    time_budget_s: a wall-clock safety cap only, checked between iterations. When it binds the
        result says so (``wall_cap_bound``, "WALL-CLOCK CAP" in the message) and is no longer
        reproducible; the default is far above what a solve takes on a busy 2-core machine;
    fd_step_rad: forward-difference step; rtol: stop when an iteration from a fresh Jacobian
        lowers J by less than this fraction; refresh_below: recompute the Jacobian after an
        iteration on an updated one that lowered J by less than this;
    step_method: 'cholesky' (box_qp on the normal equations) or 'bvls' (scipy's lsq_linear on the
        stacked system, the pre-#11 step: the same steps, 70 % of a solve in its SVDs);
    jacobian_starts: where the difference batches start (jacobian()): 'periods' or 'knots' (pre-#11).

    norm_smoothing: mu of the step model's weights c_i = W_i / sqrt(||r_i||^2 + mu^2) (0: the pre-#11
        floor, W_i / ||r_i||). J is a sum of norms, kinked where a knot's residual vanishes; with
        c_i = W_i / ||r_i|| a knot driven close to zero takes over the step and the descent stalls
        in that kink (docs/model.md §8.2);
    extra_starts, start_spread_rad, seed: besides the warm start, ``extra_starts`` starts at the
        warm start (or 0) plus uniform noise of +-start_spread_rad, drawn from (seed, period index);
        the lowest J wins. A start that costs more than Delta = 0 descends from 0, and a start already
        descended from is skipped: after period 0 the perturbed starts usually cost more than 0, so a
        solve is then in practice two descents, from the warm start and from 0. J has many local minima of very different quality (docs/model.md §8.2), and
        which one a single descent finds changes with any detail (the step count, the difference step).
        max_iterations and max_jacobians are per descent, so a solve does at most
        (1 + extra_starts) x max_jacobians Jacobians.

    The defaults (2 Jacobians, 2 extra starts, mu = 1e-3, 'boundaries' weighting of problem.py) are the
    cheapest setting measured that stays below the issue-#11 errors (0.023 at 3T, 0.015 at 6T from the
    paper's initial state) under every refinement tried: 100, 200, 400 substeps per period, difference
    steps 3e-5, 1e-4, 3e-4 rad, four seeds, both formulations (docs/model.md §8.2, docs/mpc.md).

    fd_step_rad is also a smoothing scale. The lift of docs/model.md §4 jumps where U1 U3 changes sign,
    so J(z) is rugged at small scales: a 1e-5 rad forward difference sometimes straddles a jump
    (the assembled gradient was off by 2x along a random direction), 1e-7 is accurate but leads
    the iteration into nearby kinks.
    """

    max_iterations: int = 40
    max_jacobians: int = 2
    time_budget_s: float = 600.0
    fd_step_rad: float = 1e-4
    rtol: float = 1e-6  # 1e-4 before: the measurements of docs/model.md §8.2 were made with 1e-6
    refresh_below: float = 0.02
    damping0: float = 1e-4
    step_method: str = "cholesky"
    jacobian_starts: str = "periods"
    norm_smoothing: float = 1e-3
    extra_starts: int = 2
    start_spread_rad: float = 3e-3
    seed: int = 0

    def __post_init__(self) -> None:
        if self.step_method not in ("cholesky", "bvls"):
            raise ParameterError(f"step_method: must be 'cholesky' or 'bvls', got {self.step_method!r}")
        if self.jacobian_starts not in ("periods", "knots"):
            raise ParameterError(f"jacobian_starts: must be 'periods' or 'knots', got {self.jacobian_starts!r}")
        if self.max_iterations < 0:
            raise ParameterError(f"max_iterations: must be >= 0, got {self.max_iterations}")
        if self.max_jacobians < 1:
            raise ParameterError(f"max_jacobians: must be >= 1, got {self.max_jacobians}")
        if not self.time_budget_s > 0:
            raise ParameterError(f"time_budget_s: must be > 0 s, got {self.time_budget_s}")
        if not (0 < self.fd_step_rad < 1e-2):
            raise ParameterError(f"fd_step_rad: must be in (0, 0.01) rad, got {self.fd_step_rad}")
        if not (0.0 <= self.norm_smoothing < 1.0):
            raise ParameterError(f"norm_smoothing: must be in [0, 1), got {self.norm_smoothing}")
        if self.extra_starts < 0:
            raise ParameterError(f"extra_starts: must be >= 0, got {self.extra_starts}")
        if not (0.0 <= self.start_spread_rad <= 0.1):
            raise ParameterError(f"start_spread_rad: must be in [0, 0.1] rad, got {self.start_spread_rad}")
        if self.seed < 0:
            raise ParameterError(f"seed: must be >= 0, got {self.seed}")


#: The solver settings before issue #11 (10 s wall-time budget, 40 iterations): ``./fwuav bench``
#: runs them beside the defaults.
LEGACY_OPTIONS = dict(max_iterations=40, max_jacobians=10_000, time_budget_s=10.0, step_method="bvls",
                      jacobian_starts="knots", rtol=1e-4, norm_smoothing=0.0, extra_starts=0)


@dataclass
class SolveResult:
    """z: the solution (n_z,); cost J(z) and J(0); iterations; success and a message; wall time;
    the work done (rollouts: trajectories flown, jacobians) and whether the wall-clock cap bound."""

    z: np.ndarray
    cost: float
    cost_at_zero: float
    iterations: int
    success: bool
    message: str
    solve_time_s: float
    history: list[float] = field(default_factory=list)
    rollouts: int = 0
    jacobians: int = 0
    wall_cap_bound: bool = False
    cpu_time_s: float = 0.0  #: process CPU time of the solve, all threads (steadier than wall time under load)
    starts: int = 1  #: descents done (SolverOptions.extra_starts + 1, less the duplicates)
    best_start: int = 0  #: which of them gave z (0: the warm start)
    duplicate: bool = False  #: a descent that stopped because its start was already descended from


def jacobian(problem: MpcProblem, state0: BodyState, t0_s: float, z: np.ndarray, X: np.ndarray,
             step: float, starts: tuple[int, ...] | None = None) -> np.ndarray:
    """dX(t_i)/dz by forward differences: (N_p, 18, n_z). X (N_p, 18) the nominal knot states.

    The perturbation of knot g acts from knot g - 1 on (causality), so its trajectory may start at
    any knot s <= g - 1 from the nominal state there. ``starts`` are the knots where batches start:
    all the perturbations whose knot lies in [s + 1, next start] form one batch, flown from knot s to
    the end of the horizon (one simulate call per start; fewer starts: fewer calls, more steps).
    Default: the period boundaries, the fastest of the layouts measured (every knot: 1.8x slower)."""
    P, n, Np = problem.horizon_periods, problem.n_s, problem.n_knots
    ub = problem.delta_bound_rad
    dt = problem.T_s / n
    steps_per_knot = problem.substeps_per_period // n
    Jx = np.zeros((Np, 18, problem.n_z))
    base = knots_of(problem, z)[0]  # (6, Np + 1)
    col_of = {p * n + k: np.arange(problem.n_z).reshape(P, N_DELTA, n - 1)[p, :, k - 1]
              for p in range(P) for k in range(1, n)}  # global knot -> its 6 columns
    starts = tuple(range(0, Np, n)) if starts is None else starts
    bounds = sorted({s for s in starts if 0 <= s < Np} | {0}) + [Np]
    for s, s_next in zip(bounds[:-1], bounds[1:]):
        knots_g = [g for g in range(s + 1, s_next + 1) if g in col_of]
        if not knots_g:
            continue
        cols = np.concatenate([col_of[g] for g in knots_g])
        B = len(cols)
        h = np.where(z[cols] + step <= ub, step, -step)  # stay inside the bounds
        knots = np.repeat(base[None], B, axis=0)
        for b, g in enumerate(np.repeat(knots_g, N_DELTA)):
            knots[b, b % N_DELTA, g] += h[b]
        start = state0 if s == 0 else BodyState.from_vector(X[s - 1])
        s0 = BodyState(*(np.repeat(a, B, axis=0) for a in start))
        kin = FlappingKinematics.stack([problem.kinematics] * B)
        traj = simulate(problem.model, kin, s0, (Np - s) / n, problem.substeps_per_period,
                        delta=problem.delta_schedule(knots, t0_s), t0_s=t0_s + s * dt, envelope=problem.envelope,
                        wind=problem.wind)
        rows = np.arange(1, Np - s + 1) * steps_per_knot
        Xp = traj.states_at(rows).to_vector().reshape(B, Np - s, 18)
        Jx[s:, :, cols] = np.moveaxis((Xp - X[None, s:]) / h[:, None, None], 0, -1)
        for g in knots_g:  # before t_{g-1} the difference is only rounding (batched vs single rollout)
            Jx[s:g - 1, :, col_of[g]] = 0.0
    return Jx


def step_weights(W_i: np.ndarray, norms: np.ndarray, mu: float) -> np.ndarray:
    """The weights c_i of the reweighted Gauss-Newton model (module docstring), (N_p,): the smoothed
    norm's W_i / sqrt(||r_i||^2 + mu^2) (docs/model.md §8.2); mu = 0: W_i / ||r_i|| with the pre-#11
    floor 1e-9 + 1e-6 max ||r||."""
    if mu > 0:
        return W_i / np.sqrt(norms ** 2 + mu ** 2)
    return W_i / np.maximum(norms, 1e-9 + 1e-6 * norms.max())


def broyden(A: np.ndarray, dz: np.ndarray, dX: np.ndarray) -> np.ndarray:
    """Broyden's rank-one update of the knot-state Jacobian A (N_p, 18, n_z) so that A dz = dX."""
    shape = A.shape
    A2 = A.reshape(-1, shape[-1])
    A2 = A2 + np.outer(dX - A2 @ dz, dz) / float(dz @ dz)
    return A2.reshape(shape)


class MpcSolver:
    """``solve(state0, t0_s, z_init)`` for one MPC problem; ``solve`` keeps no state between calls
    (the node passes the shifted previous solution as z_init).

    Each iteration solves the step subproblem for several damping values and flies all the
    candidates in one batch; the best one is accepted if it lowers J. The difference Jacobian is
    computed at the start and whenever an iteration fails; after an accepted step it is updated
    with Broyden's rank-one formula (the knot states of the accepted candidate are known), so most
    iterations cost one batched rollout instead of a Jacobian. Every decision depends on the work
    done, never on the clock (SolverOptions), except the safety cap.
    """

    DAMPING_FACTORS = (0.1, 1.0, 10.0, 100.0)

    def __init__(self, problem: MpcProblem, options: SolverOptions | None = None) -> None:
        self.problem = problem
        self.options = options or SolverOptions()
        self._limit = problem.step_constraints()  # (G, s) or None: |G z| <= s besides the box
        if self._limit is not None and self.options.step_method != "cholesky":
            raise ParameterError("step_method: only 'cholesky' takes the per-interval Delta limit "
                                 f"(formulation {problem.formulation!r}), got {self.options.step_method!r}")

    def _costs(self, state0, t0_s, Z) -> tuple[np.ndarray, np.ndarray]:
        X = knot_states(self.problem, state0, t0_s, Z)
        return cost(self.problem, X), X

    def solve(self, state0: BodyState, t0_s: float, z_init: np.ndarray | None = None) -> SolveResult:
        """The best of 1 + ``extra_starts`` descents (``start_points``) by J; their work is summed."""
        t_start, cpu_start = time.perf_counter(), time.process_time()
        tried: set[bytes] = set()
        runs = []
        for k, z_start in enumerate(self.start_points(t0_s, z_init)):
            r = self._descend(state0, t0_s, z_start, t_start, tried)
            runs.append((k, r))
            if r.wall_cap_bound or not np.isfinite(r.cost):
                break  # the cap binds for the whole solve; a diverging Delta = 0 prediction for every start
        k_best, best = min(((k, r) for k, r in runs if not r.duplicate), key=lambda kr: kr[1].cost)
        n = sum(not r.duplicate for _, r in runs)
        skipped = len(runs) - n  # starts that came back to one already descended from
        message = best.message + (f"; best of {n} descent{'s' if n > 1 else ''} from {len(runs)} starts (start {k_best}"
                                  f"{f', {skipped} already descended from' if skipped else ''})" if len(runs) > 1 else "")
        return SolveResult(best.z, best.cost, best.cost_at_zero, sum(r.iterations for _, r in runs), best.success,
                           message, time.perf_counter() - t_start, best.history, sum(r.rollouts for _, r in runs),
                           sum(r.jacobians for _, r in runs), any(r.wall_cap_bound for _, r in runs),
                           time.process_time() - cpu_start, starts=n, best_start=k_best)

    def start_points(self, t0_s: float, z_init: np.ndarray | None) -> list[np.ndarray | None]:
        """z_init (the warm start; None: zero), then ``extra_starts`` points base + U(-s, s)^n_z, s =
        ``start_spread_rad``, base = z_init or 0, clipped to the box. The random stream derives from
        (seed, period index) only, so a solve is a pure function of its inputs. With max_iterations = 0
        (no optimization) only z_init."""
        pb, opt = self.problem, self.options
        if opt.max_iterations == 0:
            return [z_init]
        period = int(round(t0_s / pb.T_s))
        rng = np.random.default_rng(np.random.SeedSequence([opt.seed, max(period, 0)]))
        base = np.zeros(pb.n_z) if z_init is None else np.asarray(z_init, dtype=float)
        extra = [np.clip(base + rng.uniform(-1.0, 1.0, pb.n_z) * opt.start_spread_rad,
                         -pb.delta_bound_rad, pb.delta_bound_rad) for _ in range(opt.extra_starts)]
        return [z_init] + extra

    def _descend(self, state0: BodyState, t0_s: float, z_init, t_start: float, tried: set[bytes]) -> SolveResult:
        """One damped Gauss-Newton descent from z_init (from 0 if z_init is infeasible or costs more than
        Delta = 0). A start that turns out to be one already descended from (``tried``) stops at once,
        marked ``duplicate``: the descent is deterministic, so it would end where that one ended."""
        pb, opt = self.problem, self.options
        cpu_start = time.process_time()
        bound = pb.delta_bound_rad
        z0 = np.zeros(pb.n_z)
        z = z0 if z_init is None else np.clip(np.asarray(z_init, dtype=float), -bound, bound)
        if not pb.feasible(z):
            z = z0  # a warm start outside the per-interval limit (shifted() keeps it inside)
        J, X = self._costs(state0, t0_s, np.stack([z0, z]))
        rollouts, jacobians = 2, 0
        J_zero = float(J[0])
        if not np.isfinite(J[1]) or J[1] > J[0]:
            z, J_cur, X = z0, J[0], X[0]
        else:
            J_cur, X = J[1], X[1]
        history = [float(J_cur)]

        def result(message, success, capped=False, duplicate=False):
            return SolveResult(z, float(J_cur), J_zero, it, success, message, time.perf_counter() - t_start,
                               history, rollouts, jacobians, capped, time.process_time() - cpu_start,
                               duplicate=duplicate)

        it = 0
        if not np.isfinite(J_cur):
            z = z0
            return result("prediction diverges with Delta = 0: sending Delta = 0", False)
        key = z.tobytes()
        if key in tried:
            return result("start already descended from", True, duplicate=True)
        tried.add(key)
        lam = opt.damping0
        A, fresh = None, False
        while True:
            if it >= opt.max_iterations:
                return result(f"iteration limit ({opt.max_iterations})", True)
            if A is None and jacobians >= opt.max_jacobians:
                return result(f"Jacobian limit ({opt.max_jacobians})", True)
            if time.perf_counter() - t_start > opt.time_budget_s:
                return result(f"WALL-CLOCK CAP {opt.time_budget_s:g} s bound (result depends on machine load): "
                              "best iterate sent", False, True)
            if A is None:
                starts = tuple(range(pb.n_knots)) if opt.jacobian_starts == "knots" else None
                A = jacobian(pb, state0, t0_s, z, X, opt.fd_step_rad, starts)
                fresh, jacobians, rollouts = True, jacobians + 1, rollouts + pb.n_z
            lams = [lam * f for f in self.DAMPING_FACTORS]
            steps = self._steps(z, X, A, lams)
            cand = np.clip(z[None] + steps, -bound, bound)
            Jc, Xc = self._costs(state0, t0_s, cand)
            rollouts += len(cand)
            it += 1
            best = int(np.argmin(Jc))
            if Jc[best] < J_cur:
                decrease = (J_cur - Jc[best]) / J_cur
                dz, dX = cand[best] - z, (Xc[best] - X).reshape(-1)
                A, was_fresh = broyden(A, dz, dX), fresh
                z, J_cur, X, lam, fresh = cand[best], Jc[best], Xc[best], max(lams[best], 1e-9), False
                history.append(float(J_cur))
                if decrease < opt.rtol and was_fresh:
                    return result(f"converged (J decreased by {decrease:.1e} < rtol {opt.rtol:g})", True)
                if decrease < opt.refresh_below:
                    A = None  # slow progress on an updated Jacobian: a fresh one next
            elif fresh:
                lam *= 1e3  # even the most damped step failed: a much shorter one next
                if lam > 1e4:
                    return result("converged (no descent step from a fresh Jacobian)", True)
            else:
                A = None  # the updated Jacobian misled: recompute it here

    def _steps(self, z, X, A, lams) -> np.ndarray:
        """The bounded, damped (Marquardt-scaled), reweighted Gauss-Newton steps (module docstring),
        one per damping value: (len(lams), n_z)."""
        pb = self.problem
        r = residuals(pb, X)  # (Np, 18)
        Aw = pb.W_x[None, :, None] * A
        c = step_weights(pb.W_i, np.linalg.norm(r, axis=1), self.options.norm_smoothing)
        sc = np.sqrt(c)[:, None]
        M = (sc[:, :, None] * Aw).reshape(-1, pb.n_z)
        b = -(sc * r).reshape(-1)
        bound = pb.delta_bound_rad
        lo, hi = -bound - z, bound - z
        if self.options.step_method == "bvls":
            scale = np.sqrt((M * M).sum(0)) + 1e-12
            lo_hi = (np.minimum(lo, -1e-15), np.maximum(hi, 1e-15))
            return np.array([lsq_linear(np.concatenate([M, np.diag(np.sqrt(lam) * scale)]),
                                        np.concatenate([b, np.zeros(pb.n_z)]), bounds=lo_hi, method="bvls").x
                             for lam in lams])
        # einsum, not BLAS: on a loaded 2-core machine OpenBLAS's threads made M'M 14-36 ms instead of 2
        H, g = np.einsum("ij,ik->jk", M, M), np.einsum("ij,i->j", M, b)
        D = np.diag(H).copy() + 1e-24  # Marquardt scaling: the same damping as the bvls rows
        if self._limit is not None:  # the box and |G (z + d)| <= s as one set of inequalities
            G, s = self._limit
            A = np.concatenate([G, -G])
            b = np.concatenate([s - G @ z, s + G @ z])
            if bound < s * (pb.n_s // 2):  # the box is tighter than what the limit implies
                eye = np.eye(pb.n_z)
                A, b = np.concatenate([A, eye, -eye]), np.concatenate([b, hi, -lo])
            return np.array([ineq_qp(H + lam * np.diag(D), g, A, np.maximum(b, 0.0)) for lam in lams])
        return np.array([box_qp(H + lam * np.diag(D), g, lo, hi) for lam in lams])

    def gradient(self, state0: BodyState, t0_s: float, z: np.ndarray) -> np.ndarray:  # noqa: D102
        """dJ/dz as the solver sees it: sum_i W_i A_i^T r_i / ||r_i|| with the difference Jacobian."""
        pb = self.problem
        X = knot_states(pb, state0, t0_s, z)[0]
        r = residuals(pb, X)
        A = pb.W_x[None, :, None] * jacobian(pb, state0, t0_s, z, X, self.options.fd_step_rad)
        return np.einsum("i,ijk,ij->k", pb.W_i / np.linalg.norm(r, axis=1), A, r)


def box_qp(H: np.ndarray, g: np.ndarray, lo: np.ndarray, hi: np.ndarray, max_passes: int | None = None) -> np.ndarray:
    """argmin 1/2 d'Hd - g'd subject to lo <= d <= hi, H positive definite (lo <= 0 <= hi): a
    primal active-set method on Cholesky solves of the free block; the bounds of the step
    subproblem are active mostly at small damping (up to half of them), a pass per change of the
    active set. Deterministic;
    returns the last feasible point if the pass limit (default 4 n) is reached."""
    n = len(g)
    max_passes = 4 * n if max_passes is None else max_passes
    at_lo, at_hi = np.zeros(n, bool), np.zeros(n, bool)
    d = np.zeros(n)
    for _ in range(max_passes):
        free = ~(at_lo | at_hi)
        fixed = np.where(at_lo, lo, np.where(at_hi, hi, 0.0))
        d_new = fixed.copy()
        if free.any():
            rhs = g[free] - H[np.ix_(free, ~free)] @ fixed[~free]
            d_new[free] = cho_solve(cho_factor(H[np.ix_(free, free)]), rhs)
        out = free & ((d_new < lo) | (d_new > hi))
        if out.any():
            # step from d towards d_new as far as the box allows, then fix the blocking bounds
            with np.errstate(divide="ignore", invalid="ignore"):
                step = d_new - d
                a = np.where(step < 0, (lo - d) / step, np.where(step > 0, (hi - d) / step, np.inf))
            alpha = float(np.clip(np.min(a[out]), 0.0, 1.0))
            d = np.clip(d + alpha * (d_new - d), lo, hi)
            at_lo |= free & (d <= lo + 1e-15 * (1 + abs(lo)))
            at_hi |= free & (d >= hi - 1e-15 * (1 + abs(hi)))
            continue
        d = d_new
        grad = H @ d - g  # KKT: at a lower bound grad >= 0, at an upper bound grad <= 0
        release = (at_lo & (grad < 0)) | (at_hi & (grad > 0))
        if not release.any():
            return d
        worst = np.argmax(np.where(release, np.abs(grad), -1.0))
        at_lo[worst] = at_hi[worst] = False
    return np.clip(d, lo, hi)


def _cholesky_solve(H: np.ndarray, B: np.ndarray) -> np.ndarray:
    """H^-1 B for H positive definite, B (n, k): numpy's Cholesky factor, then forward and back
    substitution with einsum. Not LAPACK's potrs: with many right-hand sides its threaded BLAS took
    45-80 ms instead of 8 on a loaded 2-core machine (as for M'M in MpcSolver._steps)."""
    L = np.linalg.cholesky(H)
    Y = np.array(B, dtype=float, copy=True)
    for i in range(L.shape[0]):  # L y = b
        Y[i] = (Y[i] - np.einsum("j,jk->k", L[i, :i], Y[:i])) / L[i, i]
    for i in range(L.shape[0] - 1, -1, -1):  # L^T x = y
        Y[i] = (Y[i] - np.einsum("j,jk->k", L[i + 1:, i], Y[i + 1:])) / L[i, i]
    return Y


def ineq_qp(H: np.ndarray, g: np.ndarray, A: np.ndarray, b: np.ndarray, max_passes: int | None = None) -> np.ndarray:
    """argmin 1/2 d'Hd - g'd subject to A d <= b, H positive definite, b >= 0 (d = 0 feasible): the
    primal active-set method (Nocedal & Wright, Alg. 16.3) from d = 0, each pass an equality-
    constrained solve through the Schur complement A_W H^-1 A_W^T of the working set W. A blocking
    constraint that is a combination of W's rows (a degenerate vertex: |Delta_2| <= 0.1 is also reached
    by two steps of 0.05, so the box row is the sum of two difference rows) is not added: it holds with W
    and is checked again as soon as W changes; adding it made the Schur complement singular (LinAlgError
    from the paper's state with delta_bound_rad 0.1, 0.075 or 0.05). W stays linearly independent.
    Deterministic; returns the last feasible point if the pass limit (default 4 m) is reached. For the
    per-interval Delta limit of the 'authors' formulation (box_qp: box only)."""
    n, m = len(g), len(b)
    max_passes = 4 * m if max_passes is None else max_passes
    sol = _cholesky_solve(H, np.concatenate([g[:, None], A.T], axis=1))
    Hg, HA = sol[:, 0], sol[:, 1:]  # H^-1 g, H^-1 A^T (n, m)
    mv = lambda M, v: np.einsum("ij,j->i", M, v)  # noqa: E731  (no threaded BLAS, see above)
    row_scale = np.abs(A).sum(1)
    W: list[int] = []
    d = np.zeros(n)
    for _ in range(max_passes):
        if W:
            AW, HAW = A[W], HA[:, W]
            S = np.einsum("ij,jk->ik", AW, HAW)
            lam = np.linalg.solve(S, mv(AW, Hg) - b[W])
            x = Hg - mv(HAW, lam)
        else:
            lam, x = np.zeros(0), Hg
        p = x - d
        if np.abs(p).max() <= 1e-14 * (1.0 + np.abs(d).max()):
            if not W or lam.min() >= 0.0:
                return x
            W.pop(int(np.argmin(lam)))  # the most negative multiplier leaves the working set
            d = x
            continue
        Ap = mv(A, p)
        slack = np.maximum(b - mv(A, d), 0.0)
        blocking = Ap > 1e-15 * row_scale * np.abs(p).max()
        cand = np.where(blocking, slack / np.where(blocking, Ap, 1.0), np.inf)
        cand[W] = np.inf
        j = int(np.argmin(cand))
        if cand[j] >= 1.0:
            d = x
            continue
        d = d + cand[j] * p
        if not (W and _in_row_space(A[W], A[j])):
            W.append(j)
    return d


def _in_row_space(rows: np.ndarray, a: np.ndarray, rtol: float = 1e-10) -> bool:
    """Whether ``a`` is, to ``rtol`` of its norm, a combination of ``rows`` (least squares residual)."""
    coef = np.linalg.lstsq(rows.T, a, rcond=None)[0]
    return float(np.linalg.norm(rows.T @ coef - a)) <= rtol * float(np.linalg.norm(a))
