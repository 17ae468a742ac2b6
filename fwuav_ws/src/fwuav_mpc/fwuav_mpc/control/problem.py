"""The paper's MPC problem (§4.4, docs/model.md §8), described apart from any solver. No ROS.

Decision variables z: Delta at the interior knots of each period of the horizon, shape
(n_periods, 6, N_s - 1) flattened (Delta = 0 at every period boundary); 2 x 6 x 9 = 108 values.
Cost: J = sum_{i=1}^{N_p} W_i || W_x o (X(t_i) - X_d(t_i)) ||_2 over the 18-vector state at the
knots t_i = t0 + i T / N_s, with X_d the hover orbit repeated every period.

Two knot weightings W_i (``MpcProblem.weighting``, docs/model.md §8.2):
- "boundaries" (default): weight 1 on the knots at the period boundaries (t_10, t_20) and
  INTERIOR_WEIGHT = 3e-4 on the others, normalized to sum 1: the controller of the Poincare map of the
  periodic orbit, which the published boundary error measures;
- "paper": W_i = 10^linspace(-0.5, 1, N_p), normalized to sum 1 (the paper's).

Two formulations (``MpcProblem.formulation``, docs/model.md §8):
- "paper" (default): the sixth control on psi_0 (psi_0,R/L += +-Delta_6) as the paper states, box
  |Delta| <= 0.2 rad;
- "authors": as the authors' own MPC code set it: the sixth control on psi_m (psi_m,R/L += +-Delta_6),
  Delta changing by at most 0.05 rad per interval (a linear inequality on consecutive knots,
  |Delta_k - Delta_(k-1)| <= 0.05 with Delta = 0 at the boundaries, so |Delta| <= 0.25 rad). Their
  decision variables were the 120 slopes with 12 equalities; the knot values here span the same
  108-dimensional set, so the feasible Delta(t) are the same.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fwuav_sim.model.kinematics import DELTA_RATES, N_DELTA, DeltaSchedule, FlappingKinematics
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState, Envelope, FlightModel
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.wind import Wind
from fwuav_sim.scenario import Scenario
from fwuav_sim.tracking import W_X


#: formulation -> (what the sixth control acts on, |Delta| bound [rad], per-interval change limit [rad]
#: or None); docs/model.md §8.
FORMULATIONS = {"paper": ("psi_0", 0.2, None), "authors": ("psi_m", 0.25, 0.05)}


#: Knot weightings (docs/model.md §8.2): the first is the default.
WEIGHTINGS = ("boundaries", "paper")
#: "boundaries": the weight of a knot inside a period relative to a boundary knot (docs/model.md §8.2).
INTERIOR_WEIGHT = 3e-4


def check_weighting(weighting: str) -> str:
    """``weighting`` if it is one of WEIGHTINGS, else ParameterError naming the field and the choices."""
    if weighting not in WEIGHTINGS:
        raise ParameterError(f"weighting: must be one of {', '.join(WEIGHTINGS)}, got {weighting!r}")
    return weighting


def knot_weights(n_knots: int, n_s: int = 10, weighting: str = WEIGHTINGS[0]) -> np.ndarray:
    """W_i, i = 1..N_p, normalized to sum 1 (docs/model.md §8, §8.2): 'paper' 10^linspace(-0.5, 1, N_p);
    'boundaries' 1 at the period boundaries (i a multiple of n_s), INTERIOR_WEIGHT elsewhere."""
    if check_weighting(weighting) == "paper":
        w = 10.0 ** np.linspace(-0.5, 1.0, n_knots)
    else:  # "boundaries"
        w = np.where(np.arange(1, n_knots + 1) % n_s == 0, 1.0, INTERIOR_WEIGHT)
    return w / w.sum()


@dataclass(frozen=True)
class MpcProblem:
    """Everything constant across solves. Built with ``problem_from(scenario)``.

    model, kinematics: the prediction model (the simulator's variant and substeps).
    X_ref: (N_s + 1, 18) the hover orbit at the knots of one period (row 0 = period start).
    formulation: "paper" or "authors" (module docstring, FORMULATIONS); sets the two below and
        what the sixth control acts on (``sixth``).
    delta_bound_rad: box bound |Delta| <= bound on every decision variable (None: the formulation's).
    delta_step_rad: largest change of Delta over one interval, |Delta_k - Delta_(k-1)| (boundaries
        included, where Delta = 0); None: no such limit (the formulation's when not given: 'authors'
        0.05 rad; 'paper' none; 0 or less: none).
    weighting: the knot weights W_i, 'boundaries' (default) or 'paper' (module docstring, WEIGHTINGS).
    delta_rates: whether the prediction's joint motion carries dDelta/dt, 'with' (default) or
        'without' (the authors' kinematics, docs/model.md §3.3); the plant should fly the same.
    """

    model: FlightModel
    kinematics: FlappingKinematics
    X_ref: np.ndarray
    n_s: int = 10
    horizon_periods: int = 2
    substeps_per_period: int = 100
    delta_bound_rad: float | None = None
    W_x: np.ndarray = field(default_factory=lambda: W_X.copy())
    envelope: Envelope = field(default_factory=Envelope)
    formulation: str = "paper"
    delta_step_rad: float | None = None
    weighting: str = WEIGHTINGS[0]
    delta_rates: str = DELTA_RATES[0]
    displacement_m: tuple = (0.0, 0.0, 0.0)  #: the reference's displacement per period, v T [m] (0: hover)
    wind: Wind | None = None  #: the wind the predictions fly in (the reference orbit's; None: still air)

    def __post_init__(self) -> None:
        check_weighting(self.weighting)
        if self.delta_rates not in DELTA_RATES:
            raise ParameterError(f"delta_rates: must be one of {', '.join(DELTA_RATES)}, got {self.delta_rates!r}")
        if self.formulation not in FORMULATIONS:
            raise ParameterError(f"formulation: must be one of {', '.join(FORMULATIONS)}, got {self.formulation!r}")
        _, bound, step = FORMULATIONS[self.formulation]
        if self.delta_bound_rad is None:
            object.__setattr__(self, "delta_bound_rad", bound)
        if self.delta_step_rad is None:
            object.__setattr__(self, "delta_step_rad", step)
        elif not (np.isfinite(self.delta_step_rad)):
            raise ParameterError(f"delta_step_rad: must be finite, got {self.delta_step_rad}")
        elif self.delta_step_rad <= 0.0:
            object.__setattr__(self, "delta_step_rad", None)
        if self.n_s < 2 or self.substeps_per_period % self.n_s:
            raise ParameterError(f"n_s: must be >= 2 and divide substeps_per_period ({self.substeps_per_period}), "
                                 f"got {self.n_s}")
        if self.horizon_periods < 1:
            raise ParameterError(f"horizon_periods: must be >= 1, got {self.horizon_periods}")
        if not (0.0 < self.delta_bound_rad <= 1.5):  # None was replaced above
            raise ParameterError(f"delta_bound_rad: must be in (0, 1.5] rad, got {self.delta_bound_rad}")
        if self.X_ref.shape != (self.n_s + 1, 18):
            raise ParameterError(f"X_ref: expected shape ({self.n_s + 1}, 18), got {self.X_ref.shape}")

    @property
    def sixth(self) -> str:
        """What the sixth control acts on: 'psi_0' (paper) or 'psi_m' (authors' code)."""
        return FORMULATIONS[self.formulation][0]

    def delta_schedule(self, knots: np.ndarray, t0_s) -> DeltaSchedule:
        """The Delta schedule of knots (B, 6, M + 1) from t0_s, with this formulation's sixth control
        and the problem's delta_rates."""
        return DeltaSchedule(knots, t0_s, self.T_s / self.n_s, self.sixth, self.delta_rates)

    def step_constraints(self) -> tuple[np.ndarray, float] | None:
        """(G, s): the per-interval limit as |G z| <= s, G (P * 6 * N_s, n_z) the knot differences of
        every period and control (boundary knots 0), or None without a limit."""
        if self.delta_step_rad is None:
            return None
        n, P = self.n_s, self.horizon_periods
        D = np.zeros((n, n - 1))  # rows k = 1..n: Delta_k - Delta_(k-1), Delta_0 = Delta_n = 0
        D[np.arange(n - 1), np.arange(n - 1)] = 1.0
        D[np.arange(1, n), np.arange(n - 1)] = -1.0
        return np.kron(np.eye(P * N_DELTA), D), float(self.delta_step_rad)

    def feasible(self, z: np.ndarray, tol: float = 1e-12) -> bool:
        """z (n_z,) within the box and the per-interval limit."""
        z = np.asarray(z, dtype=float)
        ok = bool(np.all(np.abs(z) <= self.delta_bound_rad + tol))
        con = self.step_constraints()
        return ok and (con is None or bool(np.all(np.abs(con[0] @ z) <= con[1] + tol)))

    @property
    def T_s(self) -> float:
        return float(self.kinematics.T)

    @property
    def n_knots(self) -> int:
        """N_p: knots in the horizon with a cost term (t_1 .. t_{N_p})."""
        return self.horizon_periods * self.n_s

    @property
    def n_z(self) -> int:
        return self.horizon_periods * N_DELTA * (self.n_s - 1)

    @property
    def W_i(self) -> np.ndarray:
        return knot_weights(self.n_knots, self.n_s, self.weighting)

    def X_d(self) -> np.ndarray:
        """(N_p, 18) the reference at t_1 .. t_{N_p}: the orbit repeated every period, moved by its
        displacement per period (0 for hover) in each period after the first."""
        i = np.arange(self.n_knots)
        X = self.X_ref[(i % self.n_s) + 1].copy()  # t_i with i = 1..N_p
        X[:, 0:3] += (i // self.n_s)[:, None] * np.asarray(self.displacement_m)[None]
        return X


def problem_from(orbit: Scenario, **kw) -> MpcProblem:
    """The problem with the reference orbit of a hover scenario (its initial state and kinematics;
    its delta_rates unless given)."""
    n_s = kw.get("n_s", 10)
    S = kw.get("substeps_per_period", orbit.substeps_per_period)
    traj = simulate(orbit.model, orbit.kinematics, orbit.state0, 1, S, wind=orbit.wind)
    X = traj.rows_of(0).to_vector()
    kw.setdefault("wind", orbit.wind)
    kw.setdefault("substeps_per_period", S)
    kw.setdefault("delta_rates", orbit.delta_rates)
    kw.setdefault("displacement_m", tuple(orbit.displacement_m))
    return MpcProblem(model=orbit.model, kinematics=orbit.kinematics, X_ref=X[:: S // n_s], **kw)


def knots_of(problem: MpcProblem, z: np.ndarray) -> np.ndarray:
    """Decision vectors z (B, n_z) -> Delta knots (B, 6, N_p + 1), zero at every period boundary."""
    z = np.atleast_2d(z)
    B, P, n = z.shape[0], problem.horizon_periods, problem.n_s
    inner = z.reshape(B, P, N_DELTA, n - 1)
    knots = np.zeros((B, N_DELTA, P * n + 1))
    for p in range(P):
        knots[:, :, p * n + 1:(p + 1) * n] = inner[:, p]
    return knots


def first_period_knots(problem: MpcProblem, z: np.ndarray) -> np.ndarray:
    """(6, N_s + 1) knots of the first period of one solution: what is applied."""
    return knots_of(problem, z)[0, :, : problem.n_s + 1]


def shifted(problem: MpcProblem, z: np.ndarray) -> np.ndarray:
    """Warm start for the next period: drop the first period, append zeros."""
    inner = np.asarray(z).reshape(problem.horizon_periods, N_DELTA, problem.n_s - 1)
    return np.concatenate([inner[1:], np.zeros_like(inner[:1])]).reshape(-1)


def knot_states(problem: MpcProblem, state0: BodyState, t0_s: float, z: np.ndarray) -> np.ndarray:
    """Predicted 18-vector states at t_1 .. t_{N_p} for each z (B, n_z): (B, N_p, 18); NaN rows
    where a prediction left the envelope."""
    z = np.atleast_2d(z)
    B = z.shape[0]
    kin = FlappingKinematics.stack([problem.kinematics] * B) if B > 1 else problem.kinematics
    s0 = BodyState(*(np.repeat(a, B, axis=0) for a in state0))
    delta = problem.delta_schedule(knots_of(problem, z), t0_s)
    traj = simulate(problem.model, kin, s0, problem.horizon_periods, problem.substeps_per_period, delta=delta,
                    t0_s=t0_s, envelope=problem.envelope, wind=problem.wind)
    step = problem.substeps_per_period // problem.n_s
    rows = np.arange(1, problem.n_knots + 1) * step
    X = traj.states_at(rows).to_vector()
    return X.reshape(B, problem.n_knots, 18)


def residuals(problem: MpcProblem, X: np.ndarray) -> np.ndarray:
    """r_i = W_x o (X(t_i) - X_d(t_i)): (..., N_p, 18)."""
    return problem.W_x * (X - problem.X_d())


def cost(problem: MpcProblem, X: np.ndarray) -> np.ndarray:
    """J = sum_i W_i ||r_i|| (paper §4.5); +inf for a prediction that diverged."""
    J = (problem.W_i * np.linalg.norm(residuals(problem, X), axis=-1)).sum(-1)
    return np.where(np.isfinite(J), J, np.inf)


def weighted_error(problem: MpcProblem, state: BodyState, t_s: float) -> np.ndarray:
    """||W_x o (X(t) - X_d(t))|| at a knot time t (the demo's per-period figure), (B,)."""
    k = int(round((t_s / problem.T_s) * problem.n_s)) % problem.n_s
    return np.linalg.norm(problem.W_x * (state.to_vector() - problem.X_ref[k]), axis=-1)
