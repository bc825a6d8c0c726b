"""Scanning rules for places and extents: ends ("to the end of the hall"), places ("at the second
intersection"), counts ("past two intersections"), distances ("about fifty metres") and side locations ("on
your left"). Each takes the sentence's :class:`~lang2sym.symbolizer.scan.SentenceScanner`, a word position and
whether a verb came shortly before, and returns ``(Segment, next position)`` or None."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..rules.lexicon import NUMERIC
from .classes import (
    APPROX,
    COUNT_NOUN,
    COUNT_PREP,
    DETERMINER,
    DIRECTION,
    DISTANCE_UNIT,
    DISTANCE_VAGUE,
    END,
    MISHEARD_DETERMINER,
    MOTION_VERB,
    NUMBER,
    NUMBER_HOMOPHONE,
    ORDINAL,
    PATH_NOUN,
    PLACE_PREP,
    SIDE_TAIL,
    TURN_VERB,
)
from .segments import LAST, Segment

if TYPE_CHECKING:
    from .scan import SentenceScanner

Found = tuple[Segment, int] | None


def end_phrase(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    found = scanner.at(p, END, "end")
    if found is None:
        return None
    end = skip_of_path(scanner, found.end)
    kind = "location" if found.rule.value == "at" else "end"
    return scanner.seg(kind, p, end, ["U*"], "sym.end"), end


def skip_of_path(scanner: SentenceScanner, q: int) -> int:
    """Skip "of the (long) hall" after an end phrase."""
    w, m = scanner.words, scanner.masks
    if q < len(w) and w[q] in scanner.grammar.path_of:
        r = q + 1
        if r < len(w) and m[r] & DETERMINER:
            r += 1
        for extra in range(3):
            if r + extra < len(w) and m[r + extra] & (PATH_NOUN | COUNT_NOUN):
                return r + extra + 1
    elif q < len(w) and m[q] & PATH_NOUN:
        return q + 1
    return q


def place(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "at the second intersection" = U then the turn; "after the second intersection" = U U."""
    w, m = scanner.words, scanner.masks
    prep = scanner.at(p, PLACE_PREP, "place_prep")
    to = w[p] in scanner.grammar.to_place and (
        after_verb or scanner.after_straight
    )  # "go straight to the next corner"
    if prep is None and not to:
        return None
    q = prep.end if prep is not None else p + 1
    if q < len(w) and m[q] & DETERMINER:
        q += 1
    ordinal = scanner.value_at(q, ORDINAL, "ordinal")
    if ordinal is None:
        if prep is not None and prep.rule.value == "at" and q < len(w) and m[q] & COUNT_NOUN:
            return scanner.seg("location", p, q + 1, [], "sym.at_intersection"), q + 1
        return None
    n, size = int(ordinal[0]), ordinal[1]
    r = q + size
    if r >= len(w) or not m[r] & COUNT_NOUN:
        return None
    passed = prep is not None and prep.rule.value == "past"  # "after/past the 2nd intersection" = U U
    if n == LAST and passed:
        return None  # "after the last junction": past the end of nothing
    if n == LAST:  # "at the last junction": to the end
        return scanner.seg("location", p, r + 1, ["U*"], "sym.at_last", value=1), r + 1
    count = n if passed else n - 1
    rule = "sym.after_nth" if passed else "sym.at_nth"
    return scanner.seg("location", p, r + 1, ["U"] * count, rule, value=count), r + 1


def count_phrase(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "past two intersections", "for three blocks", "skip two turns" = N x U."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    prep = scanner.at(p, COUNT_PREP, "count_prep")
    q = prep.end if prep is not None else p
    if prep is None and not (after_verb or scanner.after_straight):
        return None  # "two blocks" counts only after a verb: "go straight two blocks"
    if prep is None and p > 0 and w[p - 1] in g.to_place:
        return None  # "you'll come to a crossroads": a place, not a count
    det = q < len(w) and w[q] in g.count_determiner
    if det:
        q += 1
    if prep is not None:
        # "past like two corners", "past, um, three junctions" (the filler's commas), "for about three blocks"
        while q < len(w) and (w[q] in g.count_hedge or w[q] in g.pause_punct) and q - prep.end < 3:
            q += 1
    number = scanner.value_at(q, NUMBER, "number")
    if number is None and prep is not None and q + 1 < len(w) and m[q + 1] & COUNT_NOUN:
        number = scanner.value_at(q, NUMBER_HOMOPHONE, "number_homophone")  # "past too junctions"
    if number is not None and not (det and w[q] in g.indefinite_article):
        n, size = int(number[0]), number[1]
        r = q + size
        if r < len(w) and w[r] in g.count_more:
            r += 1
        if r < len(w) and m[r] & COUNT_NOUN:
            skip = w[p] in g.skip_prep  # value -n: a skip count, which an ordinal after it may replace
            return scanner.seg("count", p, r + 1, ["U"] * n, "sym.count", value=-n if skip else n), r + 1
        return None
    if prep is None:
        return None
    ordinal = scanner.value_at(q, ORDINAL, "ordinal") if det else None
    if ordinal is not None and ordinal[0] > 0 and q + ordinal[1] < len(w) and m[q + ordinal[1]] & COUNT_NOUN:
        n = int(ordinal[0])
        r = q + ordinal[1] + 1
        return scanner.seg("count", p, r, ["U"] * n, "sym.count_ordinal", value=n), r
    if det and q < len(w) and m[q] & COUNT_NOUN and w[q] not in g.turn_word:
        return scanner.seg("count", p, q + 1, ["U"], "sym.count_one", value=1), q + 1
    return None


def distance_phrase(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "about fifty metres", "a bit": a distance adds no symbol (it joins the phrase before it)."""
    w, m = scanner.words, scanner.masks
    found = scanner.at(p, DISTANCE_VAGUE, "distance_vague")
    if found is not None:
        return scanner.seg("distance", p, found.end, [], "sym.distance"), found.end
    q = p
    approx = scanner.at(q, APPROX, "approx")
    if approx is not None:
        q = approx.end
    number = scanner.value_at(q, NUMBER, "number")
    if number is None:
        if q < len(w) and m[q] & NUMERIC:
            number = (0, 1)
        else:
            return None
    r = q + number[1]
    if r < len(w) and m[r] & DISTANCE_UNIT:
        return scanner.seg("distance", p, r + 1, [], "sym.distance"), r + 1
    return None


def side_location(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "on your left", "to the right" (not after a turn verb), "left-hand side", "the left side"."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    if w[p] in g.side_prep:
        q = p + 1
        if q < len(w) and m[q] & DETERMINER:
            q += 1
        elif (slip := scanner.at(q, MISHEARD_DETERMINER, "misheard_determiner")) is not None:
            q = slip.end  # a speech-recogniser "on you're left"
        if q < len(w) and w[q] in g.side_intensifier:
            q += 1
        if q >= len(w) or not m[q] & DIRECTION or (w[q] in g.homophone_right and q == p + 1):
            return None  # "to write": a homophone of right stands for it only after "your", "the"
        end = side_tail(scanner, q + 1)
        if end > q + 1 and q == p + 1 and p > 0 and m[p - 1] & MOTION_VERB:
            # "you go in right side"
            return scanner.seg("turn", p, end, [scanner.direction(q)], "sym.side_toward"), end
        if w[p] in g.to_place and after_verb and end == q + 1:
            return scanner.seg("turn", p, q + 1, [scanner.direction(q)], "sym.turn_to"), q + 1
        # "go through the doorway on your right"; not "the room to the right of the oven" (the oven's side)
        entry = entry_start(scanner, p) if not (end < len(w) and w[end] in g.path_of) else -1
        if entry >= 0:
            return scanner.seg("turn", entry, end, [scanner.direction(q)], "sym.side_entry"), end
        return scanner.seg("skip", p, end, [], "sym.side"), end
    if m[p] & DIRECTION:
        end = side_tail(scanner, p + 1)
        if end > p + 1:
            if toward_side(scanner, p):  # "you go left side", "then right side", "you go in right side"
                return scanner.seg("turn", p, end, [scanner.direction(p)], "sym.side_toward"), end
            return scanner.seg("skip", p, end, [], "sym.side"), end
    return None


def toward_side(scanner: SentenceScanner, p: int) -> bool:
    """Whether the side phrase at word ``p`` (no preposition before it: "left side") follows a motion verb,
    "in" after one, or "then": motion toward that side, a turn."""
    w, m = scanner.words, scanner.masks
    q = p - 1
    if q >= 0 and w[q] in scanner.grammar.entry_prep:
        q -= 1
    if (
        q < 0
        or not w[p + 1 : p + 2]
        or w[p + 1] in scanner.grammar.hand_tail_start
        or w[p] in scanner.grammar.homophone_right
    ):
        return False  # "the left-hand side", "left hand": where something is
    return bool(m[q] & (MOTION_VERB | TURN_VERB)) or w[q] in scanner.grammar.slot_after


def entry_start(scanner: SentenceScanner, p: int) -> int:
    """Where the motion into the side location at word ``p`` starts, or -1: a motion verb and "into"/
    "through", or "take"/"enter", then the place's words ("the doorway", "the big room"), within six words
    and with no boundary, direction, verb or describing word between ("go into the corridor with the lifts
    on your left" says where the lifts are)."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    q = p - 1
    while q >= 0 and p - q <= 6:
        word = w[q]
        if word in g.entry_verb and q + 1 < p:
            return q
        if word in g.entry_prep and q + 1 < p:
            v = q - 1
            while v >= 0 and w[v] in g.entry_prep:
                v -= 1  # "go in through the door"
            return v if v >= 0 and m[v] & (MOTION_VERB | TURN_VERB) and w[v] not in g.entry_prep else -1
        if scanner.is_boundary(q) or m[q] & (DIRECTION | MOTION_VERB | TURN_VERB) or word in g.entry_stop:
            return -1
        q -= 1
    return -1


def side_tail(scanner: SentenceScanner, q: int) -> int:
    """Past "-hand side", "hand side", "side" after a direction word (the longest ``side_tail`` phrase)."""
    found = scanner.at(q, SIDE_TAIL, "side_tail")
    return q if found is None else found.end
