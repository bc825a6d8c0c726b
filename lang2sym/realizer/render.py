"""Rendering: :func:`realize`, and the renderer that says a realization clause by clause, with the joiners
between clauses, boosters, reordered pairs ("before you turn left, go straight") and the choice of surface
form for each phrase."""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from typing import Any

from lang2sym.floorplan import SYMBOLS
from lang2sym.trust import TrustConfig

from .builder import TextBuilder
from .cues import CueWriter
from .gold import LabelledText, Realization
from .lexicon import BOOSTERS_IMPERATIVE, BOOSTERS_NOUN_PHRASE
from .phrases import Phrase
from .plan import Clause, CuePlan, plan_clauses
from .remarks import RemarkWriter
from .surface import Surface, elliptical, imperative, negated, noun_phrase

VOICES = ("plain", "terse", "chatty", "confident", "lost", "non_native", "asr")
_NO_CUES = CuePlan()


def _allowed_voice(voice: str) -> str:
    if voice not in VOICES:
        raise ValueError(f"voice {voice!r} is not one of {', '.join(VOICES)}")
    return voice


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
    plan: CuePlan = _NO_CUES,
    rng: random.Random | int | None = None,
    config: Any = None,
    places: Mapping[int, Sequence[str]] | None = None,
    *,
    voice: str = "plain",
) -> Realization:
    """Turn ``symbols`` into guidance text with its gold labels.

    ``plan`` sets how often each cue is used; ``rng`` (a ``random.Random`` or a seed) makes the output
    reproducible; ``config`` is anything with ``a_hes``, ``a_rep``, ``a_unc`` (attributes or mapping keys;
    missing ones are ``TrustConfig()``'s); ``places`` maps a symbol index to the names of the places at the
    node that symbol brings the robot to (the last symbol's places are named as the destination; key ``-1``
    names the place for guidance without symbols). They only add landmark remarks, never symbols. ``voice``
    is one of :data:`VOICES` and shapes the wording ("terse" is short, "asr" lowercase without punctuation).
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
    config = _trust_config(config)
    text = Renderer(symbols, plan, rng, places or {}, _allowed_voice(voice)).render()
    return text.realization(symbols, config)


class Renderer:
    """One realization: the symbols, plan, rng and voice, and the labelled text they are written into."""

    def __init__(
        self,
        symbols: list[str],
        plan: CuePlan,
        rng: random.Random,
        places: Mapping[int, Sequence[str]],
        voice: str,
    ):
        self.symbols = symbols
        self.plan = plan
        self.rng = rng
        self.places = {int(k): list(v) for k, v in places.items()}
        self.voice = voice
        self.b = TextBuilder(lowercase=voice == "asr", punctuate=voice != "asr")
        self.out = LabelledText(self.b)
        self.cues = CueWriter(self.out, rng, voice)
        self.remarks = RemarkWriter(self.out, rng, voice, self.places, len(symbols), self.cues)

    def render(self) -> LabelledText:
        """Say the symbols: opener, clauses with their joiners and cues, closer. Returns the labelled text."""
        b, rng = self.b, self.rng
        self.remarks.opener()
        clauses = plan_clauses(self.symbols, self.plan, rng, self.voice, b.punctuate, self.places)
        prev_phrase: Phrase | None = None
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
                        self.out.scope_enders.append((b.word(word)[0], b.sentence))
                        self.out.tags.add("but")
                    else:
                        b.word(self._slip(word))
            after_then = clause.joiner.endswith("then") or clause.sentence_connective in ("Then", "And then")
            if clause.reorder:
                self._render_pair(clause)
            else:
                self._render_single(clause, prev_phrase, after_then)
            prev_phrase = clause.phrases[-1]
        # Unpunctuated text has no sentence end after a post-positioned hedge on the last phrase, so nothing
        # may follow it there: the hedge must stay at the very end to keep its one-phrase scope.
        tail_ok = self.b.punctuate or not clauses or clauses[-1].hedge != "post"
        trailing_filler = tail_ok and bool(clauses) and rng.random() < self.plan.hesitation * 0.15
        self.remarks.closer(trailing_filler, allowed=tail_ok, landmarks=self.plan.landmarks)
        b.end_sentence("!" if self.voice == "chatty" and rng.random() < 0.3 else ".")
        return self.out

    def _slip(self, word: str) -> str:
        """An ASR-style homophone slip on a connective ("than" for "then")."""
        if self.voice == "asr" and word == "then" and self.rng.random() < 0.2:
            self.out.tags.add("asr_slip")
            return "than"
        return word

    def _render_single(self, clause: Clause, prev: Phrase | None, after_then: bool) -> None:
        b, rng = self.b, self.rng
        phrase = clause.phrases[0]
        for _ in range(clause.hesitation):
            self.cues.filler(phrase.indices)
        again = (
            prev is not None
            and phrase.kind == "turn"
            and prev.direction == phrase.direction
            and prev.kind in ("turn", "end_turn", "nth", "ordinal")
            and rng.random() < 0.6
        )
        np_form = noun_phrase(phrase, self.voice, rng)
        # A bare noun phrase ("2nd left") starts a sentence or follows "then", never "and".
        np_ok = after_then or clause.joiner in ("", ".")
        surface: Surface | None = None
        if clause.booster:
            if np_form is not None and rng.random() < 0.5:
                words = rng.choice(BOOSTERS_NOUN_PHRASE)
                for w in words:
                    pos = b.word(w)[0]
                    if w != "it's":
                        self.out.scope_enders.append((pos, b.sentence))
                surface = np_form
            else:
                surface = imperative(phrase, self.voice, rng, again=again)
                options = [(w, you) for w, you in BOOSTERS_IMPERATIVE if surface.verb_first or not you]
                words, you = rng.choice(options)
                if surface.tokens[0] == "you":
                    words, you = words.removeprefix("you "), False  # "you definitely | you make left"
                    if words == "I'm sure":
                        words = "definitely"
                head, _, booster = words.rpartition(" ") if words.startswith("you ") else ("", "", words)
                if head:
                    b.word(head)
                self.out.scope_enders.append((b.word(booster)[0], b.sentence))
                if you and words == "I'm sure":
                    b.word("you")
            self.out.tags.add("booster")
        elif clause.hedge == "pre":
            surface = self.cues.pre_hedge(phrase, np_form, again)
        if surface is None:
            ell = elliptical(phrase, rng, again) if after_then and not clause.booster else None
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
                surface = imperative(phrase, self.voice, rng, again=again)
                # Negation only where no filler or repair makes it unclear which phrase a cue belongs to.
                plain = not (clause.hesitation or clause.repair or clause.repetition or again)
                if plain and phrase.kind in ("turn", "ordinal") and rng.random() < 0.05:
                    surface = negated(phrase, rng)
        self.out.tags.update(surface.tags)
        self._tag_phrase(phrase)
        # Any position after the clause's hedge/booster words and before its own words marks the phrase.
        self.out.phrase_starts.append((len(b.text), b.sentence, phrase.indices))
        self.cues.write_phrase(surface, phrase, clause)
        if clause.landmark:
            self.remarks.landmark(phrase, clause.landmark, surface)
        if clause.hedge == "post":
            self.cues.post_hedge(phrase)

    def _tag_phrase(self, phrase: Phrase) -> None:
        syms = [self.symbols[i] for i in phrase.indices]
        if "L" in syms or "R" in syms:
            self.out.tags.add("turn")
        if phrase.kind in ("straight", "count", "twice") and "U" in syms:
            self.out.tags.add("straight")
        if phrase.kind == "count":
            self.out.tags.add("count")
        if "U*" in syms:
            self.out.tags.add("end")
        if "D" in syms:
            self.out.tags.add("turn_around")

    def _render_pair(self, clause: Clause) -> None:
        """A before/after clause: "before you turn left, go straight" = U L (text order differs)."""
        b, rng = self.b, self.rng
        first, second = clause.phrases  # execution order
        if clause.hedge == "pre":
            self.cues.pre_hedge(None, None, False)
        s1, s2 = imperative(first, self.voice, rng), imperative(second, self.voice, rng)
        for surface in (s1, s2):
            self.out.tags.update(surface.tags)
        self._tag_phrase(first)
        self._tag_phrase(second)
        self.out.tags.add("reorder")

        def write(phrase: Phrase, surface: Surface, sub: bool) -> None:
            self.out.phrase_starts.append((len(b.text), b.sentence, phrase.indices))
            if sub and surface.tokens[0] != "you":
                b.word("you")
            b.tokens(surface.tokens)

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
