"""The co-simulation as a Gymnasium environment (the ``[gym]`` extra; docs/gym.md).

Importing this package registers ``odgpf_sumo/Avoidance-v0``; ``gymnasium.make("odgpf_sumo.env:odgpf_sumo/Avoidance-v0",
...)`` imports it first, so it works without a prior import, in a vector environment's subprocesses too.
Only this package imports gymnasium: the rest of odgpf_sumo runs without it.
"""

from __future__ import annotations

import gymnasium

from odgpf_sumo.env.avoidance import ENV_ID, AvoidanceEnv
from odgpf_sumo.env.settings import EnvConfig, RewardConfig

ENTRY_POINT = "odgpf_sumo.env.avoidance:AvoidanceEnv"

if ENV_ID not in gymnasium.registry:  # importing twice (or reloading) registers once
    gymnasium.register(id=ENV_ID, entry_point=ENTRY_POINT, disable_env_checker=False)

__all__ = ["ENTRY_POINT", "ENV_ID", "AvoidanceEnv", "EnvConfig", "RewardConfig"]
