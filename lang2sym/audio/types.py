"""What the audio front end takes and how it fails: a request (a recording with its transcript or word
timings) and AudioError. The facts it reports (words, pauses) are typed with the Guidance, in
:mod:`lang2sym.guidance`."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

#: Where the word timings came from, in the order they are preferred.
SOURCES = ("words", "alignment", "recognition")
PAUSE_KINDS = ("silent", "filled")


class AudioError(ValueError):
    """Audio that cannot be analysed (unreadable, empty, silent, corrupt...) or timings that do not fit it.

    The message names the input and what is wrong with it.
    """


@dataclass(frozen=True)
class AudioRequest:
    """One recording to analyse, with at most one of a transcript or word timings.

    ``words`` is a path to a word-timing JSON file, or the parsed JSON (a list or dict).
    """

    source: Any
    transcript: str | None = None
    words: Any = None
    name: str = field(default="")

    def label(self) -> str:
        """How errors name this input: the file, or ``<samples>`` for an in-memory array."""
        if self.name:
            return self.name
        if isinstance(self.source, str | Path):
            return str(self.source)
        return "<samples>"


@dataclass(frozen=True)
class Heard:
    """A word or filler heard at ``start``-``end``; ``token`` is its transcript token (None: inserted)."""

    word: str
    start: float
    end: float
    token: int | None
    confidence: float | None = None  # recognition only: see :mod:`.recognize`
