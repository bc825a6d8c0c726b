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
from ..rules.lexicon import BIT, NUMERIC, PUNCT, Lexicon
from .classes import (
    ALONG_PREP,
    BOUNDARY,
    COPULA,
    DETERMINER,
    DIRECTION,
    END,
    MOTION_VERB,
    NUMBER,
    PATH_NOUN,
    SCOPE_END,
    STRAIGHT,
    TURN_AROUND,
    TURN_VERB,
)
from .segments import Phrase

#: the mask of the words an unresolved motion needs: a text with none is not searched
UNRESOLVED_CUE: Final = BIT["unresolved_cue"]
_VERB: Final = MOTION_VERB | TURN_VERB
_CLAUSE_END: Final = PUNCT | BOUNDARY | SCOPE_END  # "but" opens a clause too
#: Overlapping spans become one, of the kind that comes first here.
KINDS: Final = ("around", "map", "angle", "floor")
#: How far back (in words) a span reaches for the verb of its motion.
_VERB_REACH: Final = 4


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
        self.lex = lexicon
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
            match = self.lex.match([word], 0, category)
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
        for idx in sentences:
            reader = _Sentence(self, idx, f.norms, f.masks, f.heads, on_map)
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


class _Sentence:
    """One sentence's words (normalised texts, masks, heads) and the rules that read them."""

    __slots__ = ("g", "w", "m", "h", "n", "on_map")

    def __init__(
        self,
        g: UnresolvedFinder,
        idx: list[int],
        norms: list[str],
        masks: list[int],
        heads: list[int],
        on_map: bool,
    ):
        self.g = g
        self.on_map = on_map
        self.w: list[str] = [norms[i] for i in idx]
        self.m: list[int] = [masks[i] for i in idx]
        self.h: list[int] = [heads[i] for i in idx]
        self.n = len(idx)

    def spans(self) -> list[Span]:
        g, w = self.g, self.w
        out: list[Span] = []
        clause = 0  # where the current clause starts
        for p in range(self.n):
            word = w[p]
            if self.m[p] & _CLAUSE_END and word not in g.transparent and not self.number_and(p, clause):
                clause = p + 1
                continue
            found: Span | None = None
            if word in g.angle_unit:
                found = self.angle(p, clause)
            elif word in g.angle_word:
                found = self.after_verb(p, clause, "angle", "angle_word")
            elif word in g.compass:
                found = self.compass(p, clause)
            elif word in g.page_word:
                found = self.page(p, clause)
            elif word in g.clockwise:
                found = self.clockwise(p, clause)
            elif word in g.floor_adverb:
                found = self.after_verb(p, clause, "floor", "floor_adverb")
            elif word in g.floor_way:
                found = self.floor_way(p, clause)
            elif word in g.floor_level:
                found = self.floor_level(p, clause)
            elif word in g.up_down:
                found = self.bare_up_down(p) or self.straight_up_down(p, clause)
            elif word in g.map_line:
                found = self.map_line(p, clause)
            elif word in g.landmark_side:
                found = self.landmark_side(p, clause)
            elif word in g.around_word:
                found = self.around(p, clause)
            elif word in g.around_verb:
                found = self.circle(p)
            if found is not None:
                out.append(found)
        return out

    # -- word tests ------------------------------------------------------------------------------------
    def is_verb(self, p: int) -> bool:
        return bool((self.m[p] | self.h[p]) & _VERB) or self.w[p] in self.g.verbs

    def verb_before(self, p: int, clause: int, reach: int = _VERB_REACH) -> int:
        """The position of the motion verb of the clause at most ``reach`` words before ``p``, or -1; none
        after a copula ("it's north of the lobby" places, it does not move)."""
        for q in range(p - 1, max(clause, p - reach) - 1, -1):
            if self.m[q] & COPULA:
                return -1
            if self.is_verb(q):
                return q
        return -1

    def copula_in(self, a: int, b: int) -> bool:
        return any(self.m[q] & COPULA for q in range(a, b))

    def span(self, first: int, last: int, kind: str, word: str, category: str) -> Span:
        rule, why = self.g.rule_of(word, category)
        return Span(first, last, kind, rule, why)

    def after_verb(self, p: int, clause: int, kind: str, category: str) -> Span | None:
        """A word that is a motion after a motion verb of its clause ("go upstairs", "head diagonally");
        none after a copula ("it's upstairs", "might be upstairs?") or without a verb."""
        verb = self.verb_before(p, clause)
        return None if verb < 0 else self.span(verb, p, kind, self.w[p], category)

    # -- angle -----------------------------------------------------------------------------------------
    def angle(self, p: int, clause: int) -> Span | None:
        """ "turn 45 degrees (to your) left", "turn left forty five degrees": not 90 or 180."""
        w, m, g = self.w, self.m, self.g
        q = p
        while q > clause and (m[q - 1] & (NUMBER | NUMERIC) or self.number_and(q - 1, clause)):
            q -= 1
        value = self.number(q, p)
        if value is not None and str(value) in g.gateway_angle:
            return None
        turned = False  # a turn verb before or a side after: else the degrees measure something else
        first = q
        r = q - 1  # back over the side and the gap words to the verb
        while r >= clause and first - r <= _VERB_REACH + 2:
            if self.is_verb(r):
                first, turned = r, True
                break
            if not (m[r] & DIRECTION or w[r] in g.angle_gap):
                break
            r -= 1
        last = p
        r = p + 1  # on over "to your left", "clockwise"
        while r < self.n and r - p <= 4 and not m[r] & _CLAUSE_END:
            if m[r] & DIRECTION or w[r] in g.clockwise:
                last, turned = r, True
                break
            if w[r] not in g.angle_gap:
                break
            r += 1
        if not turned:
            return None  # "divided by three hundred degrees", "it's twenty degrees outside"
        if any(w[k] in g.bearing_word for k in range(max(clause, first - 2), p)):
            return self.span(first, last, "map", w[p], "angle_unit")  # "turn to bearing 300 degrees"
        return self.span(first, last, "angle", w[p], "angle_unit")

    def number_and(self, q: int, clause: int) -> bool:
        """Whether word ``q`` is the "and" inside a number ("a hundred and eighty")."""
        numbers = NUMBER | NUMERIC
        return (
            self.w[q] == "and"
            and clause <= q - 1
            and q + 1 < self.n
            and bool(self.m[q - 1] & numbers)
            and bool(self.m[q + 1] & numbers)
        )

    def number(self, a: int, b: int) -> int | None:
        """The value of the number words ``a..b-1`` ("forty five" = 45, "a hundred and eighty" = 180; a
        lone article counts nothing: "a 90 degree turn")."""
        if a >= b:
            return None
        total = 0
        q = a
        while q < b:
            word = self.w[q]
            size = 1
            value = 0
            if self.m[q] & NUMERIC:
                value = int(float(word))
            elif word != "and":
                found = self.g.lex.match(self.w, q, "number")
                if found is not None:
                    size = found.end - found.start
                    if not (size == 1 and word in self.g.article):
                        value = int(found.rule.value or 0)
            total = max(total, 1) * value if value == 100 else total + value
            q += size
        return total

    # -- map -------------------------------------------------------------------------------------------
    def compass(self, p: int, clause: int) -> Span | None:
        """ "head north", "go north-east for fifty metres", "then due west"; not "the north entrance"."""
        w, g = self.w, self.g
        last = p
        while last + 2 < self.n and w[last + 1] == "-" and w[last + 2] in g.compass:
            last += 2  # north-east
        nxt = last + 1
        named = nxt < self.n and not self.m[nxt] & _CLAUSE_END and w[nxt] not in g.compass_after
        verb = self.verb_before(p, clause, _VERB_REACH + 2)
        if named and (verb < 0 or (p > 0 and self.m[p - 1] & DETERMINER)):
            return None  # an adjective: "the north entrance", "West entrance?", "the west side of the lake"
        if verb < 0:  # "then due north": an instruction only when nothing else opens its clause
            if self.copula_in(clause, p) or not all(w[q] in g.compass_lead for q in range(clause, p)):
                return None
        return self.span(verb if verb >= 0 else clause, last, "map", w[p], "compass")

    def page(self, p: int, clause: int) -> Span | None:
        """ "go up the page", "come towards the top of the map", "move across the page"; a motion, not a
        place on the page ("an inch from the bottom of the page", "on my map")."""
        w, m, g = self.w, self.m, self.g
        if not (p >= 2 and m[p - 1] & DETERMINER and w[p - 2] in g.page_prep):
            return None
        verb = self.verb_before(p - 1, clause, 8)
        if verb < 0 and p - 2 != clause:  # "Up the page, then left": elliptical, at its clause's start
            return None
        return self.span(verb if verb >= 0 else clause, p, "map", w[p], "page_word")

    def clockwise(self, p: int, clause: int) -> Span | None:
        """ "turn clockwise", "go anti-clockwise round the pond" ("round" makes it ``around``: merged)."""
        first = p
        while first > clause and self.w[first - 1] in self.g.clockwise_prefix:
            first -= 1
        verb = self.verb_before(first, clause, _VERB_REACH + 2)
        if verb < 0 and self.copula_in(clause, p):
            return None
        return self.span(verb if verb >= 0 else first, p, "map", self.w[p], "clockwise")

    # -- floor -----------------------------------------------------------------------------------------
    def floor_way(self, p: int, clause: int) -> Span | None:
        """ "up the stairs", "take the lift", "the escalator down"; not "past the stairs", nor "it's up the
        stairs" (a place)."""
        w, g = self.w, self.g
        q = p - 1
        while q >= clause and p - q <= 3 and w[q] in g.way_gap:
            q -= 1
        last = p
        if p + 1 < self.n and w[p + 1] in g.up_down:
            last = p + 1  # "take the lift up"
        if q >= clause and (w[q] in g.up_down or w[q] in g.floor_verb):
            if self.copula_in(clause, q):
                return None
            first = q
            if q - 1 >= clause and self.is_verb(q - 1) and w[q] in g.up_down:
                first = q - 1  # "go up the stairs" (not "straight up the stairs": straight is its own U)
            return self.span(first, last, "floor", w[p], "floor_way")
        if last > p:
            verb = self.verb_before(p, clause)
            return self.span(verb if verb >= 0 else p, last, "floor", w[p], "floor_way")
        return None

    def floor_level(self, p: int, clause: int) -> Span | None:
        """ "to the third floor", "down to the basement", "up a level", "a floor up"; not "on this floor"
        or "level with the lake"."""
        w, m, g = self.w, self.m, self.g
        q = p - 1
        while q >= clause and p - q <= 3 and (w[q] in g.level_gap or m[q] & (NUMBER | NUMERIC)):
            q -= 1
        gap = q < p - 1
        last = p
        if p + 1 < self.n and m[p + 1] & (NUMBER | NUMERIC):
            last = p + 1  # "to floor three"
        if gap and last + 1 < self.n and w[last + 1] in g.up_down:
            last += 1  # "one floor up"
            first = q + 1
        elif q >= clause and w[q] in g.level_lead and (gap or last > p):
            first = q
            while first > clause and w[first - 1] in g.level_lead:
                first -= 1  # "up to the top floor"
        else:
            return None
        verb = self.verb_before(first, clause)
        if verb >= 0:
            return self.span(verb, last, "floor", w[p], "floor_level")
        if self.copula_in(clause, p) or not (first == clause or self.floor_ride(clause, first)):
            return None
        return self.span(first, last, "floor", w[p], "floor_level")

    def floor_ride(self, a: int, b: int) -> bool:
        """Whether a lift or the stairs are named between ``a`` and ``b`` ("the lift to the third floor")."""
        return any(self.w[q] in self.g.floor_way for q in range(a, b))

    def bare_up_down(self, p: int) -> Span | None:
        """A motion verb + up/down with no hall word, end or "straight" after it: "go down to the lobby"
        ("go down the hall" is U; with stairs or a floor after it the floor rules find it too)."""
        w, m, g = self.w, self.m, self.g
        if p == 0 or w[p - 1] not in g.up_down_verb or (p > 1 and w[p - 2] in g.not_addressee):
            return None  # "keep down the cost", "then it comes up"
        q = p + 1
        if q < self.n and (m[q] & (STRAIGHT | DIRECTION) or w[q] in g.up_down or w[q] in g.up_down_not_after):
            return None  # "go up straight ahead", "go down left": read as they are; "come up with"
        if q < self.n and (self.h[q] | m[q]) & END and g.lex.match(w, q, "end") is not None:
            return None  # "go up to the end", "go down till the end of the hall"
        if q < self.n and w[q] in g.level_lead:
            q += 1
        if self.along_path(q):
            return None  # "go down the hall", "walk up this long corridor": U; "up the page": map
        last = p
        if q > p + 1:  # "down to the lobby": the goal belongs to the floor change
            last = q - 1
            while last + 1 < self.n and last - p < 6 and not m[last + 1] & (_CLAUSE_END | _VERB | DIRECTION):
                last += 1
        if self.on_map:
            return self.span(p - 1, last, "map", w[p], "map_up_down")
        return self.span(p - 1, last, "floor", w[p], "up_down")

    def along_path(self, q: int) -> bool:
        """Whether a path (or the page) follows at ``q``, within a few words of its clause: "the hall",
        "this long corridor", "the left side of the corridor", "the page"."""
        m = self.m
        r = q + 1 if q < self.n and m[q] & DETERMINER else q
        for s in range(r, min(r + 5, self.n)):
            if m[s] & _CLAUSE_END:
                return False
            if m[s] & PATH_NOUN or self.w[s] in self.g.page_word:
                return True
        return False

    def straight_up_down(self, p: int, clause: int) -> Span | None:
        """On a map, "go straight down" is a straight line down the page: a map direction, no ``U``."""
        if not (self.on_map and p > clause and self.m[p - 1] & STRAIGHT) or self.along_path(p + 1):
            return None  # "straight down the main concourse": U
        verb = self.verb_before(p - 1, clause)
        return self.span(verb if verb >= 0 else p - 1, p, "map", self.w[p], "map_up_down")

    def map_line(self, p: int, clause: int) -> Span | None:
        """ "go horizontally towards your right", "draw a diagonal line", "sloping to the left": a line on
        the page, with the side it goes to (no ``L``/``R`` of its own)."""
        w, m, g = self.w, self.m, self.g
        verb = self.verb_before(p, clause, _VERB_REACH + 2)
        last = p
        r = p + 1
        while r < self.n and r - p <= 4 and not m[r] & _CLAUSE_END:
            if m[r] & DIRECTION:
                last = r
                break
            if not (w[r] in g.angle_gap or w[r] in g.up_down or w[r] in g.compass or m[r] & ALONG_PREP):
                break
            r += 1
        if verb < 0 and (last == p or self.copula_in(clause, p)):
            return None  # "the diagonal corridor": an adjective
        return self.span(verb if verb >= 0 else p, last, "map", w[p], "map_line")

    def landmark_side(self, p: int, clause: int) -> Span | None:
        """ "go to the left of the well", "come out at the left-hand side of the fort": a side of a landmark,
        not the listener's; not "the left side of the corridor" (a path) nor after a copula (a place)."""
        w, m = self.w, self.m
        q = p - 1
        while q > clause and p - q <= 4 and w[q] in self.g.landmark_side_tail:
            q -= 1  # back over "-hand side", "edge"
        if q < clause or not m[q] & DIRECTION:
            return None
        verb = self.verb_before(q, clause, 8)
        if verb < 0:
            return None
        first = q  # the side phrase, from its preposition: "go down the hall to the left of the pictures"
        while first - 1 > verb and (m[first - 1] & DETERMINER or w[first - 1] in self.g.angle_gap):
            first -= 1
        last = p
        r = p + 1
        if r < self.n and m[r] & DETERMINER:
            last = r  # "to the left of that"
            r += 1
        while r < self.n and r - p <= 5 and not m[r] & (_CLAUSE_END | _VERB | DIRECTION):
            if m[r] & PATH_NOUN:
                return None  # "down the left side of the corridor": along a path
            last = r
            r += 1
        if last == p:
            return None
        return self.span(first, last, "map", w[p], "landmark_side")

    # -- around ----------------------------------------------------------------------------------------
    def around(self, p: int, clause: int) -> Span | None:
        """ "go round the lake", "curve round", "around the corner, then left"; not "turn around" (D),
        "around fifty metres" (a distance) or "around the corner to the left" (a side is given)."""
        w, m, h, g = self.w, self.m, self.h, self.g
        nxt = p + 1
        if nxt < self.n and m[nxt] & (NUMBER | NUMERIC) and not m[nxt] & DETERMINER:
            return None
        q = p - 1
        while q >= clause and p - q <= 4 and w[q] in g.around_lead:
            q -= 1
        verb = q if q >= clause and self.is_verb(q) else -1
        if verb >= 0 and w[verb] in g.around_turn_verb:
            return None  # "turn around", "turn back around", "turn all the way around": D
        if verb >= 0 and (h[verb] | m[verb]) & TURN_AROUND:
            found = self.g.lex.match(w, verb, "turn_around")
            if found is not None and found.end > p:
                return None  # "turn around", "turn round": D
        if verb < 0 and not (q < clause and not self.copula_in(clause, p)):
            return None  # "it's around the corner": a place
        last = p
        r = p + 1
        corner = False
        while r < self.n and r - p <= 5 and not m[r] & (_CLAUSE_END | _VERB | DIRECTION):
            corner = corner or w[r] in g.around_corner
            last = r
            r += 1
        while r < self.n and not m[r] & _CLAUSE_END:
            if m[r] & DIRECTION:
                if corner:
                    return None  # "round the corner to the left": turning a corner with a side is a turn
                last = r  # "go round the lake to the right": which way round, still going round it
                break
            r += 1
        return self.span(verb if verb >= 0 else p, last, "around", w[p], "around_word")

    def circle(self, p: int) -> Span | None:
        """ "circle the lake", "loop round the pond"."""
        last = p
        r = p + 1
        while r < self.n and r - p <= 5 and not self.m[r] & (_CLAUSE_END | _VERB | DIRECTION):
            last = r
            r += 1
        return self.span(p, last, "around", self.w[p], "around_verb")
