"""The pocketsphinx decoders (built once per thread), their input format and their word segments.

pocketsphinx 5 ships the English acoustic model and dictionary in its wheel: nothing is downloaded. The
aligners start with an empty dictionary and learn each transcript word from :mod:`.lexicon` when it is
first met (building a decoder on the whole dictionary would cost 0.1 s of every start).
"""

from __future__ import annotations

import os
import re
import threading
from collections.abc import Callable
from functools import wraps
from typing import TypeVar

import numpy as np

from ..guidance import WordTiming
from . import lexicon
from .types import AudioError

FRAME_S = 0.01  # pocketsphinx reports frames of 10 ms
#: Filled pauses the grammar may insert between transcript words (all in the shipped dictionary).
GRAMMAR_FILLERS = ("uh", "um", "er")
#: Every filler spelling of the dictionary (a transcript may write any of them).
FILLER_WORDS = frozenset(GRAMMAR_FILLERS + ("uhh", "umm", "erm", "err", "hmm", "hm", "mm", "ah", "ahh", "eh"))
# Wide beams: narrower ones make alignment drop words. bestpath=False: with bestpath the alignment can
# come back truncated without any error.
_BEAMS = {"beam": 1e-60, "wbeam": 1e-40, "pbeam": 1e-60}
#: Word insertion penalties (probabilities: smaller is a stronger penalty) of the strict and lenient aligners.
STRICT_WIP, LENIENT_WIP = 0.1, 0.65
_ALT = re.compile(r"\(\d+\)$")  # "the(2)": the second pronunciation of "the"
_SPELLED: dict[str, str] = {}  # words the dictionary lacks, taught to the aligners as spelled
_NON_WORDS = {"<s>", "</s>", "<sil>", "(NULL)", "[NOISE]", "[SPEECH]"}
# Letters -> ARPAbet, for words the dictionary lacks (names, codes): crude, but gives them a length.
_LETTER_PHONES = dict(
    zip(
        "abcdefghijklmnopqrstuvwxyz",
        "AE B K D EH F G HH IH JH K L M N AA P K R S T AH V W K_S Y Z".split(),
        strict=True,
    )
)


T = TypeVar("T")
_BUILDING = threading.Lock()  # one decoder built at a time: the first build also writes the domain LM


def per_thread(build: Callable[..., T]) -> Callable[..., T]:
    """Cache ``build(*args)`` per thread: a pocketsphinx Decoder holds one utterance's search state, and two
    threads decoding on one crashed the process (SIGSEGV), so each thread gets its own decoders."""
    local = threading.local()

    @wraps(build)
    def get(*args):
        cache = local.__dict__.setdefault("decoders", {})
        if args not in cache:
            with _BUILDING:
                cache[args] = build(*args)
        return cache[args]

    return get


@per_thread
def aligner(strict: bool = True):
    """A decoder without a language model, for grammars and alignment.

    ``strict`` sets a high word insertion penalty, so the grammar's optional fillers are only taken when the
    audio really has one; the lenient decoder is the fallback when the strict one finds no path.
    """
    from pocketsphinx import Decoder

    wip = STRICT_WIP if strict else LENIENT_WIP
    decoder = Decoder(
        lm=None, dict=os.devnull, bestpath=False, dither=True, seed=1, wip=wip, loglevel="FATAL", **_BEAMS
    )
    for filler in GRAMMAR_FILLERS:
        learn(decoder, filler)
    return decoder


def learn(decoder, word: str) -> bool:
    """Whether ``decoder`` can say ``word``, teaching it the dictionary's pronunciations if it has any."""
    if decoder.lookup_word(word) is not None:
        return True
    said = lexicon.pronunciations(word)
    for k, phones in enumerate(said):
        decoder.add_word(word if k == 0 else f"{word}({k + 1})", phones, False)
    return bool(said)


#: The decoder's input gets white noise this far (dB) under the recording's mean level, and never under
#: -74 dBFS (about 6 LSB of 16-bit PCM).
FLOOR_DB = -45.0
_MIN_FLOOR = 2e-4


def pcm16(samples: np.ndarray) -> bytes:
    """16-bit little-endian PCM with a noise floor under the recording's level.

    Stretches of digital silence (synthetic speech, noise gates, splices) can make the strict aligner find
    no path at all: with a floor 45 dB under the mean level it found one in 29 of 30 clean espeak-ng
    sentences, with a fixed -74 dBFS floor in 25. A higher floor would mask the fading ends of words in
    quiet recordings (the asterisk prompts of the tests); a real microphone's noise is above it anyway.
    """
    level = float(np.sqrt(np.mean(np.square(samples, dtype=np.float64)))) if len(samples) else 0.0
    sigma = max(_MIN_FLOOR, level * 10 ** (FLOOR_DB / 20))
    noise = np.random.default_rng(0).normal(0.0, sigma, len(samples)).astype(np.float32)
    return (np.clip(samples + noise, -1.0, 1.0) * 32767).astype("<i2").tobytes()


def decode(decoder, samples: np.ndarray) -> list[WordTiming] | None:
    """Run the decoder's active search over the whole utterance; the words (fillers kept), or None.

    The feature front end starts afresh each time (``reinit_feat``: 0.1 ms): it carries its cepstral mean
    and its dither noise from one utterance into the next, so that a result depended on what the decoder
    (or this thread's decoder) had decoded before it."""
    decoder.reinit_feat()
    decoder.start_utt()
    decoder.process_raw(pcm16(samples), full_utt=True)
    decoder.end_utt()
    if decoder.hyp() is None:
        return None
    out = []
    for seg in decoder.seg():
        if seg.word in _NON_WORDS:
            continue
        word = _ALT.sub("", seg.word)
        out.append(WordTiming(word, seg.start_frame * FRAME_S, (seg.end_frame + 1) * FRAME_S))
    return out


def dictionary_words(decoder, words: tuple[str, ...], notes: list[str]) -> tuple[str, ...]:
    """``words`` as the decoder can say them: a hyphenated word may split; an unknown one is spelled out."""
    out: list[str] = []
    for word in words:
        if word not in _SPELLED and learn(decoder, word):
            out.append(word)
            continue
        parts = [p for p in re.split(r"[-']", word) if p]
        if len(parts) > 1 and all([learn(decoder, p) for p in parts]):
            out.extend(parts)
            continue
        phones = _SPELLED.setdefault(word, spelled(word))
        if decoder.lookup_word(word) is None:
            decoder.add_word(word, phones, False)
        notes.append(f"{word!r} is not in the pronunciation dictionary: aligned as spelled ({phones})")
        out.append(word)
    return tuple(out)


def spelled(word: str) -> str:
    """A letter-by-letter pronunciation of ``word``; AudioError when it has no letters at all."""
    phones = " ".join(_LETTER_PHONES[c] for c in word if c in _LETTER_PHONES).replace("_", " ")
    if not phones:
        raise AudioError(f"cannot pronounce the word {word!r}: it is not in the dictionary")
    return phones


def ensure_words(decoder, words: list[str]) -> None:
    """Teach ``decoder`` each of ``words`` (the dictionary's pronunciations, else spelled)."""
    for word in words:
        if not learn(decoder, word):
            decoder.add_word(word, _SPELLED.get(word) or spelled(word), False)
