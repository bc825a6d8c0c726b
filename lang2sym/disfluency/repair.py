"""Repair detector: speech repairs with an editing term, repetitions, rough copies and cut-off words.

Each shape has its module: :mod:`.repair_terms` (an editing term, or a filler alone, between reparandum and
repair), :mod:`.repair_cutoff`, :mod:`.repair_repetition` and :mod:`.repair_rough_copy`. They are tried in
that order, each on the words the ones before left free; :mod:`.repair_context` holds what they share.
"""

from __future__ import annotations

from spacy.tokens import Doc

from ..pipeline import extensions
from ..pipeline.features import features
from ..rules.lexicon import Lexicon
from ..symbolizer.classes import CUTOFF, EDITING_TERM
from .base import RawRepair, covered, word_indices
from .repair_context import RepairContext, RepairWords
from .repair_cutoff import cutoffs
from .repair_repetition import repeats_into_reparanda, repetitions
from .repair_rough_copy import rough_copies
from .repair_terms import editing_term_repairs


class RepairDetector:
    """Finds repairs, cut-offs, repetitions and rough copies; writes ``doc._.l2s_repairs``."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        self.words = RepairWords(lexicon)

    def __call__(self, doc: Doc) -> Doc:
        extensions.put(doc, extensions.REPAIRS, self.find(doc))
        return doc

    def find(self, doc: Doc) -> list[RawRepair]:
        """The Doc's repairs, by reparandum start (the Doc is not changed)."""
        f = features(doc, self.lexicon)
        fillers = covered(extensions.get(doc, extensions.HESITATIONS))
        skip = covered(extensions.get(doc, extensions.MARKUP)) | fillers
        ctx = RepairContext(self.lexicon, self.words, f, fillers, skip)
        word_ids = word_indices(f.masks, skip)
        repairs = []
        if f.present & EDITING_TERM or fillers:
            repairs += editing_term_repairs(ctx, word_ids)
        if f.present & CUTOFF:
            repairs += cutoffs(ctx, word_ids, _used(repairs))
        used = _used(repairs)
        repairs += repetitions(ctx, [i for i in word_ids if i not in used] if used else word_ids)
        repairs += repeats_into_reparanda(ctx, word_ids, repairs)
        # A rough copy may start at another repair's repair: "we we should we must", "you j-- you're
        # going round that you're going round the".
        dropped = {i for r in repairs for i in range(r.reparandum[0], r.repair[0])}
        repairs += rough_copies(ctx, [i for i in word_ids if i not in dropped] if dropped else word_ids)
        return sorted(repairs, key=lambda r: r.reparandum[0])


def _used(repairs: list[RawRepair]) -> set[int]:
    """Tokens of the reparanda, repairs and interregna."""
    out: set[int] = set()
    for r in repairs:
        for a, b in (r.reparandum, r.repair, r.interregnum or (0, 0)):
            out.update(range(a, b))
    return out
