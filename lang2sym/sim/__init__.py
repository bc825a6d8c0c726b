"""The TrustNav simulation: a robot learns how far to trust bystanders' spoken directions (needs the `sim`
extra: gymnasium, stable-baselines3, torch).

Importing this package registers the gymnasium environment ``lang2sym/TrustNav-v0``:

>>> import gymnasium, lang2sym.sim
>>> env = gymnasium.make("lang2sym/TrustNav-v0", profile="mall", mode="gated")

The pieces: :mod:`~lang2sym.sim.world` (geometry, bystander motion), :mod:`~lang2sym.sim.bystanders` (mental
maps, what they say, what the robot hears), :mod:`~lang2sym.sim.profiles`, :mod:`~lang2sym.sim.rewards`,
:mod:`~lang2sym.sim.env`, :mod:`~lang2sym.sim.policies` (baselines), :mod:`~lang2sym.sim.train` (PPO),
:mod:`~lang2sym.sim.evaluate` and :mod:`~lang2sym.sim.plotting`. See docs/sim.md.
"""

from __future__ import annotations

import gymnasium

from lang2sym.sim.env import TrustNavEnv
from lang2sym.sim.profiles import PROFILES, Profile, get_profile
from lang2sym.sim.rewards import RewardConfig
from lang2sym.sim.spaces import Move, decode_action, encode_action
from lang2sym.sim.world import WorldConfig

ENV_ID = "lang2sym/TrustNav-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="lang2sym.sim.env:TrustNavEnv")

__all__ = [
    "ENV_ID",
    "PROFILES",
    "Move",
    "Profile",
    "RewardConfig",
    "TrustNavEnv",
    "WorldConfig",
    "decode_action",
    "encode_action",
    "get_profile",
]
