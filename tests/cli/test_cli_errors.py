"""Errors are one line: a missing optional extra names the install command, for every command that needs
one; a message quoting a long input is cut.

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
    (["analyze", str(WAV), "--plot", "{tmp}/p.png", "-t", "go straight"], "matplotlib", "plot", "-"),
    (["dataset", "show", "--floorplan", "family_house", "--out", "{tmp}/r.png"], "matplotlib", "plot", "-"),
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
        + (install if install.startswith("pip") else f"pip install 'lang2sym[{extra}]'")  # "-": the usual
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no run folder, no image


def test_a_message_quoting_a_long_input_is_one_line_of_bounded_length():
    from lang2sym.cli.errors import MAX_MESSAGE, one_line

    quoted = "could not be aligned (transcript: '" + "go left\n" * 20_000 + "')"
    line = one_line(quoted)
    assert "\n" not in line and len(line) < MAX_MESSAGE + 40
    assert line.endswith(f"... ({len(' '.join(quoted.split())) - MAX_MESSAGE:,} characters more)")
    assert one_line("short: as it is") == "short: as it is"


def test_a_json_lines_manifest_on_stdin_is_read_as_json_lines(tmp_path):
    import json

    said = "Go straight down the hall, then take the second left."
    manifest = json.dumps({"audio": str(WAV), "transcript": said})
    proc = subprocess.run(
        [sys.executable, "-m", "lang2sym.cli.app", "analyze", "--manifest", "-"],
        input=manifest + "\n",
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    record = json.loads(proc.stdout)
    assert record["audio"]["source"] == "alignment" and record["symbols"] == ["U", "U", "L"]
    listed = subprocess.run(  # a file name a line, as before
        [sys.executable, "-m", "lang2sym.cli.app", "analyze", "--manifest", "-"],
        input=f"{WAV}\n",
        capture_output=True,
        text=True,
    )
    assert listed.returncode == 0 and json.loads(listed.stdout)["audio"]["source"] == "recognition"
