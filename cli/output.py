"""Where a command's output goes (stdout or a file written through lang2sym.io.atomic), its progress bar and
its closing count: one copy for every command that writes records."""

from __future__ import annotations

import os
import stat
import sys
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

import typer

from lang2sym.io.atomic import Terminated, atomic_write, file_identity, replaced_atomically

from .errors import fail, say

PROGRESS_MIN = 200  # show a progress bar only for inputs at least this long
LONG_AUDIO_S = 60.0  # show a progress bar for one recording only when it is at least this long


@contextmanager
def output_stream(path: str | None) -> Iterator[IO[str]]:
    """stdout for None or '-'; else the file, written atomically when it is a regular file
    (lang2sym.io.atomic). Ctrl-C or SIGTERM says whether the file was left as it was, then goes on up."""
    to_stdout = path is None or path == "-"
    try:
        if to_stdout:
            yield sys.stdout
            sys.stdout.flush()
            return
        with atomic_write(path) as out:
            yield out
    except BrokenPipeError:
        raise
    except (KeyboardInterrupt, Terminated):
        kept = not to_stdout and replaced_atomically(path)
        say("interrupted" + (f"; {path} is left as it was" if kept else ""))
        raise
    except OSError as exc:
        if to_stdout:
            raise
        fail(f"--output {path}: cannot write there: {exc.strerror or exc}")


OutputPath = str | os.PathLike | None


def check_outputs(
    files: dict[str, OutputPath], inputs: Iterable[OutputPath] = (), parents: bool = True
) -> None:
    """Refuse (exit 2), before any work is done, an output that would lose data or fail late: ``files``
    maps each output option (``--output``) to its path (None or ``-``: stdout). An output that is one of
    the ``inputs`` (the same file, through symlinks and hard links; a directory stands for every file in
    it), that is a directory, or whose directory does not exist (unless not ``parents``: the command makes
    it), is an error naming the option."""
    read = _identities(inputs)
    written: dict[str, str] = {}
    for option, path in files.items():
        if path is None or path == "-":
            if _stdout_identity() in read:
                fail(f"stdout is redirected to one of the input files; write to another file ({option} FILE)")
            continue
        where = f"{option} {path}"
        if file_identity(path) in read:
            fail(f"{where} is one of the input files: writing there would replace it; choose another file")
        if os.path.isdir(path):
            fail(f"{where} is a directory; give a file name")
        parent = Path(path).parent
        if parents and not parent.is_dir():
            fail(f"{where}: directory {parent} does not exist")
        real = os.path.realpath(path)
        if real in written and replaced_atomically(path):
            fail(f"{where} is also {written[real]}: give each output its own file")
        written[real] = option


def _identities(paths: Iterable[OutputPath]) -> set[tuple[int, int]]:
    """The identities of the files ``paths`` name; a directory's files (recursively) stand in for it."""
    found = set()
    for path in paths:
        if path is None or path == "-":
            continue
        if os.path.isdir(path):
            found.update(_identities(p for p in Path(path).rglob("*") if p.is_file()))
        elif os.path.isfile(path) and (identity := file_identity(path)) is not None:
            found.add(identity)  # regular files only: reading and writing /dev/null loses nothing
    return found


def _stdout_identity() -> tuple[int, int] | None:
    """stdout's file when it is a regular file (``> out.jsonl``), else None."""
    try:
        st = os.fstat(sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # no descriptor (a test runner's buffer)
        return None
    return (st.st_dev, st.st_ino) if stat.S_ISREG(st.st_mode) else None


@contextmanager
def progress(total: int | None, label: str, minimum: int = PROGRESS_MIN) -> Iterator[Callable[[int], None]]:
    """A progress bar on a terminal's stderr for ``total`` items (none for fewer than ``minimum``, or when
    stderr is not a terminal); yields the function that advances it."""
    if total is None or total < minimum or not sys.stderr.isatty():
        yield lambda k: None
        return
    with typer.progressbar(length=total, label=label, file=sys.stderr) as bar:
        yield bar.update


@contextmanager
def audio_progress(label: str, minimum_s: float = LONG_AUDIO_S) -> Iterator[Callable[[float, float], None]]:
    """A progress bar in seconds of audio for one recording, opened at the first report (when the length
    is known) if the recording is at least ``minimum_s`` long and stderr is a terminal; yields the
    ``progress(done_s, total_s)`` callback the audio front end calls."""
    bar = None
    shown = 0

    def report(done_s: float, total_s: float) -> None:
        nonlocal bar, shown
        if bar is None:
            if total_s < minimum_s or not sys.stderr.isatty():
                return
            bar = typer.progressbar(length=int(round(total_s)), label=label, file=sys.stderr)
            bar.__enter__()
        step = int(round(done_s)) - shown
        if step > 0:
            bar.update(step)
            shown += step

    try:
        yield report
    finally:
        if bar is not None:
            bar.__exit__(None, None, None)


def count(n: int, noun: str) -> str:
    """``1 record``, ``2 records``."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def summary(n: int, bad: int, noun: str = "record") -> None:
    """Say how many records were written and how many were bad; exit 1 when some were."""
    say(f"{count(n, noun)}, {bad} bad" if bad else count(n, noun))
    if bad:
        raise typer.Exit(1)
