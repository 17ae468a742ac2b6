"""The hover task as a Gymnasium environment: one step = one flapping period (docs/controllers.md).

Action: the Delta schedule of the period, its 6 (n_s - 1) interior knot values [rad] in the order
of ControlSetup.knots_from_interior (control p at knot k is action[p (n_s - 1) + k - 1]), each in
[-action_bound_rad, action_bound_rad]; Delta is 0 at both boundaries. Observation: X - X_d at the
period boundary, the 18-vector of docs/model.md §1 (x [m], R column-major, x_dot [m/s], Omega
[rad/s]) minus the reference orbit's. Reward: -||W_x o (X - X_d)|| at the next boundary (the
paper's weighted error). Terminated: the flight left the envelope (reward -ENVELOPE_PENALTY, the
observation of the last boundary reached). Truncated: after ``max_periods`` periods.

A reset draws the initial state as the campaign does (control/perturbation.py: the MPC study's
block sizes times ``scale``) from the environment's random stream, or takes ``options["state"]``
(a BodyState) or ``options={"initial": "paper"}`` (the paper's initial state). The vector version
flies all N flights of a step in one batched call of the compiled model. No ROS.
"""
from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from fwuav_sim.model.kinematics import N_DELTA, FlappingKinematics
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState
from fwuav_sim.scenario import load_scenario

from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.perturbation import MPC_STUDY_BLOCKS, draw, perturbed_state

#: The reward of the step in which a flight leaves the envelope.
ENVELOPE_PENALTY = 100.0


def _spaces(setup: ControlSetup, action_bound_rad: float, max_periods: int) -> tuple[spaces.Box, spaces.Box]:
    """The action box, and an observation box that every state inside the envelope lies in: the
    position error within max_speed x the episode's duration + 1 m, the 9 entries of R - R_d within
    2, the velocity and rate errors within twice the envelope's limits."""
    n_u = N_DELTA * (setup.n_s - 1)
    action = spaces.Box(-action_bound_rad, action_bound_rad, shape=(n_u,), dtype=np.float64)
    env = setup.orbit.envelope
    high = np.r_[np.full(3, env.max_speed * setup.T_s * (max_periods + 1) + 1.0), np.full(9, 2.0),
                 np.full(3, 2.0 * env.max_speed), np.full(3, 2.0 * env.max_rate)]
    observation = spaces.Box(-high, high, shape=(18,), dtype=np.float64)
    return action, observation


def _check_args(setup: ControlSetup, max_periods: int, scale: float, action_bound_rad: float) -> None:
    if not (isinstance(max_periods, int) and max_periods >= 1):
        raise ValueError(f"max_periods: must be an integer >= 1, got {max_periods!r}")
    if not (np.isfinite(scale) and scale >= 0.0):
        raise ValueError(f"scale: must be a finite number >= 0, got {scale!r}")
    if not (0.0 < action_bound_rad <= setup.delta_bound_rad):
        raise ValueError(f"action_bound_rad: must be in (0, {setup.delta_bound_rad:g}] rad, got {action_bound_rad!r}")


def fly_batch(setup: ControlSetup, states: BodyState, periods: np.ndarray, actions: np.ndarray) -> tuple:
    """One period for B flights at once: states (B), their period indices (B,), actions (B, n_u).
    Returns (next states (B), left the envelope (B,) bool)."""
    B = states.batch
    knots = np.stack([setup.knots_from_interior(a) for a in actions])
    T = setup.T_s
    t0 = np.asarray(periods, dtype=float) * T
    delta = setup.schedule(knots, t0)
    kin = setup.orbit.kinematics
    kin = FlappingKinematics.stack([kin] * B) if B > 1 else kin
    traj = simulate(setup.orbit.model, kin, states, 1, setup.substeps_per_period, delta=delta, t0_s=t0,
                    envelope=setup.orbit.envelope, wind=setup.orbit.wind)
    left = np.array([s is not None for s in traj.status])
    return traj.state_at(setup.substeps_per_period), left


class _Task:
    """What the single and the vector environment share: spaces, initial states, observation, reward."""

    def __init__(self, setup: ControlSetup | None, max_periods: int, scale: float,
                 action_bound_rad: float) -> None:
        self.setup = setup or ControlSetup()
        _check_args(self.setup, max_periods, scale, action_bound_rad)
        self.max_periods, self.scale = max_periods, float(scale)
        self.action_space_1, self.observation_space_1 = _spaces(self.setup, action_bound_rad, max_periods)

    def initial(self, rng: np.random.Generator, options: dict | None) -> BodyState:
        options = options or {}
        if "state" in options:
            return options["state"]
        if options.get("initial") == "paper":
            return load_scenario("paper_initial").state0
        return perturbed_state(self.setup.orbit.state0, draw(rng, MPC_STUDY_BLOCKS, self.scale))

    def observe(self, states: BodyState) -> np.ndarray:
        """(B, 18) X - X_d at the boundary."""
        return states.to_vector() - self.setup.X_ref[0]

    def reward(self, obs: np.ndarray) -> np.ndarray:
        return -np.linalg.norm(self.setup.W_x * obs, axis=-1)


class FlappingHoverEnv(gym.Env):
    """``fwuav/FlappingHover-v0``: stabilise the hover orbit, one flapping period per step."""

    metadata = {"render_modes": []}

    def __init__(self, setup: ControlSetup | None = None, max_periods: int = 12, scale: float = 0.5,
                 action_bound_rad: float = 0.2) -> None:
        self.task = _Task(setup, max_periods, scale, action_bound_rad)
        self.action_space, self.observation_space = self.task.action_space_1, self.task.observation_space_1
        self.state: BodyState | None = None
        self.period = 0

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self.state, self.period = self.task.initial(self.np_random, options), 0
        obs = self.task.observe(self.state)[0]
        return obs, {"weighted_error": float(-self.task.reward(obs))}

    def step(self, action) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self.state is None:
            raise RuntimeError("call reset() before step()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(1, -1), self.action_space.low, self.action_space.high)
        nxt, left = fly_batch(self.task.setup, self.state, np.array([self.period]), a)
        if left[0]:
            obs = self.task.observe(self.state)[0]
            return obs, -ENVELOPE_PENALTY, True, False, {"weighted_error": float("nan"), "left_envelope": True}
        self.state, self.period = nxt, self.period + 1
        obs = self.task.observe(nxt)[0]
        reward = float(self.task.reward(obs))
        return obs, reward, False, self.period >= self.task.max_periods, {"weighted_error": -reward,
                                                                          "left_envelope": False}


class FlappingHoverVectorEnv(VectorEnv):
    """N flights of ``FlappingHoverEnv``, stepped by one batched call of the compiled model. Autoreset
    as Gymnasium's default (next step): the step after an episode ends resets that flight and
    ignores its action. Flight i seeded with seed + i flies as FlappingHoverEnv seeded with seed + i."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, setup: ControlSetup | None = None, max_periods: int = 12, scale: float = 0.5,
                 action_bound_rad: float = 0.2) -> None:
        if not (isinstance(num_envs, int) and num_envs >= 1):
            raise ValueError(f"num_envs: must be an integer >= 1, got {num_envs!r}")
        self.task = _Task(setup, max_periods, scale, action_bound_rad)
        self.num_envs = num_envs
        self.single_action_space, self.single_observation_space = self.task.action_space_1, self.task.observation_space_1
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.rngs = [np.random.default_rng() for _ in range(num_envs)]
        self.states: list[BodyState] = []
        self.periods = np.zeros(num_envs, dtype=int)
        self.done = np.zeros(num_envs, dtype=bool)

    def _reset_one(self, i: int, options: dict | None) -> None:
        self.states[i], self.periods[i], self.done[i] = self.task.initial(self.rngs[i], options), 0, False

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        if seed is not None:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else list(seed)
            self.rngs = [np.random.default_rng(s) for s in seeds]  # as gymnasium.Env.reset(seed=s) seeds np_random
        self.states = [None] * self.num_envs
        for i in range(self.num_envs):
            self._reset_one(i, options)
        obs = self.task.observe(_stack(self.states))
        return obs, {"weighted_error": -self.task.reward(obs)}

    def step(self, actions):
        actions = np.clip(np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1),
                          self.single_action_space.low, self.single_action_space.high)
        n = self.num_envs
        rewards, terminated, truncated = np.zeros(n), np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        left = np.zeros(n, dtype=bool)
        restart = np.flatnonzero(self.done)
        for i in restart:
            self._reset_one(int(i), None)
        fly = np.flatnonzero(~np.isin(np.arange(n), restart))
        if fly.size:
            nxt, out = fly_batch(self.task.setup, _stack([self.states[i] for i in fly]), self.periods[fly],
                                 actions[fly])
            for j, i in enumerate(fly):
                if out[j]:
                    left[i] = terminated[i] = True
                    rewards[i] = -ENVELOPE_PENALTY
                else:
                    self.states[i] = nxt.index(slice(j, j + 1))
                    self.periods[i] += 1
                    truncated[i] = self.periods[i] >= self.task.max_periods
        obs = self.task.observe(_stack(self.states))
        ok = ~left & ~np.isin(np.arange(n), restart)
        rewards[ok] = self.task.reward(obs[ok])
        self.done = terminated | truncated
        return obs, rewards, terminated, truncated, {"left_envelope": left}


def _stack(states: list[BodyState]) -> BodyState:
    return BodyState(*(np.concatenate(parts) for parts in zip(*states)))
