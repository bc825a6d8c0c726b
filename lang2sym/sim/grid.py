"""The results grid as tasks: train one variant on one profile and seed, or evaluate one policy on one set of
episodes. ``run_tasks`` runs a list of them serially or on a Dask cluster (benchmarks/sim_results.py); both
give the same results, because every task seeds everything it draws from (tested on a tiny grid).

:func:`evaluate_one` is also what ``lang2sym sim evaluate`` and ``sim ablate`` call, so a figure of
docs/results.md and its recorded command run the same code on the same episodes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

#: Floor plans no profile trains on, one per profile, for the held-out-floor-plan result.
HELDOUT_PLANS = {"office": "research_lab", "mall": "museum", "misleading": "hospital_ward"}
#: tau_h of a run trained without it (the issue's "tau_h held at 0.5").
NO_TAU_H = "constant:0.5"


@dataclass(frozen=True)
class Variant:
    """One way to train: the mode, the reward scheme, memory features, and tau_h held constant or not."""

    name: str
    mode: str
    scheme: str
    memory: bool = False
    tau_h_ablation: str | None = None
    about: str = ""


VARIANTS = {
    v.name: v
    for v in (
        Variant(
            "paper", "paper", "paper", about="the paper's setup: mode paper, paper reward (reproduction)"
        ),
        Variant(
            "gated-paper-reward", "gated", "paper", about="mode gated with the paper reward (last turn's)"
        ),
        Variant("gated", "gated", "calibrated", about="mode gated, calibrated trust reward"),
        Variant(
            "gated-memory", "gated", "calibrated", True, about="gated, calibrated reward, memory features"
        ),
        Variant(
            "gated-memory-no-tau_h",
            "gated",
            "calibrated",
            True,
            NO_TAU_H,
            about="the same, tau_h held at 0.5",
        ),
        Variant(
            "gated-no-tau_h",
            "gated",
            "calibrated",
            False,
            NO_TAU_H,
            about="gated, calibrated, tau_h held at 0.5",
        ),
    )
}


def variant_config(profile: str, variant: str, hearing: str = "symbolizer") -> dict[str, Any]:
    """The env config (``train.env_config``) a variant trains on."""
    from dataclasses import replace

    from lang2sym.sim.rewards import RewardConfig
    from lang2sym.sim.train import env_config

    v = VARIANTS[variant]
    reward = replace(RewardConfig(), scheme=v.scheme)
    options: dict[str, Any] = {"memory": v.memory}
    if v.tau_h_ablation:
        options["tau_h_ablation"] = v.tau_h_ablation
    return env_config(profile, v.mode, hearing, reward=reward, **options)


def run_name(profile: str, variant: str, seed: int) -> str:
    return f"{profile}-{variant}-s{seed}"


def train_task(task: dict[str, Any]) -> dict[str, Any]:
    """Train ``task["variant"]`` on ``task["profile"]`` with ``task["seed"]`` for ``task["timesteps"]``
    steps into ``task["out"]``; returns the run's config."""
    from lang2sym.sim.train import PPOSettings, train

    settings = PPOSettings(**task.get("ppo", {}))
    config = variant_config(task["profile"], task["variant"])
    return train(
        task["out"], config, task["timesteps"], task["seed"], settings, progress=False, random_log=False
    )


def evaluation_env(
    policy: str,
    profile: str | None = None,
    mode: str | None = None,
    hearing: str | None = None,
    split: str = "heldout",
    floorplan: str | None = None,
    ablation: str | None = None,
    render_mode: str | None = None,
):
    """(env, env config, the run's model or None) for ``policy`` (a run directory or a baseline name):
    a run's own env unless overridden; a baseline's is ``env_config(profile, mode, hearing)``."""
    from lang2sym.sim.policies import BASELINES
    from lang2sym.sim.runs import load_model, read_config
    from lang2sym.sim.train import build_env, env_config

    overrides: dict[str, Any] = {"split": split}
    baseline = policy in BASELINES or policy.startswith("threshold:")  # a baseline name wins over a folder
    model = None
    if not baseline and Path(policy).is_dir():
        config, model = read_config(policy), load_model(policy)
        env_cfg = dict(config["env"])
        for key, value in (("profile", profile), ("mode", mode), ("hearing", hearing)):
            if value is not None:
                env_cfg[key] = value
    elif baseline:
        env_cfg = env_config(profile or "office", mode or "gated", hearing or "symbolizer")
    else:
        raise ValueError(
            f"unknown policy {policy!r}: neither a run directory nor a baseline "
            f"({', '.join(BASELINES)}, threshold:T)"
        )
    if floorplan is not None:
        overrides["floorplan"] = floorplan
    if ablation is not None:
        overrides["tau_h_ablation"] = ablation
    env_cfg.update(overrides)
    if model is None:
        return build_env(env_cfg, render_mode=render_mode), env_cfg, model
    try:
        return build_env(env_cfg, render_mode=render_mode), env_cfg, model
    except (TypeError, ValueError, KeyError) as exc:  # a config.json of the wrong shape or types
        raise ValueError(f"{policy}: config.json is not a run's: {exc}") from exc


def evaluate_one(
    policy: str,
    episodes: int,
    seed: int = 0,
    policy_seed: int = 0,
    decode: str = "outcome",
    **where: Any,
) -> dict[str, Any]:
    """``evaluate`` of one policy (run directory or baseline) on episodes ``seed`` .. ``seed + episodes - 1``
    of the env ``evaluation_env(policy, **where)`` describes; ``policy_seed`` seeds a baseline's own random
    choices. The report has ``per_episode`` (for pooling) and ``env`` (the config evaluated)."""
    from lang2sym.sim.evaluate import evaluate
    from lang2sym.sim.policies import LearnedPolicy, make_policy

    env, env_cfg, model = evaluation_env(policy, **where)
    agent = LearnedPolicy(model, decode=decode) if model is not None else make_policy(policy, policy_seed)
    report = evaluate(env, agent, episodes, seed, per_episode=True)
    report["env"] = env_cfg
    report["policy"] = agent.name
    return report


def replay_frames(
    policy: str, episode: int, seed: int = 0, policy_seed: int = 0, decode: str = "outcome", **where: Any
) -> list:
    """The rgb_array frames of episode ``episode`` of ``evaluate_one(policy, ..., seed=seed, **where)``, one
    per event plus the start: the same episode ``sim evaluate`` runs there (env seed ``seed + episode``; a
    baseline first plays the episodes before it, so its own random stream is where evaluate's is)."""
    from lang2sym.sim.evaluate import run_episode
    from lang2sym.sim.policies import LearnedPolicy, make_policy

    env, _, model = evaluation_env(policy, render_mode="rgb_array", **where)
    if model is not None:
        agent = LearnedPolicy(model, decode=decode)
    else:
        agent = make_policy(policy, policy_seed)
        for k in range(episode):
            run_episode(env, agent, seed + k)
    obs, _ = env.reset(seed=seed + episode)
    frames = [env.render()]
    while True:
        obs, _, terminated, truncated, _ = env.step(agent.act(obs, env))
        frames.append(env.render())
        if terminated or truncated:
            return frames


def evaluate_task(task: dict[str, Any]) -> dict[str, Any]:
    """:func:`evaluate_one` with the keyword arguments in ``task``; keeps only what pooling needs."""
    report = evaluate_one(**task)
    report["per_episode"] = [
        {
            k: s[k]
            for k in (
                "success",
                "reward",
                "extra_gateways",
                "interactions",
                "guided_decisions",
                "mean_tau_r",
                "mean_tau_h",
                "decisions",
            )
        }
        for s in report["per_episode"]
    ]
    return report


def run_tasks(fn, tasks: list[dict[str, Any]], client=None, report=None) -> list[Any]:
    """``[fn(t) for t in tasks]``, serially without a client, else as Dask tasks on ``client``; in the
    order of ``tasks`` either way. ``report`` is called with each result as it finishes."""
    if client is None:
        results = []
        for task in tasks:
            results.append(fn(task))
            if report:
                report(results[-1])
        return results
    from dask.distributed import as_completed

    futures = client.map(fn, tasks, pure=False)
    if report:
        for future in as_completed(futures):
            report(future.result())
    return client.gather(futures)
