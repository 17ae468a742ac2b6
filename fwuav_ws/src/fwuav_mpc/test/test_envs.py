"""The Gymnasium environment of the hover task (fwuav_mpc/envs): Gymnasium's own checker, the reward
against an independent weighted error, the vector environment against N single ones, termination
on leaving the envelope and truncation at the period limit. No ROS."""
from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from fwuav_mpc.envs import ENV_ID
from fwuav_mpc.envs.hover import ENVELOPE_PENALTY, FlappingHoverEnv
from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control.controller import OpenLoop
from fwuav_sim.scenario import load_scenario


def test_gymnasiums_checker_passes():
    check_env(gym.make(ENV_ID).unwrapped, skip_render_check=True)


def test_an_episode_from_the_paper_state_is_the_closed_loop_of_the_harness():
    """Delta = 0 actions from the paper's initial state: the rewards are minus the weighted errors that
    control.loop.fly records for the open loop, and the episode terminates where it leaves the envelope."""
    env = gym.make(ENV_ID, max_periods=12).unwrapped
    obs, info = env.reset(seed=0, options={"initial": "paper"})
    flight = fly(OpenLoop(ControlSetup()), 12, load_scenario("paper_initial"))
    assert info["weighted_error"] == pytest.approx(flight.errors[0], rel=1e-12)
    rewards, terminated = [], False
    while not terminated:
        obs, r, terminated, truncated, info = env.step(np.zeros(54))
        rewards.append(r)
        assert not truncated
    assert rewards[-1] == -ENVELOPE_PENALTY and len(rewards) == flight.periods_flown + 1
    assert np.allclose(-np.array(rewards[:-1]), flight.errors[1:], rtol=1e-12, atol=0)


def test_the_observation_is_the_state_error_and_the_reward_its_weighted_norm():
    setup = ControlSetup()
    env = FlappingHoverEnv(setup)
    obs, _ = env.reset(seed=5)
    X = env.state.to_vector()[0]
    assert np.array_equal(obs, X - setup.X_ref[0])
    obs, r, *_ = env.step(np.full(54, 0.01))
    W = np.r_[np.full(3, 15.0), np.full(9, 1.5), np.full(3, 5.0), np.ones(3)]  # docs/model.md §8, written out
    assert r == pytest.approx(-np.sqrt(np.sum((W * obs) ** 2)), rel=1e-12)


def test_truncated_after_max_periods():
    env = gym.make(ENV_ID, max_periods=2, scale=0.0).unwrapped
    env.reset(seed=0)
    flags = [env.step(np.zeros(54))[3] for _ in range(2)]
    assert flags == [False, True]


def test_the_vector_env_equals_n_single_envs_step_for_step():
    N, steps = 5, 4
    venv = gym.make_vec(ENV_ID, num_envs=N, vectorization_mode="vector_entry_point", max_periods=3, scale=1.0)
    obs, _ = venv.reset(seed=11)
    singles = [gym.make(ENV_ID, max_periods=3, scale=1.0).unwrapped for _ in range(N)]
    s_obs = [e.reset(seed=11 + i)[0] for i, e in enumerate(singles)]
    assert np.array_equal(obs, np.stack(s_obs))
    rng = np.random.default_rng(0)
    done, resets = np.zeros(N, dtype=bool), 0
    for _ in range(steps):
        a = rng.uniform(-0.05, 0.05, size=(N, 54))
        obs, r, te, tr, _ = venv.step(a)
        for i, e in enumerate(singles):
            if done[i]:  # next-step autoreset: this step reset flight i (its own stream goes on)
                o, resets = e.reset()[0], resets + 1
                assert np.array_equal(obs[i], o) and r[i] == 0.0 and not te[i] and not tr[i]
                continue
            o, ri, tei, tri, _ = e.step(a[i])
            assert np.array_equal(obs[i], o) and r[i] == ri and (te[i], tr[i]) == (tei, tri)
        done = te | tr
    assert resets >= 1  # the 3-period limit (or the envelope) ended episodes within the 4 steps


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="max_periods"):
        FlappingHoverEnv(max_periods=0)
    with pytest.raises(ValueError, match=r"action_bound_rad: must be in \(0, 0.5\]"):
        FlappingHoverEnv(action_bound_rad=0.9)
