"""Evaluation of the disfluency detectors and the symbolizer: on public corpora nobody here wrote, and on
the Lang2Sym dataset's gold labels.

The corpora live outside the repository, in ``../shared/eval/`` next to it (or in ``$LANG2SYM_EVAL_DIR``):
Disfl-QA and AMI (CC BY 4.0) and route instructions from R2R, HCRC Map Task and ARL SCOUT. Only the
numbers are kept here; see ``docs/evaluation.md`` for the figures and how the spans are matched.

- :mod:`.metrics`: normalisation, span P/R/F with overlap matching, removed-word P/R/F;
- :mod:`.disflqa`, :mod:`.ami`, :mod:`.routes`: one evaluation each, returning a report dataclass;
- :mod:`.lang2sym_dataset`: symbols, confidences, tau_h and task success against the dataset
  (``lang2sym dataset eval``).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

from ..jsonl import file_lines, json_objects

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
