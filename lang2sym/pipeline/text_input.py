"""What the symbolizer reads of a text: Unicode normalised, and cut into parts when it is long.

:func:`prepare` turns a user's text into the text the pipeline reads: NFKC (fullwidth ``ｌｅｆｔ`` is
``left``, ligatures are letters), a zero-width space is a space and the other invisible format characters
(joiners, bidi controls, soft hyphens, byte-order marks) are dropped, so that "turn\u200bleft" reads as "turn
left". A text longer than :data:`PART_CHARS` is cut into parts at sentence ends (else at whitespace), each
symbolized alone. :func:`assemble` joins the parts' Guidance into one whose spans, cue texts and symbol texts
refer to the text the user gave, with a note in ``Guidance.notes`` saying what was done.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from ..guidance import Cue, Guidance, Landmark, Symbol
from ..trust import tau_h

#: Longest part symbolized in one piece (characters). spaCy's Doc and the detectors' features grow with the
#: text: parts keep memory bounded whatever the input's length, and every stage stays linear.
PART_CHARS = 20_000
#: Invisible format characters (Unicode Cf and default-ignorable): dropped, or read as a space (U+200B).
_INVISIBLE = re.compile(
    "[\u00ad\u061c\u180e\u200b-\u200f\u202a-\u202e\u2060-\u2064\u2066-\u206f\ufeff\U000e0001\U000e0020-\U000e007f]"
)
_AS_SPACE = {"\u200b": " "}  # a zero-width space separates words
_SENTENCE_END = re.compile(r"[.!?;\n]\s")


@dataclass(frozen=True)
class Prepared:
    """A text as the pipeline reads it: ``parts`` (offset into ``read``, part text), and the maps from an
    index of ``read`` to the span of ``given`` it came from (None when ``read`` is ``given``)."""

    given: str
    read: str
    parts: tuple[tuple[int, str], ...]
    starts: tuple[int, ...] | None = None
    ends: tuple[int, ...] | None = None

    def span(self, start: int, end: int) -> tuple[int, int]:
        """The span of ``given`` that ``read[start:end]`` came from."""
        if self.starts is None or self.ends is None:
            return start, end
        n = len(self.read)
        first = self.starts[start] if start < n else len(self.given)
        last = self.ends[end - 1] if end > start else first
        return first, last


def prepare(text: str) -> Prepared:
    """The text the pipeline reads for ``text`` (an exact ``str``) and its parts; see the module docstring."""
    if text.isascii() or (unicodedata.is_normalized("NFKC", text) and not _INVISIBLE.search(text)):
        return Prepared(text, text, _parts(text))
    read, starts, ends = _normalized(text)
    if read == text:
        return Prepared(text, text, _parts(text))
    return Prepared(text, read, _parts(read), tuple(starts), tuple(ends))


def _normalized(text: str) -> tuple[str, list[int], list[int]]:
    """NFKC per character with its combining marks, invisible characters dropped, and for every character
    of the result the span of ``text`` it came from."""
    pieces: list[str] = []
    starts: list[int] = []
    ends: list[int] = []
    i, n = 0, len(text)
    while i < n:
        j = i + 1
        while j < n and unicodedata.combining(text[j]):
            j += 1
        cluster = text[i:j]
        if _INVISIBLE.match(cluster):
            piece = _AS_SPACE.get(cluster[0], "") + _INVISIBLE.sub("", cluster[1:])
        else:
            piece = unicodedata.normalize("NFKC", _INVISIBLE.sub("", cluster))
        pieces.append(piece)
        starts += [i] * len(piece)
        ends += [j] * len(piece)
        i = j
    return "".join(pieces), starts, ends


def _parts(text: str, limit: int = PART_CHARS) -> tuple[tuple[int, str], ...]:
    """``text`` cut into parts of at most ``limit`` characters: after the last sentence end in the first
    ``limit`` characters, else at the last whitespace, else at ``limit``."""
    if len(text) <= limit:
        return ((0, text),)
    parts = []
    start = 0
    while len(text) - start > limit:
        window = text[start : start + limit]
        ends = [m.end() for m in _SENTENCE_END.finditer(window)]
        cut = ends[-1] if ends else (max(window.rfind(" "), window.rfind("\n")) + 1 or limit)
        parts.append((start, text[start : start + cut]))
        start += cut
    parts.append((start, text[start:]))
    return tuple(parts)


def assemble(prepared: Prepared, results: list[Guidance]) -> Guidance:
    """One Guidance for the whole text from its parts' results (in order), its spans in ``given``."""
    if len(results) == 1 and prepared.starts is None:
        return results[0]
    symbols: list[Symbol] = []
    cues: list[Cue] = []
    landmarks: list[Landmark] = []
    for (offset, _), part in zip(prepared.parts, results, strict=True):
        n_symbols, n_cues = len(symbols), len(cues)
        symbols += [_symbol(prepared, s, offset, n_cues) for s in part.symbols]
        cues += [_cue(prepared, c, offset, n_symbols) for c in part.cues]
        landmarks += [_landmark(prepared, lm, offset) for lm in part.landmarks]
    notes = []
    if prepared.starts is not None:
        notes.append(
            "the text was normalised (Unicode NFKC, invisible format characters removed) before it was "
            "read; spans refer to the text as given"
        )
    if len(results) > 1:
        notes.append(
            f"the text has {len(prepared.read):,} characters: read in {len(results)} parts of at most "
            f"{PART_CHARS:,}, cut at sentence ends; a repair across a cut is not seen"
        )
    return Guidance(
        text=prepared.given,
        symbols=tuple(symbols),
        cues=tuple(cues),
        landmarks=tuple(landmarks),
        fluent_text=" ".join(p.fluent_text for p in results if p.fluent_text),
        tau_h=tau_h([s.confidence for s in symbols]),
        notes=tuple(notes),
    )


def _given(prepared: Prepared, start: int, end: int, offset: int) -> tuple[int, int]:
    return prepared.span(start + offset, end + offset)


def _symbol(prepared: Prepared, s: Symbol, offset: int, n_cues: int) -> Symbol:
    start, end = _given(prepared, s.start, s.end, offset)
    cues = tuple(c + n_cues for c in s.cues)
    return Symbol(s.direction, s.confidence, start, end, prepared.given[start:end], s.rule, cues)


def _cue(prepared: Prepared, c: Cue, offset: int, n_symbols: int) -> Cue:
    start, end = _given(prepared, c.start, c.end, offset)
    repair = None if c.repair is None else _given(prepared, *c.repair, offset)
    interregnum = None if c.interregnum is None else _given(prepared, *c.interregnum, offset)
    return Cue(
        c.type,
        prepared.given[start:end],
        start,
        end,
        c.rule,
        tuple(k + n_symbols for k in c.symbols),
        repair,
        interregnum,
        c.pause_s,
        c.start_s,
        c.end_s,
    )


def _landmark(prepared: Prepared, lm: Landmark, offset: int) -> Landmark:
    start, end = _given(prepared, lm.start, lm.end, offset)
    return Landmark(prepared.given[start:end], start, end)
