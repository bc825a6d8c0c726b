"""PPO training on TrustNav (stable-baselines3), saved as a run directory (:mod:`lang2sym.sim.runs`).

The defaults (:class:`PPOSettings`) are tuned for speed on a 2-core CPU: 8 environments in one process
(``DummyVecEnv``), rollouts of 256 steps per env, minibatches of 256, learning rate 1e-3 and one torch thread
(more threads are slower for this small MLP: see benchmarks/sim.py); gamma 0.95 and an entropy bonus of
0.02 because with SB3's 0.99 and 0 the policy often stopped asking early and never recovered in 50k steps.
"""

from __future__ import annotations

import io
import platform
import time
import warnings
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from lang2sym.sim.bystanders import cache_size
from lang2sym.sim.callbacks import TrustLogCallback, log_row
from lang2sym.sim.env import TrustNavEnv
from lang2sym.sim.policies import RandomPolicy
from lang2sym.sim.profiles import get_profile
from lang2sym.sim.rewards import RewardConfig
from lang2sym.sim.runs import (
    CONFIG,
    MODEL,
    RANDOM_LOG,
    TRAINING_LOG,
    new_run,
    write_bytes,
    write_json,
    write_log,
)
from lang2sym.sim.world import WorldConfig


@dataclass(frozen=True)
class PPOSettings:
    """PPO hyperparameters and the process set-up of a training run."""

    n_envs: int = 8
    n_steps: int = 256  # per env and rollout: a rollout is n_envs * n_steps steps
    batch_size: int = 256
    learning_rate: float = 1e-3
    n_epochs: int = 10
    gamma: float = 0.95  # episodes are at most 15 events: a short horizon
    ent_coef: float = 0.02  # keeps asking and following explored early on (see docs/sim.md)
    torch_threads: int = 1

    def __post_init__(self) -> None:
        for name in ("n_envs", "n_steps", "batch_size", "n_epochs", "torch_threads"):
            if getattr(self, name) < 1:
                raise ValueError(f"PPOSettings.{name} must be >= 1, got {getattr(self, name)}")


def default_reward(mode: str) -> RewardConfig:
    """The reward of a mode: mode paper reproduces the paper's setup with its reward (scheme "paper", which
    pays for following wrong guidance); mode gated, the default, pays for trust that was right."""
    return RewardConfig.paper() if mode == "paper" else RewardConfig()


def env_config(
    profile: str = "office",
    mode: str = "gated",
    hearing: str = "symbolizer",
    reward: RewardConfig | None = None,
    world: WorldConfig | None = None,
    **options: Any,
) -> dict[str, Any]:
    """The JSON form of TrustNavEnv's arguments (what a run directory's config stores). The reward defaults
    to :func:`default_reward` of the mode and the split to "train" (evaluation takes "heldout")."""
    get_profile(profile)
    return {
        "profile": profile,
        "mode": mode,
        "hearing": hearing,
        "reward": asdict(reward or default_reward(mode)),
        "world": asdict(world or WorldConfig()),
        "split": "train",
        **options,
    }


def build_env(config: dict[str, Any], **overrides: Any) -> TrustNavEnv:
    """A TrustNavEnv from :func:`env_config` output (``overrides`` replace its keys)."""
    kwargs = {**config, **overrides}
    kwargs["reward"] = RewardConfig(**kwargs.get("reward", {}))
    world = dict(kwargs.get("world", {}))
    if "bystander_speed" in world:
        world["bystander_speed"] = tuple(world["bystander_speed"])
    kwargs["world"] = WorldConfig(**world)
    if "hops" in kwargs:
        kwargs["hops"] = tuple(kwargs["hops"])
    return TrustNavEnv(**kwargs)


#: Seeds go to numpy's legacy seeding (below 2**32) with the env index added: 0..MAX_SEED is safe.
MAX_SEED = 2**31 - 1


def check_seed(seed: int) -> int:
    """``seed`` if it is an int in 0..MAX_SEED; else a ValueError saying so."""
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        raise ValueError(f"the seed must be an integer from 0 to {MAX_SEED}, got {seed!r}")
    return seed


def train(
    out: str | Path,
    env: dict[str, Any],
    timesteps: int = 150_000,
    seed: int = 0,
    settings: PPOSettings | None = None,
    progress: bool = True,
    overwrite: bool = False,
    random_log: bool = True,
) -> dict[str, Any]:
    """Train PPO for ``timesteps`` steps on the env described by ``env`` (see :func:`env_config`); save the
    model, config and training log in ``out``, plus (``random_log``) a random-exploration log over as many
    steps. Returns the saved config. The run is written as a unit (:func:`lang2sym.sim.runs.new_run`): a
    folder ``out`` that already holds files is a RunError unless ``overwrite``; a failed or interrupted run
    leaves it as it was."""
    if timesteps < 1:
        raise ValueError(f"timesteps must be >= 1, got {timesteps}")
    check_seed(seed)
    build_env(env).close()  # fail fast on bad arguments, before a folder is made
    with new_run(out, overwrite) as folder:
        return _train_into(folder, env, timesteps, seed, settings or PPOSettings(), progress, random_log)


def _train_into(
    out: Path,
    env: dict[str, Any],
    timesteps: int,
    seed: int,
    settings: PPOSettings,
    progress: bool,
    random_log: bool = True,
) -> dict[str, Any]:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    torch.set_num_threads(settings.torch_threads)
    venv = make_vec_env(lambda: build_env(env), n_envs=settings.n_envs, seed=seed)
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=settings.n_steps,
        batch_size=settings.batch_size,
        learning_rate=settings.learning_rate,
        n_epochs=settings.n_epochs,
        gamma=settings.gamma,
        ent_coef=settings.ent_coef,
        seed=seed,
        device="cpu",
        verbose=0,
    )
    callback = TrustLogCallback(out / TRAINING_LOG)
    start, cached = time.perf_counter(), cache_size()
    with warnings.catch_warnings():  # SB3's progress bar is tqdm.rich, which warns that it is experimental
        warnings.filterwarnings("ignore", message="rich is experimental")
        model.learn(total_timesteps=timesteps, callback=callback, progress_bar=progress)
    seconds = time.perf_counter() - start
    buffer = io.BytesIO()
    model.save(buffer)
    write_bytes(out / MODEL, buffer.getvalue())
    if random_log:  # the plots' baseline; as many env steps again, so the results grid skips it
        write_log(out / RANDOM_LOG, random_exploration(env, model.num_timesteps, seed))
    config = {
        "profile": env["profile"],
        "mode": env["mode"],
        "hearing": env["hearing"],
        "env": env,
        "ppo": asdict(settings),
        "seed": seed,
        "timesteps": model.num_timesteps,
        "train_seconds": round(seconds, 2),
        "steps_per_second": round(model.num_timesteps / seconds, 1),
        "utterances_symbolized": cache_size() - cached,
        "episodes": len(callback.rows),
        "machine": f"{platform.machine()} {platform.processor() or ''}".strip(),
        "python": platform.python_version(),
    }
    write_json(out / CONFIG, config)
    return config


def random_exploration(env: dict[str, Any], timesteps: int, seed: int) -> list[dict[str, Any]]:
    """Log rows of a uniformly random policy over ``timesteps`` steps (the paper's explorative baseline)."""
    sim, policy = build_env(env), RandomPolicy(seed)
    rows: list[dict[str, Any]] = []
    steps, episode = 0, 0
    while steps < timesteps:
        obs, _ = sim.reset(seed=seed + 1_000_000 + episode)
        while True:
            obs, _, terminated, truncated, info = sim.step(policy.act(obs, sim))
            steps += 1
            if terminated or truncated:
                rows.append(log_row(steps, episode, info["summary"]))
                episode += 1
                break
    return rows
