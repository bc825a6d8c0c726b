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
#: One registered id per profile, e.g. "lang2sym/TrustNav-misleading-v0".
PROFILE_IDS = {name: f"lang2sym/TrustNav-{name}-v0" for name in PROFILES}
#: The env truncates after max_events = 15 events (one step each); the ids add gymnasium's TimeLimit too.
MAX_EPISODE_STEPS = 15

for _id, _kwargs in ((ENV_ID, {}), *((i, {"profile": p}) for p, i in PROFILE_IDS.items())):
    if _id not in gymnasium.registry:
        gymnasium.register(
            id=_id,
            entry_point="lang2sym.sim.env:TrustNavEnv",
            max_episode_steps=MAX_EPISODE_STEPS,
            kwargs=_kwargs,
        )

__all__ = [
    "ENV_ID",
    "MAX_EPISODE_STEPS",
    "PROFILES",
    "PROFILE_IDS",
    "Move",
    "Profile",
    "RewardConfig",
    "TrustNavEnv",
    "WorldConfig",
    "decode_action",
    "encode_action",
    "get_profile",
]
