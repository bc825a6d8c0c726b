"""Silent pauses: the gaps between heard words, measured on the signal.

The word timings say *where* a pause can be (only between two words: leading and trailing silence never
count); the signal says how long it is. A pause is "no speech and no word": the voice-activity model
(:mod:`.vad`) says where there is no speech, the words say where nothing was said, so breaths, clicks and
room noise inside a gap do not split it. An adaptive energy threshold (RMS in dB, 25 ms windows every
10 ms, set per recording between its noise floor and its speech level) is kept for the one case where it
measurably helps: a wordless gap the model hears as speech, i.e. background talkers (babble).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .reading import RATE
from .vad import WINDOW_S as VAD_WINDOW_S
from .vad import Activity

HOP_S = 0.01
WINDOW_S = 0.025
#: Where between the noise floor (0) and the speech level (1) the quiet/speech threshold sits, in dB.
THRESHOLD_AT = 0.2
MIN_ABOVE_FLOOR_DB = 4.0  # never closer to the floor than this: noise frames scatter a dB or two around it
MIN_RANGE_DB = 6.0  # below this floor-to-speech range the signal gives no usable contrast
BRIDGE_S = 0.15  # louder bursts up to this long inside a gap do not end the pause
#: Whether the energy threshold may find a pause in a wordless gap the voice-activity model hears as speech.
ENERGY_IN_SPEECH = True
#: How far quiet frames next to the model's pause may move its edges (its windows lag the signal).
EDGE_S = 0.1
ABRUPT_DB = 6.5
#: How far (s) the model's pause may reach into the aligned neighbour words: it hears no speech inside a
#: word's closures, so it can correct an aligner that lets a word run on into the gap.
VAD_MARGIN_S = 0.25
#: The model still says speech for about a window after speech ends (espeak breaks, the spliced prompts).
HANGOVER_S = 0.032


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
    """Frame RMS levels: sums of squares over 5 ms blocks, taken a block of samples at a time, so memory stays
    small and flat on long recordings (numpy only: linear in the length, no JIT to pay)."""
    hop, win = int(HOP_S * RATE), int(WINDOW_S * RATE)
    half = hop // 2  # 80 samples: both the hop (2 blocks) and the window (5 blocks) are whole blocks
    n = max(1, 1 + (len(samples) - win) // hop)
    blocks = np.zeros(2 * n + 3)
    step = half * 65_536
    for at in range(0, len(samples), step):
        part = np.asarray(samples[at : at + step], dtype=np.float64)
        part = np.pad(part, (0, -len(part) % half))
        sums = np.square(part).reshape(-1, half).sum(axis=1)
        k = at // half
        blocks[k : k + len(sums)] = sums[: max(0, len(blocks) - k)]
    per = win // half
    power = sum(blocks[j : j + 2 * n : 2] for j in range(per))[:n] / win
    db = 10 * np.log10(power + 1e-12)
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


def at_floor(level: Energy) -> Energy:
    """``level`` with its threshold at the noise floor (plus :data:`MIN_ABOVE_FLOOR_DB`)."""
    return replace(level, threshold=min(level.threshold, level.floor + MIN_ABOVE_FLOOR_DB))


def _abrupt(level: Energy, t: float) -> bool:
    """Whether the sound stops abruptly at ``t`` (20 ms before it, still :data:`ABRUPT_DB` over the floor):
    a cut (synthetic speech, a splice) the model's windows lag, not a soft ending fading into the noise,
    whose end the model places better than the floor does."""
    frame = level.frame(t) - 2
    return 0 <= frame < len(level.db) and level.db[frame] >= level.floor + ABRUPT_DB


def vad_pause(vad: Activity, start: float, end: float, margin: float) -> tuple[float, float] | None:
    """The longest stretch the voice-activity model calls no speech between a word ending at ``start`` and
    the next starting at ``end`` (reaching ``margin`` into them), across short bursts inside the gap."""
    lo = max(0, vad.frame(start - margin))
    hi = min(len(vad.prob), vad.frame(end + margin) + 1)
    if hi <= lo:
        return None
    quiet = ~vad.speech[lo:hi]
    gap = (vad.frame(start) - lo, vad.frame(end) - lo)
    runs = _bridged_runs(quiet, max(1, int(round(BRIDGE_S / VAD_WINDOW_S))), gap)
    if not runs:
        return None
    a, b = max(runs, key=lambda r: r[1] - r[0])
    return vad.time(lo + a) - HANGOVER_S, vad.time(lo + b)


def silent_pauses(
    level: Energy,
    times: Sequence[tuple[float, float]],
    min_pause_s: float,
    margin: float,
    vad: Activity | None = None,
) -> list[tuple[int, float, float]]:
    """``(k, start, end)`` for each gap after heard item ``k`` with a silence of ``min_pause_s`` or more.

    A silence is "no speech and no word": with ``vad`` it is what the voice-activity model calls no speech
    inside the gap between two words; where the model hears speech all through a wordless gap of
    ``min_pause_s`` or more (background talkers), the energy threshold decides (it measurably helps in
    babble: benchmarks/audio.py). Without ``vad``, energy alone.
    """
    out = []
    for k in range(len(times) - 1):
        found = None
        if vad is not None:
            found = vad_pause(vad, times[k][1], times[k + 1][0], max(margin, VAD_MARGIN_S))
            quiet = gap_pause(level, times[k][1], times[k + 1][0], margin)
            floor = gap_pause(at_floor(level), times[k][1], times[k + 1][0], max(margin, VAD_MARGIN_S))
            if found is not None and floor is not None and floor[0] < found[1] and found[0] < floor[1]:
                # the model's 32 ms windows lag the signal: frames at the noise floor next to its pause
                # refine the edges (not merely quiet ones: a soft word ending in noise is quiet)
                start = max(floor[0], found[0] - EDGE_S) if _abrupt(level, floor[0]) else found[0]
                found = (start, min(floor[1], found[1] + EDGE_S))
            elif found is None and ENERGY_IN_SPEECH and times[k + 1][0] - times[k][1] >= min_pause_s:
                found = quiet
        else:
            found = gap_pause(level, times[k][1], times[k + 1][0], margin)
        if found is None:
            continue
        # the pause lies between the two words' midpoints, whatever the timings said
        start = max(found[0], (times[k][0] + times[k][1]) / 2)
        end = min(found[1], (times[k + 1][0] + times[k + 1][1]) / 2)
        if end - start >= min_pause_s:
            out.append((k, start, end))
    return out


def uncovered_speech(vad: Activity, words: Sequence[tuple[float, float]]) -> float:
    """The share of the recording's speech windows (voice activity) that lie outside all ``words``.

    A transcript that is not the recording's still aligns now and then (the decoder stretches its words
    and hides the rest in silence and filler models), but then much of the speech is in no word. Breaths
    and noise are no speech to the model, so they do not count against a right transcript.
    """
    loud = vad.speech
    covered = np.zeros(len(loud), dtype=bool)
    for start, end in words:
        covered[max(0, vad.frame(start)) : max(0, int(np.ceil(end / VAD_WINDOW_S)))] = True
    total = int(loud.sum())
    return float((loud & ~covered).sum()) / total if total else 0.0
