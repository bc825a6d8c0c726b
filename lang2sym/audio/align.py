"""Forced alignment of a known transcript, with optional filled pauses between its words.

The transcript becomes a finite-state grammar: its words in order, each gap between two written words
open to one filler (uh, um, er) the transcript may have left out. A strict decoder (a high insertion
penalty) runs first; a lenient one, then plain alignment without filler slots, are the fallbacks when it
finds no path. The words that come back must be the transcript's, or the result is refused: a truncated
or wrong alignment must not pass as pauses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..guidance import WordTiming
from . import sphinx
from .transcript import Token
from .types import AudioError

_FILLER_P = 0.3  # prior of a filler in each gap (with the insertion penalty, tuned on a dev set)
#: An inserted filler shorter than this is a decoder artefact (a drawn-out vowel split off its word), not a
#: filled pause: people's "uh"/"um" last 0.2-0.5 s.
MIN_INSERTED_FILLER_S = 0.15


@dataclass(frozen=True)
class Heard:
    """A word or filler heard at ``start``-``end``; ``token`` is its transcript token (None: inserted)."""

    word: str
    start: float
    end: float
    token: int | None


def align(samples: np.ndarray, tokens: list[Token], notes: list[str]) -> list[Heard]:
    """The transcript's tokens timed in ``samples`` (16 kHz), with the fillers heard between them."""
    if not tokens:
        raise AudioError("the transcript has no words to align")
    strict = sphinx.aligner(True)
    spoken = [sphinx.dictionary_words(strict, t.words, notes) for t in tokens]
    flat = [w for words in spoken for w in words]
    words = _grammar_pass(strict, samples, spoken)
    if not _matches(words, flat):
        lenient = sphinx.aligner(False)
        sphinx.ensure_words(lenient, flat)
        words = _grammar_pass(lenient, samples, spoken)
        if not _matches(words, flat):  # very noisy audio: the transcript alone, no filler slots
            lenient.set_align_text(" ".join(flat))
            words = sphinx.decode(lenient, samples)
    if words is None or not _matches(words, flat):
        got = " ".join(w.word for w in words or [] if w.word not in sphinx.GRAMMAR_FILLERS)
        raise AudioError(
            f"the transcript could not be aligned to the audio (aligned: {got!r}; "
            f"transcript: {' '.join(flat)!r}); is it the transcript of this recording?"
        )
    heard = _to_tokens(words, spoken)
    return [h for h in heard if h.token is not None or h.end - h.start >= MIN_INSERTED_FILLER_S]


def _grammar_pass(decoder, samples: np.ndarray, spoken: list[tuple[str, ...]]) -> list[WordTiming] | None:
    transitions = grammar(spoken)
    fsg = decoder.create_fsg("transcript", 0, transitions[-1][1], transitions)
    decoder.add_fsg("transcript", fsg)
    decoder.activate_search("transcript")
    return sphinx.decode(decoder, samples)


def grammar(spoken: list[tuple[str, ...]]) -> list[tuple]:
    """The transcript's finite-state grammar: (from, to, probability[, word]) arcs, from state 0 to the
    last arc's end. A filler slot lies before each written word and after the last one, but none next to a
    filler the transcript has (the decoder would split it in two; one hesitation is counted there anyway)."""
    transitions: list[tuple] = []
    state = 0
    fill = _FILLER_P / len(sphinx.GRAMMAR_FILLERS)
    for k, words in enumerate(spoken + [()]):
        if _is_filler(spoken, k) or _is_filler(spoken, k - 1):
            transitions.append((state, state + 1, 1.0))
        else:
            transitions.append((state, state + 1, 1 - _FILLER_P))
            transitions += [(state, state + 1, fill, f) for f in sphinx.GRAMMAR_FILLERS]
        state += 1
        for word in words:
            transitions.append((state, state + 1, 1.0, word))
            state += 1
    return transitions


def _is_filler(spoken: list[tuple[str, ...]], k: int) -> bool:
    return 0 <= k < len(spoken) and spoken[k][-1] in sphinx.FILLER_WORDS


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
