"""What the detectors leave on a Doc (see :mod:`lang2sym.pipeline.extensions`): raw cues and repairs in token
offsets, read by the symbolizer."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..rules.lexicon import PUNCT, SPACE


@dataclass(frozen=True)
class RawCue:
    """A lexical cue over tokens ``start:end``. ``category`` is what kind of cue it is: the rule category
    (filler, uncertainty, booster, scope_end, discourse_marker), or "pause" / "markup" for a transcription
    mark. (It is not a :attr:`lang2sym.guidance.Cue.type`, which is the affect a cue has.)"""

    category: str
    start: int
    end: int
    rule: str
    pause_s: float | None = None

    def __init__(
        self,
        category: str,
        start: int,
        end: int,
        rule: str,
        pause_s: float | None = None,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "category", category)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)
        object.__setattr__(self, "rule", rule)
        object.__setattr__(self, "pause_s", pause_s)


@dataclass(frozen=True)
class RawRepair:
    """A speech repair or repetition over token ranges: reparandum, optional interregnum, repair."""

    type: str
    reparandum: tuple[int, int]
    repair: tuple[int, int]
    interregnum: tuple[int, int] | None
    rule: str

    def __init__(
        self,
        type: str,
        reparandum: tuple[int, int],
        repair: tuple[int, int],
        interregnum: tuple[int, int] | None,
        rule: str,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "type", type)
        object.__setattr__(self, "reparandum", reparandum)
        object.__setattr__(self, "repair", repair)
        object.__setattr__(self, "interregnum", interregnum)
        object.__setattr__(self, "rule", rule)


def covered(cues: Sequence[RawCue] | None) -> set[int]:
    """Token indices covered by a list of RawCue."""
    return {i for c in cues or () for i in range(c.start, c.end)}


def word_indices(masks: list[int], skip: set[int]) -> list[int]:
    """Indices of the tokens that are words: not punctuation, not space, not in ``skip``."""
    return [i for i, mask in enumerate(masks) if not (mask & (PUNCT | SPACE) or i in skip)]
