"""Recognition without a transcript: pocketsphinx with the route-guidance language model, and a confidence
for each word and the utterance.

The route LM makes every sound a route sentence: an unrelated prompt ("please enter your password") comes
back as "believe that here path corridors". A second decoder with pocketsphinx's general English LM is
the check: a word is confident when the general decoder heard it too at that time (``1.0``), else by how
much better the word's sounds fit it than the general decoder's words over the same frames (a logistic of
the per-frame acoustic log-likelihood ratio). The utterance's confidence is the mean of its words'.

Out of domain: forced into the route LM, unrelated speech becomes word strings the LM finds unlikely; an
utterance whose mean LM log score per word (x100) is under :data:`IN_DOMAIN_AT` is flagged and gives no
symbol. The general decoder is no judge of that: on espeak-ng route speech it hears other words as often
as on unrelated human speech (benchmarks/audio_real.py, the recognition rows).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..guidance import WordTiming
from . import sphinx
from .chunks import chunk_bounds
from .reading import RATE
from .types import Heard
from .vad import Activity

#: Mean LM log score per word (x100) under which an utterance is out of domain: on 16 espeak-ng route
#: sentences it was -1 to -3, on 24 asterisk prompts (no route talk) -2 to -7.
IN_DOMAIN_AT = -3.0
#: A word inside a symbol's phrase under this confidence gives no symbol: the acoustics speak against it
#: (a logistic of the log-likelihood ratio under -1.4).
WORD_AT = 0.2


@dataclass(frozen=True)
class Recognition:
    """The words heard (each with a confidence in [0, 1]), the utterance's confidence and its fit to the
    route LM (mean LM log score per word, x100)."""

    heard: list[Heard]
    confidence: float
    domain_fit: float

    @property
    def in_domain(self) -> bool:
        return in_domain(self.domain_fit)


def in_domain(fit: float) -> bool:
    """Whether an utterance with this route-LM fit is route guidance (see :data:`IN_DOMAIN_AT`)."""
    return fit >= IN_DOMAIN_AT


@sphinx.per_thread  # a decoder per thread and kind: one decoding at a time each
def decoder(kind: str = "route"):
    """The one place recognition decoders are made (built and cached on first use).

    ``route``: the domain LM with its dictionary (:mod:`.domain_lm`), search settings pocketsphinx's defaults
    (none of language weight, insertion penalty, beams or filler/silence probabilities did better on the dev
    set, docs/audio.md). ``general``: pocketsphinx's shipped English LM and dictionary, the confidence check.
    """
    from pocketsphinx import Decoder

    if kind == "general":
        return Decoder(dither=True, seed=1, loglevel="FATAL")
    from .domain_lm import dictionary_for, model_path

    model = model_path()
    return Decoder(lm=str(model), dict=str(dictionary_for(model)), dither=True, seed=1, loglevel="FATAL")


def recognize(
    samples: np.ndarray, vad: Activity | None = None, progress: Callable[[float, float], None] | None = None
) -> Recognition:
    """The words (fillers included) recognised in ``samples`` (16 kHz), each its own token; confidences.

    With ``vad``, a long recording is decoded in chunks cut in its silences (:mod:`.chunks`), each word's
    times shifted back to the recording's clock. ``progress(done_s, total_s)`` is called after each chunk.
    """
    duration = len(samples) / RATE
    heard: list[Heard] = []
    confidences: list[float] = []
    lm: list[float] = []
    for a, b in chunk_bounds(vad, duration):
        first, last = int(round(a * RATE)), int(round(b * RATE))
        part, offset, end = samples[first:last], first / RATE, last / RATE
        route = sphinx.decode(decoder("route"), part, scores=True) or []
        general = sphinx.decode(decoder("general"), part, scores=True) or []
        said = word_confidences(route, general)
        for w, c in zip(route, said, strict=True):
            start = min(w.start + offset, end)
            heard.append(Heard(w.word, start, max(start, min(w.end + offset, end)), len(heard), c))
        confidences += said
        lm += [w.lm_score for w in route if w.lm_score is not None]
        if progress is not None:
            progress(end, duration)
    fit = 100 * float(np.mean(lm)) if lm else IN_DOMAIN_AT - 1
    return Recognition(heard, float(np.mean(confidences)) if confidences else 0.0, fit)


def word_confidences(route: list[WordTiming], general: list[WordTiming]) -> list[float]:
    """Each route word's confidence against the general decoder's words (see the module docstring)."""
    if not route:
        return []
    frames = int(round(max(w.end for w in route + general) / sphinx.FRAME_S)) + 1
    fit = _per_frame(general, frames)
    out = []
    for w in route:
        if any(g.word == w.word and g.start < w.end and w.start < g.end for g in general):
            out.append(1.0)
            continue
        a, b = int(round(w.start / sphinx.FRAME_S)), max(int(round(w.end / sphinx.FRAME_S)), 1)
        n = max(b - a, 1)
        ratio = (w.score or 0.0) / n - float(fit[a:b].sum()) / n
        out.append(1.0 / (1.0 + math.exp(-max(-30.0, min(30.0, ratio)))))
    return out


def _per_frame(words: list[WordTiming], frames: int) -> np.ndarray:
    """Each frame's share of the acoustic log-likelihood of the word covering it (0 where none)."""
    fit = np.zeros(frames + 1)
    for w in words:
        a, b = int(round(w.start / sphinx.FRAME_S)), max(int(round(w.end / sphinx.FRAME_S)), 1)
        if b > a and w.score is not None:
            fit[a:b] = w.score / (b - a)
    return fit


UNCLEAR = "[unclear]"  #: what a withheld word becomes in the heard text (markup: the symbolizer skips it)
#: Words that carry no direction of their own: never withheld (withholding them changes no symbol).
FUNCTION_WORDS = frozenset("a an the to of and then at on in it is you your".split())


def unclear_words(symbols, heard: list[Heard], spans: list[tuple[int, int]], in_domain: bool) -> set[int]:
    """The heard items inside a symbol's phrase that give no symbol: under :data:`WORD_AT`, or all of them
    when the utterance is out of domain."""
    out = set()
    for k, (h, (a, b)) in enumerate(zip(heard, spans, strict=True)):
        # out of domain, only a word the general decoder heard too (confidence 1.0) is kept
        weak = h.confidence is not None and (h.confidence < WORD_AT or not in_domain and h.confidence < 1.0)
        weak = weak and h.word not in FUNCTION_WORDS
        if weak and any(s.start < b and a < s.end for s in symbols):
            out.add(k)
    return out


def utterance_confidence(heard: list[Heard]) -> float:
    said = [h.confidence for h in heard if h.confidence is not None]
    return float(np.mean(said)) if said else 0.0


def recognition_notes(heard: list[Heard], unclear: set[int], fit: float) -> list[str]:
    """What the record must say about what was not understood."""
    notes = []
    if not in_domain(fit):
        notes.append(
            f"the speech is far from route guidance (LM fit {fit:.1f} < {IN_DOMAIN_AT}): it may not be "
            "directions at all; only words both decoders heard give symbols"
        )
    elif unclear:
        said = ", ".join(
            f"{heard[k].word!r} at {heard[k].start:.2f} s ({heard[k].confidence:.2f})"
            for k in sorted(unclear)
        )
        notes.append(f"heard without confidence (< {WORD_AT}), so no symbol: {said}")
    shaky = [
        h
        for h in heard
        if h.word in sphinx.FILLER_WORDS and h.confidence is not None and h.confidence < WORD_AT
    ]
    if shaky:
        said = ", ".join(f"{h.word!r} at {h.start:.2f} s ({h.confidence:.2f})" for h in shaky)
        notes.append(f"hesitation heard with low confidence (it may be noise): {said}")
    return notes
