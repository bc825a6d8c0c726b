"""The result of symbolizing one piece of guidance: symbols, confidences, tau_h and the cues behind them, and
for a recording the audio facts (:class:`AudioInfo`: words, pauses) that the audio front end fills in."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .frozen import reduce_frozen

if TYPE_CHECKING:  # pragma: no cover
    from .trust import TrustConfig


@dataclass(frozen=True)
class Cue:
    """An affective cue found in the text.

    ``start``/``end`` are character offsets into the guidance text. For ``repair`` and ``repetition`` they
    cover the reparandum (the words dropped); ``repair`` gives the span of the words that replace it and
    ``interregnum`` the editing term with any fillers. ``symbols`` are indices of the symbols it changed.
    """

    type: str
    text: str
    start: int
    end: int
    rule: str
    symbols: tuple[int, ...] = ()
    repair: tuple[int, int] | None = None
    interregnum: tuple[int, int] | None = None
    pause_s: float | None = None
    start_s: float | None = None  # audio cues: when the pause starts and ends, in seconds
    end_s: float | None = None

    def __init__(
        self,
        type: str,
        text: str,
        start: int,
        end: int,
        rule: str,
        symbols: tuple[int, ...] = (),
        repair: tuple[int, int] | None = None,
        interregnum: tuple[int, int] | None = None,
        pause_s: float | None = None,
        start_s: float | None = None,
        end_s: float | None = None,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "type", type)
        object.__setattr__(self, "text", text)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)
        object.__setattr__(self, "rule", rule)
        object.__setattr__(self, "symbols", symbols)
        object.__setattr__(self, "repair", repair)
        object.__setattr__(self, "interregnum", interregnum)
        object.__setattr__(self, "pause_s", pause_s)
        object.__setattr__(self, "start_s", start_s)
        object.__setattr__(self, "end_s", end_s)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "type": self.type,
            "text": self.text,
            "start": self.start,
            "end": self.end,
            "rule": self.rule,
            "symbols": list(self.symbols),
        }
        if self.repair is not None:
            out["repair"] = list(self.repair)
        if self.interregnum is not None:
            out["interregnum"] = list(self.interregnum)
        if self.pause_s is not None:
            out["pause_s"] = self.pause_s
        if self.start_s is not None:
            out["start_s"] = round(self.start_s, 3)
        if self.end_s is not None:
            out["end_s"] = round(self.end_s, 3)
        return out


@dataclass(frozen=True)
class Symbol:
    """One direction symbol with its confidence, the phrase it came from and the cues that changed it."""

    direction: str
    confidence: float
    start: int
    end: int
    text: str
    rule: str
    cues: tuple[int, ...] = ()

    def __init__(
        self,
        direction: str,
        confidence: float,
        start: int,
        end: int,
        text: str,
        rule: str,
        cues: tuple[int, ...] = (),
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "direction", direction)
        object.__setattr__(self, "confidence", confidence)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)
        object.__setattr__(self, "text", text)
        object.__setattr__(self, "rule", rule)
        object.__setattr__(self, "cues", cues)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    def to_dict(self) -> dict[str, Any]:
        return {
            "direction": self.direction,
            "confidence": self.confidence,
            "start": self.start,
            "end": self.end,
            "text": self.text,
            "rule": self.rule,
            "cues": list(self.cues),
        }


@dataclass(frozen=True)
class Landmark:
    """A landmark mention ("the kitchen"): reported, never a symbol."""

    text: str
    start: int
    end: int

    def __init__(
        self,
        text: str,
        start: int,
        end: int,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "text", text)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "start": self.start, "end": self.end}


@dataclass(frozen=True)
class WordTiming:
    """One word heard in the audio, ``start``/``end`` in seconds.

    ``span`` is the word's character span in :attr:`Guidance.text` (None until the heard text is built).
    """

    word: str
    start: float
    end: float
    span: tuple[int, int] | None = None

    def __init__(self, word: str, start: float, end: float, span: tuple[int, int] | None = None) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "word", word)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)
        object.__setattr__(self, "span", span)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    def to_dict(self) -> dict[str, Any]:
        return {"word": self.word, "start": round(self.start, 3), "end": round(self.end, 3)}


@dataclass(frozen=True)
class Pause:
    """A pause between words: ``silent`` (no speech) or ``filled`` (uh, um, er...), times in seconds.

    ``after`` is the index in :attr:`AudioInfo.words` of the word it follows (None before the first word).
    ``cue`` is the index of the hesitation cue it became in :attr:`Guidance.cues`.
    """

    start: float
    end: float
    kind: str
    after: int | None = None
    cue: int | None = None

    def __init__(
        self, start: float, end: float, kind: str, after: int | None = None, cue: int | None = None
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "end", end)
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "after", after)
        object.__setattr__(self, "cue", cue)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    @property
    def duration(self) -> float:
        return self.end - self.start

    def to_dict(self) -> dict[str, Any]:
        start, end = round(self.start, 3), round(self.end, 3)
        return {"start": start, "end": end, "kind": self.kind, "after": self.after}


@dataclass(frozen=True)
class AudioInfo:
    """The audio facts behind a Guidance: length, original sample rate, the timing source, words, pauses.

    ``notes`` says what the analysis had to assume (e.g. words spelled out because the dictionary lacks them).
    """

    duration_s: float
    sample_rate: int
    source: str
    words: tuple[WordTiming, ...] = ()
    pauses: tuple[Pause, ...] = ()
    notes: tuple[str, ...] = ()
    name: str = ""

    def __init__(
        self,
        duration_s: float,
        sample_rate: int,
        source: str,
        words: tuple[WordTiming, ...] = (),
        pauses: tuple[Pause, ...] = (),
        notes: tuple[str, ...] = (),
        name: str = "",
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "duration_s", duration_s)
        object.__setattr__(self, "sample_rate", sample_rate)
        object.__setattr__(self, "source", source)
        object.__setattr__(self, "words", words)
        object.__setattr__(self, "pauses", pauses)
        object.__setattr__(self, "notes", notes)
        object.__setattr__(self, "name", name)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "duration_s": round(self.duration_s, 3),
            "sample_rate": self.sample_rate,
            "source": self.source,
            "words": [w.to_dict() for w in self.words],
            "pauses": [p.to_dict() for p in self.pauses],
        }
        if self.notes:
            out["notes"] = list(self.notes)
        return out


@dataclass(frozen=True)
class Guidance:
    """Symbolized guidance. ``tau_h`` is the mean symbol confidence, or None when there are no symbols.

    ``audio`` is set only for guidance analysed from a recording (see :func:`lang2sym.analyze_audio`).
    ``notes`` say what was done to read the text (normalised, read in parts:
    :mod:`lang2sym.pipeline.text_input`); spans always refer to ``text``, the text as given.
    """

    text: str
    symbols: tuple[Symbol, ...] = ()
    cues: tuple[Cue, ...] = ()
    landmarks: tuple[Landmark, ...] = ()
    fluent_text: str = ""
    tau_h: float | None = field(default=None)
    audio: AudioInfo | None = None
    notes: tuple[str, ...] = ()

    def __init__(
        self,
        text: str,
        symbols: tuple[Symbol, ...] = (),
        cues: tuple[Cue, ...] = (),
        landmarks: tuple[Landmark, ...] = (),
        fluent_text: str = "",
        tau_h: float | None = None,
        audio: AudioInfo | None = None,
        notes: tuple[str, ...] = (),
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "text", text)
        object.__setattr__(self, "symbols", symbols)
        object.__setattr__(self, "cues", cues)
        object.__setattr__(self, "landmarks", landmarks)
        object.__setattr__(self, "fluent_text", fluent_text)
        object.__setattr__(self, "tau_h", tau_h)
        object.__setattr__(self, "audio", audio)
        object.__setattr__(self, "notes", notes)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    @property
    def directions(self) -> list[str]:
        """The symbols' directions, e.g. ``["U", "U", "L"]``."""
        return [s.direction for s in self.symbols]

    @property
    def confidences(self) -> list[float]:
        return [s.confidence for s in self.symbols]

    def to_dict(self) -> dict[str, Any]:
        """The CLI's JSON record (without input fields): flat symbol and confidence lists plus the details."""
        out: dict[str, Any] = {
            "text": self.text,
            "symbols": self.directions,
            "confidence": [round(c, 6) for c in self.confidences],
            "tau_h": None if self.tau_h is None else round(self.tau_h, 4),
            "cues": [c.to_dict() for c in self.cues],
            "landmarks": [lm.to_dict() for lm in self.landmarks],
            "fluent_text": self.fluent_text,
            "phrases": [s.to_dict() for s in self.symbols],
        }
        if self.audio is not None:  # text guidance keeps the record it always had
            out["audio"] = self.audio.to_dict()
        if self.notes:
            out["notes"] = list(self.notes)
        return out

    def to_html(self, config: TrustConfig | None = None) -> str:
        """A self-contained HTML page (no scripts, no network) showing the symbols over their phrases, the
        cues highlighted by type and why each confidence is what it is; see :mod:`lang2sym.html_view`."""
        from .html_view import render_page

        return render_page([self], config=config)
