"""The evaluation corpora: where they are ($LANG2SYM_EVAL_DIR, else ../shared/eval) and reading them."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

from lang2sym.io.jsonl import file_lines, json_objects

#: Environment variable naming the folder that holds ``disfluency/`` and ``routes/``.
ENV_VAR = "LANG2SYM_EVAL_DIR"


class CorpusError(ValueError):
    """A corpus file that is missing or unreadable; the message names the path."""


def eval_dir() -> Path:
    """The folder of the evaluation corpora: ``$LANG2SYM_EVAL_DIR``, else ``<repo>/../shared/eval``."""
    if os.environ.get(ENV_VAR):
        return Path(os.environ[ENV_VAR])
    return (Path(__file__).resolve().parents[2] / ".." / "shared" / "eval").resolve()


def corpus_files(path: str | Path | None, default: str, pattern: str = "*.jsonl") -> list[Path]:
    """The JSONL files to read: ``path`` (a file, or a folder whose ``pattern`` files are taken in name
    order), else ``default`` relative to :func:`eval_dir`. A missing path is a :class:`CorpusError`."""
    target = Path(path) if path is not None else eval_dir() / default
    if target.is_dir():
        files = sorted(target.glob(pattern))
        if not files:
            raise CorpusError(f"{target}: no {pattern} corpus files in this folder")
        return files
    if not target.is_file():
        unset = path is None and not os.environ.get(ENV_VAR)
        hint = f" (set {ENV_VAR} to the folder holding disfluency/ and routes/)" if unset else ""
        raise CorpusError(f"{target}: corpus file not found{hint}")
    return [target]


def read_jsonl(path: Path) -> Iterator[dict]:
    """The JSON objects of a JSONL file, one a line; a bad line is a :class:`CorpusError` naming it."""
    yield from json_objects(file_lines(path, str(path), CorpusError), CorpusError)
