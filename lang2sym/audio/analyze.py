"""``analyze_audio``: a recording (plus a transcript or word timings, if any) -> Guidance with audio cues.

Word timings come, in this order of preference, from given word timestamps, forced alignment of a given
transcript, or recognition with the route-guidance language model. Pauses are measured on the signal
(:mod:`.pauses`); the heard transcript goes through the ordinary text symbolizer (:mod:`.assemble`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import replace
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from ..guidance import AudioInfo
from .align import align
from .assemble import heard_text, to_guidance
from .pauses import energy, silent_pauses, uncovered_speech
from .reading import Audio, load_audio
from .recognize import (
    UNCLEAR,
    in_domain,
    recognition_notes,
    recognize,
    unclear_words,
    utterance_confidence,
)
from .transcript import tokenize
from .types import AudioError, AudioRequest, Heard
from .vad import Activity, activity
from .words_json import check_fits, read_words

if TYPE_CHECKING:  # pragma: no cover
    from lang2sym.guidance import Guidance
    from lang2sym.pipeline.api import Symbolizer
    from lang2sym.trust import TrustConfig

#: How far (s) a pause may reach into the neighbouring words: decoder timings are good to a frame or two,
#: given timings (a recogniser's JSON) can be off by a syllable.
MARGIN_DECODED_S = 0.08
MARGIN_GIVEN_S = 0.3
#: An alignment that leaves more than this share of the speech outside the transcript's words gets a note:
#: the transcript is probably another recording's. On the synthetic dev set right transcripts left at most
#: 0.22 out, another utterance's transcript at least 0.35 (benchmarks/audio.py measures how often it fires).
MISMATCH_SHARE = 0.3
#: Most characters of transcript that a recording can hold: this many a second, plus a few words. Fast
#: speech is about 15 characters a second (spaces included); more than 40 is another text. Checked before
#: alignment, whose cost grows with the transcript: a 1.2 MB transcript for 3 s took 181 s and 6.9 GB.
MAX_CHARS_PER_S = 40
#: ``progress(done_s, total_s)``: seconds of the recording recognised so far, of how many.
Progress = Callable[[float, float], None]
_CHARS_SLACK = 200


def analyze_audio(
    source: Any,
    transcript: str | None = None,
    words: Any = None,
    config: TrustConfig | None = None,
    progress: Progress | None = None,
) -> Guidance:
    """Analyse one recording: a path or a ``(samples, sample_rate)`` pair.

    ``transcript`` (text, may hold ``<pause>`` marks) is aligned to the audio; ``words`` (a JSON path or
    parsed JSON: ours, Whisper- or Vosk-style) gives the timings directly; with neither, the words are
    recognised. ``config`` sets the affect values and ``min_pause_s``. ``progress(done_s, total_s)``, if
    given, is called as recognition gets through a recording (after each chunk of a long one). Raises
    :class:`AudioError`, naming the input, for audio or timings that cannot be used.
    """
    from lang2sym.trust import TrustConfig

    return analyze(_symbolizer(config or TrustConfig()), AudioRequest(source, transcript, words), progress)


@lru_cache(maxsize=4)
def _symbolizer(config: TrustConfig) -> Symbolizer:
    from lang2sym.pipeline.api import Symbolizer

    return Symbolizer(config)


def analyze_many(
    symbolizer: Symbolizer,
    requests: Iterable[AudioRequest | Any],
    errors: str = "raise",
    progress: Progress | None = None,
) -> Iterator[Guidance | AudioError]:
    """Analyse recordings in order. ``errors="return"`` yields each :class:`AudioError` in its input's place
    (so a batch goes on past a bad file) instead of raising it. ``progress``: as for :func:`analyze_audio`,
    per recording."""
    if errors not in ("raise", "return"):
        raise ValueError(f"errors must be 'raise' or 'return', got {errors!r}")
    for request in requests:
        if not isinstance(request, AudioRequest):
            request = AudioRequest(request)
        try:
            yield analyze(symbolizer, request, progress)
        except AudioError as exc:
            if errors == "raise":
                raise
            yield exc


def analyze(symbolizer: Symbolizer, request: AudioRequest, progress: Progress | None = None) -> Guidance:
    """One request with ``symbolizer`` (its config gives the affects and ``min_pause_s``)."""
    label = request.label()
    if request.transcript is not None and request.words is not None:
        raise AudioError(f"{label}: give a transcript or word timings, not both")
    audio = load_audio(request.source, label)
    _check_transcript_length(request.transcript, audio.duration_s, label)
    notes: list[str] = []
    vad = activity(audio.samples)
    base, spans, heard, source, fit = _timings(audio, request, label, notes, vad, progress)
    level = energy(audio.samples)
    if source == "alignment" and not any("voice activity" in n for n in notes):
        share = uncovered_speech(vad, [(h.start, h.end) for h in heard if h.token is not None])
        if share > MISMATCH_SHARE:
            notes.append(
                f"{share:.0%} of the speech lies outside the transcript's words: "
                "is the transcript this recording's?"
            )
    margin = MARGIN_GIVEN_S if source == "words" else MARGIN_DECODED_S
    min_pause = symbolizer.config.min_pause_s
    silences = silent_pauses(level, [(h.start, h.end) for h in heard], min_pause, margin, vad)
    text, item_spans, mark_spans = heard_text(base, spans, heard, silences)
    guidance = _symbolize(symbolizer, text, label)
    confidence, complete = None, True
    notes += signal_notes(audio)
    if source == "recognition":
        confidence = utterance_confidence(heard)
        unclear = unclear_words(guidance.symbols, heard, item_spans, in_domain(fit))
        notes += recognition_notes(heard, unclear, fit)
        complete = in_domain(fit) and not unclear
        if unclear:  # those words give no symbol: symbolize again without them
            heard = [replace(h, word=UNCLEAR) if k in unclear else h for k, h in enumerate(heard)]
            base, spans = _joined([h.word for h in heard])
            text, item_spans, mark_spans = heard_text(base, spans, heard, silences)
            guidance = _symbolize(symbolizer, text, label)
    info = AudioInfo(
        audio.duration_s,
        audio.sample_rate,
        source,
        notes=tuple(notes),
        name=label,
        confidence=confidence,
        complete=complete,
    )
    return to_guidance(guidance, heard, item_spans, silences, mark_spans, info)


def _check_transcript_length(transcript: Any, seconds: float, label: str) -> None:
    """An AudioError when ``transcript`` is far longer than anyone can say in ``seconds``."""
    if not isinstance(transcript, str):
        return  # None, or a wrong type _timings names
    limit = int(MAX_CHARS_PER_S * seconds) + _CHARS_SLACK
    if len(transcript) > limit:
        raise AudioError(
            f"{label}: the transcript has {len(transcript):,} characters for {seconds:.1f} s of audio, more "
            f"than can be said in that time (at most {limit:,}); is it this recording's transcript?"
        )


def _symbolize(symbolizer: Symbolizer, text: str, label: str) -> Guidance:
    try:
        return symbolizer(text)
    except (TypeError, ValueError) as exc:
        raise AudioError(f"{label}: {exc}") from None


#: A recording with more than this share of its samples within 1% of its peak is clipped (a clean one has
#: a handful of samples there; x4 gain into full scale puts 1-2% there).
CLIPPED_SHARE = 0.002


def signal_notes(audio: Audio) -> list[str]:
    """Notes on recordings whose words are less reliable: clipped, or telephone band (8 kHz)."""
    notes = []
    if audio.at_peak > CLIPPED_SHARE:
        notes.append(
            f"the recording is clipped ({audio.at_peak:.1%} of its samples at the peak): words and pauses "
            "are less reliable"
        )
    if audio.sample_rate < 11_025:
        notes.append(
            f"the recording is {audio.sample_rate} Hz (telephone band): the acoustic model is for 16 kHz, so "
            "words are less reliable"
        )
    return notes


def _timings(
    audio: Audio,
    request: AudioRequest,
    label: str,
    notes: list[str],
    vad: Activity,
    progress: Progress | None = None,
) -> tuple[str, list[tuple[int, int]], list[Heard], str, float]:
    """(base text, token spans in it, heard items, source, route-LM fit: recognition only) from the best
    timing source the request has."""
    if request.words is not None:
        timings = read_words(request.words, label)
        check_fits(timings, audio.duration_s, label)
        base, spans = _joined([w.word for w in timings])
        return base, spans, [Heard(w.word, w.start, w.end, k) for k, w in enumerate(timings)], "words", 0.0
    try:
        if request.transcript is not None:
            if not isinstance(request.transcript, str):
                raise AudioError(f"the transcript must be a string, got {type(request.transcript).__name__}")
            tokens = tokenize(request.transcript)
            heard = align(audio.samples, tokens, notes, vad)
            return request.transcript, [(t.start, t.end) for t in tokens], heard, "alignment", 0.0
        recognition = recognize(audio.samples, vad, progress)
    except AudioError as exc:
        raise AudioError(f"{label}: {exc}") from None
    base, spans = _joined([h.word for h in recognition.heard])
    return base, spans, recognition.heard, "recognition", recognition.domain_fit


def _joined(words: list[str]) -> tuple[str, list[tuple[int, int]]]:
    """Words joined by spaces, and each word's span in the result."""
    spans, pos = [], 0
    for word in words:
        spans.append((pos, pos + len(word)))
        pos += len(word) + 1
    return " ".join(words), spans
