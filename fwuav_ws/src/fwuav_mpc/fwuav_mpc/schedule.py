"""Which period the MPC node answers next, and from which state (docs/model.md §8.3). No ROS.

Lock-step: every period boundary the simulator publishes is answered from that measured state.
One period ahead (``ahead``): the first boundary is answered from its measured state (the simulator
waits for that command), and the boundary of period p is answered for period p + 1 from the state
predicted by flying, from the measured state, the command sent for p, or Delta = 0 if none was
sent (the simulator flies Delta = 0 then). Only the newest boundary matters ahead: older ones still
queued are dropped, since their periods have begun.
"""
from __future__ import annotations

from typing import Iterator, NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import N_DELTA
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState

from .problem import MpcProblem, predict_boundary


class Job(NamedTuple):
    """Solve ``period`` (starting at t0_s) from ``state``; state None: it cannot be answered (``why``)."""

    period: int
    t0_s: float
    state: BodyState | None
    why: str = ""


class AnswerSchedule:
    """The node calls ``on_boundary`` for every boundary state it receives, then solves each ``jobs()``
    item and reports the command it sent with ``sent(period, knots)`` before taking the next."""

    def __init__(self, problem: MpcProblem, periods: int = 0, ahead: bool = False) -> None:
        self.problem, self.periods, self.ahead = problem, periods, ahead
        self.commands: dict[int, np.ndarray] = {}  # period -> knots (6, N_s + 1) sent
        self.pending: list[tuple[int, float, BodyState]] = []

    def wanted(self, period: int) -> bool:
        """Not answered yet and within ``periods`` (0: every period)."""
        return period not in self.commands and (self.periods == 0 or period < self.periods)

    def on_boundary(self, period: int, t0_s: float, state: BodyState) -> None:
        if self.ahead:
            if self.wanted(period) or self.wanted(period + 1):
                self.pending = [(period, t0_s, state)]  # older boundaries' periods have begun
        elif self.wanted(period):
            self.pending.append((period, t0_s, state))

    def sent(self, period: int, knots: np.ndarray) -> None:
        self.commands[period] = np.asarray(knots, dtype=float)

    def jobs(self) -> Iterator[Job]:
        while self.pending:
            period, t0_s, state = self.pending.pop(0)
            if self.wanted(period) and (not self.ahead or not self.commands):
                yield Job(period, t0_s, state)  # lock-step, or the first period ahead: the simulator waits
            if self.ahead and self.wanted(period + 1):
                yield self._ahead(period, t0_s, state)

    def _ahead(self, period: int, t0_s: float, state: BodyState) -> Job:
        """Period + 1 from its boundary predicted with the command of ``period`` (Delta = 0 if none)."""
        knots = self.commands.get(period, np.zeros((N_DELTA, self.problem.n_s + 1)))
        nxt = period + 1
        try:
            return Job(nxt, t0_s + self.problem.T_s, predict_boundary(self.problem, state, t0_s, knots))
        except ParameterError as exc:
            return Job(nxt, t0_s + self.problem.T_s, None, str(exc))
