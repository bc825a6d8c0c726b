"""Run a policy for N episodes and report success, extra gateways, interactions, reward and trust.

Episode i is ``env.reset(seed=seed + i)``, so every policy meets the same start, target and bystanders in
episode i (the robot's own choices then change what happens). ``evaluate`` returns the report keys
:data:`METRICS`, a 95% Wilson interval of the success rate (``success_interval``) and the trust metrics
(``trust``, :func:`lang2sym.sim.stats.trust_metrics`); the per-episode summaries, each with its gateway
decisions, are in ``report["per_episode"]`` when asked for.
"""

from __future__ import annotations

import statistics
from typing import Any

from lang2sym.sim.env import TrustNavEnv
from lang2sym.sim.policies import Policy
from lang2sym.sim.stats import bootstrap_mean, trust_metrics, wilson

#: Report keys, in order (the CLI's JSON keys).
METRICS = ("success_rate", "extra_gateways", "interactions", "reward", "mean_tau_r", "mean_tau_h", "episodes")


def run_episode(env: TrustNavEnv, policy: Policy, seed: int) -> dict[str, Any]:
    """One episode; its summary (``TrustNavEnv.summary``) with its gateway decisions (``"decisions"``)."""
    obs, _ = env.reset(seed=seed)
    decisions = []
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs, env))
        if "decision" in info:
            graded = getattr(policy, "follow_probability", None)  # a learned policy's P(execute S[t])
            decisions.append(info["decision"] if graded is None else {**info["decision"], "p_follow": graded})
        if terminated or truncated:
            return {**info["summary"], "decisions": decisions}


def evaluate(
    env: TrustNavEnv, policy: Policy, episodes: int, seed: int = 0, per_episode: bool = False
) -> dict:
    """Mean success rate, extra gateways (over successful episodes), interactions and return; mean tau_r and
    tau_h over the gateway decisions where the robot had guidance (None when it never had any)."""
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    summaries = [run_episode(env, policy, seed + i) for i in range(episodes)]
    report = summarize(summaries)
    if per_episode:
        report["per_episode"] = summaries
    return report


def summarize(summaries: list[dict[str, Any]]) -> dict[str, Any]:
    """The report of a list of episode summaries."""
    extra = [s["extra_gateways"] for s in summaries if s["success"]]
    guided = sum(s["guided_decisions"] for s in summaries)

    def weighted(key: str) -> float | None:
        if not guided:
            return None
        return sum(s[key] * s["guided_decisions"] for s in summaries if s["guided_decisions"]) / guided

    successes = sum(s["success"] for s in summaries)
    return {
        "success_rate": successes / len(summaries),
        "extra_gateways": statistics.fmean(extra) if extra else None,
        "interactions": statistics.fmean(s["interactions"] for s in summaries),
        "reward": statistics.fmean(s["reward"] for s in summaries),
        "mean_tau_r": weighted("mean_tau_r"),
        "mean_tau_h": weighted("mean_tau_h"),
        "episodes": len(summaries),
        "success_interval": wilson(successes, len(summaries)),
        "trust": trust_metrics([d for s in summaries for d in s.get("decisions", ())]),
    }


def pooled(reports: list[dict[str, Any]]) -> dict[str, Any]:
    """One report for several training seeds evaluated on the same episodes (each report made with
    ``per_episode=True``): the means over every episode of every seed, the trust metrics over every
    decision, and ``success_interval`` from the bootstrap over seeds and episodes
    (:func:`lang2sym.sim.stats.bootstrap_mean`). One report gives its own figures back with the Wilson
    interval."""
    if len(reports) == 1:
        return reports[0]
    episodes = {r["episodes"] for r in reports}
    if len(episodes) != 1:
        raise ValueError(f"pooled reports must have the same episodes, got {sorted(episodes)}")
    summaries = [s for r in reports for s in r["per_episode"]]
    report = summarize(summaries)
    report["success_interval"] = bootstrap_mean(
        [[float(s["success"]) for s in r["per_episode"]] for r in reports]
    )
    report["seeds"] = len(reports)
    report["per_episode"] = summaries
    return report
