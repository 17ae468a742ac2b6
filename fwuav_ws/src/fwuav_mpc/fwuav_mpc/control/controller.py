"""The controller interface: one small contract, many controllers, the same harness for all. No ROS.

A controller is told the timing contract and the reference once (``ControlSetup``), then maps the
state at each period boundary (``Boundary``) to the Delta schedule of the period that starts there:
``compute(boundary) -> (6, n_s + 1) knots [rad]`` (or a ``Command`` that also carries its cost and
status), piecewise linear in time, zero at both boundary knots (docs/model.md §8). The demo, the
campaign, the bench, the controller node and the Gymnasium environment all drive a controller
through this one method (docs/controllers.md). The controllers are found by name in registry.py:
``mpc`` (MpcController), ``open-loop`` (OpenLoop), ``rt-mpc`` (realtime.RealTimeMpc); any other
class is named ``MODULE:CLASS`` or ``path/to/file.py:CLASS``.
"""
from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, replace
from functools import cached_property, lru_cache
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import DELTA_RATES, N_DELTA, SIXTH_CONTROL_TARGETS, DeltaSchedule
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState
from fwuav_sim.path import Reference
from fwuav_sim.scenario import REFERENCE, Scenario, load_scenario, with_variant
from fwuav_sim.tracking import W_X, reference_rows

from fwuav_mpc.control.problem import first_period_knots, problem_from, shifted
from fwuav_mpc.control.solver import MpcSolver, SolverOptions

#: |Delta| accepted as zero at a boundary knot, as the simulator accepts it (fwuav_sim.session).
BOUNDARY_TOL_RAD = 1e-12
#: The MPC formulation that applies the sixth control where the simulator does (docs/model.md §8).
FORMULATION_OF = {"psi_0": "paper", "psi_m": "authors"}


class ControllerError(ValueError):
    """A controller cannot be loaded, built or used: one line that starts with its name (the caller puts
    the flag or parameter in front, e.g. "--controller x.py:C: ...")."""


@dataclass(frozen=True)
class ControlSetup:
    """What every controller is told once, before the first period: the simulator's timing
    contract (what /fwuav/simulator_info publishes) and the reference orbit X_d.

    reference: shipped hover-orbit name or scenario path; X_d and the hover kinematics.
    variant: aerodynamics of the plant, ``paper`` or ``consistent`` ("": the reference's own).
    substeps_per_period: the simulator's integrator steps per period.
    n_s: knot intervals per period of a command. sixth_control: what the sixth Delta acts on.
    delta_bound_rad: the largest |Delta| the simulator accepts [rad].
    delta_rates: whether the plant's joint motion carries dDelta/dt, ``with`` or ``without`` (the
    authors' kinematics, docs/model.md §3.3); "": the reference's own (``rates``).
    The reference's own ``wind:`` is the wind the controller is told: its predictions fly in it (an
    orbit held in a steady wind: scenario.held_orbit_document; docs/wind.md).
    """

    reference: str = REFERENCE["paper"]
    variant: str = "paper"
    substeps_per_period: int = 100
    n_s: int = 10
    sixth_control: str = "psi_0"
    delta_bound_rad: float = 0.5
    delta_rates: str = ""

    def __post_init__(self) -> None:
        if self.delta_rates not in ("", *DELTA_RATES):
            raise ParameterError(f"delta_rates: must be one of {', '.join(DELTA_RATES)}, got {self.delta_rates!r}")
        if self.variant not in ("", "paper", "consistent"):
            raise ParameterError(f"variant: must be paper or consistent, got {self.variant!r}")
        if not (isinstance(self.n_s, int) and 1 <= self.n_s <= 1000):
            raise ParameterError(f"n_s: must be an integer in [1, 1000], got {self.n_s!r}")
        if not (isinstance(self.substeps_per_period, int) and self.substeps_per_period >= 1
                and self.substeps_per_period % self.n_s == 0):
            raise ParameterError(f"substeps_per_period: must be a positive multiple of n_s ({self.n_s}), "
                                 f"got {self.substeps_per_period!r}")
        if self.sixth_control not in SIXTH_CONTROL_TARGETS:
            raise ParameterError(f"sixth_control: must be one of {', '.join(SIXTH_CONTROL_TARGETS)}, "
                                 f"got {self.sixth_control!r}")
        if not (0.0 < self.delta_bound_rad <= 1.5):
            raise ParameterError(f"delta_bound_rad: must be in (0, 1.5] rad, got {self.delta_bound_rad!r}")

    @cached_property
    def orbit(self) -> Scenario:
        """The reference hover orbit, with the plant's variant."""
        orbit = load_scenario(self.reference)
        return with_variant(orbit, self.variant) if self.variant else orbit

    @property
    def rates(self) -> str:
        """The plant's delta_rates, resolved ("" is the reference's)."""
        return self.delta_rates or self.orbit.delta_rates

    def schedule(self, knots: np.ndarray, t0_s) -> DeltaSchedule:
        """The Delta schedule of knots (B, 6, n_s + 1) from t0_s [s] as the plant applies it."""
        return DeltaSchedule(knots, t0_s, self.T_s / self.n_s, self.sixth_control, self.rates)

    @property
    def T_s(self) -> float:
        """The flapping period T = 1/f [s]."""
        return float(self.orbit.kinematics.T)

    @property
    def f_hz(self) -> float:
        return 1.0 / self.T_s

    @property
    def W_x(self) -> np.ndarray:
        """The state weights of the weighted error (18,), docs/model.md §8."""
        return W_X

    def knot_times_s(self, period: int) -> np.ndarray:
        """(n_s + 1,) the knot times [s] of a command for ``period``, as the simulator checks them."""
        return period * self.T_s + np.arange(self.n_s + 1) * (self.T_s / self.n_s)

    @cached_property
    def X_ref(self) -> np.ndarray:
        """(substeps_per_period, 18) the reference at every substep of one period (row 0: a boundary)."""
        return reference_rows(self.orbit, self.substeps_per_period)

    @property
    def displacement_m(self) -> np.ndarray:
        """(3,) how far the reference moves in one period [m, NED]: v T of an orbit of mean velocity v
        (docs/maneuvers.md); 0 for a hover orbit."""
        return self.orbit.displacement_m

    def origin_m(self, period: int) -> np.ndarray:
        """(3,) where the reference orbit's period ``period`` starts, relative to its first [m]: p v T."""
        return period * self.displacement_m

    def relative(self, period: int, state: BodyState, reference: "Reference | None" = None) -> BodyState:
        """``state`` at the boundary of ``period`` in the frame of that period's reference: its position less
        where the reference's period starts (``reference.origin_m``; without one, this setup's orbit at
        origin_m(period)). The flight is the same from there (nothing depends on where the vehicle is), so a
        controller of the hover orbit tracks a moving orbit, or a path, as it tracks hover."""
        origin = reference.origin_m if reference is not None else self.origin_m(period)
        return state._replace(x=state.x - origin) if np.any(origin) else state

    def boundary(self, period: int, t_s: float, state: BodyState, reference: "Reference | None" = None) -> "Boundary":
        """The Boundary a controller is given at the start of ``period``: its state relative to that
        period's reference (``relative``), the error against it, and the reference (None: this setup's)."""
        rel = self.relative(period, state, reference)
        X_d = setup_for(self, reference.orbit).X_ref[0] if reference is not None else self.X_ref[0]
        return Boundary(period, float(t_s), rel, rel.to_vector()[0] - X_d, reference)

    def weighted_error(self, state: BodyState, period: int = 0, reference: "Reference | None" = None) -> float:
        """||W_x o (X - X_d)|| of the boundary state of ``period`` (batch 1): the paper's figure of merit."""
        return float(np.linalg.norm(W_X * self.boundary(period, 0.0, state, reference).error[None], axis=-1)[0])

    def predict_boundary(self, state: BodyState, t0_s: float, knots: np.ndarray,
                         reference: "Reference | None" = None) -> BodyState:
        """The next boundary state after one period flown from ``state`` with ``knots`` (6, n_s + 1)
        by the plant model (the reference's model and kinematics, or ``reference``'s orbit's on a path;
        these substeps and sixth control); ParameterError if the flight leaves the envelope. What a
        controller one period ahead starts from."""
        delta = self.schedule(np.asarray(knots, dtype=float)[None], t0_s)
        orbit = self.orbit if reference is None else setup_for(self, reference.orbit).orbit
        traj = simulate(orbit.model, orbit.kinematics, state, 1, self.substeps_per_period, delta=delta,
                        t0_s=t0_s, envelope=orbit.envelope, wind=orbit.wind)
        if traj.status[0] is not None:
            raise ParameterError(f"prediction of the next boundary: {traj.status[0]}")
        return traj.state_at(self.substeps_per_period)

    def zero_knots(self) -> np.ndarray:
        """Delta = 0 for one period, (6, n_s + 1)."""
        return np.zeros((N_DELTA, self.n_s + 1))

    def knots_from_interior(self, u: np.ndarray) -> np.ndarray:
        """(6, n_s + 1) knots from the interior values u, (6, n_s - 1) or flat 6 (n_s - 1) in that
        order; the boundary knots are 0."""
        knots = self.zero_knots()
        knots[:, 1:-1] = np.asarray(u, dtype=float).reshape(N_DELTA, self.n_s - 1)
        return knots


@lru_cache(maxsize=256)
def setup_for(setup: ControlSetup, orbit: str) -> ControlSetup:
    """``setup`` with ``orbit`` as its reference (the same plant timing), one per orbit and process."""
    return setup if orbit == setup.reference else replace(setup, reference=orbit)


class Boundary(NamedTuple):
    """What a controller sees at the start of a period.

    period: the index of the period about to be flown; t_s: its start (simulation time) [s];
    state: the measured body state (batch 1), its position relative to where the reference's period starts
    (the same as measured for a hover orbit; less p v T for an orbit of mean velocity v, less the period's
    origin on a path: ControlSetup.relative); error: X - X_d, the 18-vector error against the reference
    at the boundary (docs/model.md §1: x, R column-major, x_dot, Omega); reference: the period's
    Reference on a path (its orbit's base kinematics are what the period flies), None when the period
    flies and tracks the controller's own setup's orbit (Controller.setup_of gives the setup either way).
    """

    period: int
    t_s: float
    state: BodyState
    error: np.ndarray
    reference: Reference | None = None


class Command(NamedTuple):
    """A controller's answer for one period: the knots (6, n_s + 1) [rad] and what it reports in
    /fwuav/controller_status (cost, cost at Delta = 0, iterations, success, message); ``horizon``:
    what it planned beyond this period, for the log line (the MPC: "horizon of 2 periods: 0.175 rad")."""

    delta: np.ndarray
    cost: float = math.nan
    cost_at_zero: float = math.nan
    iterations: int = 0
    success: bool = True
    message: str = "ok"
    horizon: str = ""


class Controller(ABC):
    """The interface: subclass it and implement ``compute`` (docs/controllers.md)."""

    def __init__(self, setup: ControlSetup) -> None:
        self.setup = setup

    @abstractmethod
    def compute(self, boundary: Boundary) -> np.ndarray | Command:
        """The Delta knots (6, n_s + 1) [rad] of the period starting at ``boundary``, or a Command."""

    def reset(self) -> None:
        """Forget what was kept between periods, before a new flight (default: nothing kept)."""

    def prepare(self, orbits: list[str]) -> None:
        """Before a path flies: build what the controller keeps per orbit for every orbit it will track
        (so that the first period on each costs no more than the others; default: nothing)."""

    def setup_of(self, boundary: Boundary) -> ControlSetup:
        """The setup of the orbit this boundary's period tracks: the boundary's reference on a path, else
        this controller's own (the same plant timing; setup_for caches one per orbit)."""
        return self.setup if boundary.reference is None else setup_for(self.setup, boundary.reference.orbit)


class OpenLoop(Controller):
    """Delta = 0 every period: the hover kinematics as they are."""

    def compute(self, boundary: Boundary) -> Command:
        return Command(self.setup.zero_knots(), message="open loop: Delta = 0")


class MpcController(Controller):
    """The paper's MPC (control/problem.py, control/solver.py): every period it solves the horizon from
    the boundary, warm-started with its previous solution shifted by one period, and applies the first
    period. ``formulation`` defaults to the one whose sixth control the simulator applies."""

    def __init__(self, setup: ControlSetup, options: SolverOptions | None = None, weighting: str = "boundaries",
                 formulation: str | None = None, horizon_periods: int = 2,
                 delta_bound_rad: float | None = None) -> None:
        super().__init__(setup)
        self._problem = dict(options=options, weighting=weighting,
                             formulation=formulation or FORMULATION_OF[setup.sixth_control],
                             horizon_periods=horizon_periods, delta_bound_rad=delta_bound_rad)
        self._solvers: dict[str, MpcSolver] = {}
        self.solver = self._solver(setup)
        self.problem = self.solver.problem
        self.z: np.ndarray | None = None

    def _solver(self, setup: ControlSetup) -> MpcSolver:
        """The solver of the problem whose reference is ``setup``'s orbit, one per orbit."""
        if setup.reference not in self._solvers:
            kw = self._problem
            problem = problem_from(setup.orbit, n_s=setup.n_s, substeps_per_period=setup.substeps_per_period,
                                   horizon_periods=kw["horizon_periods"], weighting=kw["weighting"],
                                   formulation=kw["formulation"], delta_bound_rad=kw["delta_bound_rad"],
                                   delta_rates=setup.rates)
            if problem.sixth != setup.sixth_control:
                raise ParameterError(f"formulation: {problem.formulation} puts the sixth control on "
                                     f"{problem.sixth}, the simulator on {setup.sixth_control}")
            self._solvers[setup.reference] = MpcSolver(problem, kw["options"])
        return self._solvers[setup.reference]

    def reset(self) -> None:
        self.z = None

    def prepare(self, orbits: list[str]) -> None:
        for orbit in orbits:
            self._solver(setup_for(self.setup, orbit))

    def compute(self, boundary: Boundary) -> Command:
        solver = self._solver(self.setup_of(boundary))
        z_init = None if self.z is None else shifted(self.problem, self.z)
        r = solver.solve(boundary.state, boundary.t_s, z_init)
        self.z = r.z
        message = f"{r.message}; {r.jacobians} Jacobians, {r.rollouts} rollouts"
        horizon = f"horizon of {self.problem.horizon_periods} periods: {np.abs(r.z).max():.3f} rad"
        return Command(first_period_knots(self.problem, r.z), r.cost, r.cost_at_zero, r.iterations, r.success,
                       message, horizon)


def one_line(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {' '.join(str(exc).split())}"


def checked(name: str, setup: ControlSetup, out) -> Command:
    """A controller's output as a Command, or ControllerError naming the controller and what is wrong:
    the shape (6, n_s + 1), finite values, |Delta| <= setup.delta_bound_rad, zero boundary knots."""
    cmd = out if isinstance(out, Command) else Command(out)
    try:
        delta = np.asarray(cmd.delta, dtype=float)
    except (TypeError, ValueError):
        raise ControllerError(f"{name}: compute returned {type(cmd.delta).__name__}, not an array "
                              f"of Delta knots") from None
    want = (N_DELTA, setup.n_s + 1)
    if delta.shape != want:
        raise ControllerError(f"{name}: compute returned Delta of shape {delta.shape}, expected {want} "
                              f"(6 controls x n_s + 1 knots)")
    if not np.all(np.isfinite(delta)):
        raise ControllerError(f"{name}: compute returned a non-finite Delta")
    peak = float(np.abs(delta).max())
    if peak > setup.delta_bound_rad:
        raise ControllerError(f"{name}: |Delta| = {peak:.4g} rad exceeds the simulator's bound "
                              f"{setup.delta_bound_rad:g} rad")
    edge = float(np.abs(delta[:, [0, -1]]).max())
    if edge > BOUNDARY_TOL_RAD:
        raise ControllerError(f"{name}: Delta must be 0 at both boundary knots, got {edge:.3g} rad")
    return cmd._replace(delta=delta)


def compute_checked(controller, boundary: Boundary, name: str | None = None) -> Command:
    """``controller.compute(boundary)``, checked (``checked``). An exception raised by a controller
    propagates: the harness decides whether a run fails or falls back to Delta = 0."""
    return checked(name or type(controller).__name__, controller.setup, controller.compute(boundary))
