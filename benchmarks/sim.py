"""TrustNav speed: env steps/s with true symbols and the symbolizer in the loop; PPO training steps/s.

    python benchmarks/sim.py [--steps 100000] [--runs 3] [--ppo-steps 20000] [--skip-ppo]

Env rates are the best of --runs passes of a uniformly random policy on the raw env (no gymnasium wrappers),
one process, one core; the same loop on gymnasium's CartPole-v1 in this process is the baseline of the ratio.
With the symbolizer in the loop the rate depends on how many utterances are new: four segments of new
episodes from an empty utterance cache show it filling, "replayed" runs the first segment again (every
utterance a hit) and "no cache" realizes and symbolizes every utterance. PPO rates are model.learn wall
time (default PPOSettings, with the number of envs and torch threads varied). Other processes on the
machine slow every figure: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import os
import random
import tempfile
import time

from machine import machine


def load() -> str:
    try:
        return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "load average unknown"


def step_rate(env, steps: int, seed: int) -> float:
    """Steps/s of a uniformly random policy; episode k is reset with seed + k."""
    rng = random.Random(seed)
    n_actions = env.action_space.n
    env.reset(seed=seed)
    episode, start = 0, time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.randrange(n_actions))
        if terminated or truncated:
            episode += 1
            env.reset(seed=seed + episode)
    return steps / (time.perf_counter() - start)


def best(rates) -> float:
    return max(rates)


def env_rates(steps: int, runs: int) -> None:
    import gymnasium as gym

    from lang2sym.sim import TrustNavEnv
    from lang2sym.sim.bystanders import Hearing, cache_size, clear_cache

    cartpole = best(step_rate(gym.make("CartPole-v1").unwrapped, steps, 0) for _ in range(runs))
    print(f"CartPole-v1 (the baseline of the ratios): {cartpole:,.0f} steps/s")
    print("profile     hearing                        steps/s  / CartPole  / true   new utterances")

    def row(profile: str, label: str, rate: float, true: float | None, new: int | None = None) -> None:
        slower = f"{true / rate:>6.2f}x" if true else " " * 7
        utterances = f"{new:>10,}" if new is not None else ""
        print(f"{profile:<11} {label:<28} {rate:>9,.0f}  {rate / cartpole:>9.3f}  {slower}  {utterances}")

    for profile in ("office", "mall", "misleading"):
        true_env, env = TrustNavEnv(profile, hearing="true"), TrustNavEnv(profile, hearing="symbolizer")
        step_rate(TrustNavEnv(profile, hearing="symbolizer"), 200, 10**9)  # builds the spaCy pipeline
        clear_cache()
        segments = []
        for segment in range(4):  # new episodes all along: the cache fills as states recur
            before = cache_size()
            segments.append((step_rate(env, steps, segment * 10**6), cache_size() - before))
        # true symbols and replayed episodes (cache hits) alternate, so that load from other processes
        # hits both alike; the best pass of each counts
        true_rates, replay_rates = [], []
        for _ in range(runs):
            true_rates.append(step_rate(true_env, steps, 0))
            replay_rates.append(step_rate(env, steps, 0))
        true = best(true_rates)
        row(profile, "true symbols", true, None)
        for segment, (rate, new) in enumerate(segments):
            row(
                "",
                f"symbolizer, steps {segment * steps // 1000}k-{(segment + 1) * steps // 1000}k",
                rate,
                true,
                new,
            )
        row("", "symbolizer, replayed (hits)", best(replay_rates), true, 0)
        env.hearing = Hearing(env.profile, "symbolizer", cache=False)
        row("", "symbolizer, no cache", step_rate(env, max(steps // 10, 1000), 0), true)
    wrapped = best(step_rate(gym.make("lang2sym/TrustNav-v0", hearing="true"), steps, 0) for _ in range(runs))
    raw = best(step_rate(TrustNavEnv("office", hearing="true"), steps, 0) for _ in range(runs))
    print(f"office through gym.make's wrappers: {wrapped:,.0f} steps/s ({wrapped / raw:.2f} of the raw env)")


def ppo_rates(steps: int) -> None:
    from dataclasses import replace

    from lang2sym.sim.train import PPOSettings, env_config, train

    print(f"\nPPO (stable-baselines3 MlpPolicy, CPU), {steps:,} steps, profile office")
    print("hearing      n_envs  torch threads  steps/s   / 1 env, 1 thread")
    base = None
    for hearing, n_envs, threads in (
        ("true", 1, 1),
        ("true", 1, 2),
        ("true", 8, 1),
        ("true", 8, 2),
        ("symbolizer", 8, 1),
    ):
        settings = replace(PPOSettings(), n_envs=n_envs, torch_threads=threads)
        with tempfile.TemporaryDirectory() as out:
            config = train(
                out, env_config("office", hearing=hearing), steps, seed=0, settings=settings, progress=False
            )
        rate = config["steps_per_second"]
        base = base or rate
        print(f"{hearing:<12} {n_envs:>6}  {threads:>13}  {rate:>7,.0f}   {rate / base:>6.2f}")


def default_training(timesteps: int) -> None:
    from lang2sym.sim.train import env_config, train

    print(f"\nDefault training (lang2sym sim train: 8 envs, 1 thread, the symbolizer), {timesteps:,} steps")
    for profile in ("office", "misleading"):
        with tempfile.TemporaryDirectory() as out:
            config = train(out, env_config(profile), timesteps, seed=0, progress=False)
        print(
            f"{profile:<11} {config['train_seconds']:>6.1f} s  ({config['steps_per_second']:,.0f} steps/s, "
            f"{config['utterances_symbolized']:,} utterances symbolized)"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100_000, help="env steps per measurement")
    parser.add_argument("--runs", type=int, default=3, help="passes per env measurement (best is kept)")
    parser.add_argument("--ppo-steps", type=int, default=20_000, help="PPO steps per training measurement")
    parser.add_argument("--train-steps", type=int, default=50_000, help="steps of the default training runs")
    parser.add_argument("--skip-ppo", action="store_true", help="only measure the env")
    args = parser.parse_args()
    print(f"machine: {machine()}; {load()}")
    env_rates(args.steps, args.runs)
    if not args.skip_ppo:
        ppo_rates(args.ppo_steps)
        default_training(args.train_steps)
    print(f"\n{load()}")


if __name__ == "__main__":
    main()
