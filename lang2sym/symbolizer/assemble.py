"""From parsed phrases and detected cues to a :class:`Guidance`: which cue changes which symbol.

- hesitation: the action phrase it interrupts, else the next one after it; none after the last phrase;
- repair / repetition: the phrase holding the repair's first word (the reparandum's symbols are gone);
- uncertainty: post-positioned (right after a phrase, before a clause boundary) hedges that phrase; otherwise
  every phrase from the cue to the end of its sentence, up to "but" or a booster.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from functools import cached_property
from itertools import accumulate

from spacy.tokens import Doc

from ..config import TrustConfig
from ..disfluency.base import RawCue, RawRepair
from ..docview import DocView, first_from, last_before
from ..guidance import Cue, Guidance, Landmark, Symbol
from ..trust import symbol_confidence, tau_h
from .parser import Phrase

_SENTENCE_END = {".", "!", "?", ";"}
_CONNECTIVES = {"and", "then"}
_CLAUSE_WORDS = {"and", "then", "than", "but", "so", "or"}


class Assembler:
    """Builds Guidance for a Doc from its phrases (execution order) and its cues."""

    def __init__(self, config: TrustConfig):
        self.config = config

    def build(
        self,
        doc: Doc,
        v: DocView,
        phrases: list[Phrase],
        landmarks: list[tuple[int, int]],
        removed: set[int],
        fluent_text: str,
    ) -> Guidance:
        self._v, self._removed = v, removed
        offsets, n = [], 0
        for phrase in phrases:
            offsets.append(range(n, n + len(phrase.symbols)))
            n += len(phrase.symbols)
        self._phrases, self._offsets = phrases, offsets
        # Phrases by first token, with their first tokens and the running maxima of their last tokens, so
        # that each cue finds its phrases by bisection instead of a pass over all of them.
        self._by_position = sorted(range(len(phrases)), key=lambda k: phrases[k].first)
        ordered = [phrases[k] for k in self._by_position]
        self._starts = [p.first for p in ordered]
        self._reach_last = list(accumulate((p.last for p in ordered), max))
        self._reach_end = list(accumulate((p.end for p in ordered), max))
        self._tokens = _TokenIndex(v, removed)
        cues: list[tuple[Cue, list[int]]] = []
        for h in doc._.l2s_hesitations or ():
            cues.append(
                self._cue("hesitation", h.start, h.end, h.rule, self._hesitation_target(h), h.pause_s)
            )
        for r in doc._.l2s_repairs or ():
            cues.append(self._repair_cue(r))
        hedges = doc._.l2s_hedges or []
        scope_ends = sorted(h.start for h in hedges if h.kind in ("booster", "scope_end"))
        for h in hedges:
            if h.kind == "uncertainty":
                cues.append(
                    self._cue("uncertainty", h.start, h.end, h.rule, self._hedge_scope(h, scope_ends))
                )
        cues.sort(key=lambda c: (c[0].start, c[0].end))
        cue_objs = tuple(c for c, _ in cues)
        per_symbol: list[list[int]] = [[] for _ in range(n)]
        for k, (_, targets) in enumerate(cues):
            for s in targets:
                per_symbol[s].append(k)
        symbols = []
        for phrase, rng in zip(phrases, offsets, strict=True):
            start, end = v.chars(phrase.first, phrase.last + 1)
            for s, direction in zip(rng, phrase.symbols, strict=True):
                confidence = symbol_confidence((cue_objs[k].type for k in per_symbol[s]), self.config)
                symbols.append(
                    Symbol(
                        direction,
                        confidence,
                        start,
                        end,
                        v.text[start:end],
                        phrase.rule,
                        tuple(per_symbol[s]),
                    )
                )
        marks = tuple(Landmark(v.span_text(a, b + 1), *v.chars(a, b + 1)) for a, b in landmarks)
        return Guidance(
            text=v.text,
            symbols=tuple(symbols),
            cues=cue_objs,
            landmarks=marks,
            fluent_text=fluent_text,
            tau_h=tau_h([s.confidence for s in symbols]),
        )

    # -- cue construction --------------------------------------------------------------------------
    def _cue(self, kind, start, end, rule, phrase_ids, pause_s=None, **spans) -> tuple[Cue, list[int]]:
        first, last = self._v.chars(start, end)
        targets = sorted({s for k in phrase_ids for s in self._offsets[k]})
        text = self._v.text[first:last]
        cue = Cue(kind, text, first, last, rule, tuple(targets), pause_s=pause_s, **spans)
        return cue, targets

    def _chars(self, a: int, b: int) -> tuple[int, int]:
        return self._v.chars(a, b)

    def _repair_cue(self, r: RawRepair) -> tuple[Cue, list[int]]:
        onset = r.repair[0]
        j = self._first_over(onset, self._reach_end, onset, inclusive=True)
        if j is not None:
            target: int | None = self._by_position[j]
        else:  # the phrase of the repair's clause: "just just go straight", "by the the lift"
            target = self._clause_phrase(onset)
        spans = {"repair": self._chars(*r.repair)}
        if r.interregnum is not None:
            spans["interregnum"] = self._chars(*r.interregnum)
        targets = [] if target is None else [target]
        return self._cue(r.type, r.reparandum[0], r.reparandum[1], r.rule, targets, **spans)

    def _first_over(self, limit: int, reach: list[int], token: int, inclusive: bool) -> int | None:
        """Position (in ``self._by_position``) of the first phrase that starts before ``limit`` (or at
        it, if ``inclusive``) and ends after ``token`` (or at it); ``reach``: running maxima of the ends."""
        hi = (bisect_right if inclusive else bisect_left)(self._starts, limit)
        j = (bisect_left if inclusive else bisect_right)(reach, token, 0, hi)
        return j if j < hi else None

    def _clause_phrase(self, onset: int) -> int | None:
        """The nearest phrase after token ``onset`` in its clause, else the nearest one before it (no
        phrase holds ``onset``)."""
        after = bisect_right(self._starts, onset)
        if after < len(self._starts) and self._same_clause(onset, self._by_position[after]):
            return self._by_position[after]
        # Every phrase starting before ``onset`` ends before it; the last (by position) whose end is at or
        # after the last clause boundary before ``onset`` is in its clause.
        boundary = self._tokens.last_boundary[onset]
        j = after - 1
        if j < 0 or self._reach_end[j] < boundary:
            return None
        while self._phrases[self._by_position[j]].end < boundary:
            j -= 1
        return self._by_position[j]

    def _same_clause(self, i: int, k: int) -> bool:
        """Whether token ``i`` and phrase ``k`` have no punctuation or connective between them."""
        phrase, last_boundary = self._phrases[k], self._tokens.last_boundary
        if phrase.end < i:
            return last_boundary[i] <= phrase.end
        return last_boundary[phrase.first] <= i

    # -- targets -----------------------------------------------------------------------------------
    def _hesitation_target(self, cue: RawCue) -> list[int]:
        """The first phrase (by position) that the cue interrupts or that starts after it."""
        inside = self._first_over(cue.start, self._reach_last, cue.start, inclusive=False)
        after = bisect_left(self._starts, cue.end)
        j = after if inside is None else min(inside, after)
        return [self._by_position[j]] if j < len(self._starts) else []

    def _hedge_scope(self, cue: RawCue, scope_ends: list[int]) -> list[int]:
        before = self._phrase_right_before(cue.start)
        if before is not None and self._boundary_follows(cue.end):
            return [before]
        stop = self._tokens.sentence_end[cue.start]
        k = bisect_left(scope_ends, cue.end)  # "but" or a booster after the cue ends the scope
        if k < len(scope_ends):
            stop = min(stop, scope_ends[k])
        lo, hi = bisect_left(self._starts, cue.start), bisect_left(self._starts, stop)
        # phrases that started before the cue and reach it, then those that start inside the scope
        j = bisect_left(self._reach_last, cue.start, 0, lo)
        holding = [k for k in self._by_position[j:lo] if self._phrases[k].last >= cue.start]
        return holding + self._by_position[lo:hi]

    def _phrase_right_before(self, start: int) -> int | None:
        """The phrase the cue at ``start`` directly follows: nothing but the rest of that phrase's clause
        (its landmarks: "straight down to the corner, I think") and a comma may stand between."""
        j = bisect_left(self._starts, start) - 1  # phrases starting at or after ``start`` end after it
        while j >= 0 and self._phrases[self._by_position[j]].end >= start:
            j -= 1
        if j < 0:
            return None
        last = self._phrases[self._by_position[j]].end
        # the tokens between, without the comma(s) right before the cue, hold no clause boundary
        word = self._tokens.last_word[start]
        if word > last and self._tokens.last_boundary[word + 1] > last:
            return None
        return self._by_position[j]

    def _boundary_follows(self, end: int) -> bool:
        """End of text, a sentence end, or (a comma and) "and"/"then" after ``end``."""
        v = self._v
        n = len(v)
        i = self._tokens.next_kept[end]
        if i >= n or v.texts[i] in _SENTENCE_END or v.sent_start[i] == i:
            return True
        if v.texts[i] == ",":
            i = self._tokens.next_unremoved[i + 1]
            return i >= n or v.norms[i] in _CONNECTIVES or v.texts[i] in _SENTENCE_END
        return v.norms[i] in _CONNECTIVES


class _TokenIndex:
    """Prefix and suffix arrays over a Doc's tokens (``removed`` ones aside), each built on first use, so
    that every cue's look back or ahead costs O(1) however long the text is. Each has ``len(v) + 1``
    entries, for token positions ``0..len(v)``."""

    def __init__(self, v: DocView, removed: set[int]):
        self._v, self._removed = v, removed

    @cached_property
    def sentence_end(self) -> list[int]:
        """[i] = the index just after the last token of token ``i``'s sentence (where the next one opens)."""
        v = self._v
        opens = first_from(len(v), lambda j: v.sent_start[j] == j)
        return [*opens[1:], len(v)]

    @cached_property
    def last_boundary(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is punctuation or a clause word, or -1."""
        v, removed = self._v, self._removed
        return last_before(len(v), lambda j: j not in removed and (v.punct[j] or v.norms[j] in _CLAUSE_WORDS))

    @cached_property
    def last_word(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is not punctuation, or -1."""
        v, removed = self._v, self._removed
        return last_before(len(v), lambda j: j not in removed and not v.punct[j])

    @cached_property
    def next_kept(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept and not whitespace, or ``len(v)``."""
        v, removed = self._v, self._removed
        return first_from(len(v), lambda j: j not in removed and not v.space[j])

    @cached_property
    def next_unremoved(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept, or ``len(v)``."""
        return first_from(len(self._v), lambda j: j not in self._removed)
