"""Reading one sentence left to right into segments (spec section 1): the loop, the choice of the rules that
may start at a word, and the word tests the rules share.

The rules themselves are in :mod:`.scan_actions` (turns, straight, "turn around", boundaries, modifiers) and
:mod:`.scan_places` (places, counts, distances, side locations, ends). Each takes the scanner, a position
``p`` in the sentence and whether a verb came shortly before, and returns ``(Segment, next position)`` or
None. A scanner is made per sentence (``words``: the words' normalised texts, ``masks``/``heads``: their
masks and heads, ``idx``: their Doc token indices), so nothing of one text stays on the parser.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Callable
from typing import Final

from ..pipeline.features import pick
from ..rules.lexicon import DIGIT_START, PUNCT, Lexicon, Match, bits
from . import scan_actions as actions
from . import scan_places as places
from .classes import (
    AFTER,
    AGAIN,
    ALONG_PREP,
    BEFORE,
    BOUNDARY,
    COPULA,
    COUNT_NOUN,
    DETERMINER,
    DIRECTION,
    DISCOURSE_MARKER,
    END,
    LANDMARK_PREP,
    MOTION_VERB,
    NEGATION,
    PATH_NOUN,
    PLACE_PREP,
    TURN_ADJECTIVE,
    TURN_AROUND,
    TURN_VERB,
    GrammarWords,
)
from .segments import Segment

_VERB: Final = TURN_VERB | MOTION_VERB
_ENDS_NOUN_PHRASE: Final = (
    DIRECTION
    | PLACE_PREP
    | LANDMARK_PREP
    | TURN_VERB
    | MOTION_VERB
    | NEGATION
    | BEFORE
    | AFTER
    | COPULA
    | ALONG_PREP
    | AGAIN
)


class SentenceScanner:
    """Reads one sentence into :class:`Segment` s."""

    __slots__ = (
        "lex",
        "grammar",
        "idx",
        "words",
        "masks",
        "heads",
        "doc_masks",
        "after_straight",
        "kinds",
        "_dispatch",
    )

    def __init__(
        self,
        lex: Lexicon,
        grammar: GrammarWords,
        idx: list[int],
        norms: list[str],
        masks: list[int],
        heads: list[int],
        dispatch: RuleDispatch,
    ):
        self.lex = lex
        self.grammar = grammar
        self.idx = idx
        whole = len(idx) == len(norms)  # a sentence of every token: the Doc's lists, read and never changed
        self.words: list[str] = norms if whole else [norms[i] for i in idx]
        self.masks: list[int] = masks if whole else pick(masks, idx)
        self.heads: list[int] = heads if whole else pick(heads, idx)
        self.doc_masks = masks  # every token's, the ones read through too
        self.after_straight = False
        self.kinds: set[str] = set()  # the kinds of the segments made: which sentence passes have work
        self._dispatch = dispatch

    def scan(self, landmarks: list[tuple[int, int]]) -> list[Segment]:
        """The sentence's segments; landmark spans (Doc token indices) are added to ``landmarks``."""
        w, m, h, idx, dispatch = self.words, self.masks, self.heads, self.idx, self._dispatch
        segments: list[Segment] = []
        p = 0
        verb_at: int | None = None  # position of a verb waiting for its action ("take ... the second left")
        while p < len(w):
            seg = None
            after_verb = verb_at is not None and verb_at >= p - 4
            for rule in dispatch.rules(w[p], m[p], h[p]):
                found = apply_rule(rule, self, p, after_verb)
                if found is not None:
                    seg, end = found
                    break
            else:
                if h[p] & LANDMARK_PREP:
                    seg, end = self.landmark(p, landmarks)
            if seg is None:
                if (m[p] | h[p]) & _VERB and self.is_verb(p):
                    verb_at = p
                elif not self.is_filler_word(p) and m[p] & (PUNCT | BOUNDARY):
                    verb_at = None
                p += 1
                continue
            kind = seg.kind
            if kind not in ("boundary", "skip") and verb_at is not None and seg.symbols:
                seg.first = idx[verb_at]
                if self.tells_what_was_done(verb_at):
                    seg = seg.replaced(kind="described", symbols=[])  # "you've walked straight past it"
                    kind = "described"
            if kind == "boundary" or seg.symbols or kind in ("negation", "before", "after"):
                verb_at = None
            if kind in ("distance", "tail"):
                if segments and segments[-1].symbols:  # "go straight about fifty metres": part of that phrase
                    segments[-1].tail = seg.last
                    if seg.rule == "sym.again":
                        segments[-1].again = True
            elif kind != "skip":
                segments.append(seg)
                self.kinds.add(kind)
            self.after_straight = (
                kind in ("straight", "distance") and bool(segments) and segments[-1].kind == "straight"
            )
            p = end
        return segments

    def landmark(self, p: int, landmarks: list) -> tuple[Segment | None, int]:
        """A landmark after a landmark preposition ("past the cafeteria"): no symbol, its span reported."""
        found = self.lex.match(self.words, p, "landmark_prep")
        span = self.noun_phrase(found.end) if found is not None else None
        if span is None:
            return None, p
        landmarks.append((self.idx[span[0]], self.idx[span[1] - 1]))
        return Segment("skip", self.idx[p], self.idx[span[1] - 1]), span[1]

    # -- shared by the rules ---------------------------------------------------------------------------
    def seg(self, kind: str, p: int, end: int, symbols: list[str], rule: str, value: int = 0) -> Segment:
        """A segment of the words ``p:end``."""
        return Segment(kind, self.idx[p], self.idx[end - 1], symbols, rule, value)

    def at(self, p: int, bit: int, category: str | tuple[str, ...]) -> Match | None:
        """The longest phrase of ``category`` (whose mask is ``bit``) at word ``p``; the masks say at once
        when there is none."""
        if p < len(self.words) and (self.heads[p] | self.masks[p]) & bit:
            return self.lex.match(self.words, p, category)
        return None

    def value_at(self, p: int, bit: int, category: str) -> tuple[int, int] | None:
        """``(number, length)`` of the phrase of ``category`` (ordinals, numbers) at word ``p``, if any."""
        found = self.at(p, bit, category)
        return (int(found.rule.value or 0), found.end - found.start) if found is not None else None

    def direction(self, q: int) -> str:
        """The symbol (L, R) of the direction word at ``q``."""
        found = self.at(q, DIRECTION, "direction")
        return str(found.rule.value) if found is not None else ""

    def is_verb(self, p: int) -> bool:
        mask = self.masks[p]
        return bool((mask | self.heads[p]) & _VERB) and (
            bool(mask & _VERB) or self.lex.match(self.words, p, ("turn_verb", "motion_verb")) is not None
        )

    def tells_what_was_done(self, v: int) -> bool:
        """Whether the verb at word ``v`` is in the perfect ("you've walked straight past it", "you've gone
        too far"): what the listener has done, no instruction, unless an "after"/"once"/"when" opens its
        clause ("once you've turned left at the bottom, keep going")."""
        if v == 0 or not (self.words[v - 1] in self.grammar.perfect_aux or actions.ends_subject(self, v)):
            return False  # ("you've" is a two-word subject: the tokenizer splits a lone "'ve")
        q = v - 1
        while q >= 0 and v - q <= 6 and not self.is_boundary(q):
            if (self.masks[q] | self.heads[q]) & (AFTER | BEFORE):
                return False
            q -= 1
        return True

    def marker_after(self, p: int) -> bool:
        """Whether a discourse marker read through (with its commas) stands right after word ``p``."""
        if p + 1 >= len(self.idx):
            return False
        return any(self.doc_masks[i] & DISCOURSE_MARKER for i in range(self.idx[p] + 1, self.idx[p + 1]))

    def is_verb_token(self, token: int) -> bool:
        """:meth:`is_verb` of the word that is Doc token ``token`` (False if it is not in the sentence)."""
        p = bisect_left(self.idx, token)
        return p < len(self.idx) and self.idx[p] == token and self.is_verb(p)

    def is_filler_word(self, p: int) -> bool:
        """Whether word ``p`` may stand between a verb and its action ("take the sharp left")."""
        return self.words[p] in self.grammar.verb_gap_word or bool(self.masks[p] & TURN_ADJECTIVE)

    def is_boundary(self, p: int) -> bool:
        return bool(self.masks[p] & (PUNCT | BOUNDARY))

    def noun_phrase(self, q: int) -> tuple[int, int] | None:
        """The landmark after a preposition: determiner + up to four words, not a path or count noun."""
        w, m = self.words, self.masks
        start = q
        if q < len(w) and m[q] & DETERMINER:
            q += 1
        first = q
        while q < len(w) and q - first < 4 and not self.ends_noun_phrase(q):
            q += 1
        if q == first:
            return None
        while q + 1 < len(w) and w[q] in self.grammar.landmark_and and m[q + 1] & DETERMINER:
            r = q + 2  # "past the bookshop and the food court": one landmark
            while r < len(w) and r - q < 6 and not self.ends_noun_phrase(r):
                r += 1
            if r == q + 2:
                break
            q = r
        if m[q - 1] & (PATH_NOUN | COUNT_NOUN) or w[q - 1] in self.grammar.not_landmark_head:
            return None
        return start, q

    def ends_noun_phrase(self, q: int) -> bool:
        grammar = self.grammar
        if self.is_boundary(q) or self.masks[q] & _ENDS_NOUN_PHRASE or self.words[q] in grammar.landmark_end:
            return True
        # an action starts: "you need to double back", "through the gowning room all the way"
        h = self.heads[q]
        if h & TURN_AROUND and self.lex.match(self.words, q, "turn_around") is not None:
            return True
        return bool(h & END) and self.lex.match(self.words, q, "end") is not None


#: A scanning rule: (scanner, position, a verb shortly before?) -> (segment, next position) or None.
Rule = Callable[["SentenceScanner", int, bool], "tuple[Segment, int] | None"]
#: (rule, categories its first word may have, the one-word category its first word may be in), in priority
#: order.
RULES: Final[tuple[tuple[Rule, int, str | None], ...]] = (
    (actions.boundary, bits("boundary", "scope_end", "discourse_marker"), None),
    (actions.turn_around, bits("turn_around"), None),
    (places.end_phrase, bits("end"), None),
    (places.place, bits("place_prep"), "to_place"),
    (places.count_phrase, bits("count_prep", "number"), "count_determiner"),
    (places.distance_phrase, bits("distance_vague", "approx", "number"), None),
    (places.side_location, bits("direction"), "side_prep"),
    (actions.ordinal_turn, bits("ordinal"), "ordinal_determiner"),
    (actions.turn, bits("direction", "turn_adjective"), "article"),
    (actions.straight, bits("straight", "along_prep", "motion_verb"), "follow_verb"),
    (actions.modifier, bits("repeat", "negation", "before", "after", "again"), None),
)


def apply_rule(n: int, scanner: SentenceScanner, p: int, after_verb: bool) -> tuple[Segment, int] | None:
    """``RULES[n][0](scanner, p, after_verb)``, called by name: compiled, that is a direct C call, where a
    call through the tuple goes through Python's calling convention and costs more than most rules take."""
    if n == 0:
        return actions.boundary(scanner, p, after_verb)
    if n == 1:
        return actions.turn_around(scanner, p, after_verb)
    if n == 2:
        return places.end_phrase(scanner, p, after_verb)
    if n == 3:
        return places.place(scanner, p, after_verb)
    if n == 4:
        return places.count_phrase(scanner, p, after_verb)
    if n == 5:
        return places.distance_phrase(scanner, p, after_verb)
    if n == 6:
        return places.side_location(scanner, p, after_verb)
    if n == 7:
        return actions.ordinal_turn(scanner, p, after_verb)
    if n == 8:
        return actions.turn(scanner, p, after_verb)
    if n == 9:
        return actions.straight(scanner, p, after_verb)
    if n == 10:
        return actions.modifier(scanner, p, after_verb)
    return RULES[n][0](scanner, p, after_verb)


class RuleDispatch:
    """The rules that can start on a word, as indices into :data:`RULES` in priority order: those whose
    trigger categories its phrases may start with, or whose one-word category of first words (in
    :class:`GrammarWords`) holds it (all of them for punctuation and numbers). Skipping the others saves
    most lookups and changes no result. Memoised per word (shared by all Docs: the answer depends on the
    word only)."""

    def __init__(self, grammar: GrammarWords) -> None:
        self._rules = [
            (triggers, getattr(grammar, first) if first else frozenset()) for _, triggers, first in RULES
        ]
        # word -> its rules, one memo for punctuation tokens and one for the others (keyed by the word
        # alone: a string's hash is cached, a tuple's is not)
        self._memo: dict[str, tuple[int, ...]] = {}
        self._memo_punct: dict[str, tuple[int, ...]] = {}

    def rules(self, word: str, mask: int, heads: int) -> tuple[int, ...]:
        """The rules (indices into :data:`RULES`) that may start at a word with this mask and heads."""
        memo = self._memo_punct if mask & PUNCT else self._memo
        found = memo.get(word)
        if found is None:
            every = bool(mask & (PUNCT | DIGIT_START))
            found = tuple(
                n
                for n, (triggers, first) in enumerate(self._rules)
                if every or word in first or triggers & heads
            )
            if len(memo) < 100_000:
                memo[word] = found
        return found
