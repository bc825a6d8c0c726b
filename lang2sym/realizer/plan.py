"""Planning: the cue plan (how often each cue is used), and the clauses a realization says: which phrases,
how each joins the one before, and which cues, landmarks and reorderings it carries."""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from .lexicon import JOINERS, POST_SAFE_JOINERS, SENTENCE_CONNECTIVES
from .phrases import Phrase, group_phrases


@dataclass(frozen=True)
class CuePlan:
    """How often the realizer puts each kind of cue into the guidance (probabilities per action phrase)."""

    hesitation: float = 0.0  # an action phrase is preceded by a filler
    hedge: float = 0.0  # an uncertainty hedge (pre- or post-positioned)
    repair: float = 0.0  # a phrase is first said wrong, then repaired after an editing term
    repetition: float = 0.0  # a word inside a phrase is said twice
    landmarks: float = 0.3  # a landmark / side-location remark (no symbol) is added where one fits

    def __post_init__(self) -> None:
        for name in ("hesitation", "hedge", "repair", "repetition", "landmarks"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"CuePlan.{name} must be a probability in [0, 1], got {value!r}")


@dataclass
class Clause:
    """A phrase, or a before/after pair said as one clause ("before you turn left, go straight")."""

    phrases: list[Phrase]
    reorder: str = ""  # "" | "before" | "after_tail" ("B after you A") | "after_head" ("after you A, B")
    joiner: str = ""  # how it joins the previous clause: "" (first), "." (new sentence), or a joiner text
    sentence_connective: str = ""
    but: bool = False
    booster: bool = False
    hedge: str = ""  # "" | "pre" | "post"
    hesitation: int = 0  # fillers before the clause
    repair: str = ""  # "" | "partial" | "whole"
    repetition: bool = False
    landmark: str = ""  # "" | "past" | "towards" | "at" | "distance"


def plan_clauses(
    symbols: Sequence[str],
    plan: CuePlan,
    rng: random.Random,
    voice: str,
    punctuate: bool,
    places: Mapping[int, Sequence[str]],
) -> list[Clause]:
    """Group the symbols into phrases, join them into clauses and decide each clause's joiner and cues."""
    phrases = group_phrases(symbols, rng)
    clauses: list[Clause] = []
    i = 0
    while i < len(phrases):
        phrase = phrases[i]
        nxt = phrases[i + 1] if i + 1 < len(phrases) else None
        reorder_ok = (
            voice not in ("terse", "non_native")
            and nxt is not None
            and phrase.kind in ("straight", "count", "end")
            and nxt.kind in ("turn", "ordinal", "around")
        )
        if reorder_ok and rng.random() < 0.15:
            clauses.append(Clause([phrase, nxt], reorder=rng.choice(("before", "after_tail", "after_head"))))
            i += 2
        else:
            clauses.append(Clause([phrase]))
            i += 1
    scope = False  # a pre-positioned hedge is active in the current sentence
    in_sentence = 0  # clauses in the current sentence
    for index, clause in enumerate(clauses):
        wants_hedge = rng.random() < plan.hedge
        single = not clause.reorder
        if index == 0:
            clause.joiner = ""
        else:
            prev = clauses[index - 1]
            new_sentence = punctuate and rng.random() < (0.25 + 0.15 * in_sentence)
            if voice == "terse":
                new_sentence = punctuate and rng.random() < 0.3
            if scope and not wants_hedge:
                how = rng.choices(("sentence", "but", "booster"), weights=(3 if punctuate else 0, 2, 2))[0]
                if how == "booster" and not single:
                    how = "but"
                new_sentence = how == "sentence"
                clause.but = how == "but"
                clause.booster = how == "booster"
            if new_sentence:
                clause.joiner = "."
                clause.sentence_connective = rng.choice(SENTENCE_CONNECTIVES)
                scope = False
                in_sentence = 0
            elif prev.hedge == "post":
                clause.joiner = rng.choice(POST_SAFE_JOINERS)
            elif clause.but:
                clause.joiner = rng.choice((", but then", ", but", " but then"))
            else:
                clause.joiner = rng.choice(JOINERS)
        in_sentence += 1
        if clause.booster or clause.but:
            scope = False
        if wants_hedge and not scope:
            post_ok = single and not (voice == "asr" and index < len(clauses) - 1)
            if post_ok and (rng.random() < 0.45 or voice == "asr"):
                clause.hedge = "post"
            else:
                clause.hedge = "pre"
                scope = True
        elif wants_hedge and rng.random() < 0.15 and single:
            clause.hedge = "pre"  # a second hedge inside an active scope: harmless, realistic
        if voice == "confident" and not scope and single and rng.random() < 0.25 and not clause.hedge:
            clause.booster = True
        if single:
            phrase = clause.phrases[0]
            if rng.random() < plan.hesitation:
                clause.hesitation = 2 if rng.random() < 0.12 else 1
            if rng.random() < plan.repair:
                clause.repair = "partial" if rng.random() < 0.6 else "whole"
            elif rng.random() < plan.repetition:
                clause.repetition = True
            if rng.random() < plan.landmarks and not clause.repair and clause.hedge != "post":
                clause.landmark = _landmark_kind(phrase, len(symbols), places, rng)
    return clauses


def _landmark_kind(
    phrase: Phrase, n_symbols: int, places: Mapping[int, Sequence[str]], rng: random.Random
) -> str:
    """Which landmark remark fits the phrase: "past", "towards", "at", "distance" or none ("")."""
    passed = [p for i in phrase.indices[:-1] for p in places.get(i, [])]
    last = phrase.indices[-1]
    options = []
    if phrase.kind in ("straight", "count", "end") and passed:
        options.append("past")
    if phrase.kind in ("straight", "count") and last != n_symbols - 1 and places.get(last):
        options.append("towards")
    if phrase.kind == "turn" and phrase.indices[0] > 0 and places.get(phrase.indices[0] - 1):
        options.append("at")
    if phrase.kind == "straight":
        options.append("distance")
    return rng.choice(options) if options else ""
