"""Opening text input: the whole file is checked, in chunks, before a line of it is used.

A file that cannot be decoded is refused before any output is written, with the true position of the fault:
the byte offset from the start of the file (a UTF-8 byte-order mark included) and the line. UTF-8 (with or
without a byte-order mark) is the input encoding; UTF-16 and UTF-32 are read when a byte-order mark says which
they are. A NUL character anywhere marks a binary file. A stream that cannot seek (stdin, a FIFO) is copied to
a spooled temporary file while it is checked, so that it can be read again from the start.
"""

from __future__ import annotations

import codecs
import io
import os
import tempfile
from dataclasses import dataclass
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import IO, BinaryIO

CHUNK = 1 << 20  # bytes checked at a time: memory stays flat whatever the file's size
_SPOOL_MAX = 8 << 20  # a non-seekable stream stays in memory up to this size, then goes to a temporary file

# (byte-order mark, encoding to read with, codec of the bytes after the mark); UTF-32 LE first: its mark
# starts with UTF-16 LE's.
_BOMS = (
    (codecs.BOM_UTF32_LE, "utf-32", "utf-32-le"),
    (codecs.BOM_UTF32_BE, "utf-32", "utf-32-be"),
    (codecs.BOM_UTF16_LE, "utf-16", "utf-16-le"),
    (codecs.BOM_UTF16_BE, "utf-16", "utf-16-be"),
)


class TextFileError(ValueError):
    """A file that cannot be read as text; the message names it and says what is wrong, and where."""


@dataclass
class TextFile:
    """An open, checked text file: ``stream`` reads it from the start, line endings untranslated."""

    stream: IO[str]
    encoding: str  # "utf-8", "utf-16" or "utf-32"
    lines: int  # how many line feeds it holds

    def __enter__(self) -> TextFile:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stream.close()


def open_text(source: str | os.PathLike | Traversable | BinaryIO, name: str | None = None) -> TextFile:
    """Check ``source`` (a path, a package resource or a binary stream such as ``sys.stdin.buffer``) whole
    and open it as text. ``name`` (default: the path) names it in errors. Raises :class:`TextFileError`."""
    name = name or str(source)
    raw = _open_binary(source, name)
    try:
        if raw.seekable():
            start = raw.tell()
            encoding, lines = _check(raw, name)
            raw.seek(start)
        else:
            spool = tempfile.SpooledTemporaryFile(_SPOOL_MAX)
            encoding, lines = _check(raw, name, copy_to=spool)
            spool.seek(0)
            raw.close()
            raw = spool
    except BaseException:
        raw.close()
        raise
    stream = _text_stream(raw, "utf-8-sig" if encoding == "utf-8" else encoding)
    return TextFile(stream, encoding, lines)


def _text_stream(raw: IO[bytes], encoding: str) -> IO[str]:
    return io.TextIOWrapper(raw, encoding=encoding, errors="strict", newline="")  # type: ignore[arg-type]


def _open_binary(source: str | os.PathLike | Traversable | BinaryIO, name: str) -> IO[bytes]:
    if isinstance(source, str | os.PathLike):
        path = Path(source)
        if not path.exists():
            raise TextFileError(f"{name}: no such file")
        if path.is_dir():
            raise TextFileError(f"{name}: is a directory, not a file")
        source = path
    elif not isinstance(source, Traversable):
        return source
    try:
        return source.open("rb")
    except OSError as exc:
        raise TextFileError(f"{name}: cannot read: {exc.strerror or exc}") from exc


def _read(raw: IO[bytes], name: str) -> bytes:
    try:
        return raw.read(CHUNK)
    except OSError as exc:
        raise TextFileError(f"{name}: cannot read: {exc.strerror or exc}") from exc


def _check(raw: IO[bytes], name: str, copy_to: IO[bytes] | None = None) -> tuple[str, int]:
    """(encoding, line feeds) of the whole stream, read to its end; a TextFileError on the first fault."""
    head = _read(raw, name)
    while 0 < len(head) < 4 and (more := _read(raw, name)):  # a short read must not hide a byte-order mark
        head += more
    found = ((enc, codec, len(mark)) for mark, enc, codec in _BOMS if head.startswith(mark))
    encoding, codec, bom = next(found, ("utf-8", "utf-8", 0))
    decoder = codecs.getincrementaldecoder(codec)("strict")
    offset, lines, body = bom, 0, head[bom:]  # offset: of the first byte not yet given to the decoder
    final = not head
    if copy_to is not None:
        copy_to.write(head)
    while True:
        pending = decoder.getstate()[0]  # the bytes of a character cut by the previous chunk
        at = offset - len(pending)  # where the decoded text starts in the file
        try:
            text = decoder.decode(body, final)
        except UnicodeDecodeError as exc:
            line = lines + 1 + codecs.decode(exc.object[: exc.start], codec).count("\n")
            where = f"{exc.reason} at byte offset {at + exc.start} (line {line})"
            if encoding == "utf-8":
                problem = (
                    f"is not UTF-8 text: {where}; convert it to UTF-8 first (iconv -f ITS-ENCODING -t UTF-8)"
                )
            else:
                problem = f"is not valid {encoding.upper()} text (its byte-order mark says it is): {where}"
            raise TextFileError(f"{name}: {problem}") from None
        nul = text.find("\0")
        if nul >= 0:
            where = at + len(text[:nul].encode(codec))
            line = lines + 1 + text.count("\n", 0, nul)
            raise TextFileError(
                f"{name}: looks like a binary file, not text (a NUL character at byte offset {where}, line "
                f"{line}){_utf16_hint(head) if where < len(head) else ''}"
            )
        lines += text.count("\n")
        if final:
            return encoding, lines
        offset += len(body)
        body = _read(raw, name)
        final = not body
        if copy_to is not None:
            copy_to.write(body)


def _utf16_hint(head: bytes) -> str:
    """A hint when NUL bytes sit at every other position, as in UTF-16 text without a byte-order mark."""
    for order, zeros in (("LE", head[1::2]), ("BE", head[0::2])):
        if len(zeros) >= 2 and zeros.count(0) >= 0.9 * len(zeros):
            return f"; if it is UTF-16 without a byte-order mark, convert it: iconv -f UTF-16{order} -t UTF-8"
    return ""
