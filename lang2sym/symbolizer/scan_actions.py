"""Scanning rules for actions and the words between them: boundaries, "turn around", ordinal turns, turns,
straight on, and the modifiers (negation, "twice", "before"/"after", "again"). Each takes the sentence's
:class:`~lang2sym.symbolizer.scan.SentenceScanner`, a word position and whether a verb came shortly
before, and returns ``(Segment, next position)`` or None."""

from __future__ import annotations

from typing import TYPE_CHECKING, Final

from ..rules.lexicon import PUNCT
from .classes import (
    AFTER,
    AGAIN,
    ALONG_PREP,
    BEFORE,
    BOUNDARY,
    CLAUSE_SUBJECT,
    COPULA,
    DETERMINER,
    DIRECTION,
    DISCOURSE_MARKER,
    END,
    MOTION_VERB,
    NEGATION,
    ORDINAL,
    PATH_NOUN,
    REPEAT,
    RIGHT_ADJECTIVE_NEXT,
    RIGHT_ADVERB_ALWAYS,
    RIGHT_ADVERB_NEXT,
    SCOPE_END,
    SIDE_NOUN,
    STRAIGHT,
    TURN_ADJECTIVE,
    TURN_AROUND,
    TURN_NOUN,
    TURN_VERB,
    VERB_SUBJECT,
)
from .scan_places import Found, side_tail
from .segments import Segment, ordinal_symbols

if TYPE_CHECKING:
    from .scan import SentenceScanner

_BOUNDARY_CATEGORIES: Final = ("boundary", "scope_end", "discourse_marker")
_BOUNDARY_BITS: Final = BOUNDARY | SCOPE_END | DISCOURSE_MARKER

_MODIFIERS: Final = (("repeat", REPEAT), ("negation", NEGATION), ("before", BEFORE), ("after", AFTER))


def boundary(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    w, m = scanner.words, scanner.masks
    if m[p] & PUNCT:
        if w[p] in scanner.grammar.transparent_punct:
            return Segment("skip", scanner.idx[p], scanner.idx[p]), p + 1
        return Segment("boundary", scanner.idx[p], scanner.idx[p], rule=w[p]), p + 1
    if m[p] & ORDINAL and m[p] & BOUNDARY and ordinal_turn(scanner, p, after_verb) is not None:
        return None  # "next left": an ordinal turn, not "next" as "then"
    found = scanner.at(p, _BOUNDARY_BITS, _BOUNDARY_CATEGORIES)
    if found is None:
        return None
    if m[p] & DIRECTION:  # "right so" is a marker, "right" alone is decided later
        return None
    return Segment("boundary", scanner.idx[p], scanner.idx[found.end - 1], rule=w[p]), found.end


def turn_around(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    found = scanner.at(p, TURN_AROUND, "turn_around")
    if found is None:
        return None
    return scanner.seg("turn_around", p, found.end, ["D"], "sym.turn_around"), found.end


def ordinal_turn(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "the second left" / "the 2nd turn on the right" = (N-1) x U then the turn."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    q = p
    if q < len(w) and w[q] in g.ordinal_determiner:
        q += 1
    ordinal = scanner.value_at(q, ORDINAL, "ordinal")
    if ordinal is None:
        return None
    n = int(ordinal[0])
    r = q + ordinal[1]
    if r < len(w) and w[r] in g.joining_hyphen:
        r += 1
    if r < len(w) and m[r] & DIRECTION:
        if side_tail(scanner, r + 1) > r + 1 and not (r + 1 < len(w) and w[r + 1] in g.hand_tail_start):
            return None
        direction = scanner.direction(r)
        end = r + 1
        if end < len(w) and w[end] in g.hand_tail_start and end + 1 < len(w):
            end = side_tail(scanner, end)
        while end < len(w) and w[end] in g.ordinal_turn_tail:
            end += 1
        return scanner.seg("ordinal_turn", p, end, ordinal_symbols(n, direction), "sym.ordinal", value=n), end
    # "the second turn on the left", "the third corridor to the right", "the second on the left"
    s = r
    while s < len(w) and s < r + 2 and m[s] & TURN_NOUN:
        if s > r and w[s] in g.turn_word and s + 1 < len(w) and m[s + 1] & DIRECTION:
            break  # "to the next corner turn write": the verb turn
        s += 1
    if s < len(w) and w[s] in g.ordinal_side_prep:
        t = s + 1
        if t < len(w) and m[t] & DETERMINER:
            t += 1
        if t < len(w) and m[t] & DIRECTION:
            direction = scanner.direction(t)
            end = side_tail(scanner, t + 1)
            symbols = ordinal_symbols(n, direction)
            return scanner.seg("ordinal_turn", p, end, symbols, "sym.ordinal_turn_on", value=n), end
        return None
    if s < len(w) and m[s] & SIDE_NOUN and w[s] not in g.one:
        return None
    if s > r and w[s - 1] not in g.one and w[s - 1] not in g.turn_word:
        return None
    if m[q] & BOUNDARY and not (q > p or s > r):
        return None  # "next, turn left" is a connective, not an ordinal
    # "the second one": the direction comes from a negated or repaired phrase, if any; "the next one" after a
    # negated turn counts from it (value 0)
    value = 0 if w[q] in g.next_ordinal else n
    return scanner.seg("bare_ordinal", p, max(s, r), [], "sym.ordinal_inherited", value=value), max(s, r)


def turn(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "turn left", "take a right", "hang a left", "then a right", "left again"."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    q = p
    if w[q] in g.article and q + 1 < len(w):
        q += 1
    while q < len(w) and m[q] & TURN_ADJECTIVE and q + 1 < len(w):
        q += 1
    if not m[q] & DIRECTION:
        return None
    if not is_turn_word(scanner, q, after_verb or q > p):
        return None
    direction = scanner.direction(q)
    end = q + 1
    while end < len(w) and w[end] in g.turn_tail:
        end += 1
    return scanner.seg("turn", p, end, [direction], "sym.turn"), end


def is_turn_word(scanner: SentenceScanner, q: int, in_turn_slot: bool) -> bool:
    """Whether the direction word at ``q`` is a turn, not an adverb ("right there") or verb ("you left").

    After a turn verb it is a turn ("turn right at the lift"); after "then" or a comma, unless an adverb
    follows ("then right there"); elsewhere, unless a preposition follows ("the lift right after it").
    """
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    has_next, has_prev = q + 1 < len(w), q > 0
    nxt = w[q + 1] if has_next else ""
    prev = w[q - 1] if has_prev else ""
    if w[q] in g.homophone_right:
        # "turn write", "take a write", "and then rite"; not "write it down"
        # right after the turn verb or its article, not a verb a few words back ("do we have to write")
        verb_before = has_prev and (bool(m[q - 1] & TURN_VERB) or prev in g.article)
        slot = (in_turn_slot and verb_before) or (
            prev in g.slot_after and not (has_next and m[q + 1] & DETERMINER)
        )
        return slot and nxt not in g.right_adverb_after_turn and nxt not in g.leave_object
    if w[q] in g.leave_form:
        # "you left the lift", "once you've left the lift", "Dad left his bike": the verb leave
        subject = has_prev and (m[q - 1] & VERB_SUBJECT or ends_subject(scanner, q))
        if nxt in g.leave_object and not in_turn_slot and prev not in g.slot_after:
            return False  # but "and then left, it's the last door" is a turn
        return not (subject and not in_turn_slot)
    if nxt in g.turn_word:
        return True  # "then is right turn", "it's a left turn"
    if has_next and m[q + 1] & RIGHT_ADJECTIVE_NEXT:
        return False  # "the right way": correct
    if has_prev and (m[q - 1] & COPULA or prev in g.right_correct_before):
        return False  # "it's right after the lift", "that's right"
    if q == 0 and nxt == "," and opens_talk(scanner, q + 2):
        return False  # "Right, so you go straight...": a discourse marker
    if q == 0 and nxt == "," and w[q] in g.discourse_right and q + 2 < len(w) and scanner.is_verb(q + 2):
        return False  # "Right, carry on along here": a discourse marker before an instruction
    if (q == 0 or prev == ",") and w[q] in g.discourse_right and scanner.marker_after(q):
        return False  # "Right, well, ...", "Lecture hall A, right, okay, ...": the marker was read through
    if (
        prev == ","
        and nxt in g.side_prep
        and q >= 2
        and m[q - 2] & (DIRECTION | STRAIGHT)
        and turn_place(scanner, q + 2)
    ):
        return True  # "first left, right at the top": an elliptical turn in a list of turns
    if in_turn_slot:
        # "go right ahead" is straight on; "turn right now", "take a right now" are turns
        return nxt not in g.right_adverb_after_turn or prev in g.turn_before_adverb
    if has_next and m[q + 1] & RIGHT_ADVERB_ALWAYS:
        return False
    if has_prev and m[q - 1] & BOUNDARY and not m[q - 1] & PUNCT:
        return True  # "then right at the corner"; after a bare comma a preposition still makes an adverb
    return not (has_next and m[q + 1] & RIGHT_ADVERB_NEXT)


def turn_place(scanner: SentenceScanner, r: int) -> bool:
    """Whether words ``r``.. are "(the) top/bottom/end/corner...": where a corridor ends or meets another."""
    if r < len(scanner.words) and scanner.masks[r] & DETERMINER:
        r += 1
    return r < len(scanner.words) and scanner.words[r] in scanner.grammar.turn_place_noun


def ends_subject(scanner: SentenceScanner, q: int) -> bool:
    """Whether a verb-subject phrase of two words ends right before word ``q`` ("you've")."""
    found = scanner.at(q - 2, VERB_SUBJECT, "verb_subject") if q >= 2 else None
    return found is not None and found.end == q


def opens_talk(scanner: SentenceScanner, r: int) -> bool:
    """Whether word ``r`` starts an utterance rather than a list of directions ("so", "you", "okay")."""
    return r < len(scanner.words) and bool(scanner.masks[r] & (DISCOURSE_MARKER | CLAUSE_SUBJECT))


def straight(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    """ "go straight", "forward", "down the hall", "follow the corridor", "keep going"."""
    w, m, g = scanner.words, scanner.masks, scanner.grammar
    found = scanner.at(p, STRAIGHT, "straight")
    if found is not None:
        end = found.end
        if (
            end == p + 1
            and end < len(w)
            and w[end] in g.straight_away_tail
            and not (p > 0 and m[p - 1] & MOTION_VERB)
        ):
            return scanner.seg(
                "distance", p, end + 1, [], "sym.at_once"
            ), end + 1  # "turn left straight away"
        return scanner.seg("straight", p, end, ["U"], "sym.straight"), end
    if m[p] & ALONG_PREP and p > 0 and m[p - 1] & MOTION_VERB and p + 1 < len(w) and w[p + 1] in g.along_goal:
        # "go down to the main gallery", "walk up to the desk": along the way to a landmark
        return scanner.seg("straight", p, p + 1, ["U"], "sym.along"), p + 1
    if m[p] & ALONG_PREP and p > 0 and m[p - 1] & COPULA:
        return None  # "it's along the office corridor": where it is
    if m[p] & ALONG_PREP or w[p] in g.follow_verb:
        q = p + 1
        if q < len(w) and m[q] & DETERMINER:
            q += 1
        for extra in range(3):
            r = q + extra
            if r < len(w) and m[r] & PATH_NOUN:
                if w[p] in g.way_prep and not after_verb and w[r] in g.way_noun:
                    return None
                return scanner.seg("straight", p, r + 1, ["U"], "sym.along"), r + 1
            if r >= len(w) or scanner.is_boundary(r) or m[r] & DIRECTION:
                break
            if scanner.at(r, END, "end") is not None:
                break  # "straight down all the way": the end phrase is its own unit
        return None
    found = scanner.at(p, MOTION_VERB, "motion_verb")
    if found is not None and w[p] in g.continue_verb:
        end = found.end
        if found.end - p == 1 and w[p] in g.continue_needs_particle:
            if end < len(w) and w[end] in g.continue_particle:
                end += 1
            else:
                return None
        if end < len(w) and m[end] & DIRECTION:
            return None
        if w[end - 1] in g.side_prep and end + 1 < len(w) and m[end] & DETERMINER and m[end + 1] & DIRECTION:
            return None  # "keeping on the left-hand side": where to stay, not straight on
        if end < len(w) and w[end] in g.to_place:  # "keep going to the food court" = U; "to the left" is not
            r = end + 2 if end + 1 < len(w) and m[end + 1] & DETERMINER else end + 1
            if r < len(w) and m[r] & DIRECTION:
                return None
        return scanner.seg("straight", p, end, ["U"], "sym.continue"), end
    return None


def modifier(scanner: SentenceScanner, p: int, after_verb: bool) -> Found:
    w = scanner.words
    for kind, bit in _MODIFIERS:
        found = scanner.at(p, bit, kind)
        if found is None:
            continue
        if kind in ("before", "after"):
            if w[p] not in scanner.grammar.clause_preposition:
                return None
            if not (found.end < len(w) and scanner.masks[found.end] & CLAUSE_SUBJECT):
                return None
        value = int(found.rule.value or 0) if kind == "repeat" else 0
        return scanner.seg(kind, p, found.end, [], f"sym.{kind}", value=value), found.end
    found = scanner.at(p, AGAIN, "again")
    if found is not None:  # "left again": part of the phrase before it, if any
        return scanner.seg("tail", p, found.end, [], "sym.again"), found.end
    return None
