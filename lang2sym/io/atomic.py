"""Writing output files safely: :func:`atomic_write` (and :func:`save_figure` for matplotlib figures).

A regular file (or a new path) is written to a temporary file beside it and renamed into place only when all
went well, so a failed or interrupted run never leaves a half-written file. A device (``/dev/null``), a FIFO,
a socket or a symlink is written through instead: renaming over it would replace ``/dev/null`` with a regular
file (as root) or cut a symlink.
"""

from __future__ import annotations

import os
import re
import secrets
import signal
import stat
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

#: Signals that end the process: while a temporary file exists they raise :class:`Terminated` instead, so
#: that the file is removed. SIGINT already raises KeyboardInterrupt.
_FATAL_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


_STANDARD_STREAMS = {"/dev/stdin": 0, "/dev/stdout": 1, "/dev/stderr": 2}
_FD_PATH = re.compile(r"/(?:dev/fd|proc/self/fd)/(\d+)")


class Terminated(SystemExit):
    """Raised by a fatal signal (SIGTERM, SIGHUP) inside :func:`atomic_write`; exit code 128 + signal."""

    def __init__(self, signum: int):
        super().__init__(128 + signum)
        self.signum = signum


@contextmanager
def atomic_write(
    path: str | os.PathLike, mode: str = "w", encoding: str = "utf-8", newline: str | None = None
) -> Iterator[IO[Any]]:
    """Open ``path`` for writing (``mode`` "w" for text, "wb" for bytes) and yield the stream.

    A regular file or a new path is replaced atomically when the block ends without an exception: an existing
    file keeps its permission bits, a new one gets those the umask allows. On any exception, and on SIGTERM or
    SIGHUP (turned into :class:`Terminated` while the block runs, if no handler was installed), the temporary
    file is removed and the old file is left as it was. A symlink, a device, a FIFO or a socket is opened and
    written directly (the link is followed, never replaced); ``/dev/stdout``, ``/dev/fd/N`` and the like write
    to that descriptor. Errors are OSErrors naming ``path``.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"mode must be 'w' or 'wb', got {mode!r}")
    text = {"encoding": encoding, "newline": newline} if mode == "w" else {}
    target = Path(path)
    if (fd := _descriptor_named(target)) is not None:  # write to the descriptor as the shell does
        with open(os.dup(fd), mode, **text) as out:
            yield out
        return
    if not replaced_atomically(target):  # a directory too: open() says IsADirectoryError
        with open(target, mode, **text) as out:
            yield out
        return
    with fatal_signals_raise():
        tmp = target.with_name(f".{target.name}.{secrets.token_hex(4)}.tmp")
        try:
            try:
                # 0o666 and O_EXCL: the kernel applies the umask (and a default ACL) as for any new file.
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            except OSError as exc:  # name the file asked for, not the temporary one
                raise OSError(exc.errno, exc.strerror, str(path)) from None
            with open(fd, mode, **text) as out:
                yield out
                out.flush()
                os.fsync(out.fileno())
                if target.exists():
                    os.fchmod(fd, stat.S_IMODE(target.stat().st_mode))
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise


def save_figure(figure: Any, path: str | os.PathLike, **savefig: Any) -> None:
    """Write a matplotlib ``figure`` to ``path`` with :func:`atomic_write`, in the format its suffix names
    (PNG without one); ``savefig`` goes to ``Figure.savefig``. A ValueError lists the formats when
    matplotlib cannot write the one asked for."""
    fmt = Path(path).suffix.lstrip(".").lower() or "png"
    supported = figure.canvas.get_supported_filetypes()
    if fmt not in supported:
        raise ValueError(f"cannot write {fmt!r} images; use one of {', '.join(sorted(supported))}")
    with atomic_write(path, "wb") as stream:
        figure.savefig(stream, format=fmt, **savefig)


def _descriptor_named(path: Path) -> int | None:
    """N for /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N. Reopening those would truncate a file
    the shell opened for appending (``>> log``), so the descriptor itself is written to."""
    name = os.path.abspath(path)
    if name in _STANDARD_STREAMS:
        return _STANDARD_STREAMS[name]
    match = _FD_PATH.fullmatch(name)
    return int(match.group(1)) if match else None


def file_identity(path: str | os.PathLike) -> tuple[int, int] | None:
    """(device, inode) of the file ``path`` names, symlinks followed: two paths with the same identity are
    the same file (hard links too). None for a path that does not exist or cannot be looked at."""
    try:
        st = os.stat(path)
    except (OSError, TypeError, ValueError):  # TypeError: not a path at all (an in-memory recording)
        return None
    return st.st_dev, st.st_ino


def replaced_atomically(path: str | os.PathLike) -> bool:
    """Whether :func:`atomic_write` replaces ``path`` atomically: a regular file (no symlink) or nothing."""
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except FileNotFoundError:
        return True


@contextmanager
def fatal_signals_raise() -> Iterator[None]:
    """Turn SIGTERM/SIGHUP into :class:`Terminated` for the block, where the default handler would kill
    (so that the block's clean-up runs: a temporary file or folder is removed)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {}
    for signum in _FATAL_SIGNALS:
        if signal.getsignal(signum) == signal.SIG_DFL:
            previous[signum] = signal.signal(signum, _raise_terminated)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def _raise_terminated(signum: int, frame: object) -> None:
    raise Terminated(signum)
