"""Where a command's output goes (stdout or a file written through lang2sym.io.atomic), its progress bar and
its closing count: one copy for every command that writes records."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import IO

import typer

from lang2sym.io.atomic import Terminated, atomic_write, replaced_atomically

from .errors import fail, say

PROGRESS_MIN = 200  # show a progress bar only for inputs at least this long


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


@contextmanager
def progress(total: int | None, label: str, minimum: int = PROGRESS_MIN) -> Iterator[Callable[[int], None]]:
    """A progress bar on a terminal's stderr for ``total`` items (none for fewer than ``minimum``, or when
    stderr is not a terminal); yields the function that advances it."""
    if total is None or total < minimum or not sys.stderr.isatty():
        yield lambda k: None
        return
    with typer.progressbar(length=total, label=label, file=sys.stderr) as bar:
        yield bar.update


def count(n: int, noun: str) -> str:
    """``1 record``, ``2 records``."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def summary(n: int, bad: int, noun: str = "record") -> None:
    """Say how many records were written and how many were bad; exit 1 when some were."""
    say(f"{count(n, noun)}, {bad} bad" if bad else count(n, noun))
    if bad:
        raise typer.Exit(1)
