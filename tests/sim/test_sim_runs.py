"""A run folder is written as a unit: whole or untouched, never an old model with a new log.

`sim train` trains into a temporary folder beside --out and renames it at the end; an existing run is refused
unless --overwrite; an interrupted or failed run leaves the old one byte for byte and no partial folder.
Bad seeds, damaged model files and config.json of the wrong types are one-line errors, exit 2.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from lang2sym.cli.app import app  # noqa: E402
from typer.testing import CliRunner  # noqa: E402

from lang2sym.sim.runs import LOG_FIELDS, RunError, append_log, new_run, read_log  # noqa: E402

runner = CliRunner()
SHORT = ["--timesteps", "256", "--n-envs", "1", "--no-progress", "--hearing", "true"]


def sim(*args):
    return runner.invoke(app, ["sim", *args])


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir()}


def leftovers(parent: Path) -> list[str]:
    return [p.name for p in parent.iterdir() if p.name.startswith(".")]


def copy_run(source: Path, run: Path) -> Path:
    run.mkdir()
    for name, data in snapshot(source).items():
        (run / name).write_bytes(data)
    return run


@pytest.fixture(scope="module")
def old_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "old"
    result = sim("train", "--out", str(out), "--seed", "1", *SHORT)
    assert result.exit_code == 0, result.output
    return out


def test_an_existing_run_is_refused_without_overwrite_and_replaced_with_it(old_run, tmp_path):
    run = copy_run(old_run, tmp_path / "run")
    before = snapshot(run)
    refused = sim("train", "--out", str(run), "--seed", "2", *SHORT)
    assert refused.exit_code == 2 and "already holds a training run; give --overwrite" in refused.stderr
    assert snapshot(run) == before
    replaced = sim("train", "--out", str(run), "--seed", "2", "--overwrite", *SHORT)
    assert replaced.exit_code == 0, replaced.output
    assert json.loads((run / "config.json").read_text())["seed"] == 2
    assert snapshot(run) != before and sorted(snapshot(run)) == sorted(before)
    assert leftovers(tmp_path) == []


def test_an_empty_folder_is_trained_into_and_a_symlink_followed(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "real")
    result = sim("train", "--out", str(tmp_path / "link"), "--seed", "0", *SHORT)
    assert result.exit_code == 0, result.output
    assert (tmp_path / "link").is_symlink() and (tmp_path / "real" / "model.zip").is_file()
    assert leftovers(tmp_path) == []


def _logging_folders(parent: Path) -> list[Path]:
    return [p for p in parent.glob(".run.*.tmp") if (p / "training_log.csv").exists()]


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_overwrite_leaves_the_old_run_and_no_partial_folder(old_run, tmp_path, signum, code):
    run = copy_run(old_run, tmp_path / "run")
    before = snapshot(run)
    command = [sys.executable, "-m", "lang2sym.cli.app", "sim", "train", "--out", str(run), "--overwrite"]
    proc = subprocess.Popen(
        [*command, "--timesteps", "1000000", "--n-envs", "1", "--no-progress", "--hearing", "true"],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not _logging_folders(tmp_path) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)  # until the first rollout's rows are in the temporary folder's log
    assert _logging_folders(tmp_path), "the run should be logging into its temporary folder by now"
    proc.send_signal(signum)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == code, stderr
    assert snapshot(run) == before
    assert leftovers(tmp_path) == []


def test_a_run_that_fails_leaves_no_folder(tmp_path):
    with pytest.raises(ZeroDivisionError):
        with new_run(tmp_path / "new") as folder:
            (folder / "training_log.csv").write_text("partial")
            raise ZeroDivisionError
    assert list(tmp_path.iterdir()) == []


def test_a_file_where_the_run_goes_is_refused(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(RunError, match="exists and is not a directory"):
        with new_run(tmp_path / "f"):
            pass


@pytest.mark.parametrize("command", ["train", "evaluate"])
@pytest.mark.parametrize("seed", ["-1", str(2**31), str(2**64)])
def test_a_seed_out_of_range_is_one_line_and_leaves_no_folder(tmp_path, command, seed):
    out = tmp_path / "run"
    args = ["--out", str(out), *SHORT] if command == "train" else ["--policy", "random", "--episodes", "1"]
    result = sim(command, *args, "--seed", seed)
    assert result.exit_code == 2, result.output
    assert result.stderr.splitlines() == [
        f"lang2sym sim {command}: error: --seed: the seed must be an integer from 0 to 2147483647, got {seed}"
    ]
    assert list(tmp_path.iterdir()) == []


def _cut_model(run: Path) -> None:
    data = (run / "model.zip").read_bytes()
    (run / "model.zip").write_bytes(data[: len(data) // 2])


def _garbage_model(run: Path) -> None:
    (run / "model.zip").write_bytes(b"not a zip at all\n" * 10)


def _edit_config(**changes):
    def edit(run: Path) -> None:
        config = json.loads((run / "config.json").read_text())
        for key, value in changes.items():
            if key.startswith("env_"):
                config["env"][key.removeprefix("env_")] = value
            else:
                config[key] = value
        (run / "config.json").write_text(json.dumps(config))

    return edit


@pytest.mark.parametrize(
    "damage, message",
    [
        (_cut_model, "model.zip: not a readable PPO model"),
        (_garbage_model, "model.zip: not a readable PPO model"),
        (_edit_config(env="office"), "'env' is a str, not a dict"),
        (_edit_config(profile=["office"]), "'profile' is a list, not a str"),
        (_edit_config(env_reward=[1, 2]), "config.json is not a run's"),
        (_edit_config(env_hops=7), "config.json is not a run's"),
        (_edit_config(env_world={"ask_radius": "far"}), "config.json is not a run's"),
        (_edit_config(env_mode=5), "config.json is not a run's"),
    ],
)
def test_a_damaged_run_is_a_one_line_error(old_run, tmp_path, damage, message):
    run = copy_run(old_run, tmp_path / "run")
    damage(run)
    result = sim("evaluate", "--policy", str(run), "--episodes", "1")
    assert result.exit_code == 2, result.output
    assert len(result.stderr.splitlines()) == 1 and message in result.stderr, result.stderr


@pytest.mark.parametrize(
    "log, message",
    [
        ("a,b\n1,2\n", "not a training log (no column timesteps"),
        (",".join(LOG_FIELDS) + "\n1,2,3\n", "line 2: not a training log row (wrong number of cells)"),
        (",".join(LOG_FIELDS) + "\n" + ",x" * (len(LOG_FIELDS) - 1) + "\n", "line 2: not a training log"),
        ("\xff\xfe garbage", "cannot read training log"),
    ],
)
def test_plot_of_a_malformed_log_is_exit_2_not_an_empty_curve(old_run, tmp_path, log, message):
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_bytes((old_run / "config.json").read_bytes())
    (run / "training_log.csv").write_bytes(log.encode("latin-1"))
    result = sim("plot", str(run), "--out", str(tmp_path / "p.png"))
    assert result.exit_code == 2 and message in result.stderr, result.stderr
    assert not (tmp_path / "p.png").exists()


def test_the_training_log_is_appended_to_not_rewritten(tmp_path):
    log = tmp_path / "training_log.csv"
    row = dict.fromkeys(LOG_FIELDS, 1)
    append_log(log, [row])
    inode = log.stat().st_ino
    append_log(log, [row, {**row, "mean_tau_r": None}])
    assert log.stat().st_ino == inode  # the same file, grown: not replaced each rollout
    assert log.read_text().splitlines()[0] == ",".join(LOG_FIELDS)
    assert len(read_log(log)) == 3 and read_log(log)[-1]["mean_tau_r"] is None
