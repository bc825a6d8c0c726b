"""The rule-based direction parser: fluent words -> action phrases with symbols (spec section 1).

It reads one sentence at a time, left to right, and cuts it into *segments* (:mod:`.scan`): actions (with
symbols), modifiers (negation, "twice", "before"/"after" clauses), boundaries ("and", "then", commas) and
non-actions (side locations, landmarks, "right" as an adverb). Then the sentence passes of :mod:`.passes`
run on the segments: negation, bare ordinals, merging, repetition, reordering.

Word classes come from the lexicon (``lang2sym/symbolizer/data/lexicon.jsonl``); the grammar is code. Rule
ids (``sym.*``) name the grammar rule that made each phrase.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..pipeline.features import TokenFeatures
from ..rules.lexicon import Lexicon
from . import joins, passes
from .classes import GrammarWords
from .scan import RuleDispatch, SentenceScanner
from .segments import NOT_ACTIONS, ParseResult, Phrase


class DirectionParser:
    """Parses sentences (lists of Doc token indices) into :class:`Phrase` s. Keeps no state of a text:
    one parser may parse for several threads at once."""

    def __init__(self, lexicon: Lexicon):
        self.lex = lexicon
        self.words = GrammarWords(lexicon)
        self._dispatch = RuleDispatch(self.words)

    def parse(
        self, f: TokenFeatures, sentences: Sequence[list[int]], hints: Sequence[tuple[int, str]] = ()
    ) -> ParseResult:
        """Parse each sentence of the Doc whose features are ``f``; ``hints`` are (token index, direction)
        of repaired-away directions that a bare ordinal after them may inherit ("second left, no, third")."""
        phrases: list[Phrase] = []
        landmarks: list[tuple[int, int]] = []
        hint_list = sorted(hints)
        for idx in sentences:
            scanner = SentenceScanner(self.lex, self.words, idx, f.norms, f.masks, f.heads, self._dispatch)
            segments = scanner.scan(landmarks)
            kinds = scanner.kinds
            if "negation" in kinds:
                segments = passes.negate(
                    segments,
                    hint_list,
                    scanner.idx,
                    scanner.words,
                    self.words.negation_or,
                    self.words.negation_complement,
                )
            if "bare_ordinal" in kinds:
                segments = passes.inherit_bare_ordinals(segments, hint_list)
            segments = passes.merge(segments)
            if "turn_around" in kinds:
                segments = joins.join_turn_arounds(segments, self.words.turn_around_joiner)
            if "straight" in kinds:
                segments = joins.turn_into_way(segments, scanner.is_verb_token)
            if "end" in kinds or "location" in kinds:
                segments = joins.straight_to_end(segments)
            if "count" in kinds:
                segments = joins.skip_then_ordinal(segments)
            if "repeat" in kinds:
                segments = passes.repeat(segments)
            if "before" in kinds or "after" in kinds:
                segments = passes.reorder(segments)
            for s in segments:
                if s.symbols and s.kind not in NOT_ACTIONS:
                    phrases.append(Phrase(tuple(s.symbols), s.first, s.last, s.rule, s.tail))
        return ParseResult(phrases, landmarks)
