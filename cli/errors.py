"""Messages on stderr, prefixed by the command that says them: ``lang2sym dataset eval: error: ...``.

Every command (symbolize, analyze, dataset, eval, sim) reports through :func:`fail`, :func:`failing_on` and
:func:`missing_extra`: one line, bounded in length, never a traceback.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from importlib import import_module
from typing import Any, NoReturn

import typer

#: Longest message printed (an error that quotes its input, e.g. a whole transcript, is cut to this).
MAX_MESSAGE = 500

#: The optional extra that provides each module lang2sym imports lazily, and how to install it.
EXTRA_OF_MODULE = {
    "torch": "sim",
    "stable_baselines3": "sim",
    "gymnasium": "sim",
    "soundfile": "audio",
    "soxr": "audio",
    "pocketsphinx": "audio",
    "matplotlib": "plot",
    "dask": "dask",
    "distributed": "dask",
}
INSTALL = {
    # torch first, pinned: unpinned, stable-baselines3 pulls a multi-GB CUDA build
    "sim": "pip install torch==2.13.0, then pip install 'lang2sym[sim]'",
}


def _current_context() -> Any:
    # typer 0.29 runs commands on its own copy of click (typer._click); older versions on click itself.
    for module in ("typer._click.globals", "click.globals"):
        try:
            ctx = import_module(module).get_current_context(silent=True)
        except ImportError:
            continue
        if ctx is not None:
            return ctx
    return None


def command_name() -> str:
    """``lang2sym`` and the (sub)command being run, whatever the program was called (``python -m ...``)."""
    names = []
    ctx = _current_context()
    while ctx is not None and ctx.parent is not None:
        names.append(ctx.info_name or "")
        ctx = ctx.parent
    return " ".join(["lang2sym", *reversed(names)])


def one_line(message: str, limit: int = MAX_MESSAGE) -> str:
    """``message`` on one line (line breaks as spaces), cut to ``limit`` characters and how many more."""
    flat = " ".join(message.split()) if "\n" in message or "\r" in message else message
    if len(flat) <= limit:
        return flat
    return f"{flat[:limit]}... ({len(flat) - limit:,} characters more)"


def say(message: str, command: str | None = None) -> None:
    """A line on stderr: ``lang2sym <command>: message`` (``command``: the running one)."""
    typer.echo(f"{command or command_name()}: {one_line(message)}", err=True)


def warn(message: str) -> None:
    say(f"warning: {message}")


def fail(message: str, code: int = 2, command: str | None = None) -> NoReturn:
    """Say what is wrong and exit with ``code`` (2: unreadable input or bad options)."""
    say(f"error: {message}", command)
    raise typer.Exit(code)


@contextmanager
def failing_on(*errors: type[BaseException], prefix: str = "", code: int = 2) -> Iterator[None]:
    """Turn the ``errors`` raised in the block into :func:`fail` (``prefix`` + the message)."""
    try:
        yield
    except errors as exc:
        fail(f"{prefix}{exc}", code)


def extra_for(exc: ModuleNotFoundError) -> str | None:
    """The optional extra whose absence raised ``exc`` (None: not a module of an extra)."""
    top = (exc.name or "").partition(".")[0]
    return EXTRA_OF_MODULE.get(top)


def missing_extra(exc: ModuleNotFoundError, command: str | None = None) -> NoReturn:
    """Exit 2 naming the extra to install for the module ``exc`` could not import (re-raise if none)."""
    extra = extra_for(exc)
    if extra is None:
        raise exc
    how = INSTALL.get(extra, f"pip install 'lang2sym[{extra}]'")
    top = (exc.name or "").partition(".")[0]
    fail(f"this needs the '{extra}' extra ({top} is not installed): {how}", command=command)
