"""Motions the symbol alphabet cannot say (spec section 1, "Unresolved"): angles, compass and page
directions, floor changes and going round something. They give no symbol; each is reported as a span, so a
robot knows the symbols are only part of the route and asks again.

The finder reads the fluent words of each sentence (the parser's input) and returns token spans with their
kind, rule and why; :func:`suppress` then drops the action phrases a span overlaps ("turn 45 degrees left"
gives no ``L``, "go down to the basement" no ``U``) and puts a phrase without symbols in their place, so that
a hesitation or hedge before the motion changes nothing after it. Word classes are the categories of
``lang2sym/symbolizer/data/unresolved.jsonl``; a text with none of its ``unresolved_cue`` words is not
searched.

- ``angle``: a number of degrees other than 90 and 180 ("turn forty five degrees to your left"), or a
  diagonal; the span runs from the turn verb through the side;
- ``map``: a compass word used as a direction after a motion verb, or opening a clause ("head north",
  "then due west"), not as an adjective ("the north entrance"); a page direction ("up the page"); "clockwise";
- ``floor``: "upstairs"/"downstairs" after a motion verb, up/down or "take" with stairs, a lift or an
  escalator, a floor as a goal ("to the third floor"), and a motion verb + up/down with no hall word, end or
  "straight" after it ("go down to the lobby"; "go down the hall" is ``U``);
- ``around``: a motion verb + round/around with no side in its clause ("go round the lake"; "turn around" is
  ``D``, "around fifty metres" a distance), and "circle", "loop".
"""

from __future__ import annotations

from typing import Final

from ..pipeline.features import TokenFeatures
from ..rules.lexicon import BIT, NUMERIC, Lexicon
from . import unresolved_rules as rules
from .classes import (
    COPULA,
    DETERMINER,
    NUMBER,
    PATH_NOUN,
)
from .segments import Phrase
from .unresolved_rules import CLAUSE_END, VERB, VERB_REACH

#: the mask of the words an unresolved motion needs: a text with none is not searched
UNRESOLVED_CUE: Final = BIT["unresolved_cue"]
#: Overlapping spans become one, of the kind that comes first here.
KINDS: Final = ("around", "map", "angle", "floor")


class Span:
    """An unresolved motion over positions ``first..last`` of a sentence, then of the Doc's tokens."""

    __slots__ = ("first", "last", "kind", "rule", "why")

    def __init__(self, first: int, last: int, kind: str, rule: str, why: str) -> None:
        self.first = first
        self.last = last
        self.kind = kind
        self.rule = rule
        self.why = why

    def __repr__(self) -> str:
        return f"Span({self.first}, {self.last}, {self.kind!r}, {self.rule!r})"


class UnresolvedFinder:
    """Finds unresolved motions in the sentences of a Doc; keeps nothing of a Doc between calls."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon
        words = lexicon.words
        self.angle_unit = words("angle_unit")
        self.gateway_angle = words("gateway_angle")
        self.angle_word = words("angle_word")
        self.angle_gap = words("angle_gap")
        self.compass = words("compass")
        self.compass_after = words("compass_after")
        self.compass_lead = words("compass_lead")
        self.page_word = words("page_word")
        self.page_prep = words("page_prep")
        self.clockwise = words("clockwise")
        self.clockwise_prefix = words("clockwise_prefix")
        self.floor_way = words("floor_way")
        self.floor_level = words("floor_level")
        self.floor_adverb = words("floor_adverb")
        self.floor_verb = words("floor_verb")
        self.up_down = words("up_down")
        self.up_down_verb = words("up_down_verb")
        self.up_down_not_after = words("up_down_not_after")
        self.up_down_deictic = words("up_down_deictic")
        self.not_addressee = words("not_addressee")
        self.level_lead = words("level_lead")
        self.level_gap = words("level_gap")
        self.way_gap = words("way_gap")
        self.around_word = words("around_word")
        self.around_verb = words("around_verb")
        self.around_lead = words("around_lead")
        self.around_turn_verb = words("around_turn_verb")
        self.around_corner = words("around_corner")
        self.bearing_word = words("bearing_word")
        self.map_line = words("map_line")
        self.landmark_side = words("landmark_side")
        self.landmark_side_tail = words("landmark_side_tail")
        self.map_register = words("map_register")
        self.verbs = words("unresolved_verb")
        self.article = words("indefinite_article")
        self.transparent = words("transparent_punct")
        self._rules: dict[tuple[str, str], tuple[str, str]] = {}

    def rule_of(self, word: str, category: str) -> tuple[str, str]:
        """(rule id, why) of the one-word rule of ``category`` that ``word`` is (memoised)."""
        key = (word, category)
        found = self._rules.get(key)
        if found is None:
            match = self.lexicon.match([word], 0, category)
            if match is None:
                found = (f"unres.{category}", "")
            else:
                found = (match.rule.id, str(match.rule.value or ""))
            self._rules[key] = found
        return found

    def find(self, f: TokenFeatures, sentences: list[list[int]]) -> list[Span]:
        """The unresolved spans of the Doc (token indices), in text order, overlapping ones merged."""
        out: list[Span] = []
        # guidance about a map, a page or open country ("an inch", "the page", "north", "the river"): there
        # up/down are directions on the ground or page, not floor changes
        on_map = any(word in self.map_register for word in f.norms)
        masks = f.masks
        for idx in sentences:
            if not any(masks[i] & UNRESOLVED_CUE for i in idx):
                continue  # nothing to find in this sentence
            reader = Sentence(self, idx, f.norms, masks, f.heads, on_map)
            for span in reader.spans():
                out.append(Span(idx[span.first], idx[span.last], span.kind, span.rule, span.why))
        return merge(out)


def merge(spans: list[Span]) -> list[Span]:
    """Spans in text order; overlapping ones become one, of the kind first in :data:`KINDS`."""
    spans = sorted(spans, key=lambda s: (s.first, s.last))
    out: list[Span] = []
    for s in spans:
        if out and s.first <= out[-1].last:
            top = out[-1]
            if top.kind == s.kind:  # the longer one says more ("go up" within "go up the stairs")
                keep = top if top.last - top.first >= s.last - s.first else s
            else:
                keep = top if KINDS.index(top.kind) < KINDS.index(s.kind) else s
            out[-1] = Span(top.first, max(top.last, s.last), keep.kind, keep.rule, keep.why)
        else:
            out.append(s)
    return out


def suppress(phrases: list[Phrase], spans: list[Span]) -> list[Phrase]:
    """The phrases without those a span overlaps, and a phrase without symbols for each span (after the
    others: it holds no symbol, so the symbol order stays)."""
    kept = [p for p in phrases if not any(s.first <= p.last and p.first <= s.last for s in spans)]
    return kept + [Phrase((), s.first, s.last, s.rule) for s in spans]


class Sentence:
    """One sentence's words (normalised texts, masks, heads) and the rules that read them."""

    __slots__ = ("grammar", "words", "masks", "heads", "n", "on_map")

    def __init__(
        self,
        g: UnresolvedFinder,
        idx: list[int],
        norms: list[str],
        masks: list[int],
        heads: list[int],
        on_map: bool,
    ):
        self.grammar = g
        self.on_map = on_map
        self.words: list[str] = [norms[i] for i in idx]
        self.masks: list[int] = [masks[i] for i in idx]
        self.heads: list[int] = [heads[i] for i in idx]
        self.n = len(idx)

    def spans(self) -> list[Span]:
        g, w = self.grammar, self.words
        out: list[Span] = []
        clause = 0  # where the current clause starts
        for p in range(self.n):
            word = w[p]
            mask = self.masks[p]
            if mask & CLAUSE_END and word not in g.transparent and not self.number_and(p, clause):
                clause = p + 1
                continue
            if not mask & UNRESOLVED_CUE:
                continue  # every trigger word is an unresolved_cue word (tested)
            found: Span | None = None
            if word in g.angle_unit:
                found = rules.angle(self, p, clause)
            elif word in g.angle_word:
                found = self.after_verb(p, clause, "angle", "angle_word")
            elif word in g.compass:
                found = rules.compass(self, p, clause)
            elif word in g.page_word:
                found = rules.page(self, p, clause)
            elif word in g.clockwise:
                found = rules.clockwise(self, p, clause)
            elif word in g.floor_adverb:
                found = self.after_verb(p, clause, "floor", "floor_adverb")
            elif word in g.floor_way:
                found = rules.floor_way(self, p, clause)
            elif word in g.floor_level:
                found = rules.floor_level(self, p, clause)
            elif word in g.up_down:
                found = rules.bare_up_down(self, p) or rules.straight_up_down(self, p, clause)
            elif word in g.map_line:
                found = rules.map_line(self, p, clause)
            elif word in g.landmark_side:
                found = rules.landmark_side(self, p, clause)
            elif word in g.around_word:
                found = rules.around(self, p, clause)
            elif word in g.around_verb:
                found = rules.circle(self, p)
            if found is not None:
                out.append(found)
        return out

    def is_verb(self, p: int) -> bool:
        return bool((self.masks[p] | self.heads[p]) & VERB) or self.words[p] in self.grammar.verbs

    def verb_before(self, p: int, clause: int, reach: int = VERB_REACH) -> int:
        """The position of the motion verb of the clause at most ``reach`` words before ``p``, or -1; none
        after a copula ("it's north of the lobby" places, it does not move)."""
        for q in range(p - 1, max(clause, p - reach) - 1, -1):
            if self.masks[q] & COPULA:
                return -1
            if self.is_verb(q):
                return q
        return -1

    def copula_in(self, a: int, b: int) -> bool:
        return any(self.masks[q] & COPULA for q in range(a, b))

    def span(self, first: int, last: int, kind: str, word: str, category: str) -> Span:
        rule, why = self.grammar.rule_of(word, category)
        return Span(first, last, kind, rule, why)

    def after_verb(self, p: int, clause: int, kind: str, category: str) -> Span | None:
        """A word that is a motion after a motion verb of its clause ("go upstairs", "head diagonally");
        none after a copula ("it's upstairs", "might be upstairs?") or without a verb."""
        verb = self.verb_before(p, clause)
        return None if verb < 0 else self.span(verb, p, kind, self.words[p], category)

    def number_and(self, q: int, clause: int) -> bool:
        """Whether word ``q`` is the "and" inside a number ("a hundred and eighty")."""
        numbers = NUMBER | NUMERIC
        return (
            self.words[q] == "and"
            and clause <= q - 1
            and q + 1 < self.n
            and bool(self.masks[q - 1] & numbers)
            and bool(self.masks[q + 1] & numbers)
        )

    def number(self, a: int, b: int) -> int | None:
        """The value of the number words ``a..b-1`` ("forty five" = 45, "a hundred and eighty" = 180; a
        lone article counts nothing: "a 90 degree turn")."""
        if a >= b:
            return None
        total = 0
        q = a
        while q < b:
            word = self.words[q]
            size = 1
            value = 0
            if self.masks[q] & NUMERIC:
                value = int(float(word))
            elif word != "and":
                found = self.grammar.lexicon.match(self.words, q, "number")
                if found is not None:
                    size = found.end - found.start
                    if not (size == 1 and word in self.grammar.article):
                        value = int(found.rule.value or 0)
            total = max(total, 1) * value if value == 100 else total + value
            q += size
        return total

    def floor_ride(self, a: int, b: int) -> bool:
        """Whether a lift or the stairs are named between ``a`` and ``b`` ("the lift to the third floor")."""
        return any(self.words[q] in self.grammar.floor_way for q in range(a, b))

    def along_path(self, q: int) -> bool:
        """Whether a path (or the page) follows at ``q``, within a few words of its clause: "the hall",
        "this long corridor", "the left side of the corridor", "the page"."""
        m = self.masks
        r = q + 1 if q < self.n and m[q] & DETERMINER else q
        for s in range(r, min(r + 5, self.n)):
            if m[s] & CLAUSE_END:
                return False
            if m[s] & PATH_NOUN or self.words[s] in self.grammar.page_word:
                return True
        return False
