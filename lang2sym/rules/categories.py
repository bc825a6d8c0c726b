"""The rule categories, what each holds, and how the cue categories' rules declare their scope.

Every word list the components read is a category of rules (lang2sym/disfluency/data/cues.jsonl and
lang2sym/symbolizer/data/lexicon.jsonl), so that a rule file can change any of them; the code holds only the
grammar. A category marked "one-word" is read as a set of single words (a phrase of several is not used).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

from ..frozen import reduce_frozen

#: Categories read by the disfluency detectors.
CUE_CATEGORIES: Final = {
    "filler": "a filled pause (uh, um): hesitation",
    "editing_term": "a word that announces a repair (I mean, sorry, no)",
    "uncertainty": "a hedge (probably, I think)",
    "booster": "a certainty booster; ends an uncertainty scope",
    "scope_end": "a word that ends an uncertainty scope (but)",
    "discourse_marker": "a discourse marker that is not a hesitation (so, well, you know)",
    "function_word": "closed-class words (the, of, is, what): where a repair's rough copy may start",
    "word_class": "words that can replace each other in a repair; value names the class (wh, pronoun...)",
    "cutoff": "a word broken off (j--): a restart whose fragment is the reparandum; regex on one token",
    "clause_connective": "then, but: a repair's reparandum does not reach back past one",
    "not_repetition": "a doubled phrase that is not a disfluency (bye bye)",
    "pause_mark": "a transcribed silent pause (<pause .56>); regex on the text, group 1 = seconds",
    "markup": "transcription markup that is neither speech nor pause (<laughter>); regex on the text",
    "rough_opener": "one-word: besides pronouns, wh-words, auxiliaries and determiners, what a rough copy's "
    "reparandum may open with (if, there)",
    "one_letter_word": "one-word: single letters that are words (a, i, o); another lone letter is broken off",
    "pause_punct": "one-word: punctuation a repetition may have between its copies (a comma, a dash)",
    "hyphen": "one-word: hyphens joining a word the reparandum takes whole (al-Qaeda)",
    "contraction": "a clitic and the word it stands for, as value ('s = is): 'it's not, it isn't' starts"
    " alike",
}
#: Categories read by the direction parser and the assembler.
LEXICON_CATEGORIES: Final = {
    "direction": "left/right; value L or R",
    "straight": "straight, forward, ahead",
    "motion_verb": "go, walk, head...",
    "turn_verb": "turn, take, make, hang, bear...",
    "along_prep": "down, up, along (+ a path noun = U)",
    "path_noun": "hall, corridor, hallway...",
    "ordinal": "first..tenth; value N",
    "number": "one..ten, a couple of; value N",
    "count_noun": "intersections, junctions, blocks...",
    "count_prep": "past, through, for, skip (+ N count nouns = N x U)",
    "end": "to the end, all the way...: U*",
    "turn_around": "turn around, go back...: D",
    "repeat": "twice, three times; value N",
    "again": "again, another",
    "negation": "don't, do not, never, not",
    "before": "before (+ clause)",
    "after": "after (+ clause)",
    "boundary": "and, then, after that...: ends an action phrase",
    "landmark_prep": "past, towards, until you see...: a landmark follows",
    "side_noun": "door, room...: 'the third door on the left' is a side location",
    "right_adverb_next": "words after which 'right' is an adverb: there, away, after...",
    "one": "one-word: 'one' standing for a turn ('the second one')",
    "turn_noun": "turn, turning, corridor...: 'the second turn on the left'",
    "turn_adjective": "sharp, hard, slight: 'take a sharp left'",
    "right_adverb_always": "words after which 'right' is always an adverb: there, away, ahead",
    "right_adjective_next": "nouns after which 'right' means correct: way, direction, place",
    "clause_subject": "you, going, passing: 'before' or 'after' followed by one opens a clause",
    "distance_unit": "metres, feet, steps: a distance adds nothing (spec)",
    "distance_vague": "a bit, a little way: a distance adds nothing",
    "approx": "about, around: may open a distance",
    "verb_subject": "pronouns after which 'left' is a verb: 'you left the lift'",
    "place_prep": "at, after (+ the Nth intersection); value 'at' or 'past' says which count it gives",
    "determiner": "the, a, your",
    "copula": "is, 's, are: 'it's on the left' is a side location",
    "transparent_punct": "one-word: punctuation the parser reads through, not a boundary (hyphens, quotes)",
    "path_of": "one-word: 'of' after an end phrase, before its path noun ('the end of the hall')",
    "to_place": "one-word: 'to' after a verb, opening a place or a turn ('go to the second intersection')",
    "count_determiner": "one-word: what may stand between a count preposition and a number "
    "('past another two')",
    "indefinite_article": "one-word: a, an (no count after 'the': 'past the a...')",
    "count_more": "one-word: 'more' between a number and its count noun ('two more blocks')",
    "turn_word": "one-word: the noun turn ('the second turn', 'a left turn')",
    "side_prep": "one-word: prepositions of a side location ('on your left', 'to the right')",
    "misheard_determiner": "a speech recogniser's 'your' in a side location ('on you're left')",
    "side_intensifier": "one-word: 'far', 'very' before the direction of a side location",
    "side_tail": "what may follow the direction of a side location ('-hand side', 'side', 'wall')",
    "hand_tail_start": "one-word: how a side tail of a hand starts ('hand', '-'): 'the second left-hand'",
    "joining_hyphen": "one-word: a hyphen between an ordinal and its direction ('the second-left')",
    "ordinal_determiner": "one-word: what may open an ordinal turn ('the second left', 'your first right')",
    "ordinal_turn_tail": "one-word: words after an ordinal turn that belong to it ('the second left turn')",
    "ordinal_side_prep": "one-word: 'on', 'to' in 'the second turn on the left'",
    "article": "one-word: a, an, the before a turn ('take a left')",
    "turn_tail": "one-word: words after a turn that belong to it ('turn left here', 'a right turn')",
    "leave_form": "one-word: direction words that may be the verb 'leave' ('you left the lift')",
    "right_correct_before": "one-word: words before 'right' that make it mean correct ('that's right')",
    "right_adverb_after_turn": "one-word: 'right' + these after a turn verb is no turn ('go right ahead')",
    "turn_before_adverb": "one-word: before 'right' + an adverb these still make a turn ('turn right now')",
    "along_goal": "one-word: 'down'/'up' before these is along the way ('go down to the gallery')",
    "follow_verb": "one-word: follow (+ a path noun = U)",
    "way_prep": "one-word: 'up'/'through' + 'the way' is no path unless after a verb",
    "way_noun": "one-word: 'way' (see way_prep)",
    "continue_verb": "one-word: keep, continue, carry, proceed: 'keep going' = U",
    "continue_needs_particle": "one-word: continue verbs that need a particle ('keep going', 'carry on')",
    "continue_particle": "one-word: the particle of such a verb (going, on)",
    "clause_preposition": "one-word: 'before', 'after' opening a clause that reorders the actions",
    "verb_gap_word": "one-word: words between a verb and its action that keep the verb waiting ('take the "
    "second left')",
    "landmark_and": "one-word: 'and', 'or' joining two landmarks ('past the bookshop and the food court')",
    "not_landmark_head": "one-word: a noun phrase ending in these is no landmark ('the end', 'the way')",
    "landmark_end": "one-word: words that end a landmark's noun phrase (on, of, which, till...)",
    "negation_or": "one-word: 'or', 'nor': a negation drops the actions these join ('don't take the first "
    "left or the second')",
    "clause_word": "one-word: words that start a clause: a repair's rough copy holds none, and a repair's "
    "phrase is sought within them",
    "connective": "one-word: after a hedge (and a comma) these make it post-positioned "
    "('left, I think, then')",
    "sentence_end": "one-word: punctuation that ends a hedge's sentence for post-positioning (. ! ? ;)",
    # motions the alphabet cannot say (symbolizer/data/unresolved.jsonl): a trigger's value is its why
    "unresolved_cue": "every word an unresolved motion needs: a text with none of them is not searched",
    "angle_unit": "one-word: degrees: 'turn 45 degrees' is an angle (unresolved)",
    "gateway_angle": "one-word: the angles that are symbols (90, 180)",
    "angle_word": "one-word: diagonally, angle: an angle with no number (unresolved)",
    "bearing_word": "one-word: bearing, heading: an angle naming a compass heading is a map direction",
    "map_line": "one-word: diagonally, horizontally, upwards: a line on the map or page (unresolved, map)",
    "landmark_side": "one-word: 'of' after a side: 'to the left of the well' is a side of a landmark (map)",
    "landmark_side_tail": "one-word: between a side and 'of' ('the left-hand side of the fort')",
    "map_up_down": "one-word: up, down: in guidance about a map they are page directions (map)",
    "map_register": "one-word: words that say the guidance is about a map, a page or open country (page, "
    "inches, hill, river): there up/down are directions on the ground or page",
    "angle_gap": "one-word: words between a turn verb, an angle and its side ('turn about 45 degrees to the "
    "left')",
    "compass": "one-word: north, south...: a compass direction after a motion verb (unresolved, map)",
    "compass_after": "one-word: words after a compass word that keep it a direction ('north for 50 m')",
    "compass_lead": "one-word: words that may open a clause before its compass word ('then due north')",
    "page_word": "one-word: page, map: 'up the page' is a map direction (unresolved)",
    "page_prep": "one-word: what opens a page direction ('up the page', 'the top of the page')",
    "clockwise": "one-word: clockwise, anticlockwise: a rotation (unresolved, map)",
    "clockwise_prefix": "one-word: what may stand before 'clockwise' as its own token (anti, counter, -)",
    "floor_way": "one-word: stairs, lift, escalator: going up/down them or taking them changes floor",
    "floor_level": "one-word: floor, level, basement: going to one changes floor (unresolved)",
    "floor_adverb": "one-word: upstairs, downstairs after a motion verb change floor (unresolved)",
    "floor_verb": "one-word: take, use, climb: 'take the lift' changes floor",
    "up_down": "one-word: up, down: 'go down' with no hall word after it changes floor (unresolved)",
    "up_down_verb": "one-word: the verbs of 'go up', 'come down' as a floor change",
    "up_down_not_after": "one-word: after up/down these make a phrasal verb ('come up with')",
    "not_addressee": "one-word: subjects that are not the listener ('then it comes up'): no instruction",
    "level_lead": "one-word: what opens a floor as a goal ('to the third floor', 'up a level')",
    "level_gap": "one-word: words between a floor's lead and its noun ('to the third floor')",
    "way_gap": "one-word: words between up/down or 'take' and the stairs or lift ('the main stairs')",
    "around_word": "one-word: round, around after a motion verb: going round something (unresolved)",
    "around_verb": "one-word: circle, loop: going round something (unresolved)",
    "around_turn_verb": "one-word: turn, spin: '(turn) back/all the way around' is D, not going round",
    "around_corner": "one-word: corner, bend: round one with a side is a turn; round anything else is "
    "going round",
    "around_lead": "one-word: words between a motion verb and round ('go all the way round')",
    "unresolved_verb": "one-word: verbs that open an unresolved motion besides the motion and turn verbs",
}
CATEGORIES: Final = {**CUE_CATEGORIES, **LEXICON_CATEGORIES}
#: The one-word categories: the code asks "is this word one of them?" of a set, not of a word's mask.
WORD_SETS: Final = frozenset(name for name, holds in CATEGORIES.items() if holds.startswith("one-word:"))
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


#: The scope a rule of each cue category has when it declares none, and the directions it may declare.
SCOPE_DEFAULTS: Final[dict[str, tuple[Scope, tuple[str, ...]]]] = {
    "filler": (Scope("forward", 1), ("forward",)),
    "pause_mark": (Scope("forward", 1), ("forward",)),
    "uncertainty": (
        Scope("bidirectional", None, ("booster", "scope_end")),
        ("forward", "backward", "bidirectional"),
    ),
    "booster": (Scope("terminate"), ("terminate",)),
    "scope_end": (Scope("terminate"), ("terminate",)),
    "discourse_marker": (Scope("pseudo"), ("pseudo",)),
    "not_repetition": (Scope("pseudo"), ("pseudo",)),
    "editing_term": (Scope("backward", 8, ("clause_connective",)), ("backward",)),
    "cutoff": (Scope("backward", 3), ("backward",)),
}
