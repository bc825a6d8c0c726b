"""The TrustNav results: train PPO per profile, mode and seed, evaluate it against the baselines, write
docs/results.md and its plots.

    python benchmarks/sim_results.py [--timesteps 150000] [--seeds 0 1 2] [--episodes 300] [--jobs 2]
                                     [--runs-dir .sim_runs] [--reuse] [--docs docs]

Runs (each a `lang2sym sim train` run directory under --runs-dir):
- every profile x mode (paper, gated) x seed, the symbolizer in the loop, default RewardConfig;
- every profile x seed in mode paper without the trust term (w_o = 0), for where tau_r converges;
- misleading x mode x seed with true symbols and tau_h (ablation: what hearing through the symbolizer costs).

Evaluation: seed s's episodes are env seeds 100000 (s + 1) + i, the same for every policy. The best fixed
threshold is chosen per profile, mode and hearing on separate tuning episodes (env seeds 900000 + i), then
evaluated like the others. Figures are the mean and standard deviation over the seeds. A block between the
markers <!-- discussion --> and <!-- /discussion --> in an existing results.md is kept (hand-written notes).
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

PROFILES = ("office", "mall", "misleading")
MODES = ("paper", "gated")
POLICIES = ("random", "gullible", "skeptical", "best threshold", "learned", "oracle")
THRESHOLDS = tuple(k / 10 for k in range(10))
TUNING_SEED = 900_000
KEEP_START, KEEP_END = "<!-- discussion -->", "<!-- /discussion -->"


def run_name(profile: str, mode: str, hearing: str, trust: bool, seed: int) -> str:
    return f"{profile}-{mode}-{hearing}-{'trust' if trust else 'notrust'}-s{seed}"


def env_cfg(profile: str, mode: str, hearing: str, trust: bool = True) -> dict:
    from lang2sym.sim.rewards import RewardConfig
    from lang2sym.sim.train import env_config

    reward = RewardConfig() if trust else replace(RewardConfig(), w_o=0.0)
    return env_config(profile, mode, hearing, reward=reward)


def train_task(task: tuple) -> dict:
    out, profile, mode, hearing, trust, seed, timesteps = task
    from lang2sym.sim.train import train

    return train(out, env_cfg(profile, mode, hearing, trust), timesteps, seed, progress=False)


def eval_episodes(seed: int) -> int:
    return 100_000 * (seed + 1)


def tune_task(task: tuple) -> tuple:
    """The best fixed threshold of one (profile, mode, hearing) on the tuning episodes."""
    profile, mode, hearing, episodes = task
    from lang2sym.sim.evaluate import evaluate
    from lang2sym.sim.policies import make_policy
    from lang2sym.sim.train import build_env

    env = build_env(env_cfg(profile, mode, hearing))
    rates = {
        t: evaluate(env, make_policy(f"threshold:{t}", 0), episodes, TUNING_SEED)["success_rate"]
        for t in THRESHOLDS
    }
    best = max(THRESHOLDS, key=lambda t: (rates[t], -t))
    return (profile, mode, hearing), best, rates


def eval_task(task: tuple) -> tuple:
    """Every policy on seed ``seed``'s evaluation episodes."""
    profile, mode, hearing, seed, episodes, threshold, run_dirs = task
    from lang2sym.sim.evaluate import evaluate
    from lang2sym.sim.policies import LearnedPolicy, make_policy
    from lang2sym.sim.runs import load_model
    from lang2sym.sim.train import build_env

    env = build_env(env_cfg(profile, mode, hearing))
    policies = {name: make_policy(name, seed) for name in ("random", "gullible", "skeptical", "oracle")}
    policies["best threshold"] = make_policy(f"threshold:{threshold}", seed)
    for label, run_dir in run_dirs.items():
        policies[label] = LearnedPolicy(load_model(run_dir))
    return (profile, mode, hearing, seed), {
        name: evaluate(env, policy, episodes, eval_episodes(seed)) for name, policy in policies.items()
    }


def mean_sd(values: list) -> tuple[float | None, float | None]:
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def fmt(values: list, scale: float = 1.0, digits: int = 1) -> str:
    mean, sd = mean_sd(values)
    if mean is None:
        return "-"
    return f"{mean * scale:.{digits}f} ± {sd * scale:.{digits}f}"


# -- plots ---------------------------------------------------------------------------------------------------
def save(fig, out: Path) -> None:
    import matplotlib.pyplot as plt

    from lang2sym.io.atomic import save_figure

    fig.tight_layout()
    save_figure(fig, out, dpi=100)
    plt.close(fig)


def curve(run_dir: Path, log: str, key: str, grid, window: int = 200):
    import numpy as np

    from lang2sym.sim.plotting import series
    from lang2sym.sim.runs import read_log

    steps, values = series(read_log(run_dir / log), key, window)
    return np.interp(grid, steps, values) if steps else np.full(len(grid), np.nan)


def plot_training(runs: Path, seeds: list[int], timesteps: int, out: Path) -> None:
    import matplotlib.pyplot as plt
    import numpy as np

    grid = np.linspace(timesteps / 50, timesteps, 50)
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), sharey=True)
    for ax, profile in zip(axes, PROFILES, strict=True):
        for mode, colour in (("paper", "C0"), ("gated", "C2")):
            dirs = [runs / run_name(profile, mode, "symbolizer", True, s) for s in seeds]
            ys = np.array([curve(d, "training_log.csv", "reward", grid) for d in dirs])
            ax.plot(grid, ys.mean(0), color=colour, label=f"learned, {mode}")
            ax.fill_between(grid, ys.min(0), ys.max(0), color=colour, alpha=0.15)
        dirs = [runs / run_name(profile, "paper", "symbolizer", True, s) for s in seeds]
        ys = np.array([curve(d, "random_log.csv", "reward", grid) for d in dirs])
        ax.plot(grid, ys.mean(0), color="grey", label="random exploration")
        ax.set(title=profile, xlabel="training steps")
    axes[0].set_ylabel("episode reward (rolling mean of 200)")
    axes[0].legend()
    save(fig, out)


def plot_tau(runs: Path, seeds: list[int], timesteps: int, tau_h: dict, out: Path) -> None:
    import matplotlib.pyplot as plt
    import numpy as np

    grid = np.linspace(timesteps / 50, timesteps, 50)
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), sharey=True)
    for ax, profile in zip(axes, PROFILES, strict=True):
        for trust, colour, label in (
            (True, "C0", "with r_trust"),
            (False, "C3", "without r_trust (w_o = 0)"),
        ):
            dirs = [runs / run_name(profile, "paper", "symbolizer", trust, s) for s in seeds]
            ys = np.array([curve(d, "training_log.csv", "mean_tau_r", grid) for d in dirs])
            ax.plot(grid, np.nanmean(ys, 0), color=colour, label=f"tau_r, {label}")
            ax.fill_between(grid, np.nanmin(ys, 0), np.nanmax(ys, 0), color=colour, alpha=0.15)
        ax.axhline(tau_h[profile], color="k", linestyle="--", label="mean tau_h heard (gullible)")
        ax.set(title=f"{profile} (mode paper)", xlabel="training steps", ylim=(0, 1))
    axes[0].set_ylabel("mean tau_r over guided decisions")
    axes[0].legend(fontsize=8)
    save(fig, out)


def plot_personalities(results: dict, seeds: list[int], out: Path) -> None:
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(2, 2, figsize=(14, 7))
    x = np.arange(len(PROFILES))
    width = 0.8 / len(POLICIES)
    for row, mode in enumerate(MODES):
        for col, (key, scale, label) in enumerate(
            (("success_rate", 100, "success rate (%)"), ("extra_gateways", 1, "extra gateways (successes)"))
        ):
            ax = axes[row][col]
            for k, policy in enumerate(POLICIES):
                stats = [
                    mean_sd([results[(p, mode, "symbolizer", s)][policy][key] for s in seeds])
                    for p in PROFILES
                ]
                means = [0 if m is None else m * scale for m, _ in stats]
                sds = [0 if d is None else d * scale for _, d in stats]
                ax.bar(
                    x + (k - len(POLICIES) / 2 + 0.5) * width, means, width, yerr=sds, capsize=2, label=policy
                )
            ax.set_xticks(x, PROFILES)
            ax.set(ylabel=label, title=f"mode {mode}")
    axes[0][0].legend(fontsize=8, ncol=2)
    save(fig, out)


# -- the document --------------------------------------------------------------------------------------------
HEADER = (
    "profile",
    "mode",
    "policy",
    "success %",
    "extra gateways",
    "interactions",
    "reward",
    "mean tau_r",
    "mean tau_h",
)
COLUMNS = (
    ("success_rate", 100, 1),
    ("extra_gateways", 1, 2),
    ("interactions", 1, 2),
    ("reward", 1, 2),
    ("mean_tau_r", 1, 2),
    ("mean_tau_h", 1, 2),
)


def table(results: dict, hearing: str, seeds: list[int], profiles=PROFILES) -> list[str]:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    for profile in profiles:
        for mode in MODES:
            for policy in POLICIES:
                rows = [results[(profile, mode, hearing, s)][policy] for s in seeds]
                cells = [fmt([r[key] for r in rows], scale, digits) for key, scale, digits in COLUMNS]
                lines.append("| " + " | ".join([profile, mode, policy, *cells]) + " |")
    return lines


def targets(results: dict, seeds: list[int]) -> list[str]:
    def rate(profile, mode, policy):
        return 100 * statistics.fmean(
            results[(profile, mode, "symbolizer", s)][policy]["success_rate"] for s in seeds
        )

    lines = ["| target | mode | profile | learned | reference | met? |", "|---|---|---|---|---|---|"]
    for mode in MODES:
        for profile in PROFILES:
            best = max(rate(profile, mode, "gullible"), rate(profile, mode, "skeptical"))
            learned = rate(profile, mode, "learned")
            lines.append(
                f"| within 3 points of max(gullible, skeptical) | {mode} | {profile} | {learned:.1f} | "
                f"{best:.1f} | {'yes' if learned >= best - 3 else 'no'} |"
            )
            lines.append(
                f"| clearly better than random (+10 points) | {mode} | {profile} | {learned:.1f} | "
                f"{rate(profile, mode, 'random'):.1f} | "
                f"{'yes' if learned >= rate(profile, mode, 'random') + 10 else 'no'} |"
            )
        for profile, ref, margin in (("misleading", "gullible", 4), ("office", "skeptical", 20)):
            learned, other = rate(profile, mode, "learned"), rate(profile, mode, ref)
            lines.append(
                f"| beats {ref} by >= {margin} | {mode} | {profile} | {learned:.1f} | {other:.1f} | "
                f"{'yes' if learned >= other + margin else 'no'} |"
            )
        for profile in PROFILES:
            learned, other = rate(profile, mode, "learned"), rate(profile, mode, "best threshold")
            lines.append(
                f"| vs the best fixed threshold (report) | {mode} | {profile} | {learned:.1f} | "
                f"{other:.1f} | {learned - other:+.1f} |"
            )
    return lines


INTRO = """
Generated by `python benchmarks/sim_results.py --timesteps {timesteps} --seeds {seeds} --episodes {episodes}
--jobs {jobs}` in {minutes:.0f} min (see [sim.md](sim.md) for the model and every choice in it). Each learned
policy is PPO with the default `PPOSettings` for {timesteps:,} steps; mean ± standard deviation over {n_seeds}
seeds (training seed s, evaluated on {episodes} episodes of its own seed set, the same episodes for every
policy). Training took {train} s per run with {jobs} runs in parallel on this 2-core machine (one core each;
benchmarks/sim.py times a run alone).
"""


def write_doc(path: Path, args, results, thresholds, configs, tau_h, seconds) -> None:
    kept = ""
    if path.is_file():
        old = path.read_text(encoding="utf-8")
        if KEEP_START in old and KEEP_END in old:
            kept = old[old.index(KEEP_START) : old.index(KEEP_END) + len(KEEP_END)]
    note = "(Discussion: written by hand after a run; kept when the script reruns.)"
    kept = kept or f"{KEEP_START}\n{note}\n{KEEP_END}"
    train_s = [
        c["train_seconds"] for c in configs if c["hearing"] == "symbolizer" and c["env"]["reward"]["w_o"]
    ]
    lines = [
        "# TrustNav results",
        "",
        INTRO.format(
            timesteps=args.timesteps,
            seeds=" ".join(map(str, args.seeds)),
            episodes=args.episodes,
            jobs=args.jobs,
            minutes=seconds / 60,
            n_seeds=len(args.seeds),
            train=fmt(train_s, 1, 1),
        )
        .replace("\n", " ")
        .strip(),
        "",
        "Best fixed thresholds (chosen on separate tuning episodes): "
        + ", ".join(f"{p} {m} {h}: {t}" for (p, m, h), t in sorted(thresholds.items()))
        + ".",
        "",
        kept,
        "",
        "## Targets",
        "",
        *targets(results, args.seeds),
        "",
        "## The best personality per place (the symbolizer in the loop)",
        "",
        "![success rate and extra gateways per policy](sim_personalities.png)",
        "",
        *table(results, "symbolizer", args.seeds),
        "",
        "## Ablation: true symbols and tau_h (misleading)",
        "",
        *table(results, "true", args.seeds, profiles=("misleading",)),
        "",
        "## Learning curves",
        "",
        "![episode reward over training, learned vs random exploration](sim_reward.png)",
        "",
        "## Where tau_r converges",
        "",
        "Mean heard tau_h of the guidance a gullible robot follows: "
        + ", ".join(f"{p} {tau_h[p]:.2f}" for p in PROFILES)
        + ".",
        "",
        "![tau_r over training with and without the trust reward](sim_tau.png)",
        "",
        "| profile | final tau_r, with r_trust | final tau_r, without r_trust | mean tau_h |",
        "|---|---|---|---|",
    ]
    for profile in PROFILES:
        with_t = [results[(profile, "paper", "symbolizer", s)]["learned"]["mean_tau_r"] for s in args.seeds]
        without = [
            results[(profile, "paper", "symbolizer", s)]["learned (no r_trust)"]["mean_tau_r"]
            for s in args.seeds
        ]
        lines.append(f"| {profile} | {fmt(with_t, 1, 2)} | {fmt(without, 1, 2)} | {tau_h[profile]:.2f} |")
    lines += [
        "",
        "(tau_r here is the evaluated policy's mean tau_r over the decisions where it had guidance.)",
        "",
    ]
    from lang2sym.sim.runs import write_bytes

    write_bytes(path, "\n".join(lines).encode("utf-8"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=150_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--runs-dir", type=Path, default=Path(".sim_runs"))
    parser.add_argument("--docs", type=Path, default=Path("docs"))
    parser.add_argument("--reuse", action="store_true", help="keep finished runs in --runs-dir")
    args = parser.parse_args()
    start = time.perf_counter()
    runs = args.runs_dir
    jobs = [(p, m, "symbolizer", True) for p in PROFILES for m in MODES]
    jobs += [(p, "paper", "symbolizer", False) for p in PROFILES]
    jobs += [("misleading", m, "true", True) for m in MODES]
    tasks = []
    for profile, mode, hearing, trust in jobs:
        for seed in args.seeds:
            out = runs / run_name(profile, mode, hearing, trust, seed)
            if not (args.reuse and (out / "config.json").is_file()):
                tasks.append((str(out), profile, mode, hearing, trust, seed, args.timesteps))
    pool = ProcessPoolExecutor(args.jobs, mp_context=multiprocessing.get_context("spawn"))
    with pool:
        for config in pool.map(train_task, tasks):
            print(
                f"trained {config['profile']} {config['mode']} {config['hearing']} seed {config['seed']}: "
                f"{config['train_seconds']:.0f} s",
                flush=True,
            )
        configs = [
            json.loads((runs / run_name(*j, s) / "config.json").read_text()) for j in jobs for s in args.seeds
        ]
        combos = [(p, m, "symbolizer") for p in PROFILES for m in MODES] + [
            ("misleading", m, "true") for m in MODES
        ]
        thresholds = {}
        for key, best, rates in pool.map(tune_task, [(*c, args.episodes) for c in combos]):
            thresholds[key] = best
            print(f"thresholds {key}: " + " ".join(f"{t}={r:.2f}" for t, r in rates.items()), flush=True)
        eval_tasks = []
        for profile, mode, hearing in combos:
            for seed in args.seeds:
                dirs = {"learned": str(runs / run_name(profile, mode, hearing, True, seed))}
                if mode == "paper" and hearing == "symbolizer":
                    dirs["learned (no r_trust)"] = str(runs / run_name(profile, mode, hearing, False, seed))
                eval_tasks.append(
                    (profile, mode, hearing, seed, args.episodes, thresholds[(profile, mode, hearing)], dirs)
                )
        results = dict(pool.map(eval_task, eval_tasks))
    tau_h = {
        p: statistics.fmean(
            results[(p, "paper", "symbolizer", s)]["gullible"]["mean_tau_h"] for s in args.seeds
        )
        for p in PROFILES
    }
    import matplotlib

    matplotlib.use("Agg")
    args.docs.mkdir(parents=True, exist_ok=True)
    plot_training(runs, args.seeds, args.timesteps, args.docs / "sim_reward.png")
    plot_tau(runs, args.seeds, args.timesteps, tau_h, args.docs / "sim_tau.png")
    plot_personalities(results, args.seeds, args.docs / "sim_personalities.png")
    from lang2sym.sim.runs import write_json

    write_json(runs / "results.json", {"|".join(map(str, k)): v for k, v in results.items()})
    write_doc(
        args.docs / "results.md", args, results, thresholds, configs, tau_h, time.perf_counter() - start
    )
    print(f"wrote {args.docs / 'results.md'} and its plots in {(time.perf_counter() - start) / 60:.1f} min")


if __name__ == "__main__":
    main()
