"""The rules of :mod:`.unresolved`, one function per trigger word class: each takes the sentence being read
(:class:`~lang2sym.symbolizer.unresolved.Sentence`), the position of its trigger word and where the word's
clause starts, and returns the unresolved :class:`~lang2sym.symbolizer.unresolved.Span` it opens, or None.
Positions are of the sentence's words; the sentence turns them into Doc tokens."""

from __future__ import annotations

from typing import TYPE_CHECKING, Final

from ..rules.lexicon import NUMERIC, PUNCT
from .classes import (
    ALONG_PREP,
    BOUNDARY,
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

if TYPE_CHECKING:
    from .unresolved import Sentence, Span

VERB: Final = MOTION_VERB | TURN_VERB
CLAUSE_END: Final = PUNCT | BOUNDARY | SCOPE_END  # "but" opens a clause too
#: How far back (in words) a span reaches for the verb of its motion.
VERB_REACH: Final = 4


def angle(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "turn 45 degrees (to your) left", "turn left forty five degrees": not 90 or 180."""
    w, m, g = sentence.words, sentence.masks, sentence.grammar
    q = p
    while q > clause and (m[q - 1] & (NUMBER | NUMERIC) or sentence.number_and(q - 1, clause)):
        q -= 1
    value = sentence.number(q, p)
    if value is not None and str(value) in g.gateway_angle:
        return None
    turned = False  # a turn verb before or a side after: else the degrees measure something else
    first = q
    r = q - 1  # back over the side and the gap words to the verb
    while r >= clause and first - r <= VERB_REACH + 2:
        if sentence.is_verb(r):
            first, turned = r, True
            break
        if not (m[r] & DIRECTION or w[r] in g.angle_gap):
            break
        r -= 1
    last = p
    r = p + 1  # on over "to your left", "clockwise"
    while r < sentence.n and r - p <= 4 and not m[r] & CLAUSE_END:
        if m[r] & DIRECTION or w[r] in g.clockwise:
            last, turned = r, True
            break
        if w[r] not in g.angle_gap:
            break
        r += 1
    if not turned:
        return None  # "divided by three hundred degrees", "it's twenty degrees outside"
    if any(w[k] in g.bearing_word for k in range(max(clause, first - 2), p)):
        return sentence.span(first, last, "map", w[p], "angle_unit")  # "turn to bearing 300 degrees"
    return sentence.span(first, last, "angle", w[p], "angle_unit")


def compass(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "head north", "go north-east for fifty metres", "then due west"; not "the north entrance"."""
    w, g = sentence.words, sentence.grammar
    last = p
    while last + 2 < sentence.n and w[last + 1] == "-" and w[last + 2] in g.compass:
        last += 2  # north-east
    nxt = last + 1
    named = nxt < sentence.n and not sentence.masks[nxt] & CLAUSE_END and w[nxt] not in g.compass_after
    verb = sentence.verb_before(p, clause, VERB_REACH + 2)
    if named and (verb < 0 or (p > 0 and sentence.masks[p - 1] & DETERMINER)):
        return None  # an adjective: "the north entrance", "West entrance?", "the west side of the lake"
    if verb < 0:  # "then due north": an instruction only when nothing else opens its clause
        if sentence.copula_in(clause, p) or not all(w[q] in g.compass_lead for q in range(clause, p)):
            return None
    return sentence.span(verb if verb >= 0 else clause, last, "map", w[p], "compass")


def page(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "go up the page", "come towards the top of the map", "move across the page"; a motion, not a
    place on the page ("an inch from the bottom of the page", "on my map")."""
    w, m, g = sentence.words, sentence.masks, sentence.grammar
    if not (p >= 2 and m[p - 1] & DETERMINER and w[p - 2] in g.page_prep):
        return None
    verb = sentence.verb_before(p - 1, clause, 8)
    if verb < 0 and p - 2 != clause:  # "Up the page, then left": elliptical, at its clause's start
        return None
    return sentence.span(verb if verb >= 0 else clause, p, "map", w[p], "page_word")


def clockwise(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "turn clockwise", "go anti-clockwise round the pond" ("round" makes it ``around``: merged)."""
    first = p
    while first > clause and sentence.words[first - 1] in sentence.grammar.clockwise_prefix:
        first -= 1
    verb = sentence.verb_before(first, clause, VERB_REACH + 2)
    if verb < 0 and sentence.copula_in(clause, p):
        return None
    return sentence.span(verb if verb >= 0 else first, p, "map", sentence.words[p], "clockwise")


def map_line(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "go horizontally towards your right", "draw a diagonal line", "sloping to the left": a line on
    the page, with the side it goes to (no ``L``/``R`` of its own)."""
    w, m, g = sentence.words, sentence.masks, sentence.grammar
    verb = sentence.verb_before(p, clause, VERB_REACH + 2)
    last = p
    r = p + 1
    while r < sentence.n and r - p <= 4 and not m[r] & CLAUSE_END:
        if m[r] & DIRECTION:
            last = r
            break
        if not (w[r] in g.angle_gap or w[r] in g.up_down or w[r] in g.compass or m[r] & ALONG_PREP):
            break
        r += 1
    if verb < 0 and (last == p or sentence.copula_in(clause, p)):
        return None  # "the diagonal corridor": an adjective
    return sentence.span(verb if verb >= 0 else p, last, "map", w[p], "map_line")


def landmark_side(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "go to the left of the well", "come out at the left-hand side of the fort": a side of a landmark,
    not the listener's; not "the left side of the corridor" (a path) nor after a copula (a place)."""
    w, m = sentence.words, sentence.masks
    q = p - 1
    while q > clause and p - q <= 4 and w[q] in sentence.grammar.landmark_side_tail:
        q -= 1  # back over "-hand side", "edge"
    if q < clause or not m[q] & DIRECTION:
        return None
    verb = sentence.verb_before(q, clause, 8)
    if verb < 0:
        return None
    first = q  # the side phrase, from its preposition: "go down the hall to the left of the pictures"
    while first - 1 > verb and (m[first - 1] & DETERMINER or w[first - 1] in sentence.grammar.angle_gap):
        first -= 1
    last = p
    r = p + 1
    if r < sentence.n and m[r] & DETERMINER:
        last = r  # "to the left of that"
        r += 1
    while r < sentence.n and r - p <= 5 and not m[r] & (CLAUSE_END | VERB | DIRECTION):
        if m[r] & PATH_NOUN:
            return None  # "down the left side of the corridor": along a path
        last = r
        r += 1
    if last == p:
        return None
    return sentence.span(first, last, "map", w[p], "landmark_side")


def floor_way(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "up the stairs", "take the lift", "the escalator down"; not "past the stairs", nor "it's up the
    stairs" (a place)."""
    w, g = sentence.words, sentence.grammar
    q = p - 1
    while q >= clause and p - q <= 3 and w[q] in g.way_gap:
        q -= 1
    last = p
    if p + 1 < sentence.n and w[p + 1] in g.up_down:
        last = p + 1  # "take the lift up"
    if q >= clause and (w[q] in g.up_down or w[q] in g.floor_verb):
        if sentence.copula_in(clause, q):
            return None
        first = q
        if q - 1 >= clause and sentence.is_verb(q - 1) and w[q] in g.up_down:
            first = q - 1  # "go up the stairs" (not "straight up the stairs": straight is its own U)
        return sentence.span(first, last, "floor", w[p], "floor_way")
    if last > p:
        verb = sentence.verb_before(p, clause)
        return sentence.span(verb if verb >= 0 else p, last, "floor", w[p], "floor_way")
    return None


def floor_level(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "to the third floor", "down to the basement", "up a level", "a floor up"; not "on this floor"
    or "level with the lake"."""
    w, m, g = sentence.words, sentence.masks, sentence.grammar
    q = p - 1
    while q >= clause and p - q <= 3 and (w[q] in g.level_gap or m[q] & (NUMBER | NUMERIC)):
        q -= 1
    gap = q < p - 1
    last = p
    if p + 1 < sentence.n and m[p + 1] & (NUMBER | NUMERIC):
        last = p + 1  # "to floor three"
    if gap and last + 1 < sentence.n and w[last + 1] in g.up_down:
        last += 1  # "one floor up"
        first = q + 1
    elif q >= clause and w[q] in g.level_lead and (gap or last > p):
        first = q
        while first > clause and w[first - 1] in g.level_lead:
            first -= 1  # "up to the top floor"
    else:
        return None
    verb = sentence.verb_before(first, clause)
    if verb >= 0:
        return sentence.span(verb, last, "floor", w[p], "floor_level")
    if sentence.copula_in(clause, p) or not (first == clause or sentence.floor_ride(clause, first)):
        return None
    return sentence.span(first, last, "floor", w[p], "floor_level")


def bare_up_down(sentence: Sentence, p: int) -> Span | None:
    """A motion verb + up/down with no hall word, end or "straight" after it: "go down to the lobby"
    ("go down the hall" is U; with stairs or a floor after it the floor rules find it too)."""
    w, m, g = sentence.words, sentence.masks, sentence.grammar
    if p == 0 or w[p - 1] not in g.up_down_verb or (p > 1 and w[p - 2] in g.not_addressee):
        return None  # "keep down the cost", "then it comes up"
    q = p + 1
    if q < sentence.n and (m[q] & (STRAIGHT | DIRECTION) or w[q] in g.up_down or w[q] in g.up_down_not_after):
        return None  # "go up straight ahead", "go down left": read as they are; "come up with"
    end = q + 1 if q < sentence.n and w[q] in g.up_down_deictic else q  # "down there to the very end"
    if (
        end < sentence.n
        and (sentence.heads[end] | m[end]) & END
        and g.lexicon.match(w, end, "end") is not None
    ):
        return None  # "go up to the end", "go down till the end of the hall"
    if q < sentence.n and w[q] in g.level_lead:
        q += 1
    if sentence.along_path(q):
        return None  # "go down the hall", "walk up this long corridor": U; "up the page": map
    last = p
    if q > p + 1:  # "down to the lobby": the goal belongs to the floor change
        last = q - 1
        while last + 1 < sentence.n and last - p < 6 and not m[last + 1] & (CLAUSE_END | VERB | DIRECTION):
            last += 1
    if sentence.on_map:
        return sentence.span(p - 1, last, "map", w[p], "map_up_down")
    return sentence.span(p - 1, last, "floor", w[p], "up_down")


def straight_up_down(sentence: Sentence, p: int, clause: int) -> Span | None:
    """On a map, "go straight down" is a straight line down the page: a map direction, no ``U``."""
    straight_before = p > clause and sentence.masks[p - 1] & STRAIGHT
    if not (sentence.on_map and straight_before) or sentence.along_path(p + 1):
        return None  # "straight down the main concourse": U
    verb = sentence.verb_before(p - 1, clause)
    return sentence.span(verb if verb >= 0 else p - 1, p, "map", sentence.words[p], "map_up_down")


def around(sentence: Sentence, p: int, clause: int) -> Span | None:
    """ "go round the lake", "curve round", "around the corner, then left"; not "turn around" (D),
    "around fifty metres" (a distance) or "around the corner to the left" (a side is given)."""
    w, m, h, g = sentence.words, sentence.masks, sentence.heads, sentence.grammar
    nxt = p + 1
    if nxt < sentence.n and m[nxt] & (NUMBER | NUMERIC) and not m[nxt] & DETERMINER:
        return None
    q = p - 1
    while q >= clause and p - q <= 4 and w[q] in g.around_lead:
        q -= 1
    verb = q if q >= clause and sentence.is_verb(q) else -1
    if verb >= 0 and w[verb] in g.around_turn_verb:
        return None  # "turn around", "turn back around", "turn all the way around": D
    if verb >= 0 and (h[verb] | m[verb]) & TURN_AROUND:
        found = sentence.grammar.lexicon.match(w, verb, "turn_around")
        if found is not None and found.end > p:
            return None  # "turn around", "turn round": D
    if verb < 0 and not (q < clause and not sentence.copula_in(clause, p)):
        return None  # "it's around the corner": a place
    last = p
    r = p + 1
    corner = False
    while r < sentence.n and r - p <= 5 and not m[r] & (CLAUSE_END | VERB | DIRECTION):
        corner = corner or w[r] in g.around_corner
        last = r
        r += 1
    while r < sentence.n and not m[r] & CLAUSE_END:
        if m[r] & DIRECTION:
            if corner:
                return None  # "round the corner to the left": turning a corner with a side is a turn
            last = r  # "go round the lake to the right": which way round, still going round it
            break
        r += 1
    return sentence.span(verb if verb >= 0 else p, last, "around", w[p], "around_word")


def circle(sentence: Sentence, p: int) -> Span | None:
    """ "circle the lake", "loop round the pond"."""
    last = p
    r = p + 1
    while r < sentence.n and r - p <= 5 and not sentence.masks[r] & (CLAUSE_END | VERB | DIRECTION):
        last = r
        r += 1
    return sentence.span(p, last, "around", sentence.words[p], "around_verb")
