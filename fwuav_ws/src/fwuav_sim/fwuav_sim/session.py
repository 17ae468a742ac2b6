"""The simulator's workspace, free of ROS: settings, command checks and period-by-period flight.

The simulator node (``ros/sim_node.py``) only translates between ROS messages and this module,
including the lock-step decisions (``LockStep``: which Delta to fly, when to wait, when to stop). A
``Session`` flies one flapping period at a time with ``simulate`` (the same call as
``./fwuav simulate``), so a run split into periods reproduces the offline run.
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import DELTA_RATES, N_DELTA, SIXTH_CONTROL_TARGETS, DeltaSchedule, FlappingKinematics
from fwuav_sim.model.limits import MAX_PERIODS, MAX_SUBSTEPS_PER_PERIOD
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import Scenario

#: Allowed range of each numeric setting (inclusive), shared by validation and the ROS descriptors.
RANGES: dict[str, tuple[float, float]] = {
    "substeps_per_period": (1, MAX_SUBSTEPS_PER_PERIOD),
    "periods": (0, MAX_PERIODS),
    "real_time_factor": (0.0, 1000.0),
    "command_timeout_s": (0.001, 86_400.0),
    "wait_for_controller_s": (0.0, 86_400.0),
    "delta_bound_rad": (0.0, 1.5),
    "n_s": (1, 1000),
}
ON_TIMEOUT = ("hold", "stop")
BOUNDARY_TOL_RAD = 1e-12  #: |Delta| accepted as zero at a period boundary (docs/model.md §8)
TIME_TOL_S = 1e-9  #: accepted mismatch of a command's start and knot times


@dataclass(frozen=True)
class SimSettings:
    """How the simulator runs; every field is validated on construction (ParameterError names it).

    periods: flapping periods to fly, 0 = until stopped. real_time_factor: flight seconds per
    wall second in free-running mode, 0 = as fast as possible. on_timeout: 'hold' flies the
    period with Delta = 0 and a warning, 'stop' ends the run. delta_bound_rad: largest |Delta|
    accepted in a command. n_s: knot intervals per period of a command (docs/model.md §8).
    sixth_control: what a command's sixth Delta acts on: 'psi_0' (the paper) or 'psi_m' (the
    authors' code, the MPC's formulation 'authors'; docs/model.md §3.3). delta_rates: whether the
    joint motion carries dDelta/dt, 'with' (default) or 'without' (the authors' kinematics;
    docs/model.md §3.3). wait_first_command:
    free-running, wait (up to command_timeout_s, then on_timeout) for the first period's command
    and run free from there: the start-up of a controller that solves one period ahead.
    """

    substeps_per_period: int = 100
    periods: int = 0
    lockstep: bool = True
    real_time_factor: float = 1.0
    command_timeout_s: float = 30.0
    on_timeout: str = "hold"
    wait_for_controller_s: float = 0.0
    delta_bound_rad: float = 0.5
    n_s: int = 10
    sixth_control: str = "psi_0"
    wait_first_command: bool = False
    delta_rates: str = DELTA_RATES[0]

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in RANGES:
                lo, hi = RANGES[f.name]
                integral = f.type == "int"
                ok_type = isinstance(value, int) if integral else isinstance(value, (int, float))
                if isinstance(value, bool) or not ok_type or not (lo <= value <= hi):
                    kind = "an integer" if integral else "a number"
                    raise ParameterError(f"{f.name}: must be {kind} in [{lo:g}, {hi:g}], got {value!r}")
        for name in ("lockstep", "wait_first_command"):
            if not isinstance(getattr(self, name), bool):
                raise ParameterError(f"{name}: must be true or false, got {getattr(self, name)!r}")
        if self.on_timeout not in ON_TIMEOUT:
            raise ParameterError(f"on_timeout: must be one of {', '.join(ON_TIMEOUT)}, got {self.on_timeout!r}")
        if self.sixth_control not in SIXTH_CONTROL_TARGETS:
            raise ParameterError(f"sixth_control: must be one of {', '.join(SIXTH_CONTROL_TARGETS)}, "
                                 f"got {self.sixth_control!r}")
        if self.delta_rates not in DELTA_RATES:
            raise ParameterError(f"delta_rates: must be one of {', '.join(DELTA_RATES)}, got {self.delta_rates!r}")


class CommandError(ValueError):
    """A wing-kinematics command is refused; the message says why."""


def check_command(period_index: int, start_time_s: float, knot_times_s, delta, expected_period: int,
                  period_start_s: float, T_s: float, settings: SimSettings) -> np.ndarray:
    """The knots (6, n_s+1) [rad] of a valid command for ``expected_period``, else CommandError.

    A command must name ``expected_period`` (command_slot: the period about to be flown or the next),
    start at its boundary, carry n_s + 1 knot times T/n_s apart and 6 x (n_s + 1) finite values
    within the bound, zero at both ends (§8).
    """
    n_s = settings.n_s
    if period_index != expected_period:
        raise CommandError(f"period_index {period_index}: expected {expected_period}")
    if abs(start_time_s - period_start_s) > TIME_TOL_S:
        raise CommandError(f"start_time_s {start_time_s!r}: period {expected_period} starts at {period_start_s!r} s")
    times = np.asarray(knot_times_s, dtype=float)
    want = period_start_s + np.arange(n_s + 1) * (T_s / n_s)
    if times.shape != want.shape or not np.all(np.abs(times - want) <= TIME_TOL_S):
        raise CommandError(f"knot_times_s: expected {n_s + 1} times {T_s / n_s:.6g} s apart from {period_start_s:.6g} s")
    values = np.asarray(delta, dtype=float)
    if values.size != N_DELTA * (n_s + 1):
        raise CommandError(f"delta: expected {N_DELTA} x {n_s + 1} = {N_DELTA * (n_s + 1)} values, got {values.size}")
    knots = values.reshape(N_DELTA, n_s + 1)
    if not np.all(np.isfinite(knots)):
        raise CommandError("delta: every value must be finite")
    worst = float(np.abs(knots).max())
    if worst > settings.delta_bound_rad:
        raise CommandError(f"delta: |Delta| = {worst:.4g} rad exceeds delta_bound_rad {settings.delta_bound_rad:g} rad")
    if np.abs(knots[:, [0, -1]]).max() > BOUNDARY_TOL_RAD:
        raise CommandError("delta: must be 0 at both period boundaries (docs/model.md §8)")
    knots = knots.copy()
    knots[:, [0, -1]] = 0.0
    return knots


def command_slot(period_index: int, current_period: int, period_start_s: float, T_s: float) -> tuple[int, float]:
    """(period, start time [s]) a command naming ``period_index`` is checked against: the period about
    to be flown, or the one after it, for a controller that solves one period ahead (docs/model.md
    §8.3); a command for any other period is checked against the current one and refused."""
    if period_index == current_period + 1:
        return current_period + 1, period_start_s + T_s
    return current_period, period_start_s


class Verdict(NamedTuple):
    """A lock-step decision: go on or stop, the knots to fly (None: Delta = 0), and what to log."""

    go: bool
    knots: np.ndarray | None = None
    level: str | None = None  #: 'warning' | 'error' | None
    message: str = ""


class LockStep:
    """The simulator's side of the lock-step exchange, without ROS.

    The node passes in what it observes (commands received, how many publishers the command topic
    has) and waits only where ``must_wait`` says so; this class decides what each period flies.
    """

    def __init__(self, settings: SimSettings, command_topic: str) -> None:
        self.settings = settings
        self.topic = command_topic
        self.commands: dict[int, np.ndarray] = {}
        self.controller_seen = False
        self.warned_open_loop = False
        self.decided = 0  #: periods decided so far
        self.commanded = 0  #: periods that flew their command
        self.held: list[int] = []  #: periods flown with Delta = 0 in place of a command that was expected

    def never_commanded(self) -> bool:
        """Commands were expected (a period waited for one in vain) but not a single period flew one:
        the run did not do what it was started for (sim_node exits 3)."""
        return bool(self.held) and self.commanded == 0

    def held_note(self) -> str:
        """", or how many periods flew Delta = 0 in place of their command, for the node's done: line."""
        if not self.held:
            return ""
        shown = ", ".join(map(str, self.held[:10])) + (", ..." if len(self.held) > 10 else "")
        return f"; {len(self.held)} of {self.decided} periods flew Delta = 0 in place of a command (periods {shown})"

    def receive(self, period: int, knots: np.ndarray) -> None:
        """A command that passed ``check_command``."""
        self.controller_seen = True
        self.commands[period] = knots

    def has(self, period: int) -> bool:
        return period in self.commands

    def controller_expected(self, publishers: int) -> bool:
        """A controller has spoken, is awaited by configuration, or publishes on the command topic."""
        return self.controller_seen or self.settings.wait_for_controller_s > 0 or publishers > 0

    def waits(self) -> bool:
        """This decision waits for its command: every one in lock-step, the first with wait_first_command."""
        return self.settings.lockstep or (self.settings.wait_first_command and self.decided == 0)

    def must_wait(self, period: int, publishers: int) -> bool:
        """Wait up to command_timeout_s for this period's command before deciding."""
        return self.waits() and not self.has(period) and self.controller_expected(publishers)

    def timed_out(self, why: str) -> Verdict:
        """on_timeout: 'stop' ends the run, 'hold' flies Delta = 0 with a warning."""
        if self.settings.on_timeout == "stop":
            return Verdict(False, None, "error", f"{why}: stopping (on_timeout = stop)")
        return Verdict(True, None, "warning", f"{why}: flying Delta = 0 (on_timeout = hold)")

    def startup(self, publishers: int) -> Verdict:
        """After waiting wait_for_controller_s at start (lock-step or wait_first_command): go on, or time out."""
        wait = self.settings.wait_for_controller_s
        if not (self.waits() and wait > 0) or publishers > 0:
            return Verdict(True)
        return self.timed_out(f"no controller publishing on {self.topic} after {wait:g} s")

    def decide(self, period: int, publishers: int) -> Verdict:
        """What the period about to be flown flies (after any wait that ``must_wait`` asked for).
        Commands of earlier periods are dropped."""
        knots = self.commands.pop(period, None)
        for old in [p for p in self.commands if p < period]:
            del self.commands[old]
        waited, self.decided = self.waits(), self.decided + 1
        if knots is not None:
            self.commanded += 1
            return Verdict(True, knots)
        if not waited:  # free-running: the period starts now, with or without its command
            if self.controller_seen:
                self.held.append(period)
                return Verdict(True, None, "warning", f"period {period}: no command at its start (free-running): "
                                                      "flying Delta = 0")
            return Verdict(True)
        if self.controller_expected(publishers):
            verdict = self.timed_out(f"period {period}: no command within {self.settings.command_timeout_s:g} s")
            if verdict.go:
                self.held.append(period)
            return verdict
        if not self.warned_open_loop:
            self.warned_open_loop = True
            return Verdict(True, None, "warning", f"no controller publishing on {self.topic}: open loop (Delta = 0)")
        return Verdict(True)


class PeriodSamples(NamedTuple):
    """One flown period at every substep boundary: rows 0..S (row 0 the start, row S the end).

    t (S+1,) [s]; state: BodyState with batch axis = rows; diagnostics: the arrays of
    ``simulate(..., diagnostics=True)`` per row; n_valid rows before any divergence; status None
    or the divergence message.
    """

    period_index: int
    t: np.ndarray
    state: BodyState
    diagnostics: dict
    n_valid: int
    status: str | None


class Session:
    """The mutable workspace of one simulator run: the current state, time and period."""

    def __init__(self, scenario: Scenario, settings: SimSettings) -> None:
        self.scenario = scenario
        self.settings = settings
        self.T_s = float(scenario.kinematics.T)
        self.state = scenario.state0
        self.period_index = 0
        self._flown: tuple[int, DeltaSchedule | None] = (-1, None)  # the last period flown and its Delta

    def warm_up(self) -> None:
        """Load the compiled kernel (numba cache) with a throw-away step, so that the first period
        flown costs what every other does."""
        sc = self.scenario
        simulate(sc.model, sc.kinematics, sc.state0, 1.0 / self.settings.substeps_per_period,
                 self.settings.substeps_per_period, envelope=sc.envelope, diagnostics=True, wind=sc.wind)

    @property
    def period_start_s(self) -> float:
        return self.period_index * self.T_s

    def schedule(self, knots: np.ndarray | None) -> DeltaSchedule | None:
        """The Delta schedule (batch 1) that knots (6, n_s+1) [rad] give the current period (None: Delta = 0)."""
        if knots is None:
            return None
        return DeltaSchedule(knots[None], t0_s=self.period_start_s, dt_s=self.T_s / (knots.shape[1] - 1),
                             sixth=self.settings.sixth_control, rates=self.settings.delta_rates)

    def schedule_of_period(self, period: int) -> DeltaSchedule | None:
        """The Delta schedule the last flown period (``period``) flew (None: Delta = 0)."""
        flown, delta = self._flown
        return delta if flown == period else None

    def fly_period(self, knots: np.ndarray | None, kinematics: FlappingKinematics | None = None) -> PeriodSamples:
        """Integrate the current period with Delta knots (6, n_s+1) [rad] (None: Delta = 0), on the
        scenario's base kinematics or ``kinematics`` (a path's orbit for this period: it must flap with the
        scenario's period, ParameterError otherwise)."""
        sc, S = self.scenario, self.settings.substeps_per_period
        t0 = self.period_start_s
        kin = sc.kinematics if kinematics is None else kinematics
        if kinematics is not None and float(kinematics.T) != float(sc.kinematics.T):
            raise ParameterError(f"kinematics: flap at f = {1.0 / float(kinematics.T):.9g} Hz, the simulator's period "
                                 f"is {float(sc.kinematics.T):.9g} s (f = {1.0 / float(sc.kinematics.T):.9g} Hz)")
        delta = self.schedule(knots)
        self._flown = (self.period_index, delta)
        traj = simulate(sc.model, kin, self.state, 1, S, delta=delta, t0_s=t0, envelope=sc.envelope, diagnostics=True,
                        wind=sc.wind)
        rows = traj.rows_of(0)
        out = PeriodSamples(self.period_index, traj.t[0], rows, {k: v[0] for k, v in traj.diagnostics.items()},
                            int(traj.n_valid[0]), traj.status[0])
        if out.status is None:
            self.state = traj.state_at(S)
            self.period_index += 1
        return out


def contract(settings: SimSettings, scenario: Scenario, scenario_name: str, reference: str) -> dict:
    """The simulator's timing contract, the fields of /fwuav/simulator_info (fwuav_msgs/SimulatorInfo,
    docs/controllers.md): what a controller needs to answer the period boundaries."""
    T = float(scenario.kinematics.T)
    s = settings
    return {"scenario": scenario_name, "reference": reference, "variant": scenario.model.aero.variant,
            "period_s": T, "frequency_hz": 1.0 / T, "substeps_per_period": s.substeps_per_period, "n_s": s.n_s,
            "time_tolerance_s": TIME_TOL_S, "delta_bound_rad": s.delta_bound_rad, "sixth_control": s.sixth_control,
            "delta_rates": s.delta_rates,
            "lockstep": s.lockstep, "real_time_factor": s.real_time_factor,
            "wait_first_command": s.wait_first_command, "command_timeout_s": s.command_timeout_s,
            "on_timeout": s.on_timeout, "wait_for_controller_s": s.wait_for_controller_s}


def startup_line(settings: SimSettings, T_s: float, command_topic: str) -> str:
    """The simulator's start-up line: its timing, and what it does while no controller is there."""
    s = settings
    mode = ("lock-step" if s.lockstep else f"free-running at {s.real_time_factor:g}x real time"
            + (" after the first command" if s.wait_first_command else ""))
    head = f"{mode}; T = {T_s * 1e3:.6g} ms (f = {1.0 / T_s:.9g} Hz), n_s = {s.n_s}, commands on {command_topic}"
    waits = s.lockstep or s.wait_first_command
    if waits and s.wait_for_controller_s > 0:
        then = "flying Delta = 0 (on_timeout = hold)" if s.on_timeout == "hold" else "stopping (on_timeout = stop)"
        return f"{head}; waiting up to {s.wait_for_controller_s:g} s for a controller, then {then}"
    if waits:
        return (f"{head}; a controller already publishing is waited for, up to {s.command_timeout_s:g} s per "
                f"period; with none, open loop (Delta = 0). Starting a controller later? set "
                f"wait_for_controller_s (e.g. 30)")
    return (f"{head}; a period whose command has not arrived flies Delta = 0. A controller must be "
            f"publishing before the start (wait_first_command:=true waits for its first command)")


def settings_from(values: dict) -> SimSettings:
    """SimSettings from a mapping of field values (unknown keys refused)."""
    names = {f.name for f in fields(SimSettings)}
    unknown = set(values) - names
    if unknown:
        raise ParameterError(f"{sorted(unknown)[0]}: unknown setting (allowed: {', '.join(sorted(names))})")
    return SimSettings(**values)


def boundary_samples(session: Session) -> PeriodSamples:
    """The state at the start of the current period as a one-row PeriodSamples (energy only):
    what is known before the period's command arrives."""
    from fwuav_sim.model.dynamics import hover_energy

    st = session.state
    E = hover_energy(session.scenario.model.params, st.x, st.x_dot)
    return PeriodSamples(session.period_index, np.array([session.period_start_s]), st, {"E": E}, 1, None)
