"""Forced alignment of a known transcript, with optional filled pauses between its words.

The transcript becomes a finite-state grammar: its words in order, each gap between two written words
open to one filler (uh, um, er) the transcript may have left out. A strict decoder (a high insertion
penalty) runs first; a lenient one, then plain alignment without filler slots, are the fallbacks when it
finds no path. The words that come back must be the transcript's, or the result is refused: a truncated
or wrong alignment must not pass as pauses.
"""

from __future__ import annotations

import numpy as np

from ..guidance import WordTiming
from . import sphinx
from .fallback import partial_alignment
from .transcript import Token
from .types import AudioError, Heard
from .vad import Activity

_FILLER_P = 0.3  # prior of a filler in each gap (with the insertion penalty, tuned on a dev set)
#: An inserted filler shorter than this is a decoder artefact (a drawn-out vowel split off its word), not a
#: filled pause: people's "uh"/"um" last 0.2-0.5 s.
MIN_INSERTED_FILLER_S = 0.15


def align(
    samples: np.ndarray, tokens: list[Token], notes: list[str], vad: Activity | None = None
) -> list[Heard]:
    """The transcript's tokens timed in ``samples`` (16 kHz), with the fillers heard between them.

    With ``vad``, an alignment that fails degrades (:mod:`.fallback`: the words placed, the rest timed from
    voice activity, with a note) and an inserted filler must be heard as speech; without it, a failure is
    an AudioError.
    """
    if not tokens:
        raise AudioError("the transcript has no words to align")
    strict = sphinx.aligner(True)
    readings = [[sphinx.dictionary_words(strict, r, notes) for r in t.readings] for t in tokens]
    flat = [w for r in readings for w in r[0]]
    words = _grammar_pass(strict, samples, readings)
    spoken = _parse(words, readings)
    if spoken is None:
        lenient = sphinx.aligner(False)
        sphinx.ensure_words(lenient, [w for r in readings for reading in r for w in reading])
        words = _grammar_pass(lenient, samples, readings)
        spoken = _parse(words, readings)
    if spoken is None:  # very noisy audio: the transcript alone (first readings), no filler slots
        lenient.set_align_text(" ".join(flat))
        words = sphinx.decode(lenient, samples)
        spoken = [r[0] for r in readings] if _matches(words, flat) else None
    if spoken is None or words is None:
        if vad is None:
            got = " ".join(w.word for w in words or [] if w.word not in sphinx.GRAMMAR_FILLERS)
            raise AudioError(
                f"the transcript could not be aligned to the audio (aligned: {got[:200]!r}); "
                "is it the transcript of this recording?"
            )
        return partial_alignment(words or [], [r[0] for r in readings], vad, notes)
    heard = _to_tokens(words, spoken)
    return [h for h in heard if h.token is not None or _real_filler(h, vad)]


def _real_filler(h: Heard, vad: Activity | None) -> bool:
    """An inserted filler long enough to be one, and (with ``vad``) heard as speech for most of it: a
    breath or room noise the decoder took for "uh" is not."""
    if h.end - h.start < MIN_INSERTED_FILLER_S:
        return False
    if vad is None:
        return True
    window = vad.speech[vad.frame(h.start) : max(vad.frame(h.start) + 1, vad.frame(h.end))]
    return bool(window.mean() >= 0.5)


def _parse(
    words: list[WordTiming] | None, readings: list[list[tuple[str, ...]]]
) -> list[tuple[str, ...]] | None:
    """Which reading of each token the decoder took (fillers it inserted skipped), or None if its words
    are not the transcript's."""
    if words is None:
        return None
    said = [w.word for w in words]
    chosen: list[tuple[str, ...]] = []
    i = 0
    for options in readings:
        while i < len(said) and said[i] in sphinx.GRAMMAR_FILLERS and all(r[0] != said[i] for r in options):
            i += 1
        match = next((r for r in options if tuple(said[i : i + len(r)]) == r), None)
        if match is None:
            return None
        chosen.append(match)
        i += len(match)
    return chosen if all(w in sphinx.GRAMMAR_FILLERS for w in said[i:]) else None


def _grammar_pass(
    decoder, samples: np.ndarray, readings: list[list[tuple[str, ...]]]
) -> list[WordTiming] | None:
    transitions = grammar(readings)
    fsg = decoder.create_fsg("transcript", 0, transitions[-1][1], transitions)
    decoder.add_fsg("transcript", fsg)
    decoder.activate_search("transcript")
    return sphinx.decode(decoder, samples)


def grammar(readings: list[list[tuple[str, ...]]]) -> list[tuple]:
    """The transcript's finite-state grammar: (from, to, probability[, word]) arcs, from state 0 to the
    last arc's end. Each token is one of its readings ("500": "five hundred" or "five zero zero"). A
    filler slot lies before each written word and after the last one, but none next to a filler the
    transcript has (the decoder would split it in two; one hesitation is counted there anyway)."""
    transitions: list[tuple] = []
    count = 1

    def new() -> int:
        nonlocal count
        count += 1
        return count - 1

    state = 0
    fill = _FILLER_P / len(sphinx.GRAMMAR_FILLERS)
    for k in range(len(readings) + 1):
        after = new()
        if _is_filler(readings, k) or _is_filler(readings, k - 1):
            transitions.append((state, after, 1.0))
        else:
            transitions.append((state, after, 1 - _FILLER_P))
            transitions += [(state, after, fill, f) for f in sphinx.GRAMMAR_FILLERS]
        state = after
        if k == len(readings):
            break
        end = new()
        for reading in readings[k]:
            prev = state
            for i, word in enumerate(reading):
                to = end if i == len(reading) - 1 else new()
                transitions.append((prev, to, 1.0 / len(readings[k]) if i == 0 else 1.0, word))
                prev = to
        state = end
    return transitions


def _is_filler(readings: list[list[tuple[str, ...]]], k: int) -> bool:
    return 0 <= k < len(readings) and readings[k][0][-1] in sphinx.FILLER_WORDS


def _matches(words: list[WordTiming] | None, flat: list[str]) -> bool:
    if words is None:
        return False
    said = [w.word for w in words]
    # a filler the transcript has is a transcript word; one it lacks is an insertion
    kept = [w for w in said if w not in sphinx.GRAMMAR_FILLERS]
    expected = [w for w in flat if w not in sphinx.GRAMMAR_FILLERS]
    return kept == expected and len(said) >= len(flat)


def _to_tokens(words: list[WordTiming], spoken: list[tuple[str, ...]]) -> list[Heard]:
    """Group the aligned words back into transcript tokens; fillers between tokens are insertions."""
    out: list[Heard] = []
    i = 0
    for k, token_words in enumerate(spoken):
        while i < len(words) and words[i].word in sphinx.GRAMMAR_FILLERS and words[i].word != token_words[0]:
            out.append(Heard(words[i].word, words[i].start, words[i].end, None))
            i += 1
        if i + len(token_words) > len(words):
            raise AudioError("the alignment came back shorter than the transcript")
        first = words[i]
        i += len(token_words)
        out.append(Heard(" ".join(token_words), first.start, words[i - 1].end, k))
    out += [Heard(w.word, w.start, w.end, None) for w in words[i:]]
    return out
