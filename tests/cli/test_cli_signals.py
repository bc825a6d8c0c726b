"""A real `lang2sym symbolize` process, interrupted or cut off mid-run: exit codes and files left behind."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

COMMAND = [sys.executable, "-m", "lang2sym.cli.app", "symbolize"]


@pytest.fixture(scope="module")
def big_input(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("in") / "in.txt"
    path.write_text("turn left and then go straight\n" * 20_000)  # several seconds of work
    return path


def temporary_files(directory: Path) -> list[Path]:
    return [p for p in directory.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_mid_run_leaves_the_old_output_and_no_temporary_file(tmp_path, big_input, signum, code):
    out = tmp_path / "out.jsonl"
    out.write_text("precious\n")
    proc = subprocess.Popen(
        [*COMMAND, "--input", str(big_input), "--output", str(out)], stderr=subprocess.PIPE, text=True
    )
    deadline = time.monotonic() + 60
    while not temporary_files(tmp_path) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert temporary_files(tmp_path), "the run should be writing its temporary file by now"
    time.sleep(0.2)  # let it write some records
    proc.send_signal(signum)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == code, stderr
    assert out.read_text() == "precious\n"
    assert temporary_files(tmp_path) == []
    assert f"interrupted; {out} is left as it was" in stderr and "Traceback" not in stderr


def test_a_closed_pipe_ends_quietly_with_141(big_input):
    proc = subprocess.Popen(
        [*COMMAND, "--input", str(big_input)], stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    assert proc.stdout.readline().startswith(b'{"line": 1, ')
    proc.stdout.close()  # like `| head -1`
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 141
    assert stderr == b""
