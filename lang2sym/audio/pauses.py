"""Silent pauses: the gaps between heard words, measured on the signal with an adaptive energy threshold.

The word timings say *where* a pause can be (only between two words: leading and trailing silence never
count); the signal says how long it is. Frame energy (RMS in dB, 25 ms windows every 10 ms) is compared
with a threshold set per recording between its noise floor and its speech level, so the detector follows
the recording's SNR instead of a fixed level. Within a gap the longest run of quiet frames is the pause;
short bursts inside it (a breath, a click, low noise) do not split it, because no word was said there.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .reading import RATE

HOP_S = 0.01
WINDOW_S = 0.025
#: Where between the noise floor (0) and the speech level (1) the quiet/speech threshold sits, in dB.
THRESHOLD_AT = 0.2
MIN_ABOVE_FLOOR_DB = 4.0  # never closer to the floor than this: noise frames scatter a dB or two around it
MIN_RANGE_DB = 6.0  # below this floor-to-speech range the signal gives no usable contrast
BRIDGE_S = 0.15  # louder bursts up to this long inside a gap do not end the pause


@dataclass(frozen=True)
class Energy:
    """Frame levels of a recording and its quiet/speech threshold (all in dB)."""

    db: np.ndarray
    threshold: float
    floor: float
    speech: float

    def time(self, frame: int) -> float:
        return frame * HOP_S + WINDOW_S / 2

    def frame(self, seconds: float) -> int:
        return int(round((seconds - WINDOW_S / 2) / HOP_S))


def energy(samples: np.ndarray) -> Energy:
    """Frame RMS levels (numpy only: linear in the length, no JIT to pay)."""
    hop, win = int(HOP_S * RATE), int(WINDOW_S * RATE)
    n = max(1, 1 + (len(samples) - win) // hop)
    padded = np.pad(samples, (0, max(0, (n - 1) * hop + win - len(samples))))
    frames = np.lib.stride_tricks.as_strided(padded, (n, win), (padded.strides[0] * hop, padded.strides[0]))
    db = 10 * np.log10(np.mean(frames.astype(np.float64) ** 2, axis=1) + 1e-12)
    floor, speech = np.percentile(db, 10), np.percentile(db, 95)
    threshold = floor + max(MIN_ABOVE_FLOOR_DB, THRESHOLD_AT * (speech - floor))
    return Energy(db, float(threshold), float(floor), float(speech))


def gap_pause(
    level: Energy, start: float, end: float, margin: float, usable: bool = True
) -> tuple[float, float] | None:
    """The silent stretch between a word ending at ``start`` and the next starting at ``end``.

    The search reaches ``margin`` seconds into the neighbouring words (their timings may be off). Returns
    the longest quiet run, or the decoder's own gap when the signal has too little contrast to tell.
    """
    if not usable or level.speech - level.floor < MIN_RANGE_DB:
        return (start, end) if end > start else None
    lo = max(0, level.frame(start - margin))
    hi = min(len(level.db), level.frame(end + margin) + 1)
    if hi <= lo:
        return None
    quiet = level.db[lo:hi] < level.threshold
    gap = (level.frame(start) - lo, level.frame(end) - lo)
    runs = _bridged_runs(quiet, int(round(BRIDGE_S / HOP_S)), gap)
    if not runs:
        return None
    a, b = max(runs, key=lambda r: r[1] - r[0])
    return level.time(lo + a) - HOP_S / 2, level.time(lo + b - 1) + HOP_S / 2


def _bridged_runs(quiet: np.ndarray, bridge: int, gap: tuple[int, int]) -> list[tuple[int, int]]:
    """Runs of quiet frames [a, b), joined across loud bursts of at most ``bridge`` frames that lie inside
    the words' ``gap`` (a burst in the margin is the neighbour word's own sound, e.g. a released "t")."""
    edges = np.flatnonzero(np.diff(np.r_[0, quiet.astype(np.int8), 0]))
    runs = list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))
    joined: list[tuple[int, int]] = []
    for a, b in runs:
        last = joined[-1][1] if joined else None
        if last is not None and a - last <= bridge and last >= gap[0] and a <= gap[1]:
            joined[-1] = (joined[-1][0], b)
        else:
            joined.append((a, b))
    return joined


def silent_pauses(
    level: Energy,
    times: Sequence[tuple[float, float]],
    min_pause_s: float,
    margin: float,
) -> list[tuple[int, float, float]]:
    """``(k, start, end)`` for each gap after heard item ``k`` with a silence of ``min_pause_s`` or more."""
    out = []
    for k in range(len(times) - 1):
        found = gap_pause(level, times[k][1], times[k + 1][0], margin)
        if found is None:
            continue
        # the pause lies between the two words' midpoints, whatever the timings said
        start = max(found[0], (times[k][0] + times[k][1]) / 2)
        end = min(found[1], (times[k + 1][0] + times[k + 1][1]) / 2)
        if end - start >= min_pause_s:
            out.append((k, start, end))
    return out


def uncovered_speech(level: Energy, words: Sequence[tuple[float, float]]) -> float:
    """The share of the recording's speech frames (above the threshold) that lie outside all ``words``.

    A transcript that is not the recording's still aligns now and then (the decoder stretches its words
    and hides the rest in silence and filler models), but then much of the speech is in no word.
    """
    loud = level.db > level.threshold
    covered = np.zeros(len(loud), dtype=bool)
    for start, end in words:
        covered[max(0, level.frame(start)) : max(0, level.frame(end))] = True
    total = int(loud.sum())
    return float((loud & ~covered).sum()) / total if total else 0.0
