"""Every mask bit the components test, one name per rule category, defined here once (see
:mod:`lang2sym.rules.lexicon`): the direction grammar's and the few the disfluency detectors read."""

from __future__ import annotations

from typing import Final

from ..rules.lexicon import BIT, Lexicon

DIRECTION: Final = BIT["direction"]
STRAIGHT: Final = BIT["straight"]
MOTION_VERB: Final = BIT["motion_verb"]
TURN_VERB: Final = BIT["turn_verb"]
ALONG_PREP: Final = BIT["along_prep"]
PATH_NOUN: Final = BIT["path_noun"]
ORDINAL: Final = BIT["ordinal"]
NUMBER: Final = BIT["number"]
COUNT_NOUN: Final = BIT["count_noun"]
COUNT_PREP: Final = BIT["count_prep"]
END: Final = BIT["end"]
TURN_AROUND: Final = BIT["turn_around"]
REPEAT: Final = BIT["repeat"]
AGAIN: Final = BIT["again"]
NEGATION: Final = BIT["negation"]
BEFORE: Final = BIT["before"]
AFTER: Final = BIT["after"]
BOUNDARY: Final = BIT["boundary"]
LANDMARK_PREP: Final = BIT["landmark_prep"]
SIDE_NOUN: Final = BIT["side_noun"]
RIGHT_ADVERB_NEXT: Final = BIT["right_adverb_next"]
TURN_NOUN: Final = BIT["turn_noun"]
TURN_ADJECTIVE: Final = BIT["turn_adjective"]
RIGHT_ADVERB_ALWAYS: Final = BIT["right_adverb_always"]
RIGHT_ADJECTIVE_NEXT: Final = BIT["right_adjective_next"]
CLAUSE_SUBJECT: Final = BIT["clause_subject"]
DISTANCE_UNIT: Final = BIT["distance_unit"]
DISTANCE_VAGUE: Final = BIT["distance_vague"]
APPROX: Final = BIT["approx"]
VERB_SUBJECT: Final = BIT["verb_subject"]
PLACE_PREP: Final = BIT["place_prep"]
DETERMINER: Final = BIT["determiner"]
COPULA: Final = BIT["copula"]
SCOPE_END: Final = BIT["scope_end"]
DISCOURSE_MARKER: Final = BIT["discourse_marker"]
MISHEARD_DETERMINER: Final = BIT["misheard_determiner"]
SIDE_TAIL: Final = BIT["side_tail"]
# the detectors'
FILLER: Final = BIT["filler"]
EDITING_TERM: Final = BIT["editing_term"]
CUTOFF: Final = BIT["cutoff"]
FUNCTION_WORD: Final = BIT["function_word"]


class GrammarWords:
    """The one-word categories the grammar reads, as sets of normalised words, from one lexicon."""

    def __init__(self, lexicon: Lexicon):
        words = lexicon.words
        self.transparent_punct = words("transparent_punct")
        self.path_of = words("path_of")
        self.to_place = words("to_place")
        self.count_determiner = words("count_determiner")
        self.indefinite_article = words("indefinite_article")
        self.count_more = words("count_more")
        self.turn_word = words("turn_word")
        self.one = words("one")
        self.side_prep = words("side_prep")
        self.side_intensifier = words("side_intensifier")
        self.hand_tail_start = words("hand_tail_start")
        self.joining_hyphen = words("joining_hyphen")
        self.ordinal_determiner = words("ordinal_determiner")
        self.ordinal_turn_tail = words("ordinal_turn_tail")
        self.ordinal_side_prep = words("ordinal_side_prep")
        self.article = words("article")
        self.turn_tail = words("turn_tail")
        self.leave_form = words("leave_form")
        self.right_correct_before = words("right_correct_before")
        self.right_adverb_after_turn = words("right_adverb_after_turn")
        self.turn_before_adverb = words("turn_before_adverb")
        self.along_goal = words("along_goal")
        self.follow_verb = words("follow_verb")
        self.way_prep = words("way_prep")
        self.way_noun = words("way_noun")
        self.continue_verb = words("continue_verb")
        self.continue_needs_particle = words("continue_needs_particle")
        self.continue_particle = words("continue_particle")
        self.clause_preposition = words("clause_preposition")
        self.verb_gap_word = words("verb_gap_word")
        self.landmark_and = words("landmark_and")
        self.not_landmark_head = words("not_landmark_head")
        self.landmark_end = words("landmark_end")
        self.negation_or = words("negation_or")
