"""The symbolizer's work on one Doc: read the detectors' cues, parse the fluent words, build the Guidance."""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import Final

from spacy.tokens import Doc, Span

from ..disfluency.base import RawCue, RawRepair, covered
from ..pipeline import extensions
from ..pipeline.features import TokenFeatures, features
from ..rules.lexicon import SPACE, Lexicon
from ..trust import TrustConfig
from .assemble import Assembler
from .classes import DIRECTION
from .parser import DirectionParser

_COMMA_RUN: Final = re.compile(",{2,}")
_SPACED_PUNCT: Final = tuple((" " + punct, punct) for punct in (",", ".", "?", "!", ";", ":"))
_SPACE_BEFORE_PUNCT: Final = re.compile(" [,.?!;:]")
# Cue categories that the parser reads through, as if they were not there ("go, I think, left").
_TRANSPARENT: Final = ("uncertainty", "booster")


class GuidanceBuilder:
    """Turns a Doc with detector annotations into ``doc._.l2s_guidance`` (and, when the keys are set, the
    cue and phrase spans in ``doc.spans``). Keeps nothing of a Doc between calls."""

    def __init__(
        self,
        lexicon: Lexicon,
        config: TrustConfig,
        cue_spans: str | None = extensions.CUE_SPANS,
        phrase_spans: str | None = extensions.PHRASE_SPANS,
    ):
        self.lexicon = lexicon
        self.config = config
        self.parser = DirectionParser(lexicon)
        self.assembler = Assembler(config, lexicon)
        self.cue_spans, self.phrase_spans = cue_spans, phrase_spans
        self._hashes: dict[int, tuple] = {}  # id(string store) -> (the store, {label: hash})

    def __call__(self, doc: Doc, spans: bool = True) -> Doc:
        """Writes ``doc._.l2s_guidance``, and with ``spans`` the span groups whose keys are set."""
        f = features(doc, self.lexicon)
        # typed, so that compiled code reads their fields directly (doc._ values are untyped)
        markup: Sequence[RawCue] = extensions.get(doc, extensions.MARKUP) or ()
        hesitations: Sequence[RawCue] = extensions.get(doc, extensions.HESITATIONS) or ()
        repairs: Sequence[RawRepair] = extensions.get(doc, extensions.REPAIRS) or ()
        scope_cues: Sequence[RawCue] = extensions.get(doc, extensions.SCOPE_CUES) or ()
        removed = covered(markup) | covered(hesitations)
        for r in repairs:  # everything from the reparandum to the repair goes, commas included
            removed.update(range(r.reparandum[0], r.repair[0]))
        skip = set(removed)
        if scope_cues:
            skip.update(i for c in scope_cues if c.category in _TRANSPARENT for i in range(c.start, c.end))
            skip |= _parenthetical_markers(scope_cues, f)
        hints = [
            (r.reparandum[1] - 1, str(found.rule.value))
            for r in repairs
            for i in range(*r.reparandum)
            if (f.masks[i] | f.heads[i]) & DIRECTION
            and (found := self.lexicon.match(f.norms, i, "direction")) is not None
        ]
        parsed = self.parser.parse(f, sentences(f, skip), hints)
        guidance, cue_tokens = self.assembler.build(
            f,
            parsed.phrases,
            parsed.landmarks,
            removed,
            fluent_text(f, removed),
            hesitations,
            repairs,
            scope_cues,
        )
        extensions.put(doc, extensions.GUIDANCE, guidance)
        if spans and (self.cue_spans or self.phrase_spans):
            label = self._labels(doc)
            if self.cue_spans:
                doc.spans[self.cue_spans] = [
                    Span(doc, a, b, label=label(cue.type), span_id=label(cue.rule))
                    for cue, (a, b) in zip(guidance.cues, cue_tokens, strict=True)
                ]
            if self.phrase_spans:
                doc.spans[self.phrase_spans] = [
                    Span(doc, p.first, p.last + 1, label=label(" ".join(p.symbols)), span_id=label(p.rule))
                    for p in parsed.phrases
                ]
        return doc

    def _labels(self, doc: Doc) -> Callable[[str], int]:
        """The string-store hash of a span label, memoised per string store (there are few labels)."""
        strings = doc.vocab.strings
        memo = self._hashes.get(id(strings))
        if memo is None or memo[0] is not strings:
            memo = self._hashes[id(strings)] = (strings, {})
        hashes = memo[1]

        def label(text: str) -> int:
            found = hashes.get(text)
            if found is None:
                found = hashes[text] = strings.add(text)
            return found

        return label


def sentences(f: TokenFeatures, skip: set[int]) -> list[list[int]]:
    """The token indices of each sentence, without the tokens in ``skip`` and whitespace tokens."""
    n = len(f)
    if not skip and not f.present & SPACE and (not n or f.sent_start[-1] == 0):
        return [list(range(n))] if n else []
    out: list[list[int]] = [[]]
    sent_start, masks = f.sent_start, f.masks
    for i in range(n):
        if sent_start[i] == i and i and out[-1]:
            out.append([])
        if i in skip or masks[i] & SPACE:
            continue
        out[-1].append(i)
    return [s for s in out if s]


def _parenthetical_markers(cues: Sequence[RawCue], f: TokenFeatures) -> set[int]:
    """A discourse marker between commas ("for, like, three blocks") and its closing comma: read through."""
    out: set[int] = set()
    for c in cues:
        if c.category == "discourse_marker" and c.start > 0 and c.end < len(f):
            if f.texts[c.start - 1] == "," and f.texts[c.end] == ",":
                out.update(range(c.start - 1, c.end + 1))
    return out


def squeeze(text: str) -> str:
    """``" ".join(text.split())``: whitespace runs as one space, none at the ends. Most texts have no
    other whitespace than single spaces inside (a printable str has no whitespace but " "), and stay."""
    if text.isprintable() and "  " not in text and text[:1] != " " and text[-1:] != " ":
        return text
    return " ".join(text.split())


def fluent_text(f: TokenFeatures, removed: set[int]) -> str:
    """The text without the removed tokens, with tidy spaces and no dangling commas."""
    if removed:
        parts: list[str] = []
        for i, text in enumerate(f.texts):
            if i in removed:
                if parts and not parts[-1].endswith(" ") and f.spaces[i]:
                    parts.append(" ")
                continue
            parts.append(text + " " if f.spaces[i] else text)
        text = squeeze("".join(parts))
    else:
        text = squeeze(f.text)
    if _SPACE_BEFORE_PUNCT.search(text):
        for spaced, punct in _SPACED_PUNCT:
            text = text.replace(spaced, punct)
    if "," in text:
        if ",," in text:
            text = _COMMA_RUN.sub(",", text)
        text = text.replace(",.", ".").replace(",?", "?").replace(",!", "!")
    return text.strip(" ,;")
