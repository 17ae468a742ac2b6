"""Which period the controller node answers next, and from which state (docs/model.md §8.3). No ROS.

Lock-step: every period boundary the simulator publishes is answered from that measured state.
``ahead`` = N periods ahead (N >= 1): the first boundary is answered from its measured state (the
simulator waits for that command) and for periods 1 .. N; after that, the boundary of period p is
answered for period p + N, from the state predicted by flying, from the measured state, the
commands sent for p .. p + N - 1 (Delta = 0 for a period none was sent for: the simulator flies
Delta = 0 then). A command then has N periods of wall time minus one solve to arrive: with N = 2 a
solve that once takes longer than a period is still in time. Only the newest boundary matters
ahead: older ones still queued are dropped, since their periods have begun.

Every measured boundary after the first is compared with its prediction from the boundary before
it and the command sent for that period (``on_boundary`` returns the weighted distance
||W_x o (X_measured - X_predicted)||, the setup's W_x), in lock-step as ahead: with the simulator's
model and substeps it is round-off when the period was flown with its command, and larger when the
command came late, was refused, or the plant differs from the prediction model: the signal "was my
command flown" of every controller.
"""
from __future__ import annotations

from typing import Iterator, NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import N_DELTA
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState

from fwuav_mpc.control.controller import ControlSetup

#: A measured boundary farther than this from its prediction (weighted, as the MPC cost) was not flown
#: as predicted: its period's command came late, or the simulator's model differs from the MPC's.
PREDICTION_TOL = 1e-6
#: The most periods ahead a node answers (AnswerSchedule ``ahead``).
MAX_AHEAD = 4


class Job(NamedTuple):
    """Solve ``period`` (starting at t0_s) from ``state``; state None: it cannot be answered (``why``)."""

    period: int
    t0_s: float
    state: BodyState | None
    why: str = ""


class AnswerSchedule:
    """The node calls ``on_boundary`` for every boundary state it receives, then solves each ``jobs()``
    item and reports the command it sent with ``sent(period, knots)`` before taking the next."""

    def __init__(self, setup: ControlSetup, periods: int = 0, ahead: int = 0, reference=None) -> None:
        """ahead: periods ahead, 0 lock-step (True counts as 1); reference: a path's ``reference(period)
        -> Reference | None``, whose orbit each period's prediction flies (None: the setup's orbit)."""
        if not (isinstance(ahead, (bool, int)) and 0 <= int(ahead) <= MAX_AHEAD):
            raise ParameterError(f"ahead: must be an integer in [0, {MAX_AHEAD}], got {ahead!r}")
        self.setup, self.periods, self.ahead = setup, periods, int(ahead)
        self.reference = reference or (lambda period: None)
        self.commands: dict[int, np.ndarray] = {}  # period -> knots (6, N_s + 1) sent
        self.pending: list[tuple[int, float, BodyState]] = []
        self.previous: tuple[int, float, BodyState] | None = None  # the last measured boundary

    def wanted(self, period: int) -> bool:
        """Not answered yet and within ``periods`` (0: every period)."""
        return period not in self.commands and (self.periods == 0 or period < self.periods)

    def on_boundary(self, period: int, t0_s: float, state: BodyState) -> float | None:
        """Take the boundary state of ``period``; return its weighted distance to the state predicted
        from the previous boundary with the command sent for its period (Delta = 0 if none), None
        for the first boundary, after a gap, or if the prediction left the envelope."""
        predicted = self._prediction(period)
        self.previous = (period, t0_s, state)
        if self.ahead:
            if any(self.wanted(q) for q in range(period, period + self.ahead + 1)):
                self.pending = [(period, t0_s, state)]  # older boundaries' periods have begun
        elif self.wanted(period):
            self.pending.append((period, t0_s, state))
        if predicted is None:
            return None
        return float(np.linalg.norm(self.setup.W_x * (state.to_vector() - predicted.to_vector())))

    def done(self) -> bool:
        """With ``periods`` > 0: every period 0 .. periods-1 answered and the boundary after the last one
        received (its command was flown); never without ``periods``."""
        return (self.periods > 0 and all(p in self.commands for p in range(self.periods))
                and self.previous is not None and self.previous[0] >= self.periods)

    def next_unanswered(self) -> int:
        """The first period no command was sent for (where a new path can start)."""
        return max(self.commands, default=-1) + 1

    def sent(self, period: int, knots: np.ndarray) -> None:
        self.commands[period] = np.asarray(knots, dtype=float)

    def jobs(self) -> Iterator[Job]:
        while self.pending:
            period, t0_s, state = self.pending.pop(0)
            if self.wanted(period) and (not self.ahead or not self.commands):
                yield Job(period, t0_s, state)  # lock-step, or the first period ahead: the simulator waits
            for target in range(period + 1, period + self.ahead + 1):
                if self.wanted(target):  # answered in order: each prediction flies the commands just sent
                    yield self._ahead(period, t0_s, state, target)

    def _flown(self, period: int) -> np.ndarray:
        """The knots the simulator flies in ``period``: the command sent for it, else Delta = 0."""
        return self.commands.get(period, np.zeros((N_DELTA, self.setup.n_s + 1)))

    def _ahead(self, period: int, t0_s: float, state: BodyState, target: int) -> Job:
        """``target`` from its boundary predicted by flying, from the boundary of ``period``, the commands
        of ``period`` .. ``target`` - 1 (Delta = 0 where none was sent)."""
        T = self.setup.T_s
        try:
            for k in range(period, target):
                state = self.setup.predict_boundary(state, t0_s + (k - period) * T, self._flown(k), self.reference(k))
        except ParameterError as exc:
            return Job(target, t0_s + (target - period) * T, None, str(exc))
        return Job(target, t0_s + (target - period) * T, state)

    def _prediction(self, period: int) -> BodyState | None:
        """The boundary of ``period`` predicted (one rollout, as ``_ahead``) from the previous measured
        boundary if it is that of ``period - 1``, else None."""
        if self.previous is None or self.previous[0] != period - 1:
            return None
        prev, t0_s, state = self.previous
        try:
            return self.setup.predict_boundary(state, t0_s, self._flown(prev), self.reference(prev))
        except ParameterError:
            return None
