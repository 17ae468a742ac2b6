"""Gymnasium environments of the hover task (no ROS): importing this package registers
``fwuav/FlappingHover-v0`` (``gymnasium.make``; ``gymnasium.make_vec`` steps N flights in one batched
call of the compiled model). See hover.py and docs/controllers.md."""
from __future__ import annotations

import gymnasium

ENV_ID = "fwuav/FlappingHover-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="fwuav_mpc.envs.hover:FlappingHoverEnv",
                       vector_entry_point="fwuav_mpc.envs.hover:FlappingHoverVectorEnv")
