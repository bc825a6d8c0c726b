"""From parsed phrases and detected cues to a :class:`Guidance`: which cue changes which symbol.

- hesitation: the action phrase it interrupts, else the next one after it; none after the last phrase;
- repair / repetition: the phrase holding the repair's first word (the reparandum's symbols are gone);
- uncertainty: post-positioned (right after a phrase, before a clause boundary) hedges that phrase; otherwise
  every phrase from the cue to the end of its sentence, up to "but" or a booster.

The Guidance, its symbols and its cues are built once, at the end, from plain records.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Iterable, Sequence

from ..disfluency.base import RawCue, RawRepair
from ..guidance import Cue, Guidance, Landmark, Symbol
from ..pipeline.features import TokenFeatures, first_from, last_before
from ..rules.categories import Scope, default_scope
from ..rules.lexicon import PUNCT, SPACE, Lexicon
from ..trust import CUE_CATEGORY, TrustConfig, tau_h
from .segments import Phrase


class _PendingCue:
    """A cue before it becomes a :class:`Cue`: in tokens (``start:end``), with the phrases it changes; a
    repair's own words and its interregnum are already in characters."""

    __slots__ = ("type", "start", "end", "rule", "phrases", "pause_s", "repair", "interregnum")

    def __init__(
        self,
        type: str,
        start: int,
        end: int,
        rule: str,
        phrases: list[int],
        pause_s: float | None = None,
        repair: tuple[int, int] | None = None,
        interregnum: tuple[int, int] | None = None,
    ) -> None:
        self.type = type
        self.start = start
        self.end = end
        self.rule = rule
        self.phrases = phrases
        self.pause_s = pause_s
        self.repair = repair
        self.interregnum = interregnum


class Assembler:
    """Builds Guidance for a Doc from its phrases (execution order) and its cues; the words that end
    clauses and sentences come from the lexicon (categories clause_word, connective, sentence_end)."""

    def __init__(self, config: TrustConfig, lexicon: Lexicon):
        self.config = config
        self.lexicon = lexicon
        self.words = _ClauseWords(lexicon)
        self._scopes: dict[str, Scope] = {}  # rule id -> its scope
        self._affects: dict[str, float] = {
            category: config.affect(cue_type) for cue_type, category in CUE_CATEGORY.items()
        }

    def confidence(self, cue_types: Iterable[str]) -> float:
        """:func:`lang2sym.trust.symbol_confidence` with this config, computed here: trust.py is not compiled
        (spaCy's config validation reads TrustConfig's class defaults), and a call into it cost 1.6 us."""
        confidence = 1.0
        for category in {CUE_CATEGORY[t] for t in cue_types}:
            confidence *= self._affects[category]
        return confidence

    def scope_of(self, cue: RawCue) -> Scope:
        """The scope the cue's rule declares (its category's default if the rule is not in the lexicon)."""
        scope = self._scopes.get(cue.rule)
        if scope is None:
            rules = self.lexicon.rules
            rule = rules[cue.rule] if cue.rule in rules else None
            category = "pause_mark" if cue.category == "pause" else cue.category
            found = rule.scope if rule is not None else None
            scope = self._scopes[cue.rule] = found or default_scope(category)
        return scope

    def build(
        self,
        f: TokenFeatures,
        phrases: list[Phrase],
        landmarks: list[tuple[int, int]],
        removed: set[int],
        fluent_text: str,
        hesitations: Sequence[RawCue] = (),
        repairs: Sequence[RawRepair] = (),
        scope_cues: Sequence[RawCue] = (),
    ) -> tuple[Guidance, list[tuple[int, int]]]:
        """The Guidance, and the token range of each of its cues."""
        has_cues = hesitations or repairs or scope_cues
        targets = _Targets(f, phrases, removed, self.words) if has_cues and phrases else None
        cues: list[_PendingCue] = []
        for h in hesitations:
            hit = targets.hesitation(h, self.scope_of(h).max_scope) if targets else []
            cues.append(_PendingCue("hesitation", h.start, h.end, h.rule, hit, h.pause_s))
        for r in repairs:
            hit = targets.repair(r) if targets else []
            inter = f.chars(*r.interregnum) if r.interregnum is not None else None
            first, end = r.reparandum
            cues.append(_PendingCue(r.type, first, end, r.rule, hit, None, f.chars(*r.repair), inter))
        ends: dict[tuple[str, ...], list[int]] = {}  # terminated_by -> where those cues start
        for h in scope_cues:
            scope = self.scope_of(h)
            if scope.direction in ("terminate", "pseudo"):
                continue  # "but", "definitely", "so": no scope of their own
            if scope.terminated_by not in ends:
                ends[scope.terminated_by] = sorted(
                    c.start for c in scope_cues if c.category in scope.terminated_by
                )
            hit = targets.hedge_scope(h, ends[scope.terminated_by], scope) if targets else []
            cues.append(_PendingCue("uncertainty", h.start, h.end, h.rule, hit))
        text = f.text
        cue_objs: list[Cue] = []
        cue_tokens: list[tuple[int, int]] = []
        if cues:
            offsets = _offsets(phrases)
            cues.sort(key=lambda c: f.chars(c.start, c.end))
            for c in cues:
                first, last = f.chars(c.start, c.end)
                changed = tuple(sorted({s for k in c.phrases for s in offsets[k]}))
                words = text[first:last]
                cue = Cue(c.type, words, first, last, c.rule, changed, c.repair, c.interregnum, c.pause_s)
                cue_objs.append(cue)
                cue_tokens.append((c.start, c.end))
        symbols: list[Symbol] = []
        if cue_objs:
            per_symbol: list[list[int]] = [[] for phrase in phrases for _ in phrase.symbols]
            for k, cue in enumerate(cue_objs):
                for s in cue.symbols:
                    per_symbol[s].append(k)
        n = 0
        for phrase in phrases:
            start, end = f.chars(phrase.first, phrase.last + 1)
            phrase_text = text[start:end]
            for direction in phrase.symbols:
                on = per_symbol[n] if cue_objs else ()
                if on:
                    confidence = self.confidence([cue_objs[k].type for k in on])
                    symbol = Symbol(direction, confidence, start, end, phrase_text, phrase.rule, tuple(on))
                    symbols.append(symbol)
                else:
                    symbols.append(Symbol(direction, 1.0, start, end, phrase_text, phrase.rule))
                n += 1
        marks = tuple(Landmark(f.span_text(a, b + 1), *f.chars(a, b + 1)) for a, b in landmarks)
        guidance = Guidance(
            text=text,
            symbols=tuple(symbols),
            cues=tuple(cue_objs),
            landmarks=marks,
            fluent_text=fluent_text,
            tau_h=tau_h([s.confidence for s in symbols]),
        )
        return guidance, cue_tokens


class _ClauseWords:
    """The one-word categories the assembler reads, from one lexicon."""

    def __init__(self, lexicon: Lexicon):
        self.clause_word = lexicon.words("clause_word")
        self.connective = lexicon.words("connective")
        self.sentence_end = lexicon.words("sentence_end")


def _offsets(phrases: list[Phrase]) -> list[range]:
    """The symbol indices of each phrase."""
    out, n = [], 0
    for phrase in phrases:
        out.append(range(n, n + len(phrase.symbols)))
        n += len(phrase.symbols)
    return out


def _running_max(values: list[int]) -> list[int]:
    """``list(itertools.accumulate(values, max))``, without a call per item."""
    out: list[int] = []
    top = values[0] if values else 0
    for v in values:
        top = v if v > top else top
        out.append(top)
    return out


class _Targets:
    """Which phrases each cue of one Doc changes. Phrases by first token, with their first tokens and the
    running maxima of their last tokens, so that each cue finds its phrases by bisection instead of a pass
    over all of them."""

    def __init__(self, f: TokenFeatures, phrases: list[Phrase], removed: set[int], words: _ClauseWords):
        self.features = f
        self.words = words
        self.phrases = phrases
        self.by_position = sorted(range(len(phrases)), key=lambda k: phrases[k].first)
        ordered = [phrases[k] for k in self.by_position]
        self.starts = [p.first for p in ordered]
        self.reach_last = _running_max([p.last for p in ordered])
        self.reach_end = _running_max([p.end for p in ordered])
        self.tokens = _TokenIndex(f, removed, words.clause_word)

    def repair(self, r: RawRepair) -> list[int]:
        """The phrase holding the repair's first word, else the phrase of its clause."""
        onset = r.repair[0]
        j = self._first_over(onset, self.reach_end, onset, inclusive=True)
        if j is not None:
            return [self.by_position[j]]
        target = self._clause_phrase(onset)  # "just just go straight", "by the the lift"
        return [] if target is None else [target]

    def _first_over(self, limit: int, reach: list[int], token: int, inclusive: bool) -> int | None:
        """Position (in ``self.by_position``) of the first phrase that starts before ``limit`` (or at
        it, if ``inclusive``) and ends after ``token`` (or at it); ``reach``: running maxima of the ends."""
        hi = (bisect_right if inclusive else bisect_left)(self.starts, limit)
        j = (bisect_left if inclusive else bisect_right)(reach, token, 0, hi)
        return j if j < hi else None

    def _clause_phrase(self, onset: int) -> int | None:
        """The nearest phrase after token ``onset`` in its clause, else the nearest one before it (no
        phrase holds ``onset``)."""
        after = bisect_right(self.starts, onset)
        if after < len(self.starts) and self._same_clause(onset, self.by_position[after]):
            return self.by_position[after]
        # Every phrase starting before ``onset`` ends before it; the last (by position) whose end is at or
        # after the last clause boundary before ``onset`` is in its clause.
        boundary = self.tokens.last_boundary[onset]
        j = after - 1
        if j < 0 or self.reach_end[j] < boundary:
            return None
        while self.phrases[self.by_position[j]].end < boundary:
            j -= 1
        return self.by_position[j]

    def _same_clause(self, i: int, k: int) -> bool:
        """Whether token ``i`` and phrase ``k`` have no punctuation or connective between them."""
        phrase, last_boundary = self.phrases[k], self.tokens.last_boundary
        if phrase.end < i:
            return last_boundary[i] <= phrase.end
        return last_boundary[phrase.first] <= i

    def hesitation(self, cue: RawCue, max_scope: int | None) -> list[int]:
        """The first phrase (by position) that the cue interrupts or that starts after it (and the next ones,
        up to ``max_scope`` in all)."""
        inside = self._first_over(cue.start, self.reach_last, cue.start, inclusive=False)
        after = bisect_left(self.starts, cue.end)
        j = after if inside is None else min(inside, after)
        return self.by_position[j : j + (max_scope or len(self.starts))]

    def hedge_scope(self, cue: RawCue, scope_ends: list[int], scope: Scope) -> list[int]:
        """The phrases a hedge changes: the one it follows when it looks back (always for ``backward``,
        when post-positioned for ``bidirectional``), else those from it to the end of its sentence or the
        first cue of its ``terminated_by`` categories after it; at most ``max_scope``."""
        before = self._phrase_right_before(cue.start)
        if scope.direction == "backward":
            return [] if before is None else self._back_from(before, cue.start, scope.max_scope or 1)
        if before is not None and scope.direction == "bidirectional" and self._boundary_follows(cue.end):
            return [self.by_position[before]]
        found = self._forward(cue, scope_ends)
        return found if scope.max_scope is None else found[: scope.max_scope]

    def _back_from(self, j: int, start: int, count: int) -> list[int]:
        """The phrase at position ``j`` and the ``count - 1`` before it in the sentence of token ``start``."""
        opens = self.features.sent_start[start]
        return [self.by_position[i] for i in range(max(j - count + 1, 0), j + 1) if self.starts[i] >= opens]

    def _forward(self, cue: RawCue, scope_ends: list[int]) -> list[int]:
        """The phrases from the cue to the end of its sentence or the first scope end after it."""
        stop = self.tokens.sentence_end[cue.start]
        k = bisect_left(scope_ends, cue.end)  # "but" or a booster after the cue ends the scope
        if k < len(scope_ends):
            stop = min(stop, scope_ends[k])
        lo, hi = bisect_left(self.starts, cue.start), bisect_left(self.starts, stop)
        # phrases that started before the cue and reach it, then those that start inside the scope
        j = bisect_left(self.reach_last, cue.start, 0, lo)
        holding = [k for k in self.by_position[j:lo] if self.phrases[k].last >= cue.start]
        return holding + self.by_position[lo:hi]

    def _phrase_right_before(self, start: int) -> int | None:
        """The position (in ``by_position``) of the phrase the cue at ``start`` directly follows: nothing but
        the rest of that phrase's clause (its landmarks: "straight down to the corner, I think") and a comma
        may stand between."""
        j = bisect_left(self.starts, start) - 1  # phrases starting at or after ``start`` end after it
        while j >= 0 and self.phrases[self.by_position[j]].end >= start:
            j -= 1
        if j < 0:
            return None
        last = self.phrases[self.by_position[j]].end
        # the tokens between, without the comma(s) right before the cue, hold no clause boundary
        word = self.tokens.last_word[start]
        if word > last and self.tokens.last_boundary[word + 1] > last:
            return None
        return j

    def _boundary_follows(self, end: int) -> bool:
        """End of text, a sentence end, or (a comma and) "and"/"then" after ``end``."""
        f, connective, sentence_end = self.features, self.words.connective, self.words.sentence_end
        n = len(f)
        i = self.tokens.next_kept[end]
        if i >= n or f.texts[i] in sentence_end or f.sent_start[i] == i:
            return True
        if f.texts[i] == ",":
            i = self.tokens.next_unremoved[i + 1]
            return i >= n or f.norms[i] in connective or f.texts[i] in sentence_end
        return f.norms[i] in connective


class _TokenIndex:
    """Prefix and suffix arrays over a Doc's tokens (``removed`` ones aside), each built on first use, so
    that every cue's look back or ahead costs O(1) however long the text is. Each has ``len(f) + 1``
    entries, for token positions ``0..len(f)``. (Not ``functools.cached_property``: in a class compiled by
    mypyc it computes on every access, which made assembly quadratic.)"""

    def __init__(self, f: TokenFeatures, removed: set[int], clause_words: frozenset[str]):
        self.features, self.removed, self.clause_words = f, removed, clause_words
        self._sentence_end: list[int] | None = None
        self._last_boundary: list[int] | None = None
        self._last_word: list[int] | None = None
        self._next_kept: list[int] | None = None
        self._next_unremoved: list[int] | None = None

    @property
    def sentence_end(self) -> list[int]:
        """[i] = the index just after the last token of token ``i``'s sentence (where the next one opens)."""
        if self._sentence_end is None:
            f = self.features
            opens = first_from([start == j for j, start in enumerate(f.sent_start)])
            self._sentence_end = [*opens[1:], len(f)]
        return self._sentence_end

    @property
    def last_boundary(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is punctuation or a clause word, or -1."""
        if self._last_boundary is None:
            f, removed, clause_words = self.features, self.removed, self.clause_words
            self._last_boundary = last_before(
                [
                    j not in removed and bool(mask & PUNCT or f.norms[j] in clause_words)
                    for j, mask in enumerate(f.masks)
                ]
            )
        return self._last_boundary

    @property
    def last_word(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is not punctuation, or -1."""
        if self._last_word is None:
            f, removed = self.features, self.removed
            self._last_word = last_before(
                [j not in removed and not mask & PUNCT for j, mask in enumerate(f.masks)]
            )
        return self._last_word

    @property
    def next_kept(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept and not whitespace, or ``len(f)``."""
        if self._next_kept is None:
            f, removed = self.features, self.removed
            self._next_kept = first_from(
                [j not in removed and not mask & SPACE for j, mask in enumerate(f.masks)]
            )
        return self._next_kept

    @property
    def next_unremoved(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept, or ``len(f)``."""
        if self._next_unremoved is None:
            self._next_unremoved = first_from([j not in self.removed for j in range(len(self.features))])
        return self._next_unremoved
