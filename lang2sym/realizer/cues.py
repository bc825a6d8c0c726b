"""Writing the cues: fillers (hesitation), hedges before or after a phrase (uncertainty), repairs with
their editing terms, and repetitions, each recorded as a gold cue over the words it spans."""

from __future__ import annotations

import random
from collections.abc import Sequence

from .gold import LabelledText
from .lexicon import (
    EDITING_TERMS,
    FILLERS,
    POST_HEDGES,
    PRE_ANY,
    PRE_NOUN_PHRASE,
    REPEATABLE,
    WHOLE_ONLY_EDITING,
)
from .phrases import Phrase, wrong_phrase
from .plan import Clause
from .surface import Surface, imperative, noun_phrase


class CueWriter:
    """Writes a realization's cues into its labelled text, drawing every choice from ``rng``."""

    def __init__(self, out: LabelledText, rng: random.Random, voice: str):
        self.out = out
        self.b = out.b
        self.rng = rng
        self.voice = voice

    def filler(self, symbols: list[int], commas: bool | None = None) -> None:
        """A filler ("um") that hedges ``symbols``, set off by commas or not (None: either, at random)."""
        b = self.b
        word = self.rng.choice(FILLERS)
        if commas is None:
            commas = self.rng.random() < 0.5
        if commas and b.text and not b.text.endswith((",", ".", "!", "?")):
            b.punct(",", fluent=False)
        start, end = b.word(word, fluent=False)
        if commas:
            b.punct(",", fluent=False)
        self.out.cue("hesitation", start, end, symbols)
        self.out.tags.add("hesitation")

    def pre_hedge(self, phrase: Phrase | None, np_form: Surface | None, again: bool) -> Surface | None:
        """Write a pre-positioned hedge; return the phrase's surface to write after it (None for a pair)."""
        rng = self.rng
        surface: Surface | None = None
        if phrase is not None and np_form is not None and rng.random() < 0.6:
            surface = np_form
            templates = list(PRE_NOUN_PHRASE)
        else:
            templates = list(PRE_ANY)
            if phrase is not None:
                surface = imperative(phrase, self.voice, rng, again=again)
                if surface.verb_first:
                    you = [] if surface.tokens[0] == "you" else [("w", "you")]
                    templates += [[("c", c)] + you for c in ("I think", "I think", "I guess", "I suppose")]
                    if you and phrase.kind == "turn":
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
                self.out.pre_hedges.append((len(self.out.cues), start, b.sentence))
                self.out.cue("uncertainty", start, end, [])
        self.out.tags.add("uncertainty_pre")

    def post_hedge(self, phrase: Phrase) -> None:
        """A hedge right after the phrase it covers: ", I think", "or so"."""
        b = self.b
        cue = self.rng.choice(POST_HEDGES)
        if phrase.kind in ("count", "ordinal") and self.rng.random() < 0.15:
            cue = "or so"
        else:
            b.punct(",")
        start, end = b.word(cue)
        self.out.cue("uncertainty", start, end, phrase.indices)
        self.out.tags.add("uncertainty_post")

    def write_phrase(self, surface: Surface, phrase: Phrase, clause: Clause) -> None:
        """Write the phrase's words, with a repair or a repetition if the clause has one."""
        b, rng = self.b, self.rng
        tokens = surface.tokens
        repair = clause.repair
        if repair == "whole" and not surface.verb_first and surface.slots:
            repair = "partial"  # "it's probably the second, sorry, the third left" rather than a new verb
        if repair == "whole" or (repair == "partial" and not surface.slots):
            wrong = wrong_phrase(phrase, rng)
            wrong_np = None if surface.verb_first else noun_phrase(wrong, self.voice, rng)
            wrong_surface = wrong_np or imperative(wrong, self.voice, rng)
            if wrong_surface.tokens[0] == "you" and b.text.endswith("you"):
                # "I think you | make left" needs no 2nd "you"
                wrong_surface = Surface(wrong_surface.tokens[1:])
            r_start = b.tokens(wrong_surface.tokens, fluent=False)[0]
            r_end = len(b.text)
            interregnum = self._interregnum(phrase, whole=True)
            rep = b.tokens(tokens)
            self._add_repair((r_start, r_end), interregnum, rep, phrase)
            return
        if repair == "partial":
            a, z, wrong_tokens = rng.choice(surface.slots)
            b.tokens(tokens[:a])
            r_start, r_end = b.tokens(wrong_tokens, fluent=False)
            interregnum = self._interregnum(phrase, whole=False)
            rep = b.tokens(tokens[a:z])
            self._add_repair((r_start, r_end), interregnum, rep, phrase)
            b.tokens(tokens[z:])
            return
        if clause.repetition:
            candidates = [i for i, t in enumerate(tokens[:-1]) if t.lower() in REPEATABLE]
            if candidates:
                i = rng.choice(candidates)
                b.tokens(tokens[:i])
                first = b.word(tokens[i], fluent=False)
                if rng.random() < 0.25:
                    self.filler(phrase.indices, commas=False)
                second = b.word(tokens[i])
                self.out.cue("repetition", first[0], first[1], phrase.indices, repair=second)
                self.out.tags.add("repetition")
                b.tokens(tokens[i + 1 :])
                return
        b.tokens(tokens)

    def _interregnum(self, phrase: Phrase, whole: bool) -> tuple[int, int]:
        """The editing term of a repair ("sorry", ", no,"), maybe after a filler; returns its span."""
        b, rng = self.b, self.rng
        options = [e for e in EDITING_TERMS if whole or e[0] not in WHOLE_ONLY_EDITING]
        words, commas = rng.choice(options)
        filler = rng.random() < 0.3
        if commas or filler:
            b.punct(",", fluent=False)
        start = -1
        if filler:
            word = rng.choice(FILLERS)
            s, e = b.word(word, fluent=False)
            self.out.cue("hesitation", s, e, phrase.indices)
            self.out.tags.add("hesitation")
            start = s
        s, end = b.word(words, fluent=False)
        start = s if start < 0 else start
        if commas or filler:
            b.punct(",", fluent=False)
        return start, end

    def _add_repair(
        self,
        reparandum: tuple[int, int],
        interregnum: tuple[int, int],
        repair: tuple[int, int],
        phrase: Phrase,
    ) -> None:
        self.out.cue(
            "repair",
            reparandum[0],
            reparandum[1],
            list(phrase.indices),
            repair=list(repair),
            interregnum=list(interregnum),
        )
        self.out.tags.add("repair")
