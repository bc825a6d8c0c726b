"""Action phrases: the symbols grouped the way people chunk a route ("take the second left" is one phrase
with the symbols U L), and the wrong phrase a speaker says before repairing it."""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass

from .lexicon import OPPOSITE, TURN_WORD


@dataclass
class Phrase:
    """One action phrase: its kind, the symbol indices it yields and the kind's parameters."""

    kind: str  # straight | count | ordinal | turn | twice | end | end_turn | around | nth
    indices: list[int]
    direction: str = ""  # "L"/"R" for the turn that ends the phrase
    n: int = 0  # straight run length (count), or the number of U before the turn (ordinal, nth)
    after_form: bool = False  # nth: "after the Nth intersection" (N = n) instead of "at the (n+1)th"


def group_phrases(symbols: Sequence[str], rng: random.Random) -> list[Phrase]:
    """Split the symbols into action phrases the way people chunk a route."""
    phrases: list[Phrase] = []
    i, n = 0, len(symbols)
    while i < n:
        sym = symbols[i]
        if sym == "U":
            j = i
            while j < n and symbols[j] == "U":
                j += 1
            run = j - i
            turn_next = j < n and symbols[j] in TURN_WORD
            phrases.extend(_group_run(i, run, symbols[j] if turn_next else "", rng))
            i = j + 1 if turn_next else j
        elif sym in TURN_WORD:
            if i + 1 < n and symbols[i + 1] == sym and rng.random() < 0.25:
                phrases.append(Phrase("twice", [i, i + 1], direction=sym))
                i += 2
            else:
                kind = "nth" if rng.random() < 0.04 else "turn"
                phrases.append(Phrase(kind, [i], direction=sym))
                i += 1
        elif sym == "U*":
            if i + 1 < n and symbols[i + 1] in TURN_WORD and rng.random() < 0.35:
                phrases.append(Phrase("end_turn", [i, i + 1], direction=symbols[i + 1]))
                i += 2
            else:
                phrases.append(Phrase("end", [i]))
                i += 1
        else:  # "D"
            phrases.append(Phrase("around", [i]))
            i += 1
    return phrases


def _group_run(i: int, run: int, turn: str, rng: random.Random) -> list[Phrase]:
    """Phrases for ``run`` U symbols starting at index ``i``, followed by the turn ``turn`` (or none)."""
    if run > 8:  # nobody counts eleven intersections: say a long run in chunks of four to six
        size = rng.randint(4, 6)
        head = Phrase("count", list(range(i, i + size)), n=size)
        return [head] + _group_run(i + size, run - size, turn, rng)
    straight = list(range(i, i + run))
    if not turn:
        if run == 1:
            return [Phrase("straight", straight)]
        if run == 2 and rng.random() < 0.1:
            return [Phrase("twice", straight)]
        return [Phrase("count", straight, n=run)]
    turn_index = i + run
    options = []  # (weight, builder)
    if run <= 4:
        options.append((4, lambda: [Phrase("ordinal", straight + [turn_index], direction=turn, n=run)]))
        options.append((1, lambda: [Phrase("nth", straight + [turn_index], direction=turn, n=run)]))
        options.append(
            (
                1,
                lambda: [Phrase("nth", straight + [turn_index], direction=turn, n=run, after_form=True)],
            )
        )
    if run == 1:
        options.append(
            (4, lambda: [Phrase("straight", straight), Phrase("turn", [turn_index], direction=turn)])
        )
    else:
        options.append(
            (2, lambda: [Phrase("count", straight, n=run), Phrase("turn", [turn_index], direction=turn)])
        )
        # "go straight and take the second left": one U spoken alone, the rest in the ordinal.
        if run - 1 <= 4:
            options.append(
                (
                    3,
                    lambda: [
                        Phrase("straight", straight[:1]),
                        Phrase("ordinal", straight[1:] + [turn_index], direction=turn, n=run - 1),
                    ],
                )
            )
    weights = [w for w, _ in options]
    return rng.choices([b for _, b in options], weights=weights)[0]()


def wrong_ordinal(n: int, rng: random.Random) -> int:
    """A neighbouring ordinal a speaker might say by mistake (1..10, never n)."""
    choices = [m for m in (n - 1, n + 1) if 1 <= m <= 10]
    return rng.choice(choices)


def wrong_phrase(phrase: Phrase, rng: random.Random) -> Phrase:
    """A phrase that says a different route: what the speaker says before repairing it."""
    if phrase.kind in ("turn", "twice", "end_turn") and phrase.direction:
        return Phrase("turn", [0], direction=OPPOSITE[phrase.direction])
    if phrase.kind in ("ordinal", "nth"):
        if rng.random() < 0.5:
            return Phrase("ordinal", [0], direction=OPPOSITE[phrase.direction], n=phrase.n)
        n = wrong_ordinal(phrase.n + 1, rng) - 1
        return Phrase("ordinal", [0], direction=phrase.direction, n=n)
    if phrase.kind in ("straight", "count", "end", "around", "twice"):
        if phrase.kind == "around" and rng.random() < 0.3:
            return Phrase("straight", [0])
        return Phrase("turn", [0], direction=rng.choice("LR"))
    raise AssertionError(f"unknown phrase kind {phrase.kind!r}")
