"""Reading guidance records from .txt, .jsonl and .csv input, one record a line, with per-line errors."""

from __future__ import annotations

import csv
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from lang2sym.io.jsonl import parse_object, split_lines
from lang2sym.io.textfile import TextFile, TextFileError, open_text

FORMATS = ("txt", "jsonl", "csv")
#: Longest CSV field read, in characters (the csv module's default is 131,072). Longer guidance texts are
#: refused by the text limit (lang2sym.MAX_CHARS) with their own error record; carried columns may be longer.
CSV_FIELD_LIMIT = 1 << 20


class InputError(Exception):
    """An input file that cannot be read at all (missing, unreadable, binary, wrong encoding)."""


@dataclass(frozen=True)
class Record:
    """One input line: its 1-based number, the fields to carry through, and the text (the value of the key
    field: ``text`` for guidance, ``audio`` for a manifest's recording) or an error."""

    line: int
    fields: dict[str, Any]
    text: str | None
    error: str | None = None


def input_format(path: str, given: str | None) -> str:
    """The input format: ``given``, else the file's extension; stdin (``-``) defaults to txt."""
    if given:
        if given not in FORMATS:
            raise InputError(f"--input-format {given!r} is not one of {', '.join(FORMATS)}")
        return given
    if path == "-":
        return "txt"
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix in FORMATS:
        return suffix
    if suffix in ("json", "ndjson"):
        return "jsonl"
    raise InputError(
        f"{path}: cannot tell the format from the extension {suffix!r}; use .txt, .jsonl or .csv "
        "or give --input-format"
    )


def open_input(path: str, stdin: IO[bytes]) -> TextFile:
    """Open ``path`` (or stdin for ``-``) as text, checked whole first: a file that cannot be decoded is an
    InputError before any record is read (lang2sym.io.textfile)."""
    try:
        return open_text(stdin if path == "-" else path, "stdin" if path == "-" else path)
    except TextFileError as exc:
        raise InputError(str(exc)) from exc


def read_records(stream: IO[str], fmt: str, source: str, key: str = "text") -> Iterator[Record]:
    """Yield one :class:`Record` per input line (per CSV row); blank .jsonl lines are skipped. ``key`` is
    the field (column) that holds each record's string: a .txt line is that string whole."""
    try:
        if fmt == "csv":
            yield from _csv_records(stream, source, key)
            return
        for number, line in enumerate(split_lines(stream), 1):
            if fmt == "txt":
                yield Record(number, {}, line)
            elif line.strip():
                yield _json_record(number, line, key)
    except (UnicodeDecodeError, OSError) as exc:  # checked before: the file changed while being read
        raise InputError(f"{source}: cannot read it any more: {exc}") from exc


def _json_record(number: int, line: str, key: str) -> Record:
    try:
        data = parse_object(line)
    except ValueError as exc:
        return Record(number, {}, None, str(exc))
    text = data.get(key)
    if not isinstance(text, str):
        problem = (
            f"has no field '{key}'"
            if key not in data
            else f"field '{key}' is {type(text).__name__}, not a string"
        )
        return Record(number, data, None, f"record {problem}")
    return Record(number, data, text)


def _csv_records(stream: IO[str], source: str, key: str) -> Iterator[Record]:
    """A record per CSV row, numbered by the line the row starts on; a row the csv module cannot parse (a
    field over :data:`CSV_FIELD_LIMIT`) becomes an error record and the rows after it are read on."""
    csv.field_size_limit(max(csv.field_size_limit(), CSV_FIELD_LIMIT))
    reader = csv.reader(stream)
    header = next(reader, None)
    if header is None or key not in header:
        raise InputError(f"{source}: CSV has no '{key}' column (columns: {', '.join(header or [])})")
    while True:
        line = reader.line_num + 1
        try:
            row = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            yield Record(line, {}, None, f"CSV row cannot be read: {exc}")
            continue
        if not row:  # a blank line
            continue
        fields = dict(zip(header, row, strict=False))
        text = fields.get(key)
        if text is None:
            yield Record(line, fields, None, f"row has no value in column '{key}'")
        else:
            yield Record(line, fields, text)
