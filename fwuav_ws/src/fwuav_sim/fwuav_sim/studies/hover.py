"""Hover orbits (paper §4.3, docs/model.md §7): the published optimization problem and its solver,
and its extension to orbits of a commanded mean velocity (forward, climbing flight: docs/maneuvers.md).

Decision variables: the symmetric wing stroke, the abdomen stroke, the flapping frequency and the
initial body state of a planar periodic hover (20 with abdomen undulation, 18 with the abdomen
fixed). Objective J = 1e4 int_0^T |E| dt + 1e3 int_0^T |dE/dt| dt on the 201 points of one period
(E = 1/2 m |x_dot|^2 - m g e3.x; trapezoid rule; dE/dt by forward differences, so the second
integral is the total variation of E). Constraints: phi_m + |phi_0| <= 75 deg, psi_m + |psi_0|
<= 5 deg, and one-period periodicity. Plain numpy/scipy, no ROS.

Periodicity: symmetric wings on a body with x(0) = 0, R(0) = exp(theta_B e2), x_dot_2(0) = 0 and
Omega(0) = (0, Omega_2, 0) exert no lateral force, roll or yaw moment, so the flight stays in the
x1-x3 plane and the lateral periodicity constraints hold identically (their gradients vanish,
which makes SLSQP's subproblem singular). x_dot_2(0) stays a decision variable, as published, with
the equality x_dot_2(0) = 0 in place of those lateral constraints; without it SLSQP found
non-planar "orbits" (x_dot_2 = 0.13 m/s) that close in x but tumble in roll and yaw. The kept
constraints, scaled as published: x1, x3 (T) - (0) [m], 1e-2 x the pitch change of R [rad],
1e-1 x (x_dot_1, x_dot_3) changes [m/s], 1e-3 x the Omega_2 change [rad/s], and x_dot_2(0) [m/s].
A reported orbit must also meet the floors on the full residuals (ORBIT_X_M, ORBIT_X_DOT_MPS) and
pass the refinement check (refinement_check: it closes and keeps its J at 2x and 4x the substeps).

A mean velocity v = (v1, 0, v3) [m/s, NED: v3 < 0 climbs] replaces x(T) = x(0) by x(T) - x(0) = v T with
T = 1/f (the maneuvers' orbits: the paper's remark that its construction extends to forward flight and
climbing); everything else is as above, hover is v = 0. A lateral mean velocity is refused: symmetric
wings fly planar orbits.
phi_K is kept below PHI_K_MAX < 1: at phi_K = 1 the stroke reversal is impulsive (docs/model.md §7).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from fwuav_sim.model.dynamics import hover_energy
from fwuav_sim.model.kinematics import AbdomenStroke, FlappingKinematics, WingStroke
from fwuav_sim.model.lie import axis_rotation
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState, Envelope, FlightModel, make_model
from fwuav_sim.model.simulate import simulate

DEG = np.pi / 180.0
F_NOMINAL_HZ = 10.2247  #: docs/model.md §7: f in [0.85, 1.15] x this
PSI_N = 2.0

#: Upper bound of phi_K (docs/model.md §7). The published box is [0, 1], but phi_K -> 1 sharpens the
#: stroke reversal: its half-width in phase is sqrt(1 - phi_K^2) / phi_K and the peak flapping
#: acceleration grows like 1 / sqrt(1 - phi_K^2); at phi_K = 1 (a triangle wave) the reversal is an
#: impulse the fixed-step flight cannot represent. At 0.95 its half-width spans about 10 of the 200
#: steps of a period (peak acceleration 2.4 x the sinusoid's) and the Table 1 orbit (0.9493) is inside.
PHI_K_MAX = 0.95

#: (name, lower, upper) of every decision variable (docs/model.md §7). The published lower bounds 0
#: of phi_K and theta_C are open in the kinematics (phi_K in (0, 1), theta_C > 0): 1e-3 here.
VARIABLES: list[tuple[str, float, float]] = [
    ("beta", -np.pi / 8, np.pi / 5), ("phi_m", 0.0, np.pi / 2), ("phi_K", 1e-3, PHI_K_MAX),
    ("phi_0", -np.pi / 2, np.pi / 2), ("theta_m", 0.0, 40 * DEG), ("theta_C", 1e-3, 3.0),
    ("theta_0", -np.pi / 6, np.pi / 6), ("theta_a", -np.pi / 2, np.pi / 2), ("psi_m", 0.0, 5 * DEG),
    ("psi_a", -np.pi, np.pi), ("psi_0", -5 * DEG, 5 * DEG),
    ("x_dot_1", -2.0, 2.0), ("x_dot_2", -2.0, 2.0), ("x_dot_3", -2.0, 2.0),
    ("theta_A_m", 0.0, np.pi / 12), ("theta_A_0", np.pi / 15, np.pi / 4), ("theta_A_a", -np.pi, np.pi),
    ("f", 0.85 * F_NOMINAL_HZ, 1.15 * F_NOMINAL_HZ), ("theta_B", 0.0, np.pi / 4), ("Omega_2", -5.0, 5.0),
]
FIXED_ABDOMEN_DROPS = ("theta_A_m", "theta_A_a")  #: abdomen fixed at theta_A_0
CONSTRAINT_SCALES = np.array([1.0, 1.0, 1e-2, 1e-1, 1e-1, 1e-3, 1.0])
CONSTRAINT_NAMES = ("x1", "x3", "theta_B", "x_dot_1", "x_dot_3", "Omega_2", "x_dot_2(0)")
ORBIT_X_M, ORBIT_X_DOT_MPS = 1e-6, 1e-5  #: largest full one-period residuals of a reported orbit
ORBIT_TOL = 1e-7  #: largest scaled constraint violation of a reported orbit
PENALTY = 1e3  #: J and constraint values of a trajectory that leaves the (wide) envelope
MAX_SPEED_MPS = 5.0  #: the largest mean-velocity component an orbit is sought for (a Monarch cruises at ~2 m/s)


def cost_J(t_s: np.ndarray, E_J: np.ndarray) -> np.ndarray:
    """J = 1e4 int |E| dt + 1e3 int |dE/dt| dt over one period (docs/model.md §7), time on the last axis:
    trapezoidal for the first integral, sum of |E_k+1 - E_k| for the second (exact for piecewise-linear E)."""
    return 1e4 * np.trapezoid(np.abs(E_J), t_s, axis=-1) + 1e3 * np.abs(np.diff(E_J, axis=-1)).sum(-1)


@dataclass(frozen=True)
class HoverProblem:
    """One hover optimization: variant, abdomen 'varying' | 'fixed', the bounds, substeps."""

    variant: str = "paper"
    abdomen: str = "varying"
    substeps_per_period: int = 200
    lower: dict = field(default_factory=dict)  #: overrides of the published bounds, by name
    upper: dict = field(default_factory=dict)
    velocity_mps: tuple = (0.0, 0.0, 0.0)  #: the orbit's mean velocity v [m/s, NED]: x(T) - x(0) = v T
    fixed: dict = field(default_factory=dict)  #: variables held at a value, not decided (e.g. {"f": 11.7575})
    model: FlightModel = field(init=False, repr=False)
    names: tuple = field(init=False)
    lb: np.ndarray = field(init=False, repr=False)
    ub: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if self.abdomen not in ("varying", "fixed"):
            raise ParameterError(f"abdomen: must be varying or fixed, got {self.abdomen!r}")
        v = tuple(float(c) for c in self.velocity_mps)
        if len(v) != 3 or not all(np.isfinite(v)) or max(abs(c) for c in v) > MAX_SPEED_MPS:
            raise ParameterError(f"velocity: must be 3 finite components within +-{MAX_SPEED_MPS:g} m/s, got "
                                 f"{self.velocity_mps!r}")
        if v[1] != 0.0:
            raise ParameterError(f"velocity: the lateral component must be 0 (symmetric wings fly planar orbits, "
                                 f"docs/maneuvers.md), got {v[1]:g} m/s")
        object.__setattr__(self, "velocity_mps", v)
        known = {v[0] for v in VARIABLES}
        for n, value in self.fixed.items():
            lo, hi = next((lo, hi) for name, lo, hi in VARIABLES if name == n) if n in known else (0.0, 0.0)
            if n not in known or (self.abdomen == "fixed" and n in FIXED_ABDOMEN_DROPS):
                raise ParameterError(f"fixed: {n} is not a decision variable")
            if not (np.isfinite(value) and lo <= value <= hi):
                raise ParameterError(f"fixed: {n} = {value!r} is outside its bounds [{lo:g}, {hi:g}]")
        rows = [v for v in VARIABLES if not (self.abdomen == "fixed" and v[0] in FIXED_ABDOMEN_DROPS)
                and v[0] not in self.fixed]
        names = tuple(r[0] for r in rows)
        for given in (self.lower, self.upper):
            unknown = set(given) - set(names)
            if unknown:
                raise ParameterError(f"{sorted(unknown)[0]}: not a decision variable ({', '.join(names)})")
        lb = np.array([self.lower.get(n, lo) for n, lo, _ in rows], dtype=float)
        ub = np.array([self.upper.get(n, hi) for n, _, hi in rows], dtype=float)
        for n, lo, hi in zip(names, lb, ub):
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise ParameterError(f"{n}: infeasible bounds [{lo:g}, {hi:g}] (need lower < upper)")
        put = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731
        put("model", make_model(self.variant))
        put("names", names)
        put("lb", lb)
        put("ub", ub)

    @property
    def n(self) -> int:
        return len(self.names)

    def check_start(self, v: np.ndarray) -> None:
        """Refuse a start outside the bounds, naming the first offending variable."""
        v = np.asarray(v, dtype=float)
        if v.shape != (self.n,):
            raise ParameterError(f"start: expected {self.n} values ({', '.join(self.names)}), got {v.shape}")
        for n, x, lo, hi in zip(self.names, v, self.lb, self.ub):
            if not (lo <= x <= hi):
                raise ParameterError(f"{n}: start value {x:.6g} is outside its bounds [{lo:.6g}, {hi:.6g}]")


def _values(problem: HoverProblem, V: np.ndarray) -> dict[str, np.ndarray]:
    """Columns of V (B, n) by name, with the fixed-abdomen variables filled in (0) and the ``fixed`` ones."""
    d = {n: V[:, i] for i, n in enumerate(problem.names)}
    for n, value in problem.fixed.items():
        d[n] = np.full(V.shape[0], float(value))
    for n in FIXED_ABDOMEN_DROPS:
        d.setdefault(n, np.zeros(V.shape[0]))
    return d


def unpack(problem: HoverProblem, V: np.ndarray) -> tuple[FlappingKinematics, BodyState]:
    """Kinematics (batch) and initial states of decision vectors V (B, n)."""
    V = np.atleast_2d(V)
    d = _values(problem, V)
    kins = []
    for b in range(V.shape[0]):
        g = {k: float(a[b]) for k, a in d.items()}
        wing = WingStroke(phi_m=g["phi_m"], phi_K=g["phi_K"], phi_0=g["phi_0"], theta_m=g["theta_m"],
                          theta_C=g["theta_C"], theta_0=g["theta_0"], theta_a=g["theta_a"], psi_m=g["psi_m"],
                          psi_a=g["psi_a"], psi_0=g["psi_0"], psi_N=PSI_N)
        abdomen = AbdomenStroke(theta_A_m=g["theta_A_m"], theta_A_0=g["theta_A_0"], theta_A_a=g["theta_A_a"])
        kins.append(FlappingKinematics(f=g["f"], beta=g["beta"], right=wing, left=wing, abdomen=abdomen))
    kin = FlappingKinematics.stack(kins) if len(kins) > 1 else kins[0]
    B = V.shape[0]
    R0 = np.stack([axis_rotation(1, float(t)) for t in d["theta_B"]])  # R(0) = exp(theta_B e2^)
    Omega0 = np.zeros((B, 3))
    Omega0[:, 1] = d["Omega_2"]
    x_dot0 = np.stack([d["x_dot_1"], d["x_dot_2"], d["x_dot_3"]], 1)
    return kin, BodyState(np.zeros((B, 3)), R0, x_dot0, Omega0)


class Evaluation:
    """J (B,), periodicity constraints c_eq (B, 7) (scaled) and inequalities c_in (B, 2) >= 0,
    the unscaled periodicity residuals, for decision vectors V (B, n): one batched simulation."""

    def __init__(self, problem: HoverProblem, V: np.ndarray) -> None:
        V = np.atleast_2d(V)
        kin, s0 = unpack(problem, V)
        S = problem.substeps_per_period
        tr = simulate(problem.model, kin, s0, 1, S, envelope=Envelope(max_speed=50.0, max_rate=5000.0))
        B, N = tr.t.shape
        E = hover_energy(problem.model.params, tr.x.reshape(B * N, 3), tr.x_dot.reshape(B * N, 3)).reshape(B, N)
        self.J = cost_J(tr.t, E)
        end = tr.state_at(S)
        dx = end.x - s0.x - np.asarray(problem.velocity_mps)[None] / np.asarray(kin.f).reshape(-1, 1)  # - v T
        pitch = np.arctan2(end.R[:, 0, 2], end.R[:, 0, 0]) - np.arctan2(s0.R[:, 0, 2], s0.R[:, 0, 0])
        dv = end.x_dot - s0.x_dot
        dw = end.Omega - s0.Omega
        raw = np.column_stack([dx[:, 0], dx[:, 2], pitch, dv[:, 0], dv[:, 2], dw[:, 1], s0.x_dot[:, 1]])
        self.c_eq = raw * CONSTRAINT_SCALES
        d = _values(problem, V)
        self.c_in = np.column_stack([75 * DEG - d["phi_m"] - np.abs(d["phi_0"]),
                                     5 * DEG - d["psi_m"] - np.abs(d["psi_0"])])
        self.residual_x_m = np.linalg.norm(dx, axis=1)
        self.residual_x_dot_mps = np.linalg.norm(dv, axis=1)
        self.residual_Omega_radps = np.linalg.norm(dw, axis=1)
        self.residual_pitch_rad = np.abs(pitch)
        bad = (tr.n_valid < S + 1) | ~np.isfinite(self.J)
        self.J = np.where(bad, PENALTY, self.J)
        self.c_eq = np.where(bad[:, None], PENALTY, self.c_eq)

    def violation(self) -> np.ndarray:
        """Largest scaled constraint violation per vector (B,)."""
        return np.maximum(np.abs(self.c_eq).max(1), np.maximum(-self.c_in, 0.0).max(1))

    def is_orbit(self, tol: float) -> np.ndarray:
        """Scaled violation below tol and the full residuals (all of x, x_dot, Omega) below the floors."""
        return ((self.violation() < tol) & (self.residual_x_m < ORBIT_X_M)
                & (self.residual_x_dot_mps < ORBIT_X_DOT_MPS) & (self.residual_Omega_radps < 1e-3))


#: The refinement check of a found orbit (docs/model.md §7): flown one period at its own substeps and
#: at 2x and 4x as many, it must close within these (Euclidean norms of the one-period changes) ...
REFINE_FACTORS = (1, 2, 4)
CLOSE_X_M, CLOSE_X_DOT_MPS, CLOSE_OMEGA_RADPS = 2e-5, 1e-3, 0.03
#: ... and its J may change by less than this (relative: (max - min) / min over the three flights).
J_REFINE_REL = 5e-3


@dataclass(frozen=True)
class Refinement:
    """One-period closure and J of one orbit at substeps S, 2S, 4S (docs/model.md §7)."""

    substeps: tuple
    x_m: tuple  #: |x(T) - x(0)| per flight
    x_dot_mps: tuple  #: |x_dot(T) - x_dot(0)|
    Omega_radps: tuple  #: |Omega(T) - Omega(0)|
    J: tuple

    @property
    def J_change(self) -> float:
        return (max(self.J) - min(self.J)) / min(self.J)

    @property
    def passed(self) -> bool:
        return (max(self.x_m) <= CLOSE_X_M and max(self.x_dot_mps) <= CLOSE_X_DOT_MPS
                and max(self.Omega_radps) <= CLOSE_OMEGA_RADPS and self.J_change < J_REFINE_REL
                and all(np.isfinite(self.J)))

    def describe(self) -> str:
        rows = [f"{S:>5} substeps: |dx| {x:.2e} m, |dx_dot| {v:.2e} m/s, |dOmega| {w:.2e} rad/s, J {J:.6f}"
                for S, x, v, w, J in zip(self.substeps, self.x_m, self.x_dot_mps, self.Omega_radps, self.J)]
        verdict = "passes" if self.passed else "FAILS"
        return "\n".join(rows + [f"J changes by {self.J_change:.3%}; refinement check {verdict} (limits "
                                  f"{CLOSE_X_M:g} m, {CLOSE_X_DOT_MPS:g} m/s, {CLOSE_OMEGA_RADPS:g} rad/s, "
                                  f"{J_REFINE_REL:.1%})"])

    def as_record(self) -> dict:
        return {"substeps": list(self.substeps), "x_m": list(self.x_m), "x_dot_mps": list(self.x_dot_mps),
                "Omega_radps": list(self.Omega_radps), "J": list(self.J), "J_change": self.J_change,
                "passed": self.passed}


def refinement_check(model: FlightModel, kin: FlappingKinematics, state0: BodyState,
                     substeps_per_period: int, velocity_mps=(0.0, 0.0, 0.0)) -> Refinement:
    """Fly one orbit one period at substeps_per_period x REFINE_FACTORS: closure (x against x(0) + v T)
    and J of each flight. The one test of "found" for the optimizer and of every shipped orbit_*.yaml
    (docs/model.md §7)."""
    out = {k: [] for k in ("substeps", "x_m", "x_dot_mps", "Omega_radps", "J")}
    displacement = np.asarray(velocity_mps, dtype=float) * float(kin.T)
    for k in REFINE_FACTORS:
        S = int(substeps_per_period) * k
        tr = simulate(model, kin, state0, 1, S, envelope=Envelope(max_speed=50.0, max_rate=5000.0))
        end = tr.state_at(S)
        E = hover_energy(model.params, tr.x[0], tr.x_dot[0])
        out["substeps"].append(S)
        out["x_m"].append(float(np.linalg.norm(end.x[0] - state0.x[0] - displacement)))
        out["x_dot_mps"].append(float(np.linalg.norm(end.x_dot[0] - state0.x_dot[0])))
        out["Omega_radps"].append(float(np.linalg.norm(end.Omega[0] - state0.Omega[0])))
        out["J"].append(float(cost_J(tr.t[0], E)))
    return Refinement(**{k: tuple(v) for k, v in out.items()})


def feasibility_statement() -> str:
    """The test of "found" in words, with its tolerances: the progress line, the result and
    docs/hover-orbits.md use this one test (StartResult.orbit; docs/model.md §7)."""
    return (f"found = genuine orbit: bounds and inequalities held, scaled periodicity violation < {ORBIT_TOL:g}, "
            f"one-period residuals |dx| < {ORBIT_X_M:g} m, |dx_dot| < {ORBIT_X_DOT_MPS:g} m/s, |dOmega| < 1e-3 rad/s, "
            f"and at {'/'.join(f'{k}x' for k in REFINE_FACTORS)} substeps |dx| <= {CLOSE_X_M:g} m, "
            f"|dx_dot| <= {CLOSE_X_DOT_MPS:g} m/s, |dOmega| <= {CLOSE_OMEGA_RADPS:g} rad/s, J change < {J_REFINE_REL:.1%}")


def refine_vector(problem: HoverProblem, v: np.ndarray) -> Refinement:
    """refinement_check of one decision vector of a problem."""
    kin, s0 = unpack(problem, np.asarray(v, dtype=float)[None])
    return refinement_check(problem.model, kin, s0, problem.substeps_per_period, problem.velocity_mps)


#: Weight of the scaled violation in the merit J + MERIT_WEIGHT x violation_sum (screening, abandonment).
MERIT_WEIGHT = 10.0
#: A result is a polish candidate ("nearly feasible") when its largest scaled violation is below this.
NEARLY_FEASIBLE = 1e-3


def merit(J, c_eq, c_in) -> np.ndarray:
    """J + MERIT_WEIGHT x (sum |c_eq| + sum of the violated inequalities), per vector (docs/model.md §7)."""
    c_eq, c_in = np.atleast_2d(c_eq), np.atleast_2d(c_in)
    return np.asarray(J) + MERIT_WEIGHT * (np.abs(c_eq).sum(-1) + np.maximum(-c_in, 0.0).sum(-1))


@dataclass(frozen=True)
class Abandonment:
    """Early abandonment of a start, counted in SQP iterations (docs/model.md §7): after at least
    ``patience`` iterations, a start is stopped when its best merit of the last ``patience``
    iterations is not below (1 - min_progress) x its best merit before them, or when after
    ``hopeless_after`` iterations its best merit is still above ``hopeless_merit``."""

    patience: int = 20
    min_progress: float = 0.01
    hopeless_after: int = 25
    hopeless_merit: float = 0.5

    def stalled(self, history: list) -> str | None:
        """Why the merit history (one value per iteration) says stop, or None to go on."""
        k = len(history)
        if k >= self.hopeless_after and min(history) > self.hopeless_merit:
            return f"best merit {min(history):.3g} > {self.hopeless_merit:g} after {k} iterations"
        if k > self.patience:
            before, recent = min(history[:-self.patience]), min(history[-self.patience:])
            if recent > (1.0 - self.min_progress) * before:
                return (f"merit stalled: best {recent:.4g} in the last {self.patience} iterations vs "
                        f"{before:.4g} before")
        return None


class _Abandoned(Exception):
    pass


@dataclass
class StartResult:
    """Outcome of one SQP run: the vector, J, violation, residuals, iterations, time, message."""

    start_index: int
    v: np.ndarray
    J: float
    violation: float
    residual_x_m: float
    residual_x_dot_mps: float
    orbit: bool  #: periodic at its own substeps and passes the refinement check (docs/model.md §7)
    iterations: int
    wall_s: float
    success: bool
    message: str
    refinement: Refinement | None = None  #: None when not periodic at its own substeps
    abandoned: bool = False  #: stopped early by the Abandonment rule
    merit_history: list = field(default_factory=list)  #: merit after each SQP iteration
    evaluations: int = 0  #: trajectories flown (values and derivatives)

    @property
    def merit(self) -> float:
        return float(self.J + MERIT_WEIGHT * self.violation)

    @property
    def nearly_feasible(self) -> bool:
        return self.violation < NEARLY_FEASIBLE and self.J < PENALTY


class _Cache:
    """Values at one v from one trajectory; derivatives (forward differences, one batch of n + 1)
    only where SLSQP asks for them (its line-search points need values only)."""

    def __init__(self, problem: HoverProblem, rel_step: float) -> None:
        self.problem, self.rel_step = problem, rel_step
        self.key = self.dkey = None
        self.trajectories = 0

    def at(self, v: np.ndarray):
        key = v.tobytes()
        if key != self.key:
            ev = Evaluation(self.problem, v)
            self.trajectories += 1
            self.J, self.c_eq, self.c_in = ev.J[0], ev.c_eq[0], ev.c_in[0]
            self.key = key
        return self

    def d(self, v: np.ndarray):
        key = v.tobytes()
        if key != self.dkey:
            pb = self.problem
            h = self.rel_step * (pb.ub - pb.lb)
            h = np.where(v + h <= pb.ub, h, -h)
            ev = Evaluation(pb, np.vstack([v, v + np.diag(h)]))
            self.trajectories += len(h) + 1
            self.J, self.c_eq, self.c_in, self.key = ev.J[0], ev.c_eq[0], ev.c_in[0], key
            self.dJ = (ev.J[1:] - ev.J[0]) / h
            self.dc_eq = ((ev.c_eq[1:] - ev.c_eq[0]) / h[:, None]).T
            self.dc_in = ((ev.c_in[1:] - ev.c_in[0]) / h[:, None]).T
            self.dkey = key
        return self


def solve_start(problem: HoverProblem, v0: np.ndarray, start_index: int = 0, max_iterations: int = 300,
                ftol: float = 1e-12, rel_step: float = 1e-7, abandon: Abandonment | None = None) -> StartResult:
    """One SLSQP run from v0 with batched forward-difference derivatives; a pure function of its
    arguments. With ``abandon``, the run stops early when its merit stalls (Abandonment)."""
    from scipy.optimize import minimize

    problem.check_start(v0)
    cache = _Cache(problem, rel_step)
    history: list = []
    why: list = []
    best = {}

    def callback(intermediate_result):
        c = cache.at(intermediate_result.x)
        history.append(float(merit(c.J, c.c_eq, c.c_in)[0]))
        if history[-1] <= min(history):
            best["x"] = np.copy(intermediate_result.x)
        reason = abandon.stalled(history) if abandon is not None else None
        if reason:
            why.append(reason)
            raise StopIteration

    t0 = time.perf_counter()
    res = minimize(
        lambda v: cache.at(v).J, v0, jac=lambda v: cache.d(v).dJ, method="SLSQP",
        bounds=list(zip(problem.lb, problem.ub)), callback=callback,
        constraints=[{"type": "eq", "fun": lambda v: cache.at(v).c_eq, "jac": lambda v: cache.d(v).dc_eq},
                     {"type": "ineq", "fun": lambda v: cache.at(v).c_in, "jac": lambda v: cache.d(v).dc_in}],
        options={"maxiter": max_iterations, "ftol": ftol})
    v = np.clip(res.x, problem.lb, problem.ub)
    ev = Evaluation(problem, v)
    if not res.success and "x" in best:  # stopped early (abandoned, iteration limit): the best-merit iterate
        vb = np.clip(best["x"], problem.lb, problem.ub)
        eb = Evaluation(problem, vb)
        if merit(eb.J, eb.c_eq, eb.c_in)[0] < merit(ev.J, ev.c_eq, ev.c_in)[0]:
            v, ev = vb, eb
    periodic = bool(ev.is_orbit(ORBIT_TOL)[0])
    refinement = refine_vector(problem, v) if periodic else None
    message = f"abandoned: {why[0]}" if why else str(res.message)
    return StartResult(start_index, v, float(ev.J[0]), float(ev.violation()[0]), float(ev.residual_x_m[0]),
                       float(ev.residual_x_dot_mps[0]), periodic and refinement.passed, int(res.nit),
                       time.perf_counter() - t0, bool(res.success) and not why, message, refinement,
                       abandoned=bool(why), merit_history=history, evaluations=cache.trajectories + 1)


def random_starts(problem: HoverProblem, n: int, seed: int, screen: int = 0, batch: int = 256) -> np.ndarray:
    """n starts uniform in the bounds, moved onto the inequality constraints' feasible side.

    With screen > n: draw ``screen`` candidates, evaluate them in batches and keep the n with the
    lowest merit J + 10 x (scaled periodicity violation), so the SQP runs start near periodic
    flight."""
    rng = np.random.default_rng(seed)
    V = _uniform(problem, max(n, screen), rng)
    if screen <= n:
        return V[:n]
    merit = np.concatenate([_merit(Evaluation(problem, V[i:i + batch])) for i in range(0, len(V), batch)])
    return V[np.argsort(merit)[:n]]


def _merit(ev: "Evaluation") -> np.ndarray:
    return merit(ev.J, ev.c_eq, ev.c_in)


def _uniform(problem: HoverProblem, n: int, rng: np.random.Generator) -> np.ndarray:
    V = problem.lb + rng.random((n, problem.n)) * (problem.ub - problem.lb)
    idx = {name: i for i, name in enumerate(problem.names)}
    for a, b, limit in (("phi_m", "phi_0", 75 * DEG), ("psi_m", "psi_0", 5 * DEG)):
        total = V[:, idx[a]] + np.abs(V[:, idx[b]])
        scale = np.minimum(1.0, limit / np.maximum(total, 1e-12))
        V[:, idx[a]] *= scale
        V[:, idx[b]] *= scale
    return V


def vector_from(problem: HoverProblem, scenario) -> np.ndarray:
    """The decision vector of a hover scenario (e.g. Table 1), for --polish."""
    kin, s0 = scenario.kinematics, scenario.state0
    w, a = kin.right, kin.abdomen
    values = {"beta": kin.beta, "f": kin.f, **{k: getattr(w, k) for k in WingStroke.__dataclass_fields__},
              **{k: getattr(a, k) for k in AbdomenStroke.__dataclass_fields__},
              "x_dot_1": s0.x_dot[0, 0], "x_dot_2": s0.x_dot[0, 1], "x_dot_3": s0.x_dot[0, 2],
              "theta_B": float(np.arctan2(s0.R[0, 0, 2], s0.R[0, 0, 0])), "Omega_2": s0.Omega[0, 1]}
    return np.array([float(np.asarray(values[n]).reshape(-1)[0]) for n in problem.names])
