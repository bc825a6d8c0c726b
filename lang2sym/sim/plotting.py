"""Plots of a training run: episode reward and tau_r against training steps, learned vs random exploration
(the paper's figures b and c). Needs matplotlib (the `plot` extra)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from lang2sym.io.atomic import save_figure
from lang2sym.sim.runs import RANDOM_LOG, TRAINING_LOG, read_config, read_log


def rolling(values: Sequence[float], window: int) -> list[float]:
    """The mean of the last ``window`` values at each position (fewer at the start)."""
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def series(rows: list[dict], key: str, window: int) -> tuple[list[float], list[float]]:
    """(timesteps, rolling mean of ``key``) over the rows where ``key`` is set."""
    kept = [r for r in rows if r.get(key) is not None]
    return [r["timesteps"] for r in kept], rolling([r[key] for r in kept], window)


def plot_run(run_dir: str | os.PathLike, out: str | os.PathLike, window: int = 200) -> Path:
    """Draw the run's reward and tau_r curves (rolling means over ``window`` episodes) into ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    run_dir = Path(run_dir)
    config = read_config(run_dir)
    learned = read_log(run_dir / TRAINING_LOG)
    random_rows = read_log(run_dir / RANDOM_LOG) if (run_dir / RANDOM_LOG).is_file() else []
    fig, (ax_r, ax_t) = plt.subplots(1, 2, figsize=(11, 4))
    ax_r.plot(*series(learned, "reward", window), label="learned (PPO)")
    if random_rows:
        ax_r.plot(*series(random_rows, "reward", window), label="random exploration", color="grey")
    ax_r.set(xlabel="training steps", ylabel=f"episode reward (mean of {window})", title="(b) reward")
    ax_r.legend()
    ax_t.plot(*series(learned, "mean_tau_r", window), label="tau_r (learned)")
    ax_t.plot(*series(learned, "mean_tau_h", window), label="tau_h heard", linestyle="--")
    ax_t.set(xlabel="training steps", ylabel="mean over guided decisions", title="(c) trust", ylim=(0, 1))
    ax_t.legend()
    fig.suptitle(
        f"{config['profile']}, mode {config['mode']}, hearing {config['hearing']}, seed {config.get('seed')}"
    )
    fig.tight_layout()
    try:
        save_figure(fig, out, dpi=110)
    finally:
        plt.close(fig)
    return Path(out)
