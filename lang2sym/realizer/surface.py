"""Surface forms: the words of one rendering of an action phrase, with the parts a partial repair may
replace: imperatives ("take the second left"), noun phrases ("the second left"), elliptical forms after
"then" ("then a right") and negated pairs ("don't take the first left, take the second one")."""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from .lexicon import NUMBERS, OPPOSITE, ORDINAL_DIGITS, ORDINALS, TURN_WORD
from .phrases import Phrase, wrong_ordinal


@dataclass
class Surface:
    """The words of one rendering of a phrase, with the parts a partial repair may replace."""

    tokens: list[str]
    slots: list[tuple[int, int, list[str]]] = field(default_factory=list)  # (start, end, wrong tokens)
    verb_first: bool = True
    tags: tuple[str, ...] = ()


def ordinal_word(n: int, voice: str, rng: random.Random) -> str:
    """The ordinal for the n-th gateway (1-based), sometimes as digits."""
    digits = voice == "terse" and rng.random() < 0.6 or rng.random() < 0.08
    return ORDINAL_DIGITS[n - 1] if digits else ORDINALS[n - 1]


def _number_tokens(n: int, rng: random.Random) -> list[str]:
    if n == 2 and rng.random() < 0.25:
        return ["a", "couple", "of"]
    return [str(n)] if rng.random() < 0.1 else [NUMBERS[n - 1]]


def imperative(phrase: Phrase, voice: str, rng: random.Random, again: bool = False) -> Surface:
    """An imperative rendering of ``phrase`` ("take the second left", "go to the end of the hall")."""
    nn = voice == "non_native"
    k = phrase.kind
    if k == "straight":
        verb = rng.choice(("go", "go", "walk", "head", "keep going", "continue"))
        adverb = rng.choice(("straight", "straight", "forward", "ahead"))
        if (verb, adverb) in (("continue", "forward"), ("head", "ahead")):
            adverb = "straight"
        if not nn and rng.random() < 0.25:
            hall = rng.choice(("hall", "corridor", "hallway"))
            verb = rng.choice(("go", "walk", "head"))
            return Surface([verb, rng.choice(("down", "along", "up")), "the", hall])
        tokens = verb.split() + [adverb]
        slots = []
        if verb in ("go", "head") and adverb == "straight":
            slots.append((len(tokens) - 1, len(tokens), [TURN_WORD[rng.choice("LR")]]))
        if nn and rng.random() < 0.5:
            tokens = ["you"] + tokens
            slots = [(a + 1, b + 1, w) for a, b, w in slots]
        return Surface(tokens, slots)
    if k == "count":
        num = _number_tokens(phrase.n, rng)
        wrong = [NUMBERS[wrong_ordinal(phrase.n, rng) - 1]]
        prefix = rng.choice(
            (
                ["go", "straight", "past"],
                ["go", "straight", "through"],
                ["go", "past"],
                ["keep", "going", "straight", "past"],
                ["walk", "straight", "through"],
                ["continue", "through"],
                ["go", "straight", "for"],
                ["skip"],
            )
        )
        if prefix[-1] == "through":
            noun = rng.choice(("intersections", "junctions", "crossings"))
        elif prefix[-1] == "past":
            noun = rng.choice(("intersections", "junctions", "crossings", "corners", "hallways", "corridors"))
        else:
            noun = "blocks" if prefix[-1] == "for" else "turns"
        if phrase.n == 1:
            noun = noun[:-1]
        tokens = prefix + num + [noun]
        # "past one, sorry, two intersections": the wrong number is said first, the noun is shared.
        return Surface(tokens, [(len(prefix), len(prefix) + len(num), wrong)], tags=("count",))
    if k == "twice":
        if phrase.direction:
            d = TURN_WORD[phrase.direction]
            return Surface([rng.choice(("turn", "go")), d, "twice"], tags=("twice",))
        return Surface([rng.choice(("go", "walk")), "straight", "twice"], tags=("twice",))
    if k in ("turn", "ordinal"):
        return _imperative_turn(phrase, voice, rng, again)
    if k == "end":
        if nn:
            return Surface(
                rng.choice(
                    (
                        ["go", "until", "end", "of", "corridor"],
                        ["you", "go", "to", "end", "of", "hall"],
                        ["go", "straight", "to", "end", "of", "corridor"],
                    )
                ),
                tags=("end",),
            )
        options = (
            ["go", "to", "the", "end", "of", "the", "hall"],
            ["walk", "all", "the", "way", "down"],
            ["go", "all", "the", "way", "down", "the", "corridor"],
            ["go", "straight", "till", "the", "end", "of", "the", "corridor"],
            ["keep", "going", "until", "the", "end", "of", "the", "hallway"],
            ["go", "as", "far", "as", "you", "can"],
            ["head", "to", "the", "end", "of", "the", "hall"],
            ["go", "forward", "till", "the", "end", "of", "the", "corridor"],
            ["go", "all", "the", "way", "down"],
            ["walk", "to", "the", "end", "of", "the", "corridor"],
        )
        return Surface(list(rng.choice(options)), tags=("end",))
    if k == "end_turn":
        d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
        head = rng.choice(
            (
                ["at", "the", "end"],
                ["at", "the", "end", "of", "the", "hall"],
                ["at", "the", "end", "of", "the", "corridor"],
            )
        )
        verb = rng.choice((["turn"], ["take", "a"], ["go"], ["make", "a"]))
        tokens = head + [","] + verb + [d]
        return Surface(tokens, [(len(tokens) - 1, len(tokens), [o])], verb_first=False, tags=("end",))
    if k == "around":
        if nn:
            return Surface(
                rng.choice((["turn", "back"], ["go", "back"], ["you", "turn", "back"])), tags=("turn_around",)
            )
        options = (
            ["turn", "around"],
            ["turn", "around"],
            ["go", "back"],
            ["head", "back"],
            ["turn", "back"],
            ["make", "a", "U-turn"],
            ["go", "the", "other", "way"],
            ["go", "back", "the", "way", "you", "came"],
        )
        return Surface(list(rng.choice(options)), tags=("turn_around",))
    if k == "nth":
        return _imperative_nth(phrase, voice, rng)
    raise AssertionError(f"unknown phrase kind {k!r}")


def _imperative_turn(phrase: Phrase, voice: str, rng: random.Random, again: bool) -> Surface:
    d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
    nn = voice == "non_native"
    if phrase.kind == "ordinal" or (phrase.kind == "turn" and rng.random() < 0.12):
        n = phrase.n + 1
        if n == 1:
            ordw = rng.choice(("first", "first", "next", "immediate"))
        else:
            ordw = ordinal_word(n, voice, rng)
        wrong_ord = ORDINALS[wrong_ordinal(n, rng) - 1]
        verb = [] if voice == "terse" else (["take"] if nn else [rng.choice(("take", "take", "make"))])
        det = [] if nn or (voice == "terse" and rng.random() < 0.5) else ["the"]
        if not nn and voice != "terse" and rng.random() < 0.15:
            tokens = verb + det + [ordw, "turn", "on", "the", d]
            dir_slot = (len(tokens) - 1, len(tokens), [o])
        else:
            tokens = verb + det + [ordw, d]
            dir_slot = (len(tokens) - 1, len(tokens), [o])
        ord_slot = (len(verb), len(verb) + len(det) + 1, det + [wrong_ord])
        if nn and rng.random() < 0.5:
            tokens = ["you"] + tokens
            ord_slot = (ord_slot[0] + 1, ord_slot[1] + 1, ord_slot[2])
            dir_slot = (dir_slot[0] + 1, dir_slot[1] + 1, dir_slot[2])
        return Surface(tokens, [ord_slot, dir_slot], verb_first=bool(verb), tags=("ordinal",))
    if again:
        form = rng.choice((["turn", d, "again"], ["take", "another", d], ["go", d, "again"]))
        return Surface(form, tags=("again",))
    if nn:
        form = rng.choice((["make", d], ["you", "make", d], ["you", "turn", d], ["turn", d], ["take", d]))
        return Surface(form, [(len(form) - 1, len(form), [o])])
    verb = rng.choice(
        (
            ("turn",),
            ("turn",),
            ("take", "a"),
            ("take", "a"),
            ("make", "a"),
            ("hang", "a"),
            ("go",),
            ("bear",),
            ("head",),
        )
    )
    tokens = list(verb) + [d]
    if verb in (("take", "a"), ("make", "a")) and rng.random() < 0.3:
        tokens.append("turn")
    start = 1
    return Surface(tokens, [(start, start + len(verb), list(verb[1:]) + [o])])


def _imperative_nth(phrase: Phrase, voice: str, rng: random.Random) -> Surface:
    d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
    det = [] if voice == "non_native" else ["the"]
    if phrase.after_form:
        n = phrase.n
        head = ["after"] + det + [ordinal_word(n, voice, rng), "intersection"]
    else:
        n = phrase.n + 1
        head = ["at"] + det + [ordinal_word(n, voice, rng), "intersection"]
    ord_at = 1 + len(det)
    wrong = ORDINALS[wrong_ordinal(n, rng) - 1]
    turn = rng.choice((["turn", d], ["take", "a", d], ["go", d]))
    if voice == "non_native":
        turn = ["you", "make", d]
    if phrase.after_form or rng.random() < 0.5:
        tokens = head + [","] + turn
        slots = [(ord_at, ord_at + 1, [wrong]), (len(tokens) - 1, len(tokens), [o])]
        return Surface(tokens, slots, verb_first=False, tags=("nth_intersection",))
    tokens = turn + head
    slots = [(len(turn) - 1, len(turn), [o]), (len(turn) + ord_at, len(turn) + ord_at + 1, [wrong])]
    return Surface(tokens, slots, tags=("nth_intersection",))


def noun_phrase(phrase: Phrase, voice: str, rng: random.Random) -> Surface | None:
    """A noun phrase ("the second left", "a right") for "it's ..." and "then ...", if the phrase has one."""
    if phrase.kind not in ("turn", "ordinal"):
        return None
    d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
    if phrase.kind == "turn" and rng.random() < 0.7:
        # Never a bare "right" here: "it's right" / "maybe right" would read as "correct".
        tokens = rng.choice((["a", d], ["a", d], ["a", d, "turn"]))
        return Surface(tokens, [(0, 2, ["a", o])], verb_first=False)
    n = phrase.n + 1
    ordw = rng.choice(("first", "next")) if n == 1 else ordinal_word(n, voice, rng)
    det = [] if voice in ("non_native", "terse") and rng.random() < 0.6 else ["the"]
    tokens = det + [ordw, d]
    slots = [
        (0, len(det) + 1, det + [ORDINALS[wrong_ordinal(n, rng) - 1]]),
        (len(tokens) - 1, len(tokens), [o]),
    ]
    return Surface(tokens, slots, verb_first=False, tags=("ordinal",))


def elliptical(phrase: Phrase, rng: random.Random, again: bool) -> Surface | None:
    """What follows "then" without a verb: "then a right", "then left again", "then straight on"."""
    if phrase.kind == "turn":
        d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
        if again:
            return Surface([d, "again"], verb_first=False, tags=("elliptical", "again"))
        tokens = rng.choice((["a", d], [d], ["a", d, "turn"]))
        slot = (0, 2, ["a", o]) if tokens[0] == "a" else (0, 1, [o])
        return Surface(tokens, [slot], verb_first=False, tags=("elliptical",))
    if phrase.kind == "straight":
        return Surface(rng.choice((["straight"], ["straight", "on"])), verb_first=False, tags=("elliptical",))
    return None


def negated(phrase: Phrase, rng: random.Random) -> Surface:
    """A negated wrong phrase, then the right one: "don't take the first left, take the second one".

    The negated phrase yields nothing (spec: negation removes); "one" takes its direction.
    """
    d, o = TURN_WORD[phrase.direction], TURN_WORD[OPPOSITE[phrase.direction]]
    if phrase.kind == "turn" and rng.random() < 0.5:
        return Surface(["don't", "turn", o, ",", rng.choice(("turn", "go")), d], tags=("negation",))
    n = phrase.n + 1
    wrong = ORDINALS[wrong_ordinal(n, rng) - 1]
    tokens = ["don't", "take", "the", wrong, d, ",", "take", "the", ORDINALS[n - 1], "one"]
    return Surface(tokens, tags=("negation", "ordinal"))
