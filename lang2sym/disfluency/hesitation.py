"""Hesitation detector: filled pauses (uh, um, er...) and transcribed silent pauses (<pause 0.56>)."""

from __future__ import annotations

from spacy.tokens import Doc

from ..pipeline import extensions
from ..pipeline.features import TokenFeatures, features
from ..rules.lexicon import ALPHA, PUNCT, SPACE, Lexicon
from ..symbolizer.classes import FILLER
from ..trust import TrustConfig
from .base import RawCue


class HesitationDetector:
    """Marks fillers and pauses as hesitation cues, and other transcription markup as non-words.

    A pause mark counts as hesitation when its duration is at least ``min_pause_s``; a mark without a
    duration (``<pause>``) was noticeable enough for the transcriber to mark it, so it counts too.
    """

    def __init__(self, lexicon: Lexicon, config: TrustConfig):
        self.lexicon = lexicon
        self.config = config

    def __call__(self, doc: Doc) -> Doc:
        f = features(doc, self.lexicon)
        hesitations: list[RawCue] = []
        markup: list[RawCue] = []
        taken: set[int] = set()
        if "<" in f.text:  # every transcription mark is a tag
            self._marks(doc, f, hesitations, markup, taken)
        if f.present & FILLER:
            self._fillers(f, hesitations, taken)
            hesitations.sort(key=lambda c: c.start)
        extensions.put(doc, extensions.MARKUP, markup)
        extensions.put(doc, extensions.HESITATIONS, hesitations)
        return doc

    def _marks(
        self, doc: Doc, f: TokenFeatures, hesitations: list[RawCue], markup: list[RawCue], taken: set[int]
    ) -> None:
        for category in ("pause_mark", "markup"):
            for rule, m in self.lexicon.text_matches(f.text, category):
                span = doc.char_span(m.start(), m.end(), alignment_mode="expand")
                if span is None or any(i in taken for i in range(span.start, span.end)):
                    continue
                taken.update(range(span.start, span.end))
                if category == "pause_mark":
                    seconds = float(m.group(1)) if m.lastindex and m.group(1) else None
                    if seconds is None or seconds >= self.config.min_pause_s:
                        hesitations.append(RawCue("pause", span.start, span.end, rule.id, seconds))
                        continue
                markup.append(RawCue("markup", span.start, span.end, rule.id))

    def _fillers(self, f: TokenFeatures, hesitations: list[RawCue], taken: set[int]) -> None:
        words, masks, heads = f.norms, f.masks, f.heads
        for i in range(len(words)):
            if not (masks[i] | heads[i]) & FILLER or i in taken or masks[i] & (PUNCT | SPACE):
                continue
            found = self.lexicon.match(words, i, "filler")
            if found is None:
                continue
            nxt = words[i + 1] if i + 1 < len(words) else ""
            if nxt in found.rule.not_before or _hyphenated(f, i):
                continue
            hesitations.append(RawCue("filler", i, i + 1, found.rule.id))


def _hyphenated(f: TokenFeatures, i: int) -> bool:
    """Whether token ``i`` is part of a hyphenated word: "mm-hmm", "uh-huh" and "uh-oh" are backchannels and
    interjections (a yes, a no, an alarm), not filled pauses."""
    texts, spaces, masks = f.texts, f.spaces, f.masks
    after = i + 2 < len(texts) and texts[i + 1] == "-" and not spaces[i] and not spaces[i + 1]
    before = i >= 2 and texts[i - 1] == "-" and not spaces[i - 1] and not spaces[i - 2]
    return (after and bool(masks[i + 2] & ALPHA)) or (before and bool(masks[i - 2] & ALPHA))
