"""The closed loop in-process, for any controller: the simulator's Session as the plant, one period
at a time (docs/controllers.md). No ROS. The offline API, the campaign and the bench fly through it;
the demo and the controller node fly the same controller over DDS.
"""
from __future__ import annotations

import math
import time
from typing import NamedTuple

import numpy as np

from fwuav_sim.estimation.ekf import ominus
from fwuav_sim.estimation.onboard import Sensing
from fwuav_sim.model.params import ParameterError
from fwuav_sim.scenario import Scenario, load_scenario
from fwuav_sim.session import Session, SimSettings
from fwuav_sim.tracking import W_X

from fwuav_mpc.control.controller import Boundary, Command, ControlSetup, compute_checked, setup_for


class Flight(NamedTuple):
    """One closed-loop flight: the weighted error at every boundary reached (periods_flown + 1
    values), each period's command and compute wall time [s], why it stopped early (None: it flew
    every period), and the boundary each command answered (what DAgger labels, studies/train.py)."""

    errors: list[float]
    commands: list[Command]
    compute_s: list[float]
    status: str | None
    boundaries: list[Boundary]
    controller_failed: bool = False  #: the flight stopped because the controller raised (fly's on_error "stop")
    x_m: np.ndarray | None = None  #: (N, 3) position [m, NED] of every substep flown, row p S boundary p
    #: on estimated state (fly's sensing): (P, 12) the estimate's error (estimate (-) truth: x [m], theta
    #: [rad, body], x_dot [m/s], Omega [rad/s]) at each boundary a command answered, and its sigmas (P, 12)
    estimate_error: np.ndarray | None = None
    estimate_sigma: np.ndarray | None = None


    @property
    def periods_flown(self) -> int:
        return len(self.errors) - 1

    def padded_errors(self, periods: int) -> list[float]:
        """errors followed by NaN up to periods + 1 values (a flight that left the envelope)."""
        return self.errors + [math.nan] * (periods + 1 - len(self.errors))


def sim_settings(setup: ControlSetup) -> SimSettings:
    """The simulator's settings that a ControlSetup describes."""
    return SimSettings(substeps_per_period=setup.substeps_per_period, n_s=setup.n_s,
                       sixth_control=setup.sixth_control, delta_bound_rad=setup.delta_bound_rad,
                       delta_rates=setup.rates)


ON_ERROR = ("raise", "stop")


def fly(controller, periods: int, initial: str | Scenario = "paper_initial", on_error: str = "raise",
        plan=None, sensing: Sensing | None = None) -> Flight:
    """Fly ``periods`` periods from ``initial`` (a scenario or its name; its kinematics are the
    hover kinematics Delta acts on) under ``controller``, whose setup says how the plant runs.

    on_error: what an exception of the controller (or an invalid answer, ControllerError) does:
    "raise" passes it on; "stop" ends the flight there as a flight the controller lost
    (``controller_failed``, the error in ``status``): a campaign's row, counted like any other.
    plan: a path's Plan (fwuav_sim.path): each period flies its reference orbit's base kinematics and the
    controller is told it (Boundary.reference); the errors are against it. None: every period flies the
    scenario's kinematics and tracks the setup's orbit.
    sensing: the controller is told the estimate of the sensors' measurements (docs/sensing.md) instead
    of the true state; the errors stay against the truth. None: the true state."""
    if on_error not in ON_ERROR:
        raise ValueError(f"on_error: must be one of {', '.join(ON_ERROR)}, got {on_error!r}")
    setup: ControlSetup = controller.setup
    scenario = load_scenario(initial) if isinstance(initial, str) else initial
    session = Session(scenario, sim_settings(setup))
    reference = (lambda p: None) if plan is None else plan.at  # noqa: E731
    if plan is not None:
        controller.prepare(plan.orbits())
    onboard = None if sensing is None else sensing.onboard(setup.orbit.model, session.T_s, setup.substeps_per_period,
                                                           session.state, setup.orbit.wind)
    est_err, est_sig = [], []
    first = setup.boundary(0, session.period_start_s, session.state, reference(0))
    errors, commands, compute_s, status, boundaries = [_weighted(first)], [], [], None, []
    x_rows = [session.state.x]  # boundary 0, then rows 1..S of every period

    def done(**kw) -> Flight:
        extra = {} if onboard is None else {"estimate_error": np.array(est_err).reshape(-1, 12),
                                            "estimate_sigma": np.array(est_sig).reshape(-1, 12)}
        return Flight(errors, commands, compute_s, status, kw.pop("boundaries", boundaries),
                      x_m=np.concatenate(x_rows), **kw, **extra)

    for _ in range(periods):
        told = session.state
        if onboard is not None:
            try:
                estimate = onboard.boundary()
            except ParameterError as exc:  # its prediction left the envelope: the vehicle is lost to it
                status = f"period {session.period_index}: the estimator lost the vehicle: {exc}"
                return done()
            told = estimate.state
            est_err.append(ominus(told, session.state)[0])
            est_sig.append(estimate.sigma[:12])
        boundary = setup.boundary(session.period_index, session.period_start_s, told,
                                  reference(session.period_index))
        boundaries.append(boundary)
        t0 = time.perf_counter()
        try:
            command = compute_checked(controller, boundary)
        except Exception as exc:
            if on_error == "raise":
                raise
            status = f"period {session.period_index}: the controller raised {type(exc).__name__}: {exc}"
            return done(boundaries=boundaries[:-1], controller_failed=True)
        compute_s.append(time.perf_counter() - t0)
        commands.append(command)
        kinematics = None if boundary.reference is None else setup_for(setup, boundary.reference.orbit).orbit.kinematics
        kin = scenario.kinematics if kinematics is None else kinematics
        delta = session.schedule(command.delta)
        if onboard is not None:
            try:
                onboard.command(kin, delta)
            except ParameterError as exc:
                status = f"period {session.period_index}: the estimator lost the vehicle: {exc}"
                return done()
        out = session.fly_period(command.delta, kinematics)
        if onboard is not None:
            onboard.flown(out.period_index, out.t, out.state, out.n_valid, scenario.model, kin, delta, scenario.wind)
        x_rows.append(out.state.x[1:out.n_valid])
        if out.status is not None:
            status = f"period {out.period_index}: {out.status}"
            break
        p = session.period_index
        errors.append(_weighted(setup.boundary(p, session.period_start_s, session.state, reference(p))))
    return done()


def _weighted(boundary: Boundary) -> float:
    """||W_x o (X - X_d)|| of a boundary against its period's reference (docs/model.md §8)."""
    return float(np.linalg.norm(W_X * boundary.error[None], axis=-1)[0])  # as ControlSetup.weighted_error
