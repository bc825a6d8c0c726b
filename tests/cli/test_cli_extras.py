"""A missing optional extra is one line naming the install command, for every command that needs one.

Each case runs the CLI in a fresh process where the extra's module cannot be imported (``sys.modules[m] =
None``, which is how Python reports a module that is not installed: ModuleNotFoundError naming it).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

WAV = Path(__file__).parents[2] / "datasets" / "examples" / "guidance.wav"
SIM = "pip install torch==2.13.0, then pip install 'lang2sym[sim]'"

CASES = [
    (["sim", "train", "--out", "{tmp}/run", "--timesteps", "256"], "torch", "sim", SIM),
    (["sim", "train", "--out", "{tmp}/run"], "stable_baselines3", "sim", SIM),
    (["sim", "evaluate", "--policy", "random", "--episodes", "1"], "gymnasium", "sim", SIM),
    (["sim", "plot", "{tmp}", "--out", "{tmp}/p.png"], "gymnasium", "sim", SIM),
    (["analyze", str(WAV)], "soundfile", "audio", "pip install 'lang2sym[audio]'"),
    (["analyze", str(WAV)], "pocketsphinx", "audio", "pip install 'lang2sym[audio]'"),
    (["analyze", str(WAV), "--plot", "{tmp}/p.png", "-t", "go straight"], "matplotlib", "plot", "plot]'"),
    (["dataset", "show", "--floorplan", "family_house", "--out", "{tmp}/r.png"], "matplotlib", "plot", "plot]'"),
]


@pytest.mark.parametrize(("args", "module", "extra", "install"), CASES)
def test_a_missing_extra_is_one_line_naming_the_install_command(tmp_path, args, module, extra, install):
    code = (
        f"import sys; sys.modules[{module!r}] = None\n"
        "from lang2sym.cli.app import main\nsys.argv = ['lang2sym', *sys.argv[1:]]\nmain()\n"
    )
    argv = [a.format(tmp=tmp_path) for a in args]
    proc = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, timeout=300)
    command = " ".join(["lang2sym", *[a for a in args[:2] if not a.startswith(("-", "/", "{"))]])
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert proc.stderr.splitlines() == [
        f"{command}: error: this needs the '{extra}' extra ({module} is not installed): "
        + (install if install.startswith("pip") else f"pip install 'lang2sym[{extra}]'")
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no run folder, no image
