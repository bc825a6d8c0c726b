"""Remarks: the words of a realization that yield no symbol. An opener ("Sure!"), landmarks along the way
("passing the kitchen"), a closer ("the lifts are on your left", "you can't miss it"), and guidance without
any direction ("The lab is right here")."""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence

from .cues import CueWriter
from .gold import LabelledText
from .lexicon import COMPASS, DISTANCES, NO_ARTICLE, SIDES, WORD_FORMS
from .phrases import Phrase
from .surface import Surface


class RemarkWriter:
    """Writes the remarks of a realization into its labelled text, drawing every choice from ``rng``."""

    def __init__(
        self,
        out: LabelledText,
        rng: random.Random,
        voice: str,
        places: Mapping[int, Sequence[str]],
        n_symbols: int,
        cues: CueWriter,
    ):
        self.out = out
        self.b = out.b
        self.rng = rng
        self.voice = voice
        self.places = places
        self.n_symbols = n_symbols
        self.cues = cues

    def opener(self) -> None:
        """Maybe a remark before the first phrase ("Oh, the kitchen? Sure!"), as often as the voice says."""
        b, rng = self.b, self.rng
        dest = self._destination()
        p = {"chatty": 0.8, "lost": 0.4, "plain": 0.15, "confident": 0.3, "asr": 0.15}.get(self.voice, 0.0)
        if not self.n_symbols or rng.random() >= p:
            return
        if dest and rng.random() < 0.4:
            b.word(rng.choice(("oh, ", "", "you mean ")) + place_words(dest))
            b.end_sentence("?")
        if self.voice == "lost":
            b.word(rng.choice(("let me think", "oh, let me see", "hold on")))
            b.end_sentence()
            return
        b.word(rng.choice(("sure", "of course", "yes", "no problem", "okay", "oh, easy")))
        b.end_sentence("!" if rng.random() < 0.5 else ".")

    def landmark(self, phrase: Phrase, kind: str, surface: Surface) -> None:
        """A landmark remark after the phrase: a distance, or a place passed, ahead or at the turn."""
        b, rng = self.b, self.rng
        if kind == "distance":
            b.word(rng.choice(DISTANCES))
            self.out.tags.add("distance")
            return
        if kind == "past":
            names = [p for i in phrase.indices[:-1] for p in self.places.get(i, [])]
        elif kind == "towards":
            names = self.places.get(phrase.indices[-1], [])
        else:
            names = self.places.get(phrase.indices[0] - 1, [])
        name = rng.choice(names)
        prep = {"past": "past", "towards": rng.choice(("towards", "towards", "toward")), "at": "at"}[kind]
        if prep == "past" and "past" in surface.tokens:
            prep = "passing"  # "go straight past two corners, passing the kitchen"
            b.punct(",")
        b.word(prep)
        self.out.landmark(place_words(name))

    def closer(self, trailing_filler: bool, allowed: bool, landmarks: float) -> None:
        """A remark after the last phrase: destination, side location, "you can't miss it" (no symbol)."""
        b, rng = self.b, self.rng
        if not self.n_symbols:
            self.no_direction()
            return
        dest = self._destination()
        p = {"chatty": 0.9, "terse": 0.0, "confident": 0.4, "asr": 0.2}.get(self.voice, 0.35)
        p = max(p, landmarks) if self.voice != "terse" else 0.0
        b.end_sentence()
        if trailing_filler:
            self.cues.filler([], commas=False)  # after the last phrase: a hesitation that affects nothing
            b.punct(",", fluent=False)
        if not allowed or rng.random() >= p:
            return
        choice = rng.random()
        if dest and choice < 0.45:
            self.out.landmark(place_words(dest))
            verb = is_or_are(dest)
            if rng.random() < 0.5:
                b.word(rng.choice((verb, "will be")) + " " + rng.choice(SIDES))
                self.out.tags.add("side_location")
            else:
                b.word(
                    rng.choice(
                        (f"{verb} right there", "will be right there", f"{verb} right in front of you")
                    )
                )
                self.out.tags.add("right_adverb")
        elif choice < 0.65:
            b.word(
                "it's "
                + rng.choice(("the second door", "the third door", "the first door", "the last door"))
                + " "
                + rng.choice(SIDES)
            )
            self.out.tags.add("side_location")
        elif choice < 0.75:
            b.word("you'll see it right away")
            self.out.tags.add("right_adverb")
        else:
            b.word(rng.choice(("you can't miss it", "good luck", "hope that helps", "have a nice day")))

    def no_direction(self) -> None:
        """Guidance without any symbol: "The lab is right here", "Sure! It's that way"."""
        b, rng = self.b, self.rng
        self.out.tags.add("no_direction")
        dest = self.places.get(-1, [None])[0] if self.places.get(-1) else None
        choice = rng.random()
        if dest and choice < 0.5:
            self.out.landmark(place_words(dest))
            if rng.random() < 0.5:
                b.word(is_or_are(dest) + " " + rng.choice(SIDES))
                self.out.tags.add("side_location")
            else:
                b.word(is_or_are(dest) + " right here")
                self.out.tags.add("right_adverb")
        elif choice < 0.75:
            b.word(rng.choice(("sure", "oh, yes")))
            b.end_sentence("!")
            b.word("it's that way")
        else:
            start, end = b.word("I don't know")
            self.out.cue("uncertainty", start, end, [])
            self.out.tags.add("uncertainty_pre")
            b.punct(",")
            b.word(rng.choice(("I'm new here", "ask at the front desk")))

    def _destination(self) -> str | None:
        names = self.places.get(self.n_symbols - 1, [])
        return names[0] if names else None


def place_words(name: str) -> str:
    """A place key as a noun phrase: "toilets_east" -> "the east toilets", "gate_12" -> "gate 12"."""
    words = [w for w in name.replace("-", "_").split("_") if w]
    if len(words) > 1 and words[-1] in COMPASS:
        words = [words[-1]] + words[:-1]  # "stairs_east" -> "east stairs"
    words = [WORD_FORMS.get(w, w.upper() if len(w) == 1 else w) for w in words]
    phrase = " ".join(words)
    # Numbered or lettered places ("gate 6", "lab A") and mass nouns ("radiology") take no article.
    if words[-1].isdigit() or len(words[-1]) == 1 and len(words) > 1 or phrase in NO_ARTICLE:
        return phrase
    return "the " + phrase


def is_or_are(place: str) -> str:
    """ "is" or "are" for a place key ("the lifts are", "the kitchen is")."""
    last = place_words(place).split()[-1]
    return "are" if last.endswith("s") and not last.endswith(("ss", "'s")) else "is"
