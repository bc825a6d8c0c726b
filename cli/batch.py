"""Symbolizing a stream of input records: one output record per input record, in input order.

Each output record has the input's ``line``; a good one the Guidance fields, an error record ``error``; both
keep the input's other fields under ``input``. A bad record (unreadable line, no text, text the symbolizer
refuses, even a fault inside the symbolizer) becomes an error record in its place, and the batch goes on.
"""

from __future__ import annotations

import json
import re
from collections.abc import Collection, Iterable, Iterator
from itertools import islice
from typing import IO, Any

from .records import Record

CHUNK = 512  # records symbolized per batch; keeps memory flat on large inputs
_SURROGATE = re.compile("[\ud800-\udfff]")


def symbolize_chunks(symbolizer, records: Iterable[Record]) -> Iterator[list[dict[str, Any]]]:
    """The output records, a list per chunk of up to :data:`CHUNK` input records."""
    iterator = iter(records)
    while chunk := list(islice(iterator, CHUNK)):
        yield list(_chunk_results(symbolizer, chunk))


def write_chunks(
    chunks: Iterable[list[dict[str, Any]]], out: IO[str], advance=lambda n: None
) -> tuple[int, int]:
    """Write the records as JSON Lines; (records written, error records among them)."""
    n = bad = 0
    for chunk in chunks:
        out.writelines(dumps(record) + "\n" for record in chunk)
        n += len(chunk)
        bad += sum("error" in record for record in chunk)
        advance(len(chunk))
    return n, bad


def dumps(record: dict[str, Any]) -> str:
    """One JSON line, non-ASCII characters as they are; ASCII escapes if a carried field holds a lone
    surrogate (which no encoding can write)."""
    line = json.dumps(record, ensure_ascii=False)
    return json.dumps(record) if not line.isascii() and _SURROGATE.search(line) else line


def _chunk_results(symbolizer, chunk: list[Record]) -> Iterator[dict[str, Any]]:
    from lang2sym.pipeline.api import check_text

    problems = []
    for record in chunk:
        problem = record.error
        if problem is None:
            try:
                check_text(record.text)
            except (TypeError, ValueError) as exc:
                problem = str(exc)
        problems.append(problem)
    results = iter(
        _symbolize_all(symbolizer, [r.text for r, p in zip(chunk, problems, strict=True) if p is None])
    )
    for record, problem in zip(chunk, problems, strict=True):
        result = next(results) if problem is None else problem
        yield output_record(record, result)


def output_record(record: Record, result, own: Collection[str] = ("text",)) -> dict[str, Any]:
    """``{"line": N, "input": {...}, **guidance}``, or ``{"line": N, "error": "...", "input": {...}}``
    when ``result`` is an error message. ``input`` holds the record's fields but its ``own`` ones, which the
    output says itself (omitted when there are none): no input field can overwrite an output field or make a
    good record look like an error."""
    out: dict[str, Any] = {"line": record.line}
    if isinstance(result, str):
        out["error"] = result
    carried = {key: value for key, value in record.fields.items() if key not in own}
    if carried:
        out["input"] = carried
    if not isinstance(result, str):
        out.update(result.to_dict())
    return out


def _symbolize_all(symbolizer, texts: list[str]) -> list:
    """A Guidance per text, or the error message of a text the symbolizer failed on."""
    try:
        return list(symbolizer.pipe(texts))
    except Exception:  # one text broke the chunk: find it, a text at a time, and keep the others
        return [_symbolize_one(symbolizer, text) for text in texts]


def _symbolize_one(symbolizer, text: str):
    try:
        return symbolizer(text)
    except Exception as exc:
        return f"internal error while symbolizing this text ({type(exc).__name__}: {exc}); please report it"
