"""The realizer's words: ordinals, fillers, editing terms, hedges, boosters, connectives, place-name forms.

They are data (``lang2sym/realizer/data/lexicon.json``), read once at import; lists become tuples (nested
lists nested tuples), the form the realizer indexes and ``random.choice`` draws from.
"""

from __future__ import annotations

import json
from importlib import resources
from importlib.resources.abc import Traversable

#: The lexicon file (lang2sym.audio.domain_lm also hashes it: its language model is built from these words).
LEXICON_FILE: Traversable = resources.files("lang2sym.realizer").joinpath("data", "lexicon.json")


def _tuples(items: list) -> tuple:
    """JSON lists back to the nested tuples the realizer indexes."""
    return tuple(_tuples(x) if isinstance(x, list) else x for x in items)


_LEX = json.loads(LEXICON_FILE.read_text(encoding="utf-8"))

TURN_WORD = {"L": "left", "R": "right"}
OPPOSITE = {"L": "R", "R": "L"}
ORDINALS = _tuples(_LEX["ordinals"])  # "first" ... "tenth"
ORDINAL_DIGITS = _tuples(_LEX["ordinal_digits"])  # "1st" ... "10th"
NUMBERS = _tuples(_LEX["numbers"])  # "one" ... "ten"
FILLERS = _tuples(_LEX["fillers"])
# Words a repetition may double: verbs and function words, never direction, number or ordinal words.
REPEATABLE = frozenset(_LEX["repeatable"])
# Editing terms of a repair: (words, set off by commas). A filler may come in front of any of them.
EDITING_TERMS = _tuples(_LEX["editing_terms"])
WHOLE_ONLY_EDITING = frozenset(_LEX["whole_only_editing"])  # "take a, scratch that, a right": nobody
# Post-positioned hedges: ", I think" right after the phrase they hedge (repeats weight the choice).
POST_HEDGES = _tuples(_LEX["post_hedges"])
# Boosters before an imperative: the booster words, then "you" when the phrase starts with its verb.
BOOSTERS_IMPERATIVE = _tuples(_LEX["boosters_imperative"])
BOOSTERS_NOUN_PHRASE = _tuples(_LEX["boosters_np"])
DISTANCES = _tuples(_LEX["distances"])
SIDES = _tuples(_LEX["sides"])
SENTENCE_CONNECTIVES = _tuples(_LEX["sentence_connectives"])
JOINERS = _tuples(_LEX["joiners"])
# After a post-positioned hedge the spec wants a clause boundary: a comma + and/then, or a sentence end.
POST_SAFE_JOINERS = _tuples(_LEX["post_safe_joiners"])
# Pre-positioned hedge templates: ("c", cue words) | ("w", plain words) | (",", ""). PRE_NOUN_PHRASE go
# before a noun phrase ("I think it's | the second left"), PRE_ANY before anything ("maybe | take a left").
PRE_NOUN_PHRASE = _tuples(_LEX["pre_np"])
PRE_ANY = _tuples(_LEX["pre_any"])
# Place keys as words: compass words go first ("stairs_east" -> "east stairs"), some keys have a spelling,
# some names take no article.
COMPASS = frozenset(_LEX["compass"])
WORD_FORMS = dict(_LEX["word_forms"])
NO_ARTICLE = frozenset(_LEX["no_article"])
