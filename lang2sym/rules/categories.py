"""The rule categories, what each holds, and how the cue categories' rules declare their scope.

Every word list the components read is a category of rules (lang2sym/disfluency/data/cues.jsonl and
lang2sym/symbolizer/data/lexicon.jsonl), so that a rule file can change any of them; the code holds only the
grammar. Each category is one :class:`Category` record: what it holds, whether it is read as a set of single
words, and for a cue category with a scope its default scope and the directions its rules may declare.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

from ..frozen import reduce_frozen


@dataclass(frozen=True)
class Scope:
    """A rule's scope: ``direction``; ``max_scope``, how far it reaches (action phrases for hesitations and
    hedges, words back for editing terms and cut-offs; None: to the end of the sentence); and the cue
    categories that end it."""

    direction: str
    max_scope: int | None = None
    terminated_by: tuple[str, ...] = ()

    def __init__(
        self, direction: str, max_scope: int | None = None, terminated_by: tuple[str, ...] = ()
    ) -> None:
        # written out for the compiled engine (Rule.scope makes one per call): see lang2sym/frozen.py
        object.__setattr__(self, "direction", direction)
        object.__setattr__(self, "max_scope", max_scope)
        object.__setattr__(self, "terminated_by", terminated_by)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)


@dataclass(frozen=True)
class Category:
    """A rule category: what its rules hold (``holds``); ``one_word``: read as a set of single words (a
    phrase of several is not used), not through a word's mask; for a cue category with a scope, ``scope``
    (what a rule that declares none has) and ``directions`` (the ones a rule may declare)."""

    holds: str
    one_word: bool = False
    scope: Scope | None = None
    directions: tuple[str, ...] = ()

    def __init__(
        self,
        holds: str,
        one_word: bool = False,
        scope: Scope | None = None,
        directions: tuple[str, ...] = (),
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "holds", holds)
        object.__setattr__(self, "one_word", one_word)
        object.__setattr__(self, "scope", scope)
        object.__setattr__(self, "directions", directions)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)


def _word(holds: str) -> Category:
    """A one-word category."""
    return Category(holds, one_word=True)


#: Categories read by the disfluency detectors.
CUE_CATEGORIES: Final[dict[str, Category]] = {
    "filler": Category(
        "a filled pause (uh, um): hesitation", scope=Scope("forward", 1), directions=("forward",)
    ),
    "editing_term": Category(
        "a word that announces a repair (I mean, sorry, no)",
        scope=Scope("backward", 8, ("clause_connective",)),
        directions=("backward",),
    ),
    "uncertainty": Category(
        "a hedge (probably, I think)",
        scope=Scope("bidirectional", None, ("booster", "scope_end")),
        directions=("forward", "backward", "bidirectional"),
    ),
    "booster": Category(
        "a certainty booster; ends an uncertainty scope", scope=Scope("terminate"), directions=("terminate",)
    ),
    "scope_end": Category(
        "a word that ends an uncertainty scope (but)", scope=Scope("terminate"), directions=("terminate",)
    ),
    "discourse_marker": Category(
        "a discourse marker that is not a hesitation (so, well, you know)",
        scope=Scope("pseudo"),
        directions=("pseudo",),
    ),
    "function_word": Category(
        "closed-class words (the, of, is, what): where a repair's rough copy may start"
    ),
    "word_class": Category(
        "words that can replace each other in a repair; value names the class (wh, pronoun...)"
    ),
    "cutoff": Category(
        "a word broken off (j--): a restart whose fragment is the reparandum; regex on one token",
        scope=Scope("backward", 3),
        directions=("backward",),
    ),
    "clause_connective": Category("then, but: a repair's reparandum does not reach back past one"),
    "not_repetition": Category(
        "a doubled phrase that is not a disfluency (bye bye)", scope=Scope("pseudo"), directions=("pseudo",)
    ),
    "pause_mark": Category(
        "a transcribed silent pause (<pause .56>); regex on the text, group 1 = seconds",
        scope=Scope("forward", 1),
        directions=("forward",),
    ),
    "markup": Category(
        "transcription markup that is neither speech nor pause (<laughter>); regex on the text"
    ),
    "rough_opener": _word(
        "besides pronouns, wh-words, auxiliaries and determiners, what a rough copy's reparandum may open "
        "with (if, there)"
    ),
    "one_letter_word": _word("single letters that are words (a, i, o); another lone letter is broken off"),
    "pause_punct": _word("punctuation a repetition may have between its copies (a comma, a dash)"),
    "hyphen": _word("hyphens joining a word the reparandum takes whole (al-Qaeda)"),
    "contraction": Category(
        "a clitic and the word it stands for, as value ('s = is): 'it's not, it isn't' starts alike"
    ),
}
#: Categories read by the direction parser and the assembler.
LEXICON_CATEGORIES: Final[dict[str, Category]] = {
    "direction": Category("left/right; value L or R"),
    "straight": Category("straight, forward, ahead"),
    "motion_verb": Category("go, walk, head..."),
    "turn_verb": Category("turn, take, make, hang, bear..."),
    "along_prep": Category("down, up, along (+ a path noun = U)"),
    "path_noun": Category("hall, corridor, hallway..."),
    "ordinal": Category("first..tenth; value N"),
    "number": Category("one..ten, a couple of; value N"),
    "count_noun": Category("intersections, junctions, blocks..."),
    "count_prep": Category("past, through, for, skip (+ N count nouns = N x U)"),
    "end": Category("to the end, all the way...: U*"),
    "turn_around": Category("turn around, go back...: D"),
    "repeat": Category("twice, three times; value N"),
    "again": Category("again, another"),
    "negation": Category("don't, do not, never, not"),
    "before": Category("before (+ clause)"),
    "after": Category("after (+ clause)"),
    "boundary": Category("and, then, after that...: ends an action phrase"),
    "landmark_prep": Category("past, towards, until you see...: a landmark follows"),
    "side_noun": Category("door, room...: 'the third door on the left' is a side location"),
    "right_adverb_next": Category("words after which 'right' is an adverb: there, away, after..."),
    "one": _word("'one' standing for a turn ('the second one')"),
    "turn_noun": Category("turn, turning, corridor...: 'the second turn on the left'"),
    "turn_adjective": Category("sharp, hard, slight: 'take a sharp left'"),
    "right_adverb_always": Category("words after which 'right' is always an adverb: there, away, ahead"),
    "right_adjective_next": Category("nouns after which 'right' means correct: way, direction, place"),
    "clause_subject": Category("you, going, passing: 'before' or 'after' followed by one opens a clause"),
    "distance_unit": Category("metres, feet, steps: a distance adds nothing (spec)"),
    "distance_vague": Category("a bit, a little way: a distance adds nothing"),
    "approx": Category("about, around: may open a distance"),
    "verb_subject": Category("pronouns after which 'left' is a verb: 'you left the lift'"),
    "place_prep": Category(
        "at, after (+ the Nth intersection); value 'at' or 'past' says which count it gives"
    ),
    "determiner": Category("the, a, your"),
    "copula": Category("is, 's, are: 'it's on the left' is a side location"),
    "transparent_punct": _word("punctuation the parser reads through, not a boundary (hyphens, quotes)"),
    "path_of": _word("'of' after an end phrase, before its path noun ('the end of the hall')"),
    "to_place": _word("'to' after a verb, opening a place or a turn ('go to the second intersection')"),
    "count_determiner": _word("what may stand between a count preposition and a number ('past another two')"),
    "indefinite_article": _word("a, an (no count after 'the': 'past the a...')"),
    "count_more": _word("'more' between a number and its count noun ('two more blocks')"),
    "turn_word": _word("the noun turn ('the second turn', 'a left turn')"),
    "side_prep": _word("prepositions of a side location ('on your left', 'to the right')"),
    "misheard_determiner": Category("a speech recogniser's 'your' in a side location ('on you're left')"),
    "side_intensifier": _word("'far', 'very' before the direction of a side location"),
    "side_tail": Category("what may follow the direction of a side location ('-hand side', 'side', 'wall')"),
    "hand_tail_start": _word("how a side tail of a hand starts ('hand', '-'): 'the second left-hand'"),
    "joining_hyphen": _word("a hyphen between an ordinal and its direction ('the second-left')"),
    "ordinal_determiner": _word("what may open an ordinal turn ('the second left', 'your first right')"),
    "ordinal_turn_tail": _word("words after an ordinal turn that belong to it ('the second left turn')"),
    "ordinal_side_prep": _word("'on', 'to' in 'the second turn on the left'"),
    "article": _word("a, an, the before a turn ('take a left')"),
    "turn_tail": _word("words after a turn that belong to it ('turn left here', 'a right turn')"),
    "leave_form": _word("direction words that may be the verb 'leave' ('you left the lift')"),
    "right_correct_before": _word("words before 'right' that make it mean correct ('that's right')"),
    "right_adverb_after_turn": _word("'right' + these after a turn verb is no turn ('go right ahead')"),
    "turn_before_adverb": _word("before 'right' + an adverb these still make a turn ('turn right now')"),
    "along_goal": _word("'down'/'up' before these is along the way ('go down to the gallery')"),
    "follow_verb": _word("follow (+ a path noun = U)"),
    "way_prep": _word("'up'/'through' + 'the way' is no path unless after a verb"),
    "way_noun": _word("'way' (see way_prep)"),
    "continue_verb": _word("keep, continue, carry, proceed: 'keep going' = U"),
    "continue_needs_particle": _word("continue verbs that need a particle ('keep going', 'carry on')"),
    "continue_particle": _word("the particle of such a verb (going, on)"),
    "clause_preposition": _word("'before', 'after' opening a clause that reorders the actions"),
    "verb_gap_word": _word(
        "words between a verb and its action that keep the verb waiting ('take the second left')"
    ),
    "landmark_and": _word("'and', 'or' joining two landmarks ('past the bookshop and the food court')"),
    "not_landmark_head": _word("a noun phrase ending in these is no landmark ('the end', 'the way')"),
    "landmark_end": _word("words that end a landmark's noun phrase (on, of, which, till...)"),
    "negation_or": _word(
        "'or', 'nor': a negation drops the actions these join ('don't take the first left or the second')"
    ),
    "clause_word": _word(
        "words that start a clause: a repair's rough copy holds none, and a repair's phrase is sought "
        "within them"
    ),
    "connective": _word("after a hedge (and a comma) these make it post-positioned ('left, I think, then')"),
    "sentence_end": _word("punctuation that ends a hedge's sentence for post-positioning (. ! ? ;)"),
}
CATEGORIES: Final = {**CUE_CATEGORIES, **LEXICON_CATEGORIES}
#: The one-word categories: the code asks "is this word one of them?" of a set, not of a word's mask.
WORD_SETS: Final = frozenset(name for name, category in CATEGORIES.items() if category.one_word)
#: The cue categories whose rules have a scope.
SCOPED: Final = tuple(name for name, category in CATEGORIES.items() if category.scope is not None)
REQUIRES: Final = {
    "phrase_before": "only after an action phrase (actually)",
    "word_before": "not at the start of a clause",
}
NEXT_TO_TERM: Final = {
    "before": "an editing term only right before another term, a filler or a new question (or uh)",
    "after": "an editing term only right after another term (no, tell me who)",
}

#: Scope directions (as medspaCy's ConText has them).
DIRECTIONS: Final = {
    "forward": "the cue changes the action phrases after it (from the one it interrupts)",
    "backward": "the cue looks back: a hedge at the phrase right before it; an editing term or a cut-off for "
    "the reparandum's start",
    "bidirectional": "a hedge right after a phrase and before a clause boundary hedges that phrase "
    "(post-positioned); otherwise every phrase after it",
    "terminate": "the cue ends the scope of the cues whose rules name its category in terminated_by",
    "pseudo": "the phrase is matched so that it is read as no cue of its kind (no scope)",
}


def default_scope(category: str) -> Scope:
    """The scope of a rule of this cue category that declares none (KeyError for a category without)."""
    scope = CATEGORIES[category].scope
    if scope is None:
        raise KeyError(f"category {category!r} has no scope")
    return scope
