"""When forced alignment fails (heavy noise, clipping): the words it could place, the rest timed by voice.

A failed alignment is not an error: the words the decoder placed in order from the start are kept, and
the transcript's other words are laid over the speech the voice-activity model hears after them, in
proportion to their length, with each stretch of no speech put at the nearest word boundary. The pauses
then come from the voice activity alone; a note says which words were aligned and which were estimated.
"""

from __future__ import annotations

import bisect

from ..guidance import WordTiming
from . import sphinx
from .types import AudioError, Heard
from .vad import Activity

#: Stretches of no speech shorter than this are within a word or between words said together.
MIN_GAP_S = 0.15


def placed_prefix(words: list[WordTiming], spoken: list[tuple[str, ...]]) -> list[Heard]:
    """The whole transcript tokens the decoder placed in order from the start (inserted fillers skipped)."""
    said = [w for w in words if w.word not in sphinx.GRAMMAR_FILLERS]
    out: list[Heard] = []
    i = 0
    for k, token_words in enumerate(spoken):
        got = said[i : i + len(token_words)]
        if [w.word for w in got] != list(token_words):
            break
        out.append(Heard(" ".join(token_words), got[0].start, got[-1].end, k))
        i += len(token_words)
    return out


def partial_alignment(
    words: list[WordTiming], spoken: list[tuple[str, ...]], vad: Activity, notes: list[str]
) -> list[Heard]:
    """The tokens the alignment placed, then the others timed from voice activity; a note says which."""
    placed = placed_prefix(words, spoken)
    t0 = placed[-1].end if placed else 0.0
    rest = voice_timed(spoken[len(placed) :], vad, t0, len(placed))
    n = sum(len(t) for t in spoken)
    done = sum(len(spoken[h.token]) for h in placed)  # type: ignore[index]
    if placed:
        notes.append(
            f"the transcript could not be aligned whole (noise or clipping?): its first {done} of {n} words "
            "are aligned, the others and the pauses among them are timed from voice activity"
        )
    else:
        notes.append(
            "the transcript could not be aligned (noise or clipping?): its words and pauses are timed from "
            "voice activity, not aligned"
        )
    return placed + rest


def voice_timed(spoken: list[tuple[str, ...]], vad: Activity, t0: float, first: int) -> list[Heard]:
    """``spoken`` (tokens ``first``, ``first + 1``...) spread over the speech heard after ``t0``."""
    if not spoken:
        return []
    segments = [(max(a, t0), b) for a, b in vad.segments(MIN_GAP_S) if b > t0]
    if not segments:
        raise AudioError("the transcript could not be aligned and no speech is heard to time it by")
    # speech time before each segment starts: position p in [0, total] maps to a time
    lengths = [b - a for a, b in segments]
    before = [0.0]
    for length in lengths:
        before.append(before[-1] + length)
    total = before[-1]
    weights = [sum(len(w) for w in token) or 1 for token in spoken]
    bounds = [0.0]
    for w in weights:
        bounds.append(bounds[-1] + total * w / sum(weights))
    # put each stretch of no speech (between segments j-1 and j, at position before[j]) at the nearest
    # word boundary that is still free and keeps the boundaries in order
    snapped: dict[int, int] = {}  # boundary index -> segment that starts after it
    for j in range(1, len(segments)):
        k = min(range(1, len(spoken)), key=lambda b: abs(bounds[b] - before[j]), default=None)
        if k is None or k in snapped:
            continue
        if any(b < k and s > j or b > k and s < j for b, s in snapped.items()):
            continue
        snapped[k] = j
        bounds[k] = before[j]

    def at(p: float, starting: bool) -> float:
        j = (bisect.bisect_right if starting else bisect.bisect_left)(before, p) - 1
        j = min(max(j, 0), len(segments) - 1)
        return segments[j][0] + min(p - before[j], lengths[j])

    out = []
    for k, token in enumerate(spoken):
        start, end = at(bounds[k], True), at(bounds[k + 1], False)
        out.append(Heard(" ".join(token), start, max(start, end), first + k))
    return out
