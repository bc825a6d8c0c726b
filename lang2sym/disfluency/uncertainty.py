"""Uncertainty detector: hedges (probably, I think), boosters (definitely) and scope ends (but).

It only finds the cues; their scope (pre- or post-positioned) depends on the action phrases, so the
symbolizer decides it (spec section 2, "Uncertainty scope"), as each cue's rule declares it.
"""

from __future__ import annotations

from typing import Final

from spacy.tokens import Doc

from ..pipeline import extensions
from ..pipeline.features import features
from ..rules.lexicon import Lexicon, bits
from .base import RawCue, covered

HEDGE_CATEGORIES: Final = ("uncertainty", "booster", "scope_end", "discourse_marker")
_TRIGGERS: Final = bits(*HEDGE_CATEGORIES)


class UncertaintyDetector:
    """Finds the longest hedge, booster, scope-end or discourse-marker phrase at each token."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon

    def __call__(self, doc: Doc) -> Doc:
        f = features(doc, self.lexicon, sentences=False)  # hedges are found within or across sentences
        cues: list[RawCue] = []
        if f.present & _TRIGGERS:
            skip = covered(extensions.get(doc, extensions.MARKUP))
            skip |= covered(extensions.get(doc, extensions.HESITATIONS))
            words, masks, heads = f.norms, f.masks, f.heads
            resume = 0  # the end of the last cue: cues do not overlap
            for i in range(len(words)):
                if i < resume or not (masks[i] | heads[i]) & _TRIGGERS or i in skip:
                    continue
                found = self.lexicon.match(words, i, HEDGE_CATEGORIES)
                if found is None or any(j in skip for j in range(found.start, found.end)):
                    continue
                cues.append(RawCue(found.category, found.start, found.end, found.rule.id))
                resume = found.end
        extensions.put(doc, extensions.SCOPE_CUES, cues)
        return doc
