"""`lang2sym sim train|evaluate|plot`: a short real PPO run, its saved files, the reports, errors, --help."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from lang2sym.cli.app import app  # noqa: E402
from lang2sym.cli.sim_cmd import POLICY_HELP, PROFILE_HELP  # noqa: E402
from typer.testing import CliRunner  # noqa: E402

from lang2sym.sim.evaluate import METRICS  # noqa: E402
from lang2sym.sim.policies import BASELINES  # noqa: E402
from lang2sym.sim.profiles import PROFILES  # noqa: E402
from lang2sym.sim.runs import LOG_FIELDS, read_log, write_bytes  # noqa: E402

runner = CliRunner()


def sim(*args):
    return runner.invoke(app, ["sim", *args])


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A real (short) training run: 4 envs x 256 steps x 2 rollouts, the symbolizer in the loop."""
    out = tmp_path_factory.mktemp("run") / "office"
    result = sim(
        "train",
        "--profile",
        "office",
        "--timesteps",
        "2048",
        "--seed",
        "3",
        "--out",
        str(out),
        "--n-envs",
        "4",
        "--mode",
        "gated",
    )
    assert result.exit_code == 0, result.output
    assert "trained 2,048 steps" in result.stdout
    return out


def test_train_saves_model_config_and_logs(run_dir):
    assert sorted(p.name for p in run_dir.iterdir()) == [
        "config.json",
        "model.zip",
        "random_log.csv",
        "training_log.csv",
    ]
    config = json.loads((run_dir / "config.json").read_text())
    assert (config["profile"], config["mode"], config["hearing"], config["seed"]) == (
        "office",
        "gated",
        "symbolizer",
        3,
    )
    assert (
        config["timesteps"] == 2048
        and config["ppo"]["n_envs"] == 4
        and config["ppo"]["learning_rate"] == 1e-3
    )
    assert config["env"]["reward"]["scheme"] == "calibrated" and config["utterances_symbolized"] > 0
    assert config["env"]["split"] == "train" and config["env"]["memory"] is True
    header = (run_dir / "training_log.csv").read_text().splitlines()[0]
    assert header.split(",") == list(LOG_FIELDS)
    rows = read_log(run_dir / "training_log.csv")
    assert len(rows) == config["episodes"] > 50
    assert rows[-1]["timesteps"] <= 2048 and {r["success"] for r in rows} <= {0.0, 1.0}
    assert any(r["mean_tau_r"] is not None for r in rows)  # the callback logged tau_r
    assert len(read_log(run_dir / "random_log.csv")) > 50


def test_evaluate_a_trained_run_as_json(run_dir):
    result = sim("evaluate", "--policy", str(run_dir), "--episodes", "20", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert list(report) == [*METRICS, "success_interval", "seeds", "trust"] and report["episodes"] == 20
    assert 0.0 <= report["success_interval"][0] <= report["success_rate"] <= report["success_interval"][1]
    assert set(report["trust"]) >= {
        "follow_rate_right",
        "follow_rate_wrong",
        "follow_rate_low_tau_h",
        "auc_follow_right",
        "corr_tau_r_tau_h",
    }
    other = sim(
        "evaluate", "--policy", str(run_dir), "--episodes", "5", "--profile", "mall", "--mode", "paper"
    )
    assert other.exit_code == 0
    assert "learned on mall (mode paper, hearing symbolizer, split heldout)" in other.stdout
    argmax = sim("evaluate", "--policy", str(run_dir), "--episodes", "20", "--json", "--decode", "argmax")
    assert argmax.exit_code == 0, argmax.output
    assert list(json.loads(argmax.stdout))[: len(METRICS)] == list(METRICS)
    bad = sim("evaluate", "--policy", str(run_dir), "--episodes", "2", "--decode", "sample")
    assert bad.exit_code == 2 and "--decode must be one of outcome, argmax, got 'sample'" in bad.stderr
    # a baseline ignores --decode, but a value that means nothing is still refused
    bad_baseline = sim("evaluate", "--policy", "gullible", "--episodes", "2", "--decode", "sample")
    assert bad_baseline.exit_code == 2 and "--decode must be one of" in bad_baseline.stderr


def test_evaluate_a_baseline_as_a_table():
    result = sim(
        "evaluate", "--policy", "gullible", "--profile", "misleading", "--episodes", "10", "--hearing", "true"
    )
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0] == "gullible on misleading (mode gated, hearing true, split heldout)"
    assert [line.split()[0] for line in lines[1 : 1 + len(METRICS)]] == list(METRICS)
    assert lines[1 + len(METRICS)].startswith("  success 95% interval")


def test_evaluate_pools_seeds_and_reads_the_split_and_the_policy_seed(run_dir):
    def report(*args):
        result = sim("evaluate", "--episodes", "12", "--json", *args)
        assert result.exit_code == 0, result.output
        return json.loads(result.stdout)

    one = report("--policy", str(run_dir))
    two = report("--policy", str(run_dir), "--policy", str(run_dir))
    assert two["seeds"] == 2 and two["success_rate"] == one["success_rate"]
    assert two["trust"]["decisions"] == 2 * one["trust"]["decisions"]
    heldout, train = report("--policy", "random"), report("--policy", "random", "--split", "train")
    assert heldout != train
    assert report("--policy", "random", "--policy-seed", "1") != heldout  # the policy's own stream
    assert report("--policy", "random") == heldout  # and reproducible


def test_ablate_reports_normal_constant_and_shuffled_with_intervals(run_dir):
    result = sim("ablate", str(run_dir), "--profile", "office", "--episodes", "10", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert list(report) == ["normal", "tau_h_constant", "tau_h_shuffled"]
    for entry in report.values():
        low, high = entry["success_interval"]
        assert low <= entry["success_rate"] <= high
    assert report["tau_h_constant"]["value"] == round(report["normal"]["mean_tau_h"], 4)
    assert set(report["tau_h_shuffled"]["drop"]) == {"mean", "interval", "seeds"}


def test_ablate_retrain_adds_a_run_trained_without_tau_h(tmp_path):
    run = tmp_path / "tiny"
    trained = sim(
        "train",
        "--profile",
        "office",
        "--timesteps",
        "512",
        "--n-envs",
        "2",
        "--out",
        str(run),
        "--no-progress",
    )
    assert trained.exit_code == 0, trained.output
    result = sim("ablate", str(run), "--episodes", "4", "--retrain", "--json")
    assert result.exit_code == 0, result.output
    assert "retrained_without_tau_h" in json.loads(result.stdout)
    config = json.loads((tmp_path / "tiny-no-tau_h" / "config.json").read_text())
    assert config["env"]["tau_h_ablation"] == "constant:0.5" and config["seed"] == 0


def test_replay_writes_the_gif_of_one_episode(run_dir, tmp_path):
    out = tmp_path / "ep.gif"
    result = sim("replay", str(run_dir), "--episode", "1", "--out", str(out))
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:6] == b"GIF89a" and [p.name for p in tmp_path.iterdir()] == ["ep.gif"]
    bad = sim("replay", str(run_dir), "--out", str(tmp_path / "ep.mp4"))
    assert bad.exit_code == 2 and "only .gif" in bad.stderr


def test_plot_draws_a_png(run_dir, tmp_path):
    out = tmp_path / "curves.png"
    result = sim("plot", str(run_dir), "--out", str(out), "--window", "20")
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["curves.png"]  # no temporary file left


def test_plot_in_a_format_matplotlib_cannot_write_is_exit_2(run_dir, tmp_path):
    out = tmp_path / "curves.xyz"
    result = sim("plot", str(run_dir), "--out", str(out))
    assert result.exit_code == 2 and f"--out {out}: cannot write 'xyz' images" in result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args, message",
    [
        (["evaluate", "--policy", "trusting"], "unknown policy 'trusting'"),
        (["evaluate", "--policy", "random", "--profile", "lab"], "unknown profile 'lab'"),
        (["evaluate", "--policy", "random", "--mode", "lazy"], "mode must be one of paper, gated"),
        (["train", "--out", "x", "--hearing", "telepathy"], "hearing must be one of"),
        (["plot", "no/such/run", "--out", "x.png"], "not a training run directory"),
    ],
)
def test_bad_input_is_a_clear_error(args, message):
    result = sim(*args)
    assert result.exit_code == 2 and message in result.stderr


def test_a_run_directory_without_a_model_is_an_error(run_dir, tmp_path):
    (tmp_path / "config.json").write_text((run_dir / "config.json").read_text())
    result = sim("evaluate", "--policy", str(tmp_path))
    assert result.exit_code == 2 and "no model.zip" in result.stderr


def test_help_texts_name_every_profile_and_baseline():
    assert PROFILE_HELP == ", ".join(list(PROFILES)[:-1]) + " or " + list(PROFILES)[-1]
    assert all(name in POLICY_HELP for name in BASELINES)


def test_files_are_replaced_atomically_and_symlinks_written_through(tmp_path):
    target = tmp_path / "log.csv"
    target.write_text("old")
    write_bytes(target, b"new")
    assert target.read_bytes() == b"new" and [p.name for p in tmp_path.iterdir()] == ["log.csv"]
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    write_bytes(link, b"through")
    assert link.is_symlink() and target.read_bytes() == b"through"


def test_sim_help_imports_no_heavy_module():
    """`sim --help` and its commands' --help load neither torch, SB3, gymnasium nor spaCy."""
    heavy = ("torch", "stable_baselines3", "gymnasium", "spacy", "matplotlib", "pandas")
    for args in (["sim", "--help"], ["sim", "train", "--help"], ["sim", "evaluate", "--help"]):
        code = (
            "import sys; from lang2sym.cli.app import main; sys.argv = ['lang2sym', *sys.argv[1:]]\n"
            "try:\n    main()\nexcept SystemExit as exc:\n    assert exc.code in (0, None), exc.code\n"
            f"print([m for m in {heavy!r} if m in sys.modules])"
        )
        out = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, check=True)
        assert out.stdout.splitlines()[-1] == "[]", (args, out.stdout[-300:])
    script = Path(sys.executable).with_name("lang2sym")
    result = subprocess.run(
        [str(script), "sim", "--help"], capture_output=True, text=True, env={**os.environ, "COLUMNS": "100"}
    )
    assert result.returncode == 0 and "train" in result.stdout and "evaluate" in result.stdout
