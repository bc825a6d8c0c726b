"""The TrustNav results on held-out scenarios: train PPO variants per profile and seed, evaluate them and the
baselines, write docs/results.md (benchmarks/sim_results_doc.py) from the results JSON.

    python benchmarks/sim_results.py [--timesteps 150000] [--seeds 0 1 2 3 4] [--episodes 300] [--jobs 2]
                                     [--scheduler ADDRESS | --serial] [--runs-dir .sim_runs] [--reuse]
                                     [--docs docs] [--render-only]

The grid (seeds x profiles x variants) runs as Dask tasks: a LocalCluster of --jobs single-threaded worker
processes by default, or the running cluster at --scheduler; --serial runs every task in this process. Every
task seeds all it draws from, so the results are the same either way (tests/sim/test_sim_grid.py).

- The default variant (``DEFAULT``) on every profile with every seed; in misleading also the same variant
  trained with tau_h held at 0.5 (every seed), and the earlier steps (``LADDER``) on the first
  ``--ladder-seeds`` seeds, so each step is measured old against new on the same seeds and episodes.
- Every run is trained on the "train" scenarios and evaluated on the --episodes "heldout" ones (env seeds
  0 .. episodes - 1, the same for every policy), on a floor plan no profile trains on
  (``grid.HELDOUT_PLANS``), and (misleading) with tau_h constant and shuffled.
- The baselines meet the same episodes (policy seed 0); the best fixed threshold is chosen per profile and
  mode on --episodes tuning episodes of the "train" scenarios (env seeds 900000 + i).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

PROFILES = ("office", "mall", "misleading")
DEFAULT = "gated-memory"
NO_TAU_H = "gated-memory-no-tau_h"
LADDER = ("paper", "gated-paper-reward", "gated")
BASELINES = ("random", "gullible", "skeptical", "oracle", "asking-oracle")
THRESHOLDS = tuple(k / 10 for k in range(10))
TUNING_SEED = 900_000


def train_plan(args) -> list[tuple[str, str, int]]:
    """(profile, variant, seed) of every run of the grid."""
    plan = [("misleading", DEFAULT, s) for s in args.seeds]  # in order of need: the targets first
    for s in args.seeds[: args.few_seeds]:  # seed by seed, so that a grid cut short has whole seeds
        plan += [("misleading", NO_TAU_H, s), ("mall", DEFAULT, s), ("office", DEFAULT, s)]
    plan += [("misleading", v, s) for v in args.ladder for s in args.seeds[: args.ladder_seeds]]
    return plan


def mode_of(variant: str) -> str:
    from lang2sym.sim.grid import VARIANTS

    return VARIANTS[variant].mode


def eval_plan(args, runs: Path, thresholds: dict) -> list[dict]:
    """Every evaluation task: a dict of evaluate_one's arguments plus "cell" (how results.md names it)."""
    from lang2sym.sim.grid import HELDOUT_PLANS, run_name

    tasks = []
    by_setting: dict[tuple[str, str], list[int]] = {}
    for profile, variant, seed in train_plan(args):
        by_setting.setdefault((profile, variant), []).append(seed)
    where = {"heldout": {"split": "heldout"}}
    for (profile, variant), seeds in by_setting.items():
        places = dict(where, plan={"split": "all", "floorplan": HELDOUT_PLANS[profile]})
        for kind, extra in places.items():
            for seed in seeds:
                run = str(runs / run_name(profile, variant, seed))
                tasks.append({"cell": [profile, variant, kind, seed], "policy": run, **extra})
    for profile in PROFILES:
        for mode in ("gated", "paper") if profile == "misleading" else ("gated",):
            best = f"threshold:{thresholds[profile, mode]}"
            names = [
                *BASELINES,
                best,
                *(f"threshold:{t}" for t in THRESHOLDS if t != thresholds[profile, mode]),
            ]
            for name in names:
                on_plan = name in ("gullible", "oracle", best)
                for kind in ("heldout", "plan") if on_plan else ("heldout",):
                    extra = (
                        where["heldout"]
                        if kind == "heldout"
                        else {"split": "all", "floorplan": HELDOUT_PLANS[profile]}
                    )
                    tasks.append(
                        {
                            "cell": [profile, f"{mode}:{name}", kind, 0],
                            "policy": name,
                            "profile": profile,
                            "mode": mode,
                            **extra,
                        }
                    )
    for task in tasks:
        task.update(episodes=args.episodes, seed=0, policy_seed=0)
    return tasks


def tune_task(task: dict) -> dict:
    """Success of every fixed threshold on the tuning episodes of the train scenarios."""
    from lang2sym.sim.grid import evaluate_one

    return {
        str(t): evaluate_one(
            f"threshold:{t}",
            task["episodes"],
            TUNING_SEED,
            0,
            profile=task["profile"],
            mode=task["mode"],
            split="train",
        )["success_rate"]
        for t in THRESHOLDS
    }


def ablation_tasks(args, runs: Path) -> list[dict]:
    from lang2sym.sim.grid import run_name

    return [
        {
            "variant": DEFAULT,
            "runs": [str(runs / run_name("misleading", DEFAULT, s)) for s in args.seeds],
            "episodes": args.episodes,
            "retrained_seeds": args.seeds[: args.few_seeds],
        }
    ]


def ablate_task(task: dict) -> dict:
    from lang2sym.sim.ablation import ablation_report
    from lang2sym.sim.grid import run_name

    parent = Path(task["runs"][0]).parent
    retrained = [str(parent / run_name("misleading", NO_TAU_H, s)) for s in task["retrained_seeds"]]
    return ablation_report(task["runs"], task["episodes"], 0, retrained, split="heldout")


def print_trained(config: dict) -> None:
    print(
        f"trained {config['profile']} {config['mode']} seed {config['seed']}: "
        f"{config['train_seconds']:.0f} s",
        time.strftime("%H:%M:%S"),
        flush=True,
    )


def client_for(args):
    """None (serial), a Client of the cluster at --scheduler, or of a new LocalCluster."""
    if args.serial:
        return None, None
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    os.environ.setdefault("OMP_NUM_THREADS", "1")  # the workers inherit it: one core each
    cluster = LocalCluster(n_workers=args.jobs, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def run_grid(args) -> dict:
    """Train, tune, evaluate; the results as JSON-ready data."""
    from lang2sym.sim.evaluate import pooled
    from lang2sym.sim.grid import evaluate_task, run_name, run_tasks, train_task

    runs = args.runs_dir
    client, cluster = client_for(args)
    try:
        train = []
        for profile, variant, seed in train_plan(args):
            out = runs / run_name(profile, variant, seed)
            if not (args.reuse and (out / "config.json").is_file()):
                train.append(
                    {
                        "out": str(out),
                        "profile": profile,
                        "variant": variant,
                        "seed": seed,
                        "timesteps": args.timesteps,
                        "ppo": args.ppo,
                    }
                )
        started = time.perf_counter()
        run_tasks(train_task, train, client, report=print_trained)
        combos = [(p, "gated") for p in PROFILES] + [("misleading", "paper")]
        tuning = run_tasks(
            tune_task, [{"profile": p, "mode": m, "episodes": args.episodes} for p, m in combos], client
        )
        rates = {f"{p}|{m}": r for (p, m), r in zip(combos, tuning, strict=True)}
        thresholds = {
            (p, m): max(THRESHOLDS, key=lambda t: (r[str(t)], -t))
            for (p, m), r in zip(combos, tuning, strict=True)
        }
        tasks = eval_plan(args, runs, thresholds)
        reports = run_tasks(
            evaluate_task, [{k: v for k, v in t.items() if k != "cell"} for t in tasks], client
        )
        ablations = run_tasks(ablate_task, ablation_tasks(args, runs), client)
        grid_seconds = time.perf_counter() - started
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    cells: dict[str, list] = {}
    for task, report in zip(tasks, reports, strict=True):
        profile, policy, kind, _ = task["cell"]
        report["policy"] = task["policy"]  # the run directory, for the recorded command
        cells.setdefault(f"{profile}|{policy}|{kind}", []).append(report)
    out = {}
    for key, group in cells.items():
        report = pooled(group)
        out[key] = {
            **{k: v for k, v in report.items() if k not in ("per_episode", "env")},
            "success": [[int(s["success"]) for s in r["per_episode"]] for r in group],
            "policies": [r["policy"] for r in group],
            "env": group[0]["env"],
        }
    configs = [json.loads((runs / run_name(*p) / "config.json").read_text()) for p in train_plan(args)]
    return {
        "args": {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()},
        "thresholds": {f"{p}|{m}": t for (p, m), t in thresholds.items()},
        "tuning": rates,
        "cells": out,
        "ablation": dict(zip([t["variant"] for t in ablation_tasks(args, runs)], ablations, strict=True)),
        "train_seconds": [c["train_seconds"] for c in configs],
        "grid_seconds": grid_seconds,
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=150_000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    parser.add_argument("--ladder-seeds", type=int, default=2, help="seeds of the earlier variants")
    parser.add_argument("--ladder", nargs="*", default=list(LADDER), help="the earlier variants to train")
    parser.add_argument(
        "--few-seeds",
        type=int,
        default=5,
        help="seeds of office, mall and the run without tau_h (the first of --seeds)",
    )
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=2, help="LocalCluster workers")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--serial", action="store_true", help="no Dask: every task in this process")
    parser.add_argument("--runs-dir", type=Path, default=Path(".sim_runs"))
    parser.add_argument("--docs", type=Path, default=Path("docs"))
    parser.add_argument("--reuse", action="store_true", help="keep finished runs in --runs-dir")
    parser.add_argument("--render-only", action="store_true", help="rewrite results.md from results.json")
    parser.add_argument("--out", type=Path, help="results JSON (default: RUNS_DIR/results.json)")
    args = parser.parse_args(argv)
    args.ppo = {}
    path = args.out or args.runs_dir / "results.json"
    if not args.render_only:
        from lang2sym.sim.runs import write_json

        args.runs_dir.mkdir(parents=True, exist_ok=True)
        write_json(path, run_grid(args))
        print(f"wrote {path}", flush=True)
    if args.docs and str(args.docs) != "-":
        sys.path.insert(0, str(Path(__file__).parent))
        from sim_results_doc import write_results

        write_results(json.loads(path.read_text()), args.docs)
        print(f"wrote {args.docs / 'results.md'}")


if __name__ == "__main__":
    main()
