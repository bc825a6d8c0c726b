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
    "A run DIR (from `sim train`), random, gullible, skeptical, oracle or threshold:T (T = 0.0..0.9)."
)

ProfileOption = Annotated[str, typer.Option("--profile", help=f"Bystander profile: {PROFILE_HELP}.")]
ModeOption = Annotated[
    str,
    typer.Option("--mode", help="paper: tau_r only in the reward; gated: follow S[t] when tau_h >= tau_r."),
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
    mode: ModeOption = "paper",
    hearing: HearingOption = "symbolizer",
    trust_reward: Annotated[
        bool, typer.Option("--trust-reward/--no-trust-reward", help="Keep r_trust = -w_o |tau_h - tau_r|.")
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

    from lang2sym.sim.rewards import RewardConfig
    from lang2sym.sim.runs import RunError, check_new_run
    from lang2sym.sim.train import PPOSettings, train

    _check_seed(seed)
    reward = RewardConfig() if trust_reward else replace(RewardConfig(), w_o=0.0)
    config = _env_config(profile, mode, hearing, reward=reward, start_target=start_target)
    with failing_on(RunError, prefix="--out "):
        check_new_run(out, overwrite)  # before the training, not after it
    settings = replace(PPOSettings(), n_envs=n_envs, torch_threads=threads)
    with failing_on(RunError, prefix="--out "):
        saved = train(out, config, timesteps, seed, settings, progress=progress, overwrite=overwrite)
    typer.echo(
        f"trained {saved['timesteps']:,} steps in {saved['train_seconds']:.1f} s "
        f"({saved['steps_per_second']:,.0f} steps/s, {saved['episodes']:,} episodes); saved {out}/"
    )


@sim_app.command("evaluate")
def evaluate_command(
    policy: Annotated[str, typer.Option("--policy", help=POLICY_HELP)],
    profile: Annotated[
        str | None, typer.Option("--profile", help=f"{PROFILE_HELP} (default: the run's, or office).")
    ] = None,
    episodes: Annotated[int, typer.Option("--episodes", min=1, help="Episodes to run.")] = 200,
    mode: Annotated[
        str | None, typer.Option("--mode", help="paper or gated (default: the run's, or paper).")
    ] = None,
    hearing: Annotated[
        str | None, typer.Option("--hearing", help="symbolizer or true (default: the run's, or symbolizer).")
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Episode i uses env seed SEED + i.")] = 0,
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
    """Run a policy for N episodes: success rate, extra gateways, interactions, reward, mean tau_r, tau_h."""
    from lang2sym.sim.evaluate import METRICS, evaluate
    from lang2sym.sim.policies import BASELINES, DECODINGS, LearnedPolicy, make_policy
    from lang2sym.sim.runs import RunError, load_model, read_config

    if decode not in DECODINGS:  # refused for a baseline too, where it would do nothing
        fail(f"--decode must be one of {', '.join(DECODINGS)}, got {decode!r}")
    _check_seed(seed)
    from lang2sym.sim.train import build_env

    overrides = {
        k: v for k, v in (("profile", profile), ("mode", mode), ("hearing", hearing)) if v is not None
    }
    baseline = policy in BASELINES or policy.startswith("threshold:")  # a baseline name wins over a folder
    if not baseline and Path(policy).is_dir():
        try:
            config, model = read_config(policy), load_model(policy)
        except RunError as exc:
            fail(str(exc))
        env_cfg = {**config["env"], **overrides}
        agent = LearnedPolicy(model, decode=decode)
        with failing_on(TypeError, ValueError, KeyError, prefix=f"{policy}: config.json is not a run's: "):
            build_env(env_cfg).close()
    else:
        try:
            agent = make_policy(policy, seed)
        except ValueError as exc:
            fail(f"{exc} (or a run directory; {policy!r} is neither)")
        env_cfg = _env_config(
            overrides.get("profile", "office"),
            overrides.get("mode", "paper"),
            overrides.get("hearing", "symbolizer"),
        )
    try:
        env = build_env(env_cfg)
        report = evaluate(env, agent, episodes, seed)
    except ValueError as exc:
        fail(str(exc))
    if as_json:
        typer.echo(json.dumps({k: report[k] for k in METRICS}, indent=2))
        return
    typer.echo(f"{agent.name} on {env_cfg['profile']} (mode {env_cfg['mode']}, hearing {env_cfg['hearing']})")
    for key in METRICS:
        value = report[key]
        shown = "-" if value is None else (f"{value:.3f}" if isinstance(value, float) else str(value))
        typer.echo(f"  {key:<15} {shown:>8}")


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
