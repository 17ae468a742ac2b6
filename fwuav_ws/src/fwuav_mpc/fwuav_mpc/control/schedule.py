"""Which period the controller node answers next, and from which state (docs/model.md §8.3). No ROS.

Lock-step: every period boundary the simulator publishes is answered from that measured state.
One period ahead (``ahead``): the first boundary is answered from its measured state (the simulator
waits for that command), and the boundary of period p is answered for period p + 1 from the state
predicted by flying, from the measured state, the command sent for p, or Delta = 0 if none was
sent (the simulator flies Delta = 0 then). Only the newest boundary matters ahead: older ones still
queued are dropped, since their periods have begun.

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


class Job(NamedTuple):
    """Solve ``period`` (starting at t0_s) from ``state``; state None: it cannot be answered (``why``)."""

    period: int
    t0_s: float
    state: BodyState | None
    why: str = ""


class AnswerSchedule:
    """The node calls ``on_boundary`` for every boundary state it receives, then solves each ``jobs()``
    item and reports the command it sent with ``sent(period, knots)`` before taking the next."""

    def __init__(self, setup: ControlSetup, periods: int = 0, ahead: bool = False) -> None:
        self.setup, self.periods, self.ahead = setup, periods, ahead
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
            if self.wanted(period) or self.wanted(period + 1):
                self.pending = [(period, t0_s, state)]  # older boundaries' periods have begun
        elif self.wanted(period):
            self.pending.append((period, t0_s, state))
        if predicted is None:
            return None
        return float(np.linalg.norm(self.setup.W_x * (state.to_vector() - predicted.to_vector())))

    def sent(self, period: int, knots: np.ndarray) -> None:
        self.commands[period] = np.asarray(knots, dtype=float)

    def jobs(self) -> Iterator[Job]:
        while self.pending:
            period, t0_s, state = self.pending.pop(0)
            if self.wanted(period) and (not self.ahead or not self.commands):
                yield Job(period, t0_s, state)  # lock-step, or the first period ahead: the simulator waits
            if self.ahead and self.wanted(period + 1):
                yield self._ahead(period, t0_s, state)

    def _flown(self, period: int) -> np.ndarray:
        """The knots the simulator flies in ``period``: the command sent for it, else Delta = 0."""
        return self.commands.get(period, np.zeros((N_DELTA, self.setup.n_s + 1)))

    def _ahead(self, period: int, t0_s: float, state: BodyState) -> Job:
        """Period + 1 from its boundary predicted with the command of ``period`` (Delta = 0 if none)."""
        nxt = period + 1
        try:
            return Job(nxt, t0_s + self.setup.T_s, self.setup.predict_boundary(state, t0_s, self._flown(period)))
        except ParameterError as exc:
            return Job(nxt, t0_s + self.setup.T_s, None, str(exc))

    def _prediction(self, period: int) -> BodyState | None:
        """The boundary of ``period`` predicted (one rollout, as ``_ahead``) from the previous measured
        boundary if it is that of ``period - 1``, else None."""
        if self.previous is None or self.previous[0] != period - 1:
            return None
        prev, t0_s, state = self.previous
        try:
            return self.setup.predict_boundary(state, t0_s, self._flown(prev))
        except ParameterError:
            return None
