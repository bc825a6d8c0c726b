"""benchmarks/sim_results.py's grid: the same results serially and as Dask tasks on a LocalCluster."""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")
pytest.importorskip("dask.distributed")

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "sim_results.py"


def load_script():
    spec = importlib.util.spec_from_file_location("sim_results", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def tiny_args(runs: Path, serial: bool) -> argparse.Namespace:
    return argparse.Namespace(
        timesteps=512,
        seeds=[0],
        ladder_seeds=1,
        ladder=["gated"],
        few_seeds=1,
        episodes=3,
        jobs=2,
        scheduler=None,
        serial=serial,
        runs_dir=runs,
        reuse=False,
        ppo={"n_envs": 2, "n_steps": 256, "batch_size": 128},
    )


def test_the_grid_gives_the_same_results_serially_and_on_dask(tmp_path):
    script = load_script()
    serial = script.run_grid(tiny_args(tmp_path / "serial", True))
    dask = script.run_grid(tiny_args(tmp_path / "dask", False))
    assert serial["cells"].keys() == dask["cells"].keys() and len(serial["cells"]) > 20
    for key, cell in serial["cells"].items():
        other = dask["cells"][key]
        assert (cell["success"], cell["reward"], cell["trust"]) == (
            other["success"],
            other["reward"],
            other["trust"],
        ), key
    assert serial["thresholds"] == dask["thresholds"] and serial["ablation"] == dask["ablation"]
    assert {"misleading|gated-memory|heldout", "misleading|gated:gullible|plan"} <= serial["cells"].keys()
