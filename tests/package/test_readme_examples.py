"""The README's command lines name files that ship and commands that exist (one named transcripts.jsonl,
which no sample was; `show ID` gave no way to find an ID)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from lang2sym.cli.app import app
from typer.testing import CliRunner

ROOT = Path(__file__).parents[2]
OUTPUTS = {"--output", "-o", "--out", "--html", "--plot"}


def readme_commands() -> list[list[str]]:
    blocks = re.findall(r"```sh\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    lines = [line.split("  #")[0].strip() for block in blocks for line in block.splitlines()]
    return [shlex.split(line) for line in lines if line.startswith("lang2sym ") and "|" not in line]


@pytest.mark.parametrize("argv", readme_commands(), ids=lambda a: " ".join(a[:3]))
def test_a_readme_command_reads_only_shipped_files_and_exists(argv):
    inputs = [a for k, a in enumerate(argv) if "/" in a and "." in a and argv[k - 1] not in OUTPUTS]
    inputs = [a for a in inputs if not a.startswith("runs/")]  # written by the `sim train` line above
    assert all((ROOT / a).is_file() for a in inputs), inputs
    words = [a for a in argv[1:3] if not a.startswith("-") and " " not in a and "/" not in a]
    result = CliRunner().invoke(app, [*words, "--help"])
    assert result.exit_code == 0, (words, result.output)


def test_the_entry_id_of_the_show_example_is_listed():
    shown = next(a for a in readme_commands() if a[1:3] == ["dataset", "show"])
    listed = CliRunner().invoke(app, ["dataset", "list"]).stdout
    assert any(line.startswith(shown[3] + "\t") for line in listed.splitlines())
