"""The symbolizer component: reads the detectors' cues, parses the fluent words, builds the Guidance."""

from __future__ import annotations

import re

from spacy.tokens import Doc

from ..config import TrustConfig
from ..disfluency.base import covered
from ..docview import DocView, view
from ..lexicon import Lexicon
from .assemble import Assembler
from .parser import DirectionParser, Word

_COMMA_RUN = re.compile(",{2,}")
# Cue kinds that the parser reads through, as if they were not there ("go, I think, left").
_TRANSPARENT = ("uncertainty", "booster")


class SymbolizerComponent:
    """Turns a Doc with detector annotations into ``doc._.l2s_guidance``.

    Texts longer than ``max_chars`` are refused with a ValueError rather than parsed slowly.
    """

    def __init__(self, lexicon: Lexicon, config: TrustConfig):
        self.lexicon = lexicon
        self.config = config
        self.parser = DirectionParser(lexicon)
        self.assembler = Assembler(config)

    def __call__(self, doc: Doc) -> Doc:
        v = view(doc)
        repairs = doc._.l2s_repairs or []
        removed = covered(doc._.l2s_markup) | covered(doc._.l2s_hesitations)
        for r in repairs:  # everything from the reparandum to the repair goes, commas included
            removed.update(range(r.reparandum[0], r.repair[0]))
        transparent = {
            i for c in doc._.l2s_hedges or () if c.kind in _TRANSPARENT for i in range(c.start, c.end)
        }
        transparent |= _parenthetical_markers(doc, v)
        sentences = self._sentences(v, removed | transparent)
        hints = [
            (r.reparandum[1] - 1, str(found.rule.value))
            for r in repairs
            for i in range(*r.reparandum)
            if (found := self.lexicon.match(v.norms, i, "direction")) is not None
        ]
        parsed = self.parser.parse(sentences, hints)
        doc._.l2s_guidance = self.assembler.build(
            doc, v, parsed.phrases, parsed.landmarks, removed, fluent_text(v, removed)
        )
        return doc

    @staticmethod
    def _sentences(v: DocView, skip: set[int]) -> list[list[Word]]:
        sentences: list[list[Word]] = [[]]
        for i, text in enumerate(v.norms):
            if v.sent_start[i] == i and i and sentences[-1]:
                sentences.append([])
            if i in skip or v.space[i]:
                continue
            sentences[-1].append(Word(i, text, v.punct[i]))
        return [s for s in sentences if s]


def _parenthetical_markers(doc: Doc, v: DocView) -> set[int]:
    """A discourse marker between commas ("for, like, three blocks") and its closing comma: read through."""
    out: set[int] = set()
    for c in doc._.l2s_hedges or ():
        if c.kind == "discourse_marker" and c.start > 0 and c.end < len(v):
            if v.texts[c.start - 1] == "," and v.texts[c.end] == ",":
                out.update(range(c.start - 1, c.end + 1))
    return out


def fluent_text(v: DocView, removed: set[int]) -> str:
    """The text without the removed tokens, with tidy spaces and no dangling commas."""
    parts: list[str] = []
    for i, text in enumerate(v.texts):
        if i in removed:
            if parts and not parts[-1].endswith(" ") and v.whitespace[i]:
                parts.append(" ")
            continue
        parts.append(text + v.whitespace[i])
    text = " ".join("".join(parts).split())
    for punct in (",", ".", "?", "!", ";", ":"):
        text = text.replace(" " + punct, punct)
    text = _COMMA_RUN.sub(",", text)
    text = text.replace(",.", ".").replace(",?", "?").replace(",!", "!")
    return text.strip(" ,;")
