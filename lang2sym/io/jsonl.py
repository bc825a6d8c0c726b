"""Reading JSON Lines: records end at a line feed only, with errors that name the file and line.

``str.splitlines()`` also splits at U+2028, U+2029 and U+0085, which may stand raw inside a JSON string
(lang2sym writes them so), and at ``\x0b``, ``\x0c``, ``\x1c``-``\x1e`` and a lone ``\r``: it cut records
in two and misnumbered the lines after them.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from importlib.resources.abc import Traversable
from typing import IO, Any

from .textfile import TextFileError, open_text

_CHUNK = 1 << 16  # characters read at a time


def split_lines(stream: IO[str]) -> Iterator[str]:
    """The lines of a text stream (opened with ``newline=""``), split at ``\\n`` only; one ``\\r`` before the
    ``\\n`` is dropped. A last line without a line feed counts."""
    pieces: list[str] = []  # the line being read, when it spans chunks
    while chunk := stream.read(_CHUNK):
        *complete, rest = chunk.split("\n")
        if complete:
            pieces.append(complete[0])
            complete[0] = "".join(pieces)
            for line in complete:
                yield line.removesuffix("\r")
            pieces = []
        pieces.append(rest)
    if last := "".join(pieces):
        yield last.removesuffix("\r")


def json_error(exc: json.JSONDecodeError) -> str:
    """The message for a line that is not JSON (json's own message ends in "at" for some errors)."""
    return f"not valid JSON: {exc.msg.removesuffix(' at')} at column {exc.colno}"


def parse_object(line: str) -> dict[str, Any]:
    """The JSON object on one line; a ValueError says what is wrong (not valid JSON, or not an object)."""
    try:
        item = json.loads(line)
    except json.JSONDecodeError as exc:
        raise ValueError(json_error(exc)) from exc
    if not isinstance(item, dict):
        raise ValueError(f"expected a JSON object, got {type(item).__name__}")
    return item


def json_objects(lines: Iterable[tuple[str, str]], error: type[Exception]) -> Iterator[dict[str, Any]]:
    """Parse ``(location, text)`` lines (location like ``file:12``) into dicts, skipping blank lines.

    A line that is not valid JSON, or not an object, raises ``error`` with its location.
    """
    for location, line in lines:
        if not line.strip():
            continue
        try:
            yield parse_object(line)
        except ValueError as exc:
            raise error(f"{location}: {exc}") from exc


def file_lines(
    file: str | os.PathLike | Traversable, name: str, error: type[Exception]
) -> Iterator[tuple[str, str]]:
    """``(name:N, line)`` for every line of a text file, checked whole first (lang2sym.io.textfile); a file
    that cannot be read raises ``error``."""
    try:
        text = open_text(file, name)
    except TextFileError as exc:
        raise error(str(exc)) from exc
    with text:
        for number, line in enumerate(split_lines(text.stream), 1):
            yield f"{name}:{number}", line
