"""A training run's directory: the model, the run's config (JSON) and the training logs (CSV).

    DIR/model.zip          the stable-baselines3 PPO model
    DIR/config.json        profile, mode, hearing, env arguments, RewardConfig, PPO settings, seed, timing
    DIR/training_log.csv   one row per training episode (LOG_FIELDS)
    DIR/random_log.csv     the same for random exploration over as many steps (the plots' baseline)

Regular files are written atomically (a temporary file in the same directory, then ``os.replace``), so a
crash never leaves half a file; an existing symlink, device or FIFO is written through, never replaced.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from lang2sym.io.atomic import atomic_write

MODEL, CONFIG, TRAINING_LOG, RANDOM_LOG = "model.zip", "config.json", "training_log.csv", "random_log.csv"
LOG_FIELDS = (
    "timesteps",
    "episode",
    "reward",
    "success",
    "n_g",
    "n_gmin",
    "interactions",
    "mean_tau_r",
    "mean_tau_h",
)


class RunError(ValueError):
    """A run directory that cannot be read (missing or malformed file)."""


def write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` with :func:`lang2sym.io.atomic.atomic_write` (regular files atomically;
    symlinks, devices and FIFOs written through)."""
    with atomic_write(path, "wb") as out:
        out.write(data)


def write_json(path: str | os.PathLike, data: Any) -> None:
    write_bytes(path, (json.dumps(data, indent=2, sort_keys=False) + "\n").encode("utf-8"))


def write_log(path: str | os.PathLike, rows: Iterable[dict[str, Any]]) -> None:
    """A training log as CSV with the LOG_FIELDS columns (None is an empty cell)."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, LOG_FIELDS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in LOG_FIELDS})
    write_bytes(path, buffer.getvalue().encode("utf-8"))


def read_log(path: str | os.PathLike) -> list[dict[str, float | None]]:
    """A training log back as rows of floats (None for empty cells)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as exc:
        raise RunError(f"{path}: cannot read training log: {exc}") from exc
    try:
        return [{k: (float(v) if v not in ("", None) else None) for k, v in row.items()} for row in rows]
    except ValueError as exc:
        raise RunError(f"{path}: not a training log ({exc})") from exc


def read_config(run_dir: str | os.PathLike) -> dict[str, Any]:
    path = Path(run_dir) / CONFIG
    try:
        config = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise RunError(f"{run_dir}: not a training run directory ({CONFIG}: {exc})") from exc
    for key in ("profile", "mode", "env"):
        if key not in config:
            raise RunError(f"{path}: missing key {key!r}")
    return config


def load_model(run_dir: str | os.PathLike):
    """The run's PPO model (imports stable-baselines3)."""
    from stable_baselines3 import PPO

    path = Path(run_dir) / MODEL
    if not path.is_file():
        raise RunError(f"{run_dir}: no {MODEL} (train first: lang2sym sim train --out {run_dir})")
    return PPO.load(path, device="cpu")
