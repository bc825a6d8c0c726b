"""Which env options and decodings help the learned TrustNav policy: a short A/B run after sim_results.py.

    python benchmarks/sim_variants.py [--variants main calibrated ...] [--timesteps 50000] [--seeds 0 1]
                                      [--episodes 200] [--jobs 2] [--profiles office mall misleading]
                                      [--modes paper gated] [--runs-dir .sim_variants]

Each variant trains PPO (default PPOSettings unless the variant says otherwise) on every profile x mode x
seed with the symbolizer in the loop, then evaluates each model, gullible, skeptical, random and the best
fixed threshold (tuned on episodes 900000 + i) on seed s's episodes (100000 (s + 1) + i, as sim_results.py),
so all variants meet the same episodes. A variant's ``cues`` sets Profile.cues, which changes the baselines
too: they are evaluated once per cue model. Prints one table of success rates (mean ± sd over the seeds).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

import sim_results as base

#: name -> (cue model, extra env options, PPOSettings overrides, decodings to evaluate). Measured on the
#: branch sim2 and dropped since (docs/results.md): extra observation values, a factored action space and
#: an entropy schedule; a variant for them needs the env option or PPOSetting back first.
VARIANTS: dict[str, tuple[str, dict, dict, tuple[str, ...]]] = {
    "main": ("linear", {}, {}, ("argmax", "outcome")),
    "calibrated": ("calibrated", {}, {}, ("argmax", "outcome")),
}
BASELINES = ("random", "gullible", "skeptical")


def use_cues(cues: str) -> None:
    """Set every named profile's cue model in this process (the env looks profiles up by name)."""
    from lang2sym.sim import profiles

    for name, profile in list(profiles.PROFILES.items()):
        profiles.PROFILES[name] = replace(profile, cues=cues)


def train_task(task: tuple) -> dict:
    out, variant, profile, mode, seed, timesteps = task
    from lang2sym.sim.train import PPOSettings, env_config, train

    cues, options, ppo, _ = VARIANTS[variant]
    use_cues(cues)
    return train(
        out, env_config(profile, mode, **options), timesteps, seed, PPOSettings(**ppo), progress=False
    )


def baseline_task(task: tuple) -> tuple:
    """Baselines and the tuned best threshold for one (cue model, profile, mode) on every seed's episodes."""
    cues, profile, mode, seeds, episodes = task
    from lang2sym.sim.evaluate import evaluate
    from lang2sym.sim.policies import make_policy
    from lang2sym.sim.train import build_env, env_config

    use_cues(cues)
    env = build_env(env_config(profile, mode))
    rates = {
        t: evaluate(env, make_policy(f"threshold:{t}", 0), episodes, base.TUNING_SEED)["success_rate"]
        for t in base.THRESHOLDS
    }
    best = max(base.THRESHOLDS, key=lambda t: (rates[t], -t))
    out = {}
    for seed in seeds:
        policies = {name: make_policy(name, seed) for name in BASELINES}
        policies["best threshold"] = make_policy(f"threshold:{best}", seed)
        for name, policy in policies.items():
            out[name, seed] = evaluate(env, policy, episodes, base.eval_episodes(seed))["success_rate"]
    return (cues, profile, mode), best, out


def learned_task(task: tuple) -> tuple:
    run_dir, variant, profile, mode, seed, episodes = task
    from lang2sym.sim.evaluate import evaluate
    from lang2sym.sim.policies import LearnedPolicy
    from lang2sym.sim.runs import load_model
    from lang2sym.sim.train import build_env

    cues, _, _, decodes = VARIANTS[variant]
    use_cues(cues)
    config = json.loads((Path(run_dir) / "config.json").read_text())
    env, model = build_env(config["env"]), load_model(run_dir)
    out = {}
    for decode in decodes:
        report = evaluate(env, LearnedPolicy(model, decode=decode), episodes, base.eval_episodes(seed))
        out[decode] = (report["success_rate"], report["mean_tau_r"])
    return (variant, profile, mode, seed), out, config["train_seconds"]


def cell(values: list[float]) -> str:
    mean, sd = base.mean_sd(values)
    return f"{100 * mean:.1f} ± {100 * sd:.1f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--profiles", nargs="+", default=list(base.PROFILES))
    parser.add_argument("--modes", nargs="+", default=list(base.MODES))
    parser.add_argument("--timesteps", type=int, default=50_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--runs-dir", type=Path, default=Path(".sim_variants"))
    parser.add_argument("--reuse", action="store_true", help="keep finished runs in --runs-dir")
    args = parser.parse_args()
    start = time.perf_counter()
    combos = [
        (v, p, m, s) for v in args.variants for p in args.profiles for m in args.modes for s in args.seeds
    ]
    dirs = {c: args.runs_dir / f"{c[0]}-{c[1]}-{c[2]}-s{c[3]}" for c in combos}
    tasks = [
        (str(dirs[c]), *c, args.timesteps)
        for c in combos
        if not (args.reuse and (dirs[c] / "config.json").is_file())
    ]
    cue_models = sorted({VARIANTS[v][0] for v in args.variants})
    base_tasks = [
        (c, p, m, args.seeds, args.episodes) for c in cue_models for p in args.profiles for m in args.modes
    ]
    pool = ProcessPoolExecutor(args.jobs, mp_context=multiprocessing.get_context("spawn"))
    with pool:
        trained = pool.map(train_task, tasks)
        baselines = {key: (best, out) for key, best, out in pool.map(baseline_task, base_tasks)}
        for config in trained:
            print(f"trained {config['profile']} {config['mode']} seed {config['seed']}", flush=True)
        learned = list(pool.map(learned_task, [(str(dirs[c]), *c, args.episodes) for c in combos]))
    results = {key: out for key, out, _ in learned}
    seconds = [s for _, _, s in learned]
    print(f"\n{args.timesteps} steps, seeds {args.seeds}, {args.episodes} episodes per policy and seed")
    print(f"training {statistics.fmean(seconds):.0f} s per run ({args.jobs} in parallel)")
    print("| profile | mode | policy | cues | success % | mean tau_r |\n|---|---|---|---|---|---|")
    for p in args.profiles:
        for m in args.modes:
            for c in cue_models:
                best, out = baselines[c, p, m]
                for name in (*BASELINES, "best threshold"):
                    label = f"{name} ({best})" if name == "best threshold" else name
                    print(f"| {p} | {m} | {label} | {c} | {cell([out[name, s] for s in args.seeds])} | |")
            for v in args.variants:
                for decode in VARIANTS[v][3]:
                    rows = [results[v, p, m, s][decode] for s in args.seeds]
                    taus = [r[1] for r in rows if r[1] is not None]
                    tau = f"{statistics.fmean(taus):.2f}" if taus else "-"
                    print(
                        f"| {p} | {m} | learned {v} ({decode}) | {VARIANTS[v][0]} | "
                        f"{cell([r[0] for r in rows])} | {tau} |"
                    )
    per_seed = {"|".join(map(str, k)): v for k, v in results.items()}
    base_json = {
        "|".join(k): {"best": b, **{f"{n}|{s}": r for (n, s), r in o.items()}}
        for k, (b, o) in baselines.items()
    }
    (args.runs_dir / "variants.json").write_text(
        json.dumps({"learned": per_seed, "baselines": base_json}, indent=1)
    )
    print(f"done in {(time.perf_counter() - start) / 60:.1f} min", flush=True)


if __name__ == "__main__":
    main()
