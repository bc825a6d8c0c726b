"""``lang2sym sim ...``: train PPO on the TrustNav simulation, evaluate policies, plot a training run.

Only typer is imported at module level: gymnasium, stable-baselines3, torch, spaCy and matplotlib load inside
the commands, so ``lang2sym sim --help`` stays fast (tested).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from .errors import fail, failing_on
from .output import check_outputs

sim_app = typer.Typer(
    help="TrustNav: a robot learns how far to trust bystanders' spoken directions (PPO; the sim extra).",
    no_args_is_help=True,
)

# Kept in step with lang2sym.sim.profiles.PROFILES and the baselines (tested); listed here so that --help
# needs no import of the simulation.
PROFILE_HELP = "office, mall or misleading"
POLICY_HELP = (
    "A run DIR (from `sim train`), random, gullible, skeptical, oracle, asking-oracle or threshold:T "
    "(T = 0.0..0.9)."
)

ProfileOption = Annotated[str, typer.Option("--profile", help=f"Bystander profile: {PROFILE_HELP}.")]
ModeOption = Annotated[
    str,
    typer.Option(
        "--mode",
        help="gated (default): follow S[t] when tau_h >= tau_r, trust paid for being right; paper: the "
        "paper's setup reproduced (tau_r only in the reward, which pays for following wrong guidance).",
    ),
]
HearingOption = Annotated[
    str,
    typer.Option(
        "--hearing",
        help="symbolizer: the robot hears the spoken words through the Symbolizer; true: the meant symbols "
        "and confidences (ablation, faster).",
    ),
]


def _check_seed(seed: int) -> None:
    from lang2sym.sim.train import check_seed

    with failing_on(ValueError, prefix="--seed: "):
        check_seed(seed)


def _env_config(profile: str, mode: str, hearing: str, **options):
    from lang2sym.sim.train import env_config

    try:
        config = env_config(profile, mode, hearing, **options)
        from lang2sym.sim.train import build_env

        build_env(config).close()  # checks every argument
    except ValueError as exc:
        fail(str(exc))
    return config


@sim_app.command("train")
def train_command(
    out: Annotated[Path, typer.Option("--out", help="Run directory to write (created if missing).")],
    profile: ProfileOption = "office",
    timesteps: Annotated[int, typer.Option("--timesteps", min=1, help="PPO training steps.")] = 150_000,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the envs and of PPO.")] = 0,
    n_envs: Annotated[int, typer.Option("--n-envs", min=1, help="Parallel envs (one process).")] = 8,
    mode: ModeOption = "gated",
    hearing: HearingOption = "symbolizer",
    trust_reward: Annotated[
        bool, typer.Option("--trust-reward/--no-trust-reward", help="Keep the trust term (w_o or w_c).")
    ] = True,
    reward_scheme: Annotated[
        str | None,
        typer.Option("--reward", help="calibrated or paper (default: paper in mode paper, else calibrated)."),
    ] = None,
    memory: Annotated[
        bool, typer.Option("--memory/--no-memory", help="Observe how earlier guidance turned out.")
    ] = True,
    start_target: Annotated[
        str, typer.Option("--start-target", help="sampled (default) or fixed (the profile's scenario).")
    ] = "sampled",
    threads: Annotated[int, typer.Option("--threads", min=1, help="torch threads.")] = 1,
    progress: Annotated[bool, typer.Option("--progress/--no-progress", help="Show a progress bar.")] = True,
    overwrite: Annotated[
        bool, typer.Option("--overwrite", help="Replace the run already in --out (when training has ended).")
    ] = False,
) -> None:
    """Train PPO; save the model, config.json and the training logs in --out.

    The run is written into a temporary folder beside --out and renamed at the end: an interrupted or failed
    run leaves an existing --out as it was, and no partial folder.
    """
    from dataclasses import replace

    from lang2sym.sim.rewards import REWARD_SCHEMES
    from lang2sym.sim.runs import RunError, check_new_run
    from lang2sym.sim.train import PPOSettings, default_reward, train

    _check_seed(seed)
    if reward_scheme is not None and reward_scheme not in REWARD_SCHEMES:
        fail(f"--reward must be one of {', '.join(REWARD_SCHEMES)}, got {reward_scheme!r}")
    reward = default_reward(mode)
    if reward_scheme is not None:
        reward = replace(reward, scheme=reward_scheme)
    if not trust_reward:
        reward = replace(reward, w_o=0.0, w_c=0.0)
    config = _env_config(profile, mode, hearing, reward=reward, start_target=start_target, memory=memory)
    with failing_on(RunError, prefix="--out "):
        check_new_run(out, overwrite)  # before the training, not after it
    settings = replace(PPOSettings(), n_envs=n_envs, torch_threads=threads)
    with failing_on(RunError, prefix="--out "):
        saved = train(out, config, timesteps, seed, settings, progress=progress, overwrite=overwrite)
    typer.echo(
        f"trained {saved['timesteps']:,} steps in {saved['train_seconds']:.1f} s "
        f"({saved['steps_per_second']:,.0f} steps/s, {saved['episodes']:,} episodes); saved {out}/"
    )


SplitOption = Annotated[
    str,
    typer.Option(
        "--split",
        help="Which scenarios: heldout (never trained on; default), train, or all (one (plan, start, target) "
        "pair in 5 is held out).",
    ),
]
FloorplanOption = Annotated[
    str | None,
    typer.Option(
        "--floorplan", help="Evaluate on this shipped floor plan instead (a held-out plan: --split all)."
    ),
]
PolicySeedOption = Annotated[
    int, typer.Option("--policy-seed", help="Seed of a baseline's own random choices (not the episodes).")
]


@sim_app.command("evaluate")
def evaluate_command(
    policy: Annotated[
        list[str],
        typer.Option("--policy", help=POLICY_HELP + " Repeat with run DIRs of several seeds to pool them."),
    ],
    profile: Annotated[
        str | None, typer.Option("--profile", help=f"{PROFILE_HELP} (default: the run's, or office).")
    ] = None,
    episodes: Annotated[int, typer.Option("--episodes", min=1, help="Episodes to run.")] = 200,
    mode: Annotated[
        str | None, typer.Option("--mode", help="paper or gated (default: the run's, or gated).")
    ] = None,
    hearing: Annotated[
        str | None, typer.Option("--hearing", help="symbolizer or true (default: the run's, or symbolizer).")
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Episode i uses env seed SEED + i.")] = 0,
    policy_seed: PolicySeedOption = 0,
    split: SplitOption = "heldout",
    floorplan: FloorplanOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON.")] = False,
    decode: Annotated[
        str,
        typer.Option(
            "--decode",
            help="How a trained policy acts: outcome (its most probable executed move) or argmax (SB3's "
            "single most probable action).",
        ),
    ] = "outcome",
) -> None:
    """Run a policy for N episodes: success rate with a 95% interval, extra gateways, interactions, reward,
    mean tau_r and tau_h, and the trust metrics."""
    from lang2sym.sim.evaluate import pooled
    from lang2sym.sim.policies import DECODINGS
    from lang2sym.sim.runs import RunError

    if decode not in DECODINGS:  # refused for a baseline too, where it would do nothing
        fail(f"--decode must be one of {', '.join(DECODINGS)}, got {decode!r}")
    _check_seed(seed)
    where = {"profile": profile, "mode": mode, "hearing": hearing, "split": split, "floorplan": floorplan}
    try:
        reports = [_evaluate_one(p, episodes, seed, policy_seed, decode, where) for p in policy]
        report = pooled(reports)
    except (RunError, ValueError) as exc:
        fail(str(exc))
    env_cfg = reports[0]["env"]
    if as_json:
        typer.echo(json.dumps(report_json(report), indent=2))
        return
    names = reports[0]["policy"] + (f" x{len(reports)}" if len(reports) > 1 else "")
    typer.echo(
        f"{names} on {env_cfg['profile']} (mode {env_cfg['mode']}, hearing {env_cfg['hearing']}, "
        f"split {split})"
    )
    _print_report(report)


def _evaluate_one(policy: str, episodes: int, seed: int, policy_seed: int, decode: str, where: dict):
    from lang2sym.sim.grid import evaluate_one

    try:
        return evaluate_one(policy, episodes, seed, policy_seed, decode, **where)
    except ValueError as exc:
        if "config.json is not a run's" in str(exc):
            raise
        raise ValueError(f"--policy {policy}: {exc}") from exc


def report_json(report: dict) -> dict:
    """The JSON the CLI prints: the metrics, the 95% interval of the success rate, seeds, trust."""
    from lang2sym.sim.evaluate import METRICS

    out = {k: report[k] for k in METRICS}
    out["success_interval"] = list(report["success_interval"])
    out["seeds"] = report.get("seeds", 1)
    out["trust"] = report["trust"]
    return out


def _print_report(report: dict) -> None:
    from lang2sym.sim.evaluate import METRICS

    for key in METRICS:
        value = report[key]
        shown = "-" if value is None else (f"{value:.3f}" if isinstance(value, float) else str(value))
        typer.echo(f"  {key:<22} {shown:>8}")
    low, high = report["success_interval"]
    typer.echo(f"  {'success 95% interval':<22} {low:.3f}-{high:.3f}")
    for key, value in report["trust"].items():
        shown = "-" if value is None else (f"{value:.3f}" if isinstance(value, float) else str(value))
        typer.echo(f"  trust.{key:<16} {shown:>8}")


@sim_app.command("plot")
def plot_command(
    run: Annotated[Path, typer.Argument(help="A run directory from `lang2sym sim train`.")],
    out: Annotated[Path, typer.Option("--out", help="Image file to write (.png, .svg, .pdf).")],
    window: Annotated[int, typer.Option("--window", min=1, help="Episodes per rolling mean.")] = 200,
) -> None:
    """Draw episode reward and tau_r against training steps, learned vs random exploration."""
    from lang2sym.sim.plotting import plot_run
    from lang2sym.sim.runs import RunError

    check_outputs({"--out": out}, [run])
    try:
        plot_run(run, out, window)
    except RunError as exc:
        fail(str(exc))
    except ValueError as exc:  # an image format matplotlib cannot write
        fail(f"--out {out}: {exc}")
    except OSError as exc:
        fail(f"--out {out}: cannot write: {exc.strerror or exc}")
    typer.echo(f"wrote {out}")


@sim_app.command("ablate")
def ablate_command(
    runs: Annotated[
        list[Path], typer.Argument(help="Run directories (one per training seed of one setting).")
    ],
    profile: Annotated[
        str | None, typer.Option("--profile", help=f"{PROFILE_HELP} (default: the run's).")
    ] = None,
    episodes: Annotated[int, typer.Option("--episodes", min=1, help="Episodes per run.")] = 300,
    seed: Annotated[int, typer.Option("--seed", help="Episode i uses env seed SEED + i.")] = 0,
    split: SplitOption = "heldout",
    retrain: Annotated[
        bool,
        typer.Option(
            "--retrain",
            help="Also train each run again with tau_h held at 0.5 (same settings and seed, into "
            "DIR-no-tau_h; "
            "an existing one is reused) and evaluate it.",
        ),
    ] = False,
    retrained_runs: Annotated[
        list[Path] | None,
        typer.Option("--retrained", help="Runs already trained without tau_h (one per run, same order)."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON.")] = False,
) -> None:
    """Does the policy use tau_h? Success as trained, with every heard tau_h constant (its mean) and
    shuffled, and (--retrain) trained without tau_h; each with a 95% interval and its drop from normal."""
    from lang2sym.sim.ablation import ablation_report
    from lang2sym.sim.runs import RunError

    try:
        retrained = [_retrain_without_tau_h(run) for run in runs] if retrain else None
        if retrained_runs:
            retrained = [str(r) for r in retrained_runs]
        report = ablation_report(
            [str(r) for r in runs], episodes, seed, retrained, profile=profile, split=split
        )
    except (RunError, ValueError) as exc:
        fail(str(exc))
    if as_json:
        typer.echo(json.dumps(report, indent=2))
        return
    for name, entry in report.items():
        low, high = entry["success_interval"]
        drop = entry.get("drop")
        shown = (
            ""
            if drop is None
            else f"   drop {drop['mean']:+.3f} ({drop['interval'][0]:+.3f}..{drop['interval'][1]:+.3f})"
        )
        typer.echo(f"{name:<26} success {entry['success_rate']:.3f} ({low:.3f}-{high:.3f}){shown}")


def _retrain_without_tau_h(run: Path) -> str:
    """``run`` trained again with tau_h held at 0.5 (grid.NO_TAU_H), into ``RUN-no-tau_h``."""
    from lang2sym.sim.grid import NO_TAU_H
    from lang2sym.sim.runs import read_config
    from lang2sym.sim.train import PPOSettings, train

    out = run.with_name(run.name + "-no-tau_h")
    if (out / "config.json").is_file():
        return str(out)
    config = read_config(run)
    env = {**config["env"], "tau_h_ablation": NO_TAU_H}
    train(out, env, config["timesteps"], config["seed"], PPOSettings(**config["ppo"]), progress=False)
    return str(out)


@sim_app.command("replay")
def replay_command(
    policy: Annotated[str, typer.Argument(help=POLICY_HELP)],
    out: Annotated[Path, typer.Option("--out", help="The GIF to write (.gif).")],
    episode: Annotated[int, typer.Option("--episode", min=0, help="Episode N of `sim evaluate`.")] = 0,
    profile: Annotated[str | None, typer.Option("--profile", help=f"{PROFILE_HELP}.")] = None,
    mode: Annotated[str | None, typer.Option("--mode", help="paper or gated.")] = None,
    seed: Annotated[int, typer.Option("--seed", help="Episode i uses env seed SEED + i.")] = 0,
    policy_seed: PolicySeedOption = 0,
    split: SplitOption = "heldout",
    floorplan: FloorplanOption = None,
    fps: Annotated[int, typer.Option("--fps", min=1, help="Events per second in the GIF.")] = 2,
) -> None:
    """Draw one episode (the same one `sim evaluate` runs as episode N) as an animated GIF: the floor plan,
    the robot, the bystanders and what was said, one frame per event."""
    from lang2sym.sim.grid import replay_frames
    from lang2sym.sim.render import write_gif
    from lang2sym.sim.runs import RunError

    if out.suffix.lower() != ".gif":
        fail(f"--out {out}: only .gif is written (got {out.suffix or 'no suffix'})")
    where = {"profile": profile, "mode": mode, "split": split, "floorplan": floorplan}
    try:
        frames = replay_frames(policy, episode, seed, policy_seed, **where)
    except (RunError, ValueError) as exc:
        fail(str(exc))
    try:
        write_gif(frames, out, fps)
    except OSError as exc:
        fail(f"--out {out}: cannot write: {exc.strerror or exc}")
    typer.echo(f"wrote {out} ({len(frames)} frames)")
