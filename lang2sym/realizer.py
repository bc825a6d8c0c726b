"""Realizer: symbols + a cue plan -> natural route guidance with its exact gold labels.

``realize(["U", "U", "L"], CuePlan(hesitation=0.5))`` may say "Go straight and, um, take the second left" and
returns, by construction, the gold symbols, per-symbol confidences, tau_h, the cues with their character
spans and the symbols they affect (the cue format of ``docs/dataset-format.md``), phenomenon tags, landmark
spans and the fluent text (reparanda, editing terms and fillers removed). The labels follow the spec
(``shared/spec/symbols.md``): a filler hedges the next action phrase, a repair's replacement gets ``A_rep``,
a pre-positioned hedge covers the rest of its sentence unless "but" or a booster ends it, a post-positioned
hedge covers the one phrase before it. Every choice comes from the ``rng``, so a seed fixes the output.

The text is planned in three steps: group the symbols into action phrases ("units": "take the second left"
is one unit with symbols U L), join the units into sentences with connectives and decide the cues, then
render words into a builder that records every span. The gold confidences are computed from what was
rendered (cue positions, sentence ends, scope enders), so the labels cannot drift from the text.
"""

from __future__ import annotations

import json
import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from typing import Any

from lang2sym.config import TrustConfig
from lang2sym.datasets import PHENOMENA as DATASET_PHENOMENA
from lang2sym.floorplan import SYMBOLS
from lang2sym.trust import expected_confidence, tau_h_of

# Tags are reported in the order of docs/dataset-format.md.
PHENOMENA = DATASET_PHENOMENA
VOICES = ("plain", "terse", "chatty", "confident", "lost", "non_native", "asr")

# -- lexicon: lang2sym/realizer_lexicon.json ----------------------------------------------------------------
_LEX = json.loads(resources.files("lang2sym").joinpath("realizer_lexicon.json").read_text(encoding="utf-8"))


def _tuples(items: list) -> tuple:
    """JSON lists back to the nested tuples the realizer indexes."""
    return tuple(_tuples(x) if isinstance(x, list) else x for x in items)


_ORD = _tuples(_LEX["ordinals"])
_ORD_DIGIT = _tuples(_LEX["ordinal_digits"])
_NUM = _tuples(_LEX["numbers"])
_FILLERS = _tuples(_LEX["fillers"])
_DIR = {"L": "left", "R": "right"}
_OTHER = {"L": "R", "R": "L"}
# Words a repetition may double: verbs and function words, never direction, number or ordinal words.
_REPEATABLE = frozenset(_LEX["repeatable"])
# Editing terms of a repair: (words, set off by commas). A filler may come in front of any of them.
_EDITING = _tuples(_LEX["editing_terms"])
_WHOLE_ONLY_EDITING = frozenset(_LEX["whole_only_editing"])  # "take a, scratch that, a right": nobody
# Post-positioned hedges: ", I think" right after the phrase they hedge (repeats weight the choice).
_POST_HEDGES = _tuples(_LEX["post_hedges"])
# Boosters before an imperative: the booster words, then "you" when the phrase starts with its verb.
_BOOSTERS_IMP = _tuples(_LEX["boosters_imperative"])
_BOOSTERS_NP = _tuples(_LEX["boosters_np"])
_DISTANCES = _tuples(_LEX["distances"])
_SIDES = _tuples(_LEX["sides"])
_SENTENCE_CONNECTIVES = _tuples(_LEX["sentence_connectives"])
_JOINERS = _tuples(_LEX["joiners"])
# After a post-positioned hedge the spec wants a clause boundary: a comma + and/then, or a sentence end.
_POST_SAFE_JOINERS = _tuples(_LEX["post_safe_joiners"])
# Pre-positioned hedge templates: ("c", cue words) | ("w", plain words) | (",", ""). _PRE_NP go before a
# noun phrase ("I think it's | the second left"), _PRE_ANY before anything ("maybe | take a left").
_PRE_NP = _tuples(_LEX["pre_np"])
_PRE_ANY = _tuples(_LEX["pre_any"])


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


@dataclass(frozen=True)
class Realization:
    """Guidance text and its gold labels, in the fields of a dataset entry (docs/dataset-format.md)."""

    text: str
    symbols: list[str]
    confidence: list[float]
    tau_h: float | None
    cues: list[dict]
    phenomena: list[str]
    fluent_text: str
    landmarks: list[dict] = field(default_factory=list)


# -- text builder ------------------------------------------------------------------------------------------
class _Builder:
    """Writes the text and its fluent version side by side and returns the span of every word written."""

    def __init__(self, lowercase: bool, punctuate: bool):
        self.lowercase = lowercase
        self.punctuate = punctuate
        self.text = ""
        self.fluent = ""
        self.sentence = 0  # index of the current sentence (only real sentence marks advance it)
        self._cap = self._fcap = not lowercase

    def word(self, words: str, fluent: bool = True) -> tuple[int, int]:
        """Append ``words`` (one or more words) after a space; return their span in the text."""
        if self.lowercase:
            words = words.lower()
        if not self.punctuate:
            words = "".join(ch for ch in words if ch not in ",.!?;:")
        shown = words[0].upper() + words[1:] if self._cap else words
        self._cap = False
        if self.text and not self.text.endswith(" "):
            self.text += " "
        start = len(self.text)
        self.text += shown
        if fluent:
            fluent_words = words[0].upper() + words[1:] if self._fcap else words
            self._fcap = False
            self.fluent += (" " if self.fluent else "") + fluent_words
        return start, len(self.text)

    def punct(self, mark: str, fluent: bool = True) -> None:
        """Attach a punctuation mark to the previous word (dropped in unpunctuated voices)."""
        if not self.punctuate or not self.text:
            return
        self.text += mark
        if fluent and self.fluent and self.fluent[-1] not in ",.!?;:":
            self.fluent += mark

    def end_sentence(self, mark: str = ".") -> None:
        """End the sentence: a mark in punctuated voices; unpunctuated text stays one sentence."""
        if not self.punctuate or not self.text:
            return
        if self.text[-1] in ",;:":
            self.text = self.text[:-1]
        if self.text[-1] not in ".!?":
            self.text += mark
        if self.fluent:
            if self.fluent[-1] in ",;:":
                self.fluent = self.fluent[:-1]
            if self.fluent[-1] not in ".!?":
                self.fluent += mark
        self.sentence += 1
        self._cap = self._fcap = not self.lowercase


# -- units (action phrases) --------------------------------------------------------------------------------
@dataclass
class _Unit:
    """One action phrase: its kind, the symbol indices it yields and the kind's parameters."""

    kind: str  # straight | count | ordinal | turn | twice | end | end_turn | around | nth
    indices: list[int]
    direction: str = ""  # "L"/"R" for the turn that ends the unit
    n: int = 0  # straight run length (count), or the number of U before the turn (ordinal, nth)
    after_form: bool = False  # nth: "after the Nth intersection" (N = n) instead of "at the (n+1)th"


@dataclass
class _Surface:
    """The words of one rendering of a unit, with the parts a partial repair may replace."""

    tokens: list[str]
    slots: list[tuple[int, int, list[str]]] = field(default_factory=list)  # (start, end, wrong tokens)
    verb_first: bool = True
    tags: tuple[str, ...] = ()


def _group(symbols: Sequence[str], rng: random.Random) -> list[_Unit]:
    """Split the symbols into action phrases the way people chunk a route."""
    units: list[_Unit] = []
    i, n = 0, len(symbols)
    while i < n:
        sym = symbols[i]
        if sym == "U":
            j = i
            while j < n and symbols[j] == "U":
                j += 1
            run = j - i
            turn_next = j < n and symbols[j] in _DIR
            units.extend(_group_run(i, run, symbols[j] if turn_next else "", rng))
            i = j + 1 if turn_next else j
        elif sym in _DIR:
            if i + 1 < n and symbols[i + 1] == sym and rng.random() < 0.25:
                units.append(_Unit("twice", [i, i + 1], direction=sym))
                i += 2
            else:
                kind = "nth" if rng.random() < 0.04 else "turn"
                units.append(_Unit(kind, [i], direction=sym))
                i += 1
        elif sym == "U*":
            if i + 1 < n and symbols[i + 1] in _DIR and rng.random() < 0.35:
                units.append(_Unit("end_turn", [i, i + 1], direction=symbols[i + 1]))
                i += 2
            else:
                units.append(_Unit("end", [i]))
                i += 1
        else:  # "D"
            units.append(_Unit("around", [i]))
            i += 1
    return units


def _group_run(i: int, run: int, turn: str, rng: random.Random) -> list[_Unit]:
    """Units for ``run`` U symbols starting at index ``i``, followed by the turn ``turn`` (or none)."""
    if run > 8:  # nobody counts eleven intersections: say a long run in chunks of four to six
        size = rng.randint(4, 6)
        head = _Unit("count", list(range(i, i + size)), n=size)
        return [head] + _group_run(i + size, run - size, turn, rng)
    straight = list(range(i, i + run))
    if not turn:
        if run == 1:
            return [_Unit("straight", straight)]
        if run == 2 and rng.random() < 0.1:
            return [_Unit("twice", straight)]
        return [_Unit("count", straight, n=run)]
    turn_index = i + run
    options = []  # (weight, builder)
    if run <= 4:
        options.append((4, lambda: [_Unit("ordinal", straight + [turn_index], direction=turn, n=run)]))
        options.append((1, lambda: [_Unit("nth", straight + [turn_index], direction=turn, n=run)]))
        options.append(
            (
                1,
                lambda: [_Unit("nth", straight + [turn_index], direction=turn, n=run, after_form=True)],
            )
        )
    if run == 1:
        options.append(
            (4, lambda: [_Unit("straight", straight), _Unit("turn", [turn_index], direction=turn)])
        )
    else:
        options.append(
            (2, lambda: [_Unit("count", straight, n=run), _Unit("turn", [turn_index], direction=turn)])
        )
        # "go straight and take the second left": one U spoken alone, the rest in the ordinal.
        if run - 1 <= 4:
            options.append(
                (
                    3,
                    lambda: [
                        _Unit("straight", straight[:1]),
                        _Unit("ordinal", straight[1:] + [turn_index], direction=turn, n=run - 1),
                    ],
                )
            )
    weights = [w for w, _ in options]
    return rng.choices([b for _, b in options], weights=weights)[0]()


def _ordinal_word(n: int, voice: str, rng: random.Random) -> str:
    """The ordinal for the n-th gateway (1-based), sometimes as digits."""
    digits = voice == "terse" and rng.random() < 0.6 or rng.random() < 0.08
    return _ORD_DIGIT[n - 1] if digits else _ORD[n - 1]


def _number_tokens(n: int, rng: random.Random) -> list[str]:
    if n == 2 and rng.random() < 0.25:
        return ["a", "couple", "of"]
    return [str(n)] if rng.random() < 0.1 else [_NUM[n - 1]]


def _wrong_ordinal(n: int, rng: random.Random) -> int:
    """A neighbouring ordinal a speaker might say by mistake (1..10, never n)."""
    choices = [m for m in (n - 1, n + 1) if 1 <= m <= 10]
    return rng.choice(choices)


def _imp(unit: _Unit, voice: str, rng: random.Random, again: bool = False) -> _Surface:
    """An imperative rendering of ``unit`` ("take the second left", "go to the end of the hall")."""
    nn = voice == "non_native"
    k = unit.kind
    if k == "straight":
        verb = rng.choice(("go", "go", "walk", "head", "keep going", "continue"))
        adverb = rng.choice(("straight", "straight", "forward", "ahead"))
        if (verb, adverb) in (("continue", "forward"), ("head", "ahead")):
            adverb = "straight"
        if not nn and rng.random() < 0.25:
            hall = rng.choice(("hall", "corridor", "hallway"))
            verb = rng.choice(("go", "walk", "head"))
            return _Surface([verb, rng.choice(("down", "along", "up")), "the", hall])
        tokens = verb.split() + [adverb]
        slots = []
        if verb in ("go", "head") and adverb == "straight":
            slots.append((len(tokens) - 1, len(tokens), [_DIR[rng.choice("LR")]]))
        if nn and rng.random() < 0.5:
            tokens = ["you"] + tokens
            slots = [(a + 1, b + 1, w) for a, b, w in slots]
        return _Surface(tokens, slots)
    if k == "count":
        num = _number_tokens(unit.n, rng)
        wrong = [_NUM[_wrong_ordinal(unit.n, rng) - 1]]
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
        if unit.n == 1:
            noun = noun[:-1]
        tokens = prefix + num + [noun]
        # "past one, sorry, two intersections": the wrong number is said first, the noun is shared.
        return _Surface(tokens, [(len(prefix), len(prefix) + len(num), wrong)], tags=("count",))
    if k == "twice":
        if unit.direction:
            d = _DIR[unit.direction]
            return _Surface([rng.choice(("turn", "go")), d, "twice"], tags=("twice",))
        return _Surface([rng.choice(("go", "walk")), "straight", "twice"], tags=("twice",))
    if k in ("turn", "ordinal"):
        return _imp_turn(unit, voice, rng, again)
    if k == "end":
        if nn:
            return _Surface(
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
        return _Surface(list(rng.choice(options)), tags=("end",))
    if k == "end_turn":
        d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
        head = rng.choice(
            (
                ["at", "the", "end"],
                ["at", "the", "end", "of", "the", "hall"],
                ["at", "the", "end", "of", "the", "corridor"],
            )
        )
        verb = rng.choice((["turn"], ["take", "a"], ["go"], ["make", "a"]))
        tokens = head + [","] + verb + [d]
        return _Surface(tokens, [(len(tokens) - 1, len(tokens), [o])], verb_first=False, tags=("end",))
    if k == "around":
        if nn:
            return _Surface(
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
        return _Surface(list(rng.choice(options)), tags=("turn_around",))
    if k == "nth":
        return _imp_nth(unit, voice, rng)
    raise AssertionError(f"unknown unit kind {k!r}")


def _imp_turn(unit: _Unit, voice: str, rng: random.Random, again: bool) -> _Surface:
    d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
    nn = voice == "non_native"
    if unit.kind == "ordinal" or (unit.kind == "turn" and rng.random() < 0.12):
        n = unit.n + 1
        if n == 1:
            ordw = rng.choice(("first", "first", "next", "immediate"))
        else:
            ordw = _ordinal_word(n, voice, rng)
        wrong_ord = _ORD[_wrong_ordinal(n, rng) - 1]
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
        return _Surface(tokens, [ord_slot, dir_slot], verb_first=bool(verb), tags=("ordinal",))
    if again:
        form = rng.choice((["turn", d, "again"], ["take", "another", d], ["go", d, "again"]))
        return _Surface(form, tags=("again",))
    if nn:
        form = rng.choice((["make", d], ["you", "make", d], ["you", "turn", d], ["turn", d], ["take", d]))
        return _Surface(form, [(len(form) - 1, len(form), [o])])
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
    return _Surface(tokens, [(start, start + len(verb), list(verb[1:]) + [o])])


def _imp_nth(unit: _Unit, voice: str, rng: random.Random) -> _Surface:
    d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
    det = [] if voice == "non_native" else ["the"]
    if unit.after_form:
        n = unit.n
        head = ["after"] + det + [_ordinal_word(n, voice, rng), "intersection"]
    else:
        n = unit.n + 1
        head = ["at"] + det + [_ordinal_word(n, voice, rng), "intersection"]
    ord_at = 1 + len(det)
    wrong = _ORD[_wrong_ordinal(n, rng) - 1]
    turn = rng.choice((["turn", d], ["take", "a", d], ["go", d]))
    if voice == "non_native":
        turn = ["you", "make", d]
    if unit.after_form or rng.random() < 0.5:
        tokens = head + [","] + turn
        slots = [(ord_at, ord_at + 1, [wrong]), (len(tokens) - 1, len(tokens), [o])]
        return _Surface(tokens, slots, verb_first=False, tags=("nth_intersection",))
    tokens = turn + head
    slots = [(len(turn) - 1, len(turn), [o]), (len(turn) + ord_at, len(turn) + ord_at + 1, [wrong])]
    return _Surface(tokens, slots, tags=("nth_intersection",))


def _np(unit: _Unit, voice: str, rng: random.Random) -> _Surface | None:
    """A noun phrase ("the second left", "a right") for "it's ..." and "then ...", if the unit has one."""
    if unit.kind not in ("turn", "ordinal"):
        return None
    d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
    if unit.kind == "turn" and rng.random() < 0.7:
        # Never a bare "right" here: "it's right" / "maybe right" would read as "correct".
        tokens = rng.choice((["a", d], ["a", d], ["a", d, "turn"]))
        return _Surface(tokens, [(0, 2, ["a", o])], verb_first=False)
    n = unit.n + 1
    ordw = rng.choice(("first", "next")) if n == 1 else _ordinal_word(n, voice, rng)
    det = [] if voice in ("non_native", "terse") and rng.random() < 0.6 else ["the"]
    tokens = det + [ordw, d]
    slots = [(0, len(det) + 1, det + [_ORD[_wrong_ordinal(n, rng) - 1]]), (len(tokens) - 1, len(tokens), [o])]
    return _Surface(tokens, slots, verb_first=False, tags=("ordinal",))


def _elliptical(unit: _Unit, rng: random.Random, again: bool) -> _Surface | None:
    """What follows "then" without a verb: "then a right", "then left again", "then straight on"."""
    if unit.kind == "turn":
        d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
        if again:
            return _Surface([d, "again"], verb_first=False, tags=("elliptical", "again"))
        tokens = rng.choice((["a", d], [d], ["a", d, "turn"]))
        slot = (0, 2, ["a", o]) if tokens[0] == "a" else (0, 1, [o])
        return _Surface(tokens, [slot], verb_first=False, tags=("elliptical",))
    if unit.kind == "straight":
        return _Surface(
            rng.choice((["straight"], ["straight", "on"])), verb_first=False, tags=("elliptical",)
        )
    return None


def _negated(unit: _Unit, rng: random.Random) -> _Surface:
    """A negated wrong phrase, then the right one: "don't take the first left, take the second one".

    The negated phrase yields nothing (spec: negation removes); "one" takes its direction.
    """
    d, o = _DIR[unit.direction], _DIR[_OTHER[unit.direction]]
    if unit.kind == "turn" and rng.random() < 0.5:
        return _Surface(["don't", "turn", o, ",", rng.choice(("turn", "go")), d], tags=("negation",))
    n = unit.n + 1
    wrong = _ORD[_wrong_ordinal(n, rng) - 1]
    tokens = ["don't", "take", "the", wrong, d, ",", "take", "the", _ORD[n - 1], "one"]
    return _Surface(tokens, tags=("negation", "ordinal"))


def _wrong_unit(unit: _Unit, rng: random.Random) -> _Unit:
    """A unit that says a different route: what the speaker says before repairing it."""
    if unit.kind in ("turn", "twice", "end_turn") and unit.direction:
        return _Unit("turn", [0], direction=_OTHER[unit.direction])
    if unit.kind in ("ordinal", "nth"):
        if rng.random() < 0.5:
            return _Unit("ordinal", [0], direction=_OTHER[unit.direction], n=unit.n)
        n = _wrong_ordinal(unit.n + 1, rng) - 1
        return _Unit("ordinal", [0], direction=unit.direction, n=n)
    if unit.kind in ("straight", "count", "end", "around", "twice"):
        if unit.kind == "around" and rng.random() < 0.3:
            return _Unit("straight", [0])
        return _Unit("turn", [0], direction=rng.choice("LR"))
    raise AssertionError(f"unknown unit kind {unit.kind!r}")


# -- planning ------------------------------------------------------------------------------------------------
@dataclass
class _Clause:
    """A unit, or a before/after pair of units spoken as one clause ("before you turn left, go straight")."""

    units: list[_Unit]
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


def _allowed_voice(voice: str) -> str:
    if voice not in VOICES:
        raise ValueError(f"voice {voice!r} is not one of {', '.join(VOICES)}")
    return voice


class _Realizer:
    """One realization: holds the rng, plan, voice and the records the gold labels are computed from."""

    def __init__(
        self,
        symbols: list[str],
        plan: CuePlan,
        rng: random.Random,
        config: TrustConfig,
        places: Mapping[int, Sequence[str]],
        voice: str,
    ):
        self.symbols = symbols
        self.plan = plan
        self.rng = rng
        self.config = config
        self.places = {int(k): list(v) for k, v in places.items()}
        self.voice = voice
        self.b = _Builder(lowercase=voice == "asr", punctuate=voice != "asr")
        self.cues: list[dict] = []
        self.landmarks: list[dict] = []
        self.tags: set[str] = set()
        self.unit_pos: list[tuple[int, int, list[int]]] = []  # (text position, sentence, symbol indices)
        self.pre_cues: list[tuple[int, int, int]] = []  # (cue index, position, sentence)
        self.enders: list[tuple[int, int]] = []  # (position, sentence) of "but" and boosters

    # -- plan ------------------------------------------------------------------------------------------------
    def _cue(self, kind: str, start: int, end: int, symbols, **spans) -> None:
        """Record a gold cue over ``text[start:end]`` (dataset cue format) affecting ``symbols``."""
        cue = {
            "type": kind,
            "start": start,
            "end": end,
            "text": self.b.text[start:end],
            "symbols": list(symbols),
        }
        cue.update({key: list(span) for key, span in spans.items()})
        self.cues.append(cue)

    def plan_clauses(self) -> list[_Clause]:
        rng, plan, voice = self.rng, self.plan, self.voice
        units = _group(self.symbols, rng)
        clauses: list[_Clause] = []
        i = 0
        while i < len(units):
            unit = units[i]
            nxt = units[i + 1] if i + 1 < len(units) else None
            reorder_ok = (
                voice not in ("terse", "non_native")
                and nxt is not None
                and unit.kind in ("straight", "count", "end")
                and nxt.kind in ("turn", "ordinal", "around")
            )
            if reorder_ok and rng.random() < 0.15:
                clauses.append(
                    _Clause([unit, nxt], reorder=rng.choice(("before", "after_tail", "after_head")))
                )
                i += 2
            else:
                clauses.append(_Clause([unit]))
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
                new_sentence = self.b.punctuate and rng.random() < (0.25 + 0.15 * in_sentence)
                if voice == "terse":
                    new_sentence = self.b.punctuate and rng.random() < 0.3
                if scope and not wants_hedge:
                    how = rng.choices(
                        ("sentence", "but", "booster"), weights=(3 if self.b.punctuate else 0, 2, 2)
                    )[0]
                    if how == "booster" and not single:
                        how = "but"
                    new_sentence = how == "sentence"
                    clause.but = how == "but"
                    clause.booster = how == "booster"
                if new_sentence:
                    clause.joiner = "."
                    clause.sentence_connective = rng.choice(_SENTENCE_CONNECTIVES)
                    scope = False
                    in_sentence = 0
                elif prev.hedge == "post":
                    clause.joiner = rng.choice(_POST_SAFE_JOINERS)
                elif clause.but:
                    clause.joiner = rng.choice((", but then", ", but", " but then"))
                else:
                    clause.joiner = rng.choice(_JOINERS)
            in_sentence += 1
            if clause.booster or clause.but:
                scope = False
            if wants_hedge and not scope:
                post_ok = single and not (self.voice == "asr" and index < len(clauses) - 1)
                if post_ok and (rng.random() < 0.45 or self.voice == "asr"):
                    clause.hedge = "post"
                else:
                    clause.hedge = "pre"
                    scope = True
            elif wants_hedge and rng.random() < 0.15 and single:
                clause.hedge = "pre"  # a second hedge inside an active scope: harmless, realistic
            if voice == "confident" and not scope and single and rng.random() < 0.25 and not clause.hedge:
                clause.booster = True
            if single:
                unit = clause.units[0]
                if rng.random() < plan.hesitation:
                    clause.hesitation = 2 if rng.random() < 0.12 else 1
                if rng.random() < plan.repair:
                    clause.repair = "partial" if rng.random() < 0.6 else "whole"
                elif rng.random() < plan.repetition:
                    clause.repetition = True
                if rng.random() < plan.landmarks and not clause.repair and clause.hedge != "post":
                    clause.landmark = self._landmark_kind(unit)
        return clauses

    def _landmark_kind(self, unit: _Unit) -> str:
        passed = [p for i in unit.indices[:-1] for p in self.places.get(i, [])]
        last = unit.indices[-1]
        options = []
        if unit.kind in ("straight", "count", "end") and passed:
            options.append("past")
        if unit.kind in ("straight", "count") and last != len(self.symbols) - 1 and self.places.get(last):
            options.append("towards")
        if unit.kind == "turn" and unit.indices[0] > 0 and self.places.get(unit.indices[0] - 1):
            options.append("at")
        if unit.kind == "straight":
            options.append("distance")
        return self.rng.choice(options) if options else ""

    # -- render ----------------------------------------------------------------------------------------------
    def render(self) -> None:
        b, rng = self.b, self.rng
        self._opener()
        clauses = self.plan_clauses()
        prev_unit: _Unit | None = None
        for clause in clauses:
            if clause.joiner == ".":
                b.end_sentence()
                if clause.sentence_connective:
                    words = clause.sentence_connective.rstrip(",")
                    b.word(words)
                    if clause.sentence_connective.endswith(","):
                        b.punct(",")
            elif clause.joiner:
                if clause.joiner.startswith(","):
                    b.punct(",")
                for word in clause.joiner.lstrip(",").split():
                    if word == "but":
                        self.enders.append((b.word(word)[0], b.sentence))
                        self.tags.add("but")
                    else:
                        b.word(self._slip(word))
            after_then = clause.joiner.endswith("then") or clause.sentence_connective in ("Then", "And then")
            if clause.reorder:
                self._render_pair(clause)
            else:
                self._render_single(clause, prev_unit, after_then)
            prev_unit = clause.units[-1]
        # Unpunctuated text has no sentence end after a post-positioned hedge on the last phrase, so nothing
        # may follow it there: the hedge must stay at the very end to keep its one-phrase scope.
        tail_ok = self.b.punctuate or not clauses or clauses[-1].hedge != "post"
        trailing_filler = tail_ok and bool(clauses) and rng.random() < self.plan.hesitation * 0.15
        self._closer(trailing_filler, allowed=tail_ok)
        b.end_sentence("!" if self.voice == "chatty" and rng.random() < 0.3 else ".")

    def _slip(self, word: str) -> str:
        """An ASR-style homophone slip on a connective ("than" for "then")."""
        if self.voice == "asr" and word == "then" and self.rng.random() < 0.2:
            self.tags.add("asr_slip")
            return "than"
        return word

    def _filler(self, symbols: list[int], commas: bool | None = None) -> None:
        b = self.b
        word = self.rng.choice(_FILLERS)
        if commas is None:
            commas = self.rng.random() < 0.5
        if commas and b.text and not b.text.endswith((",", ".", "!", "?")):
            b.punct(",", fluent=False)
        start, end = b.word(word, fluent=False)
        if commas:
            b.punct(",", fluent=False)
        self._cue("hesitation", start, end, symbols)
        self.tags.add("hesitation")

    def _render_single(self, clause: _Clause, prev: _Unit | None, after_then: bool) -> None:
        b, rng = self.b, self.rng
        unit = clause.units[0]
        for _ in range(clause.hesitation):
            self._filler(unit.indices)
        again = (
            prev is not None
            and unit.kind == "turn"
            and prev.direction == unit.direction
            and prev.kind in ("turn", "end_turn", "nth", "ordinal")
            and rng.random() < 0.6
        )
        np_form = _np(unit, self.voice, rng)
        # A bare noun phrase ("2nd left") starts a sentence or follows "then", never "and".
        np_ok = after_then or clause.joiner in ("", ".")
        surface: _Surface | None = None
        if clause.booster:
            if np_form is not None and rng.random() < 0.5:
                words = rng.choice(_BOOSTERS_NP)
                for w in words:
                    pos = b.word(w)[0]
                    if w != "it's":
                        self.enders.append((pos, b.sentence))
                surface = np_form
            else:
                surface = _imp(unit, self.voice, rng, again=again)
                options = [(w, you) for w, you in _BOOSTERS_IMP if surface.verb_first or not you]
                words, you = rng.choice(options)
                if surface.tokens[0] == "you":
                    words, you = words.removeprefix("you "), False  # "you definitely | you make left"
                    if words == "I'm sure":
                        words = "definitely"
                head, _, booster = words.rpartition(" ") if words.startswith("you ") else ("", "", words)
                if head:
                    b.word(head)
                self.enders.append((b.word(booster)[0], b.sentence))
                if you and words == "I'm sure":
                    b.word("you")
            self.tags.add("booster")
        elif clause.hedge == "pre":
            surface = self._pre_hedge(unit, np_form, again)
        if surface is None:
            ell = _elliptical(unit, rng, again) if after_then and not clause.booster else None
            if ell is not None and (rng.random() < 0.35 or self.voice == "terse"):
                surface = ell
            elif (
                self.voice == "terse"
                and np_form is not None
                and rng.random() < 0.6
                and (after_then or np_ok and "ordinal" in np_form.tags)
            ):  # "2nd left." may open a sentence; "a left." may not
                surface = np_form
            else:
                surface = _imp(unit, self.voice, rng, again=again)
                # Negation only where no filler or repair makes it unclear which phrase a cue belongs to.
                plain = not (clause.hesitation or clause.repair or clause.repetition or again)
                if plain and unit.kind in ("turn", "ordinal") and rng.random() < 0.05:
                    surface = _negated(unit, rng)
        self.tags.update(surface.tags)
        self._tag_unit(unit)
        # Any position after the clause's hedge/booster words and before its own words marks the phrase.
        self.unit_pos.append((len(b.text), b.sentence, unit.indices))
        self._emit_surface(surface, unit, clause)
        if clause.landmark:
            self._landmark(unit, clause.landmark, surface)
        if clause.hedge == "post":
            self._post_hedge(unit)

    def _tag_unit(self, unit: _Unit) -> None:
        syms = [self.symbols[i] for i in unit.indices]
        if "L" in syms or "R" in syms:
            self.tags.add("turn")
        if unit.kind in ("straight", "count", "twice") and "U" in syms:
            self.tags.add("straight")
        if unit.kind == "count":
            self.tags.add("count")
        if "U*" in syms:
            self.tags.add("end")
        if "D" in syms:
            self.tags.add("turn_around")

    def _pre_hedge(self, unit: _Unit | None, np_form: _Surface | None, again: bool) -> _Surface | None:
        """Write a pre-positioned hedge; return the unit's surface to write after it (None for a pair)."""
        rng = self.rng
        surface: _Surface | None = None
        if unit is not None and np_form is not None and rng.random() < 0.6:
            surface = np_form
            templates = list(_PRE_NP)
        else:
            templates = list(_PRE_ANY)
            if unit is not None:
                surface = _imp(unit, self.voice, rng, again=again)
                if surface.verb_first:
                    you = [] if surface.tokens[0] == "you" else [("w", "you")]
                    templates += [[("c", c)] + you for c in ("I think", "I think", "I guess", "I suppose")]
                    if you and unit.kind == "turn":
                        templates += [you + [("c", "might"), ("w", "have to")], you + [("c", "kind of")]]
            else:
                templates += [[("c", "I think")], [("c", "I believe")]]
        if self.voice == "lost" and rng.random() < 0.5:
            templates = [t for t in templates if t[0][1] in ("I'm not sure", "I don't know", "not sure")]
        self._write_hedge(rng.choice(templates))
        return surface

    def _write_hedge(self, template: Sequence[tuple[str, str]]) -> None:
        b = self.b
        for kind, words in template:
            if kind == ",":
                b.punct(",")
            elif kind == "w":
                b.word(words)
            else:
                start, end = b.word(words)
                self.pre_cues.append((len(self.cues), start, b.sentence))
                self._cue("uncertainty", start, end, [])
        self.tags.add("uncertainty_pre")

    def _post_hedge(self, unit: _Unit) -> None:
        b = self.b
        cue = self.rng.choice(_POST_HEDGES)
        if unit.kind in ("count", "ordinal") and self.rng.random() < 0.15:
            cue = "or so"
        else:
            b.punct(",")
        start, end = b.word(cue)
        self._cue("uncertainty", start, end, unit.indices)
        self.tags.add("uncertainty_post")

    def _emit_surface(self, surface: _Surface, unit: _Unit, clause: _Clause) -> None:
        """Write the unit's words, with a repair or a repetition if the clause has one."""
        b, rng = self.b, self.rng
        tokens = surface.tokens
        repair = clause.repair
        if repair == "whole" and not surface.verb_first and surface.slots:
            repair = "partial"  # "it's probably the second, sorry, the third left" rather than a new verb
        if repair == "whole" or (repair == "partial" and not surface.slots):
            wrong = _wrong_unit(unit, rng)
            wrong_np = None if surface.verb_first else _np(wrong, self.voice, rng)
            wrong_surface = wrong_np or _imp(wrong, self.voice, rng)
            if wrong_surface.tokens[0] == "you" and b.text.endswith("you"):
                wrong_surface = _Surface(
                    wrong_surface.tokens[1:]
                )  # "I think you | make left" needs no 2nd "you"
            r_start = self._write(wrong_surface.tokens, fluent=False)[0]
            r_end = len(b.text)
            interregnum = self._interregnum(unit, whole=True)
            rep = self._write(tokens)
            self._add_repair((r_start, r_end), interregnum, rep, unit)
            return
        if repair == "partial":
            a, z, wrong_tokens = rng.choice(surface.slots)
            self._write(tokens[:a])
            r_start, r_end = self._write(wrong_tokens, fluent=False)
            interregnum = self._interregnum(unit, whole=False)
            rep = self._write(tokens[a:z])
            self._add_repair((r_start, r_end), interregnum, rep, unit)
            self._write(tokens[z:])
            return
        if clause.repetition:
            candidates = [i for i, t in enumerate(tokens[:-1]) if t.lower() in _REPEATABLE]
            if candidates:
                i = rng.choice(candidates)
                self._write(tokens[:i])
                first = b.word(tokens[i], fluent=False)
                if rng.random() < 0.25:
                    self._filler(unit.indices, commas=False)
                second = b.word(tokens[i])
                self._cue("repetition", first[0], first[1], unit.indices, repair=second)
                self.tags.add("repetition")
                self._write(tokens[i + 1 :])
                return
        self._write(tokens)

    def _write(self, tokens: Sequence[str], fluent: bool = True) -> tuple[int, int]:
        """Write tokens (words and commas); return the span from the first to the last word."""
        start = end = -1
        for token in tokens:
            if token == ",":
                self.b.punct(",", fluent=fluent)
                continue
            if token == "next" and self.b.text.lower().rstrip(", ").endswith("next"):
                token = "first"  # "Next, next right" would read as a repetition
            s, e = self.b.word(token, fluent=fluent)
            start = s if start < 0 else start
            end = e
        return start, end

    def _interregnum(self, unit: _Unit, whole: bool) -> tuple[int, int]:
        b, rng = self.b, self.rng
        options = [e for e in _EDITING if whole or e[0] not in _WHOLE_ONLY_EDITING]
        words, commas = rng.choice(options)
        filler = rng.random() < 0.3
        if commas or filler:
            b.punct(",", fluent=False)
        start = -1
        if filler:
            word = rng.choice(_FILLERS)
            s, e = b.word(word, fluent=False)
            self._cue("hesitation", s, e, unit.indices)
            self.tags.add("hesitation")
            start = s
        s, end = b.word(words, fluent=False)
        start = s if start < 0 else start
        if commas or filler:
            b.punct(",", fluent=False)
        return start, end

    def _add_repair(
        self, reparandum: tuple[int, int], interregnum: tuple[int, int], repair: tuple[int, int], unit: _Unit
    ) -> None:
        self._cue(
            "repair",
            reparandum[0],
            reparandum[1],
            list(unit.indices),
            repair=list(repair),
            interregnum=list(interregnum),
        )
        self.tags.add("repair")

    def _render_pair(self, clause: _Clause) -> None:
        """A before/after clause: "before you turn left, go straight" = U L (text order differs)."""
        b, rng = self.b, self.rng
        first, second = clause.units  # execution order
        if clause.hedge == "pre":
            self._pre_hedge(None, None, False)
        s1, s2 = _imp(first, self.voice, rng), _imp(second, self.voice, rng)
        for surface in (s1, s2):
            self.tags.update(surface.tags)
        self._tag_unit(first)
        self._tag_unit(second)
        self.tags.add("reorder")

        def write(unit: _Unit, surface: _Surface, sub: bool) -> None:
            self.unit_pos.append((len(b.text), b.sentence, unit.indices))
            if sub and surface.tokens[0] != "you":
                b.word("you")
            self._write(surface.tokens)

        if clause.reorder == "before":
            b.word("before")
            write(second, s2, True)
            b.punct(",")
            write(first, s1, False)
        elif clause.reorder == "after_tail":
            write(second, s2, False)
            b.word("after")
            write(first, s1, True)
        else:
            b.word("after")
            write(first, s1, True)
            b.punct(",")
            write(second, s2, False)

    def _landmark(self, unit: _Unit, kind: str, surface: _Surface) -> None:
        b, rng = self.b, self.rng
        if kind == "distance":
            b.word(rng.choice(_DISTANCES))
            self.tags.add("distance")
            return
        if kind == "past":
            names = [p for i in unit.indices[:-1] for p in self.places.get(i, [])]
        elif kind == "towards":
            names = self.places.get(unit.indices[-1], [])
        else:
            names = self.places.get(unit.indices[0] - 1, [])
        name = rng.choice(names)
        prep = {"past": "past", "towards": rng.choice(("towards", "towards", "toward")), "at": "at"}[kind]
        if prep == "past" and "past" in surface.tokens:
            prep = "passing"  # "go straight past two corners, passing the kitchen"
            b.punct(",")
        b.word(prep)
        start, end = b.word(_place_words(name))
        self.landmarks.append({"text": b.text[start:end], "start": start, "end": end})
        self.tags.add("landmark")

    # -- openers and closers (no symbols) -----------------------------------------------------------------
    def _destination(self) -> str | None:
        names = self.places.get(len(self.symbols) - 1, [])
        return names[0] if names else None

    def _opener(self) -> None:
        b, rng = self.b, self.rng
        dest = self._destination()
        p = {"chatty": 0.8, "lost": 0.4, "plain": 0.15, "confident": 0.3, "asr": 0.15}.get(self.voice, 0.0)
        if not self.symbols or rng.random() >= p:
            return
        if dest and rng.random() < 0.4:
            b.word(rng.choice(("oh, ", "", "you mean ")) + _place_words(dest))
            b.end_sentence("?")
        if self.voice == "lost":
            b.word(rng.choice(("let me think", "oh, let me see", "hold on")))
            b.end_sentence()
            return
        b.word(rng.choice(("sure", "of course", "yes", "no problem", "okay", "oh, easy")))
        b.end_sentence("!" if rng.random() < 0.5 else ".")

    def _closer(self, trailing_filler: bool, allowed: bool) -> None:
        """A remark after the last phrase: destination, side location, "you can't miss it" (no symbol)."""
        b, rng = self.b, self.rng
        if not self.symbols:
            self._no_direction()
            return
        dest = self._destination()
        p = {"chatty": 0.9, "terse": 0.0, "confident": 0.4, "asr": 0.2}.get(self.voice, 0.35)
        p = max(p, self.plan.landmarks) if self.voice != "terse" else 0.0
        b.end_sentence()
        if trailing_filler:
            self._filler([], commas=False)  # after the last phrase: a hesitation that affects nothing
            b.punct(",", fluent=False)
        if not allowed or rng.random() >= p:
            return
        choice = rng.random()
        if dest and choice < 0.45:
            start, end = b.word(_place_words(dest))
            self.landmarks.append({"text": b.text[start:end], "start": start, "end": end})
            self.tags.add("landmark")
            be = _be(dest)
            if rng.random() < 0.5:
                b.word(rng.choice((be, "will be")) + " " + rng.choice(_SIDES))
                self.tags.add("side_location")
            else:
                b.word(
                    rng.choice((f"{be} right there", "will be right there", f"{be} right in front of you"))
                )
                self.tags.add("right_adverb")
        elif choice < 0.65:
            b.word(
                "it's "
                + rng.choice(("the second door", "the third door", "the first door", "the last door"))
                + " "
                + rng.choice(_SIDES)
            )
            self.tags.add("side_location")
        elif choice < 0.75:
            b.word("you'll see it right away")
            self.tags.add("right_adverb")
        else:
            b.word(rng.choice(("you can't miss it", "good luck", "hope that helps", "have a nice day")))

    def _no_direction(self) -> None:
        """Guidance without any symbol: "The lab is right here", "Sure! It's that way"."""
        b, rng = self.b, self.rng
        self.tags.add("no_direction")
        dest = self.places.get(-1, [None])[0] if self.places.get(-1) else None
        choice = rng.random()
        if dest and choice < 0.5:
            start, end = b.word(_place_words(dest))
            self.landmarks.append({"text": b.text[start:end], "start": start, "end": end})
            self.tags.add("landmark")
            if rng.random() < 0.5:
                b.word(_be(dest) + " " + rng.choice(_SIDES))
                self.tags.add("side_location")
            else:
                b.word(_be(dest) + " right here")
                self.tags.add("right_adverb")
        elif choice < 0.75:
            b.word(rng.choice(("sure", "oh, yes")))
            b.end_sentence("!")
            b.word("it's that way")
        else:
            start, end = b.word("I don't know")
            self._cue("uncertainty", start, end, [])
            self.tags.add("uncertainty_pre")
            b.punct(",")
            b.word(rng.choice(("I'm new here", "ask at the front desk")))

    # -- gold ------------------------------------------------------------------------------------------------
    def gold(self) -> Realization:
        # A pre-positioned hedge covers the phrases after it in its sentence, up to a "but" or a booster.
        for cue_index, pos, sentence in self.pre_cues:
            stop = min((e for e, s in self.enders if s == sentence and e > pos), default=len(self.b.text) + 1)
            covered = [
                i for upos, s, idx in self.unit_pos if s == sentence and pos < upos < stop for i in idx
            ]
            self.cues[cue_index]["symbols"] = sorted(covered)
        confidence = expected_confidence(len(self.symbols), self.cues, self.config)
        cues = sorted(self.cues, key=lambda c: (c["start"], c["end"]))
        return Realization(
            text=self.b.text,
            symbols=list(self.symbols),
            confidence=confidence,
            tau_h=tau_h_of(confidence),
            cues=cues,
            phenomena=[t for t in PHENOMENA if t in self.tags],
            fluent_text=self.b.fluent,
            landmarks=sorted(self.landmarks, key=lambda lm: lm["start"]),
        )


_COMPASS = frozenset(_LEX["compass"])
_WORD_FORMS = dict(_LEX["word_forms"])
_NO_ARTICLE = frozenset(_LEX["no_article"])


def _place_words(name: str) -> str:
    """A place key as a noun phrase: "toilets_east" -> "the east toilets", "gate_12" -> "gate 12"."""
    words = [w for w in name.replace("-", "_").split("_") if w]
    if len(words) > 1 and words[-1] in _COMPASS:
        words = [words[-1]] + words[:-1]  # "stairs_east" -> "east stairs"
    words = [_WORD_FORMS.get(w, w.upper() if len(w) == 1 else w) for w in words]
    phrase = " ".join(words)
    # Numbered or lettered places ("gate 6", "lab A") and mass nouns ("radiology") take no article.
    if words[-1].isdigit() or len(words[-1]) == 1 and len(words) > 1 or phrase in _NO_ARTICLE:
        return phrase
    return "the " + phrase


def _be(place: str) -> str:
    """ "is" or "are" for a place key ("the lifts are", "the kitchen is")."""
    last = _place_words(place).split()[-1]
    return "are" if last.endswith("s") and not last.endswith(("ss", "'s")) else "is"


def _trust_config(config: Any) -> TrustConfig:
    """A TrustConfig from ``config``: None, a TrustConfig, a mapping or an object with a_hes/a_rep/a_unc."""
    if config is None or isinstance(config, TrustConfig):
        return config or TrustConfig()
    names = ("a_hes", "a_rep", "a_unc")
    if isinstance(config, Mapping):
        return TrustConfig(**{n: config[n] for n in names if n in config})
    return TrustConfig(**{n: getattr(config, n) for n in names if hasattr(config, n)})


def realize(
    symbols: Sequence[str],
    plan: CuePlan = CuePlan(),
    rng: random.Random | int | None = None,
    config: Any = None,
    places: Mapping[int, Sequence[str]] | None = None,
    *,
    voice: str = "plain",
) -> Realization:
    """Turn ``symbols`` into guidance text with its gold labels.

    ``plan`` sets how often each cue is used; ``rng`` (a ``random.Random`` or a seed) makes the output
    reproducible; ``config`` is anything with ``a_hes``, ``a_rep``, ``a_unc`` (attributes or mapping keys;
    defaults 0.5, 0.75, 0.5); ``places`` maps a symbol index to the names of the places at the node that
    symbol brings the robot to (the last symbol's places are named as the destination; key ``-1`` names the
    place for guidance without symbols). They only add landmark remarks, never symbols. ``voice`` is one of
    :data:`VOICES` and shapes the wording ("terse" is short, "asr" lowercase without punctuation, ...).
    Pass ``"U*"`` for a straight run that reaches the end of the corridor ("go to the end of the hall").
    """
    symbols = list(symbols)
    for index, symbol in enumerate(symbols):
        if symbol not in SYMBOLS:
            raise ValueError(f"symbols[{index}] is {symbol!r}, not one of {', '.join(SYMBOLS)}")
    if not isinstance(plan, CuePlan):
        raise TypeError(f"plan must be a CuePlan, got {type(plan).__name__}")
    if not isinstance(rng, random.Random):
        rng = random.Random(rng)
    realizer = _Realizer(symbols, plan, rng, _trust_config(config), places or {}, _allowed_voice(voice))
    realizer.render()
    return realizer.gold()
