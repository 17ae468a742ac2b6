"""Perturbed initial states as the authors drew them (docs/model.md §8.1). No ROS.

For each block (position, attitude, velocity, angular velocity) a direction with components
uniform in [-1, 1], normalised, times a magnitude uniform in [0, 1], times the block size and the
scale; the attitude as R_d exp(dtheta^), the others added to the reference state. Used by the
campaign (one random stream per run) and the Gymnasium environment (the environment's stream).
"""
from __future__ import annotations

import numpy as np

from fwuav_sim.model.lie import expm_so3
from fwuav_sim.model.state import BodyState

#: The MPC study's per-block sizes: 0.025 m, 0.25 rad, 0.1 m/s, 1 rad/s (the campaign's preset small).
MPC_STUDY_BLOCKS = (0.025, 0.25, 0.1, 1.0)


def draw(rng: np.random.Generator, block_sizes, scale: float) -> np.ndarray:
    """(12,) dx [m], dtheta [rad], dx_dot [m/s], dOmega [rad/s] drawn from ``rng``."""
    out = []
    for size in block_sizes:
        d = rng.uniform(-1.0, 1.0, 3)
        d = d / np.linalg.norm(d)
        out.append(d * rng.uniform(0.0, 1.0) * size * scale)
    return np.concatenate(out)


def perturbed_state(state0: BodyState, d: np.ndarray) -> BodyState:
    """x_d + dx, R_d exp(dtheta^), x_dot_d + dx_dot, Omega_d + dOmega (batch 1)."""
    return BodyState(state0.x + d[0:3], state0.R @ expm_so3(d[3:6])[None], state0.x_dot + d[6:9],
                     state0.Omega + d[9:12])
