"""A training run's directory: the model, the run's config (JSON) and the training logs (CSV).

    DIR/model.zip          the stable-baselines3 PPO model
    DIR/config.json        profile, mode, hearing, env arguments, RewardConfig, PPO settings, seed, timing
    DIR/training_log.csv   one row per training episode (LOG_FIELDS)
    DIR/random_log.csv     the same for random exploration over as many steps (the plots' baseline)

A run is written as a unit (:func:`new_run`): into a temporary folder beside DIR, renamed to DIR at the end,
so an interrupted or failed run leaves an existing DIR as it was and no partial folder; the training log
is appended to inside that folder as training goes. Single files (:func:`write_json`, :func:`write_bytes`)
are written atomically; an existing symlink, device or FIFO is written through, never replaced.
"""

from __future__ import annotations

import csv
import io
import json
import os
import secrets
import shutil
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from lang2sym.io.atomic import atomic_write, fatal_signals_raise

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
    """A run directory that cannot be read (missing or malformed file), or that a new run may not replace."""


@contextmanager
def new_run(out: str | os.PathLike, overwrite: bool = False) -> Iterator[Path]:
    """Yield a new temporary folder beside ``out`` to write a run into; when the block ends without an
    exception it becomes ``out`` (a symlink is followed). On an exception, Ctrl-C or SIGTERM/SIGHUP the
    folder is removed and ``out`` is left as it was. A ``out`` holding anything is a RunError unless
    ``overwrite``: then the old folder is moved aside, the new one renamed in, and the old one deleted."""
    target = check_new_run(out, overwrite)
    target.parent.mkdir(parents=True, exist_ok=True)
    with fatal_signals_raise():
        folder = target.with_name(f".{target.name}.{secrets.token_hex(4)}.tmp")
        folder.mkdir()  # mode 0o777 less the umask, as any new folder
        try:
            yield folder
            _move_into_place(folder, target)
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise


def check_new_run(out: str | os.PathLike, overwrite: bool = False) -> Path:
    """The folder a new run at ``out`` goes to (symlinks followed); a RunError if it may not go there."""
    target = Path(os.path.realpath(out))
    if target.exists() and not target.is_dir():
        raise RunError(f"{out} exists and is not a directory")
    if target.is_dir() and any(target.iterdir()) and not overwrite:
        what = "a training run" if (target / CONFIG).exists() else "files"
        raise RunError(f"{out} already holds {what}; give --overwrite to replace it, or another folder")
    return target


def _move_into_place(folder: Path, target: Path) -> None:
    """Rename ``folder`` to ``target``; an existing non-empty ``target`` is moved aside first, put back if
    the rename fails, and deleted after it."""
    if not target.is_dir() or not any(target.iterdir()):
        os.replace(folder, target)  # an empty folder is replaced in one step
        return
    old = target.with_name(f".{target.name}.{secrets.token_hex(4)}.old")
    os.rename(target, old)
    try:
        os.rename(folder, target)
    except BaseException:
        os.rename(old, target)
        raise
    shutil.rmtree(old, ignore_errors=True)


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


def append_log(path: str | os.PathLike, rows: Iterable[dict[str, Any]]) -> None:
    """Append rows to a CSV training log, with the header if the file is new: the log of a run being
    written, inside its :func:`new_run` folder (where no reader sees it until the run is whole)."""
    path = Path(path)
    new = not path.exists()
    with open(path, "a", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, LOG_FIELDS, extrasaction="ignore", lineterminator="\n")
        if new:
            writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in LOG_FIELDS})


def read_log(path: str | os.PathLike) -> list[dict[str, float | None]]:
    """A training log back as rows of floats (None for empty cells); a RunError for a file that is not
    one (another header, a row of the wrong width, a cell that is not a number)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames or []
            missing = [k for k in LOG_FIELDS if k not in header]
            if missing:
                raise RunError(f"{path}: not a training log (no column {', '.join(missing)})")
            return [_log_row(row, reader.line_num, path) for row in reader]
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise RunError(f"{path}: cannot read training log: {exc}") from exc


def _log_row(row: dict, line: int, path: str | os.PathLike) -> dict[str, float | None]:
    if None in row or None in row.values():  # more cells than the header (under None), or fewer
        raise RunError(f"{path}: line {line}: not a training log row (wrong number of cells)")
    try:
        return {k: (float(v) if v != "" else None) for k, v in row.items()}
    except ValueError as exc:
        raise RunError(f"{path}: line {line}: not a training log row ({exc})") from exc


#: The keys of a run's config.json that evaluation reads, and their JSON types.
CONFIG_TYPES = {"profile": str, "mode": str, "env": dict}


def read_config(run_dir: str | os.PathLike) -> dict[str, Any]:
    """A run's config.json; a RunError if it cannot be read or lacks a key (or has one of the wrong type)."""
    path = Path(run_dir) / CONFIG
    try:
        config = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise RunError(f"{run_dir}: not a training run directory ({CONFIG}: {exc})") from exc
    if not isinstance(config, dict):
        raise RunError(f"{path}: not a run's config (a JSON {type(config).__name__}, not an object)")
    for key, kind in CONFIG_TYPES.items():
        if key not in config:
            raise RunError(f"{path}: missing key {key!r}")
        if not isinstance(config[key], kind):
            raise RunError(f"{path}: {key!r} is a {type(config[key]).__name__}, not a {kind.__name__}")
    return config


def load_model(run_dir: str | os.PathLike):
    """The run's PPO model (imports stable-baselines3); a RunError if model.zip is missing or not a model."""
    from stable_baselines3 import PPO

    path = Path(run_dir) / MODEL
    if not path.is_file():
        raise RunError(f"{run_dir}: no {MODEL} (train first: lang2sym sim train --out {run_dir})")
    try:
        return PPO.load(path, device="cpu")
    except Exception as exc:  # a damaged zip fails anywhere in zipfile, torch or SB3, with any type
        raise RunError(f"{path}: not a readable PPO model ({type(exc).__name__}: {exc})") from None
