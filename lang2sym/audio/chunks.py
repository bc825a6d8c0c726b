"""Where a long recording is cut for recognition: in the silences the voice-activity model finds.

A decoder's search state and the per-frame arrays of the confidence check grow with the utterance, and
pocketsphinx's search over one long utterance costs more per second the longer it is (issue 21: 0.024 CPU s
per audio second at 1 min, 0.18 at 30 min). Decoding chunks of at most :data:`CHUNK_MAX_S` keeps both
bounded; cutting in a silence keeps every word whole in one chunk.
"""

from __future__ import annotations

from .vad import Activity

#: Longest chunk (s) decoded as one utterance. Route guidance is said in sentences of a few seconds, so a
#: silence is nearly always found in the second half of this window.
CHUNK_MAX_S = 25.0


def chunk_bounds(
    vad: Activity | None, duration_s: float, max_s: float | None = None
) -> list[tuple[float, float]]:
    """``(start, end)`` seconds of consecutive chunks covering ``[0, duration_s]``, none longer than
    ``max_s`` (default :data:`CHUNK_MAX_S`).

    Each cut is at the middle of the longest gap between speech stretches in the second half of the
    window a chunk may cover (else in its first half, else, with no gap at all, at the window's end).
    One pass over the gaps: linear in the recording's length.
    """
    max_s = CHUNK_MAX_S if max_s is None else max_s
    if duration_s <= max_s or vad is None:
        return [(0.0, duration_s)]
    speech = vad.segments()
    gaps = [(a[1], b[0]) for a, b in zip(speech, speech[1:], strict=False)]
    bounds: list[tuple[float, float]] = []
    start, k = 0.0, 0
    while duration_s - start > max_s:
        limit = start + max_s
        while k < len(gaps) and (gaps[k][0] + gaps[k][1]) / 2 <= start:
            k += 1
        window = []
        j = k
        while j < len(gaps) and (gaps[j][0] + gaps[j][1]) / 2 < limit:
            window.append(gaps[j])
            j += 1
        late = [g for g in window if (g[0] + g[1]) / 2 >= start + max_s / 2]
        pick = max(late or window, key=lambda g: g[1] - g[0], default=None)
        cut = (pick[0] + pick[1]) / 2 if pick is not None else limit
        bounds.append((start, cut))
        start = cut
    bounds.append((start, duration_s))
    return bounds
