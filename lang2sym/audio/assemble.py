"""From what was heard to a Guidance: the heard transcript, the symbolizer run on it, cues tied to times.

The heard transcript is the transcript (or the given/recognised words) with the fillers the audio had and
a ``<pause X.XX>`` mark at every silent pause inserted where they were heard. The text symbolizer reads
both as hesitation (rule ids ``hes.*`` and ``pause.mark``), so each lands on the symbols of the next action
phrase exactly as the spec places a hesitation. Those cues are then renamed ``audio.silent`` /
``audio.filled`` and given their times. ``Guidance.text`` is this heard transcript: every character span
(cues, symbols, words) indexes into it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ..guidance import AudioInfo, Pause, WordTiming
from .types import Heard


@dataclass(frozen=True)
class _Insert:
    text: str
    pause: int | None = None  # index into the silent pauses
    heard: int | None = None  # index into the heard items (an inserted filler)


def pause_mark(seconds: float) -> str:
    """``<pause X.XX>``, rounded up so the symbolizer never reads it as shorter than it was."""
    return f"<pause {math.ceil(seconds * 100 - 1e-9) / 100:.2f}>"


def heard_text(
    base: str,
    spans: list[tuple[int, int]],
    heard: list[Heard],
    silences: list[tuple[int, float, float]],
) -> tuple[str, list[tuple[int, int]], list[tuple[int, int]]]:
    """The heard transcript, each heard item's span in it, and each silent pause mark's span.

    ``spans`` are the tokens' spans in ``base``; ``silences`` are ``(k, start, end)``: after heard item k.
    """
    after: dict[int, list[int]] = {}
    for j, (k, _, _) in enumerate(silences):
        after.setdefault(k, []).append(j)
    out: list[str] = []
    length = 0
    item_spans: list[tuple[int, int]] = [(0, 0)] * len(heard)
    mark_spans: list[tuple[int, int]] = [(0, 0)] * len(silences)
    pending: list[_Insert] = []
    pos = 0

    def emit(text: str) -> tuple[int, int]:
        nonlocal length
        if text:
            out.append(text)
            length += len(text)
        return length - len(text), length

    def flush() -> None:
        for insert in pending:
            if out and not out[-1][-1].isspace():
                emit(" ")
            span = emit(insert.text)
            if insert.pause is not None:
                mark_spans[insert.pause] = span
            if insert.heard is not None:
                item_spans[insert.heard] = span
            emit(" ")
        pending.clear()

    for k, item in enumerate(heard):
        if item.token is None:
            pending.append(_Insert(item.word, heard=k))
        else:
            start, end = spans[item.token]
            emit(base[pos:start])
            flush()
            item_spans[k] = (length, length + end - start)
            emit(base[start:end])
            pos = end
        pending.extend(
            _Insert(pause_mark(silences[j][2] - silences[j][1]), pause=j) for j in after.get(k, [])
        )
    emit(base[pos:])
    trailing = bool(pending)  # fillers after the last word go at the end
    flush()
    text = "".join(out)
    return (text[:-1] if trailing else text), item_spans, mark_spans


def to_guidance(
    guidance,
    heard: list[Heard],
    item_spans: list[tuple[int, int]],
    silences: list[tuple[int, float, float]],
    mark_spans: list[tuple[int, int]],
    info: AudioInfo,
):
    """``guidance`` (the symbolizer's result on the heard text) with audio cues and ``audio`` filled in."""
    text = guidance.text
    words = tuple(
        WordTiming(text[a:b], h.start, h.end, (a, b), h.confidence)
        for h, (a, b) in zip(heard, item_spans, strict=True)
    )
    cues = list(guidance.cues)
    starts = _hesitation_starts(cues)
    pauses: list[Pause] = []
    for j, (k, start, end) in enumerate(silences):
        c = _cue_within(cues, starts, mark_spans[j])
        if c is not None:
            cues[c] = replace(
                cues[c], rule="audio.silent", pause_s=round(end - start, 3), start_s=start, end_s=end
            )
        pauses.append(Pause(start, end, "silent", k, c))
    for k, word in enumerate(words):
        c = _cue_within(cues, starts, item_spans[k])
        if c is None or cues[c].rule.startswith("audio."):
            continue
        cues[c] = replace(
            cues[c],
            rule="audio.filled",
            pause_s=round(word.end - word.start, 3),
            start_s=word.start,
            end_s=word.end,
        )
        pauses.append(Pause(word.start, word.end, "filled", k - 1 if k else None, c))
    pauses.sort(key=lambda p: p.start)
    info = replace(info, words=words, pauses=tuple(pauses))
    return replace(guidance, cues=tuple(cues), audio=info)


def _hesitation_starts(cues: list) -> dict[int, int]:
    """Hesitation cues by the character where they start (one lookup per heard item keeps this linear)."""
    return {cue.start: i for i, cue in enumerate(cues) if cue.type == "hesitation" and cue.end > cue.start}


def _cue_within(cues: list, starts: dict[int, int], span: tuple[int, int]) -> int | None:
    """The hesitation cue covering exactly the start of ``span`` and ending inside it, if any."""
    i = starts.get(span[0])
    return i if i is not None and cues[i].end <= span[1] else None
