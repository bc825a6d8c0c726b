"""The rule-based direction parser: fluent words -> action phrases with symbols (spec section 1).

It reads one sentence at a time, left to right, and cuts it into *units*: actions (with symbols),
modifiers (negation, "twice", "before"/"after" clauses), boundaries ("and", "then", commas) and
non-actions (side locations, landmarks, "right" as an adverb). Then, within each sentence:

1. negation drops the next action of its clause, remembering its direction for "the second one";
2. adjacent straight actions merge ("go straight past two intersections" = U U, "go to the end" = U*),
   and a place after a turn moves before it ("turn left at the end" = U* L);
3. "twice"/"three times" repeat the action before them;
4. "before you X, Y" and "Y after you X" are put in execution order.

Word classes come from the lexicon (``lang2sym/symbolizer/data/lexicon.jsonl``); this module holds only
the grammar. Rule ids (``sym.*``) name the grammar rule that made each phrase.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right, insort
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from ..lexicon import Lexicon

STRAIGHT_KINDS = ("straight", "end", "count")
_BOUNDARY_CATS = frozenset({"boundary", "scope_end", "discourse_marker"})


@dataclass(frozen=True)
class Word:
    """A token the parser sees: its index in the Doc, its normalised text, whether it is punctuation."""

    i: int
    text: str
    punct: bool = False


@dataclass
class Unit:
    """A piece of a sentence. Actions carry symbols; ``first``/``last`` are Doc token indices."""

    kind: str
    first: int
    last: int
    symbols: list[str] = field(default_factory=list)
    rule: str = ""
    value: int = 0
    tail: int = -1  # last token of the phrase with a distance after it ("go straight about 50 m")
    times: int = 1  # how often the phrase's own symbols are repeated ("twice"): symbols = own * times


@dataclass(frozen=True)
class Phrase:
    """An action phrase: its symbols in execution order and the Doc tokens it spans."""

    symbols: tuple[str, ...]
    first: int
    last: int
    rule: str
    tail: int = -1

    @property
    def end(self) -> int:
        """Last token including a trailing distance."""
        return max(self.last, self.tail)


@dataclass
class ParseResult:
    phrases: list[Phrase]
    landmarks: list[tuple[int, int]]


class DirectionParser:
    """Parses sentences of fluent :class:`Word` s into :class:`Phrase` s."""

    def __init__(self, lexicon: Lexicon):
        self.lex = lexicon
        self._rules = self._rule_table()
        self._candidates: dict[tuple[str, bool], tuple] = {}

    # -- public ------------------------------------------------------------------------------------
    def parse(
        self, sentences: Sequence[Sequence[Word]], hints: Sequence[tuple[int, str]] = ()
    ) -> ParseResult:
        """Parse each sentence; ``hints`` are (token index, direction) of repaired-away directions that a
        bare ordinal after them may inherit ("second left, no, third")."""
        phrases: list[Phrase] = []
        landmarks: list[tuple[int, int]] = []
        hint_list = sorted(hints)
        for sentence in sentences:
            units = self._scan(list(sentence), landmarks)
            units = self._apply_negation(units, hint_list)
            units = self._inherit_bare_ordinals(units, hint_list)
            units = self._merge(units)
            units = self._repeat(units)
            units = self._reorder(units)
            for u in units:
                if u.symbols and u.kind not in ("boundary", "negation", "repeat", "before", "after"):
                    phrases.append(Phrase(tuple(u.symbols), u.first, u.last, u.rule, u.tail))
        return ParseResult(phrases, landmarks)

    # -- scanning ----------------------------------------------------------------------------------
    def _scan(self, words: list[Word], landmarks: list) -> list[Unit]:
        self._w = [w.text for w in words]
        self._words = words
        units: list[Unit] = []
        self._after_straight = False
        p = 0
        verb_at: int | None = None  # position of a verb waiting for its action ("take ... the second left")
        while p < len(words):
            unit, end = self._match(p, verb_at, landmarks)
            if unit is None:
                if self._is_verb(p):
                    verb_at = p
                elif not self._is_filler_word(p):
                    verb_at = None if self._is_boundary(p) else verb_at
                p += 1
                continue
            if unit.kind not in ("boundary", "skip") and verb_at is not None and unit.symbols:
                unit.first = words[verb_at].i
            if unit.kind == "boundary" or unit.symbols or unit.kind in ("negation", "before", "after"):
                verb_at = None
            if unit.kind in ("distance", "tail"):
                if units and units[-1].symbols:  # "go straight about fifty metres": part of that phrase
                    units[-1].tail = unit.last
            elif unit.kind != "skip":
                units.append(unit)
            self._after_straight = (
                unit.kind in ("straight", "distance") and bool(units) and units[-1].kind == "straight"
            )
            p = end
        return units

    def _match(self, p: int, verb_at: int | None, landmarks: list) -> tuple[Unit | None, int]:
        w, words = self._w, self._words
        after_verb = verb_at is not None and verb_at >= p - 4
        for method in self._rules_for(w[p], words[p].punct):
            found = method(p, after_verb)
            if found is not None:
                return found
        if "landmark_prep" in self.lex.first_categories(w[p]):
            found = self.lex.match(w, p, "landmark_prep")
            span = self._noun_phrase(found.end) if found is not None else None
            if span is not None:
                landmarks.append((words[span[0]].i, words[span[1] - 1].i))
                return Unit("skip", words[p].i, words[span[1] - 1].i), span[1]
        return None, p

    def _rules_for(self, word: str, punct: bool) -> tuple:
        """The rules that can start on ``word``: those whose trigger categories it has, or whose literal first
        words it is (all for punctuation and numbers). Skipping the others saves most lookups and changes
        no result. Memoised per word."""
        key = (word, punct)
        found = self._candidates.get(key)
        if found is None:
            cats = self.lex.first_categories(word)
            every = punct or word[:1].isdigit()
            found = tuple(
                method
                for method, triggers, literals in self._rules
                if every or word in literals or not triggers.isdisjoint(cats)
            )
            if len(self._candidates) < 100_000:
                self._candidates[key] = found
        return found

    def _rule_table(self):
        """(rule, categories its first word may have, literal first words), in priority order."""
        return (
            (self._boundary, _BOUNDARY_CATS, frozenset()),
            (self._turn_around, frozenset({"turn_around"}), frozenset()),
            (self._end, frozenset({"end"}), frozenset()),
            (self._location, frozenset({"place_prep"}), frozenset({"to"})),
            (self._count, frozenset({"count_prep", "number"}), frozenset({"the", "another"})),
            (self._distance, frozenset({"distance_vague", "approx", "number"}), frozenset()),
            (self._side_location, frozenset({"direction"}), frozenset({"on", "to", "at", "from", "in"})),
            (self._ordinal_turn, frozenset({"ordinal"}), frozenset({"the", "your", "a", "that"})),
            (self._turn, frozenset({"direction", "turn_adjective"}), frozenset({"a", "an", "the"})),
            (self._straight, frozenset({"straight", "along_prep", "motion_verb"}), frozenset({"follow"})),
            (self._modifier, frozenset({"repeat", "negation", "before", "after", "again"}), frozenset()),
        )

    # Each rule below returns (Unit, next position) or None.
    def _boundary(self, p: int, after_verb: bool):
        word = self._words[p]
        if word.punct:
            if word.text in ("-", "'", '"', "(", ")"):
                return Unit("skip", word.i, word.i), p + 1
            return Unit("boundary", word.i, word.i, rule=word.text), p + 1
        if self._w[p] == "next" and self._ordinal_turn(p, after_verb) is not None:
            return None
        found = self.lex.match(self._w, p, ("boundary", "scope_end", "discourse_marker"))
        if found is None:
            return None
        if self._w[p] in ("right", "left"):  # "right so" is a marker, "right" alone is decided later
            return None
        return Unit("boundary", word.i, self._words[found.end - 1].i, rule=self._w[p]), found.end

    def _turn_around(self, p: int, after_verb: bool):
        found = self.lex.match(self._w, p, "turn_around")
        if found is None:
            return None
        return self._unit("turn_around", p, found.end, ["D"], "sym.turn_around"), found.end

    def _end(self, p: int, after_verb: bool):
        found = self.lex.match(self._w, p, "end")
        if found is None:
            return None
        end = self._skip_of_path(found.end)
        kind = "location" if found.rule.value == "at" else "end"
        return self._unit(kind, p, end, ["U*"], "sym.end"), end

    def _skip_of_path(self, q: int) -> int:
        """Skip "of the (long) hall" after an end phrase."""
        w = self._w
        if q < len(w) and w[q] == "of":
            r = q + 1
            if r < len(w) and self.lex.is_word(w[r], "determiner"):
                r += 1
            for extra in range(3):
                if r + extra < len(w) and self.lex.is_word(w[r + extra], "path_noun", "count_noun"):
                    return r + extra + 1
        elif q < len(w) and self.lex.is_word(w[q], "path_noun"):
            return q + 1
        return q

    def _location(self, p: int, after_verb: bool):
        """ "at the second intersection" = U then the turn; "after the second intersection" = U U."""
        w = self._w
        prep = self.lex.match(w, p, "place_prep")
        to = w[p] == "to" and after_verb
        if prep is None and not to:
            return None
        q = prep.end if prep is not None else p + 1
        if q < len(w) and self.lex.is_word(w[q], "determiner"):
            q += 1
        ordinal = self.lex.value(w, q, "ordinal")
        if ordinal is None:
            if prep is not None and w[p] == "at" and q < len(w) and self.lex.is_word(w[q], "count_noun"):
                return self._unit("location", p, q + 1, [], "sym.at_intersection"), q + 1
            return None
        n, size = int(ordinal[0]), ordinal[1]
        r = q + size
        if r >= len(w) or not self.lex.is_word(w[r], "count_noun"):
            return None
        passed = w[p] in ("after", "past")
        count = n if passed else n - 1
        rule = "sym.after_nth" if passed else "sym.at_nth"
        return self._unit("location", p, r + 1, ["U"] * count, rule, value=count), r + 1

    def _count(self, p: int, after_verb: bool):
        """ "past two intersections", "for three blocks", "skip two turns" = N x U."""
        w = self._w
        prep = self.lex.match(w, p, "count_prep")
        q = prep.end if prep is not None else p
        if prep is None and not (after_verb or self._after_straight):
            return None  # "two blocks" counts only after a verb: "go straight two blocks"
        det = q < len(w) and w[q] in ("the", "another")
        if det:
            q += 1
        number = self.lex.value(w, q, "number")
        if number is not None and not (det and w[q] in ("a", "an")):
            n, size = int(number[0]), number[1]
            r = q + size
            if r < len(w) and w[r] == "more":
                r += 1
            if r < len(w) and self.lex.is_word(w[r], "count_noun"):
                return self._unit("count", p, r + 1, ["U"] * n, "sym.count", value=n), r + 1
            return None
        if prep is None:
            return None
        ordinal = self.lex.value(w, q, "ordinal") if det else None
        if (
            ordinal is not None
            and q + ordinal[1] < len(w)
            and self.lex.is_word(w[q + ordinal[1]], "count_noun")
        ):
            n = int(ordinal[0])
            r = q + ordinal[1] + 1
            return self._unit("count", p, r, ["U"] * n, "sym.count_ordinal", value=n), r
        if det and q < len(w) and self.lex.is_word(w[q], "count_noun") and w[q] not in ("turn", "turning"):
            return self._unit("count", p, q + 1, ["U"], "sym.count_one", value=1), q + 1
        return None

    def _distance(self, p: int, after_verb: bool):
        """ "about fifty metres", "a bit": a distance adds no symbol (it joins the phrase before it)."""
        w = self._w
        found = self.lex.match(w, p, "distance_vague")
        if found is not None:
            return self._unit("distance", p, found.end, [], "sym.distance"), found.end
        q = p
        approx = self.lex.match(w, q, "approx")
        if approx is not None:
            q = approx.end
        number = self.lex.value(w, q, "number")
        if number is None:
            if q < len(w) and w[q].replace(".", "", 1).isdigit():
                number = (0, 1)
            else:
                return None
        r = q + number[1]
        if r < len(w) and self.lex.is_word(w[r], "distance_unit"):
            return self._unit("distance", p, r + 1, [], "sym.distance"), r + 1
        return None

    def _side_location(self, p: int, after_verb: bool):
        """ "on your left", "to the right" (not after a turn verb), "left-hand side", "the left side"."""
        w = self._w
        if w[p] in ("on", "to", "at", "from", "in"):
            q = p + 1
            if q < len(w) and self.lex.is_word(w[q], "determiner"):
                q += 1
            elif w[q : q + 2] == ["you", "'re"]:  # a speech-recogniser "on you're left"
                q += 2
            if q < len(w) and w[q] in ("very", "far"):
                q += 1
            if q >= len(w) or not self.lex.is_word(w[q], "direction"):
                return None
            end = self._side_tail(q + 1)
            if w[p] == "to" and after_verb and end == q + 1:
                direction = self.lex.value(w, q, "direction")[0]
                return self._unit("turn", p, q + 1, [direction], "sym.turn_to"), q + 1
            return self._unit("skip", p, end, [], "sym.side"), end
        if self.lex.is_word(w[p], "direction"):
            end = self._side_tail(p + 1)
            if end > p + 1:
                return self._unit("skip", p, end, [], "sym.side"), end
        return None

    def _side_tail(self, q: int) -> int:
        """Past "-hand side", "hand side", "side" after a direction word."""
        w = self._w
        if q < len(w) and w[q] == "-":
            q += 1
            if q < len(w) and w[q] == "hand":
                q += 1
                if q < len(w) and w[q] in ("side", "sides"):
                    q += 1
                return q
            return q - 1
        if q < len(w) and w[q] in ("hand", "handed"):
            q += 1
        if q < len(w) and w[q] in ("side", "sides", "wall"):
            q += 1
        return q

    def _ordinal_turn(self, p: int, after_verb: bool):
        """ "the second left" / "the 2nd turn on the right" = (N-1) x U then the turn."""
        w = self._w
        q = p
        if q < len(w) and w[q] in ("the", "your", "a", "that"):
            q += 1
        ordinal = self.lex.value(w, q, "ordinal")
        if ordinal is None:
            return None
        n = int(ordinal[0])
        r = q + ordinal[1]
        if r < len(w) and w[r] == "-":
            r += 1
        if r < len(w) and self.lex.is_word(w[r], "direction"):
            if self._side_tail(r + 1) > r + 1 and not (r + 1 < len(w) and w[r + 1] in ("hand", "-")):
                return None
            direction = self.lex.value(w, r, "direction")[0]
            end = r + 1
            if end < len(w) and w[end] in ("-", "hand") and end + 1 < len(w):
                end = self._side_tail(end)
            while end < len(w) and w[end] in ("turn", "turning", "one", "hand", "corridor", "hallway"):
                end += 1
            return self._unit("ordinal_turn", p, end, ["U"] * (n - 1) + [direction], "sym.ordinal"), end
        # "the second turn on the left", "the third corridor to the right", "the second on the left"
        s = r
        while s < len(w) and s < r + 2 and self.lex.is_word(w[s], "turn_noun"):
            s += 1
        if s < len(w) and w[s] in ("on", "to"):
            t = s + 1
            if t < len(w) and self.lex.is_word(w[t], "determiner"):
                t += 1
            if t < len(w) and self.lex.is_word(w[t], "direction"):
                direction = self.lex.value(w, t, "direction")[0]
                end = self._side_tail(t + 1)
                return self._unit(
                    "ordinal_turn", p, end, ["U"] * (n - 1) + [direction], "sym.ordinal_turn_on"
                ), end
            return None
        if s < len(w) and self.lex.is_word(w[s], "side_noun") and w[s] != "one":
            return None
        if s > r and w[s - 1] not in ("one", "turn", "turning"):
            return None
        if w[q] == "next" and not (q > p or s > r):
            return None  # "next, turn left" is a connective, not an ordinal
        # "the second one": the direction comes from a negated or repaired phrase, if any
        return self._unit("bare_ordinal", p, max(s, r), [], "sym.ordinal_inherited", value=n), max(s, r)

    def _turn(self, p: int, after_verb: bool):
        """ "turn left", "take a right", "hang a left", "then a right", "left again"."""
        w = self._w
        q = p
        if w[q] in ("a", "an", "the") and q + 1 < len(w):
            q += 1
        while q < len(w) and self.lex.is_word(w[q], "turn_adjective") and q + 1 < len(w):
            q += 1
        if not self.lex.is_word(w[q], "direction"):
            return None
        if not self._is_turn_word(q, after_verb or q > p):
            return None
        direction = self.lex.value(w, q, "direction")[0]
        end = q + 1
        while end < len(w) and w[end] in ("turn", "turning", "here", "hand", "now"):
            end += 1
        return self._unit("turn", p, end, [direction], "sym.turn"), end

    def _is_turn_word(self, q: int, in_turn_slot: bool) -> bool:
        """Whether the direction word at ``q`` is a turn, not an adverb ("right there") or verb ("you left").

        After a turn verb it is a turn ("turn right at the lift"); after "then" or a comma, unless an adverb
        follows ("then right there"); elsewhere, unless a preposition follows ("the lift right after it").
        """
        w = self._w
        nxt = w[q + 1] if q + 1 < len(w) else ""
        prev = w[q - 1] if q > 0 else ""
        if w[q] in ("left", "lefts"):
            return not (prev and self.lex.is_word(prev, "verb_subject") and not in_turn_slot)
        if nxt in ("turn", "turning"):
            return True  # "then is right turn", "it's a left turn"
        if nxt and self.lex.is_word(nxt, "right_adjective_next"):
            return False  # "the right way": correct
        if prev and (self.lex.is_word(prev, "copula") or prev in ("all", "that", "thats", "you", "alright")):
            return False  # "it's right after the lift", "that's right"
        if q == 0 and nxt == "," and self._opens_talk(q + 2):
            return False  # "Right, so you go straight...": a discourse marker
        if in_turn_slot:
            # "go right ahead" is straight on; "turn right now", "take a right now" are turns
            return nxt not in ("ahead", "away", "now") or prev in ("turn", "turning", "a", "hang", "bear")
        if nxt and self.lex.is_word(nxt, "right_adverb_always"):
            return False
        if prev and self.lex.is_word(prev, "boundary") and not self._words[q - 1].punct:
            return True  # "then right at the corner"; after a bare comma a preposition still makes an adverb
        return not (nxt and self.lex.is_word(nxt, "right_adverb_next"))

    def _opens_talk(self, r: int) -> bool:
        """Whether word ``r`` starts an utterance rather than a list of directions ("so", "you", "okay")."""
        w = self._w
        return r < len(w) and self.lex.is_word(w[r], "discourse_marker", "clause_subject")

    def _straight(self, p: int, after_verb: bool):
        """ "go straight", "forward", "down the hall", "follow the corridor", "keep going"."""
        w = self._w
        found = self.lex.match(w, p, "straight")
        if found is not None:
            return self._unit("straight", p, found.end, ["U"], "sym.straight"), found.end
        if (
            self.lex.is_word(w[p], "along_prep")
            and p > 0
            and self.lex.is_word(w[p - 1], "motion_verb")
            and p + 1 < len(w)
            and w[p + 1] in ("to", "towards", "toward", "till", "until")
        ):
            # "go down to the main gallery", "walk up to the desk": along the way to a landmark
            return self._unit("straight", p, p + 1, ["U"], "sym.along"), p + 1
        if self.lex.is_word(w[p], "along_prep") or w[p] == "follow":
            q = p + 1
            if q < len(w) and self.lex.is_word(w[q], "determiner"):
                q += 1
            for extra in range(3):
                r = q + extra
                if r < len(w) and self.lex.is_word(w[r], "path_noun"):
                    if w[p] in ("up", "through") and not after_verb and w[r] == "way":
                        return None
                    return self._unit("straight", p, r + 1, ["U"], "sym.along"), r + 1
                if r >= len(w) or self._is_boundary(r) or self.lex.is_word(w[r], "direction"):
                    break
                if self.lex.match(w, r, "end") is not None:
                    break  # "straight down all the way": the end phrase is its own unit
            return None
        found = self.lex.match(w, p, "motion_verb")
        if found is not None and w[p] in ("keep", "continue", "carry", "proceed", "keep going"):
            end = found.end
            if found.end - p == 1 and w[p] in ("keep", "carry"):
                if end < len(w) and w[end] in ("going", "walking", "on", "moving"):
                    end += 1
                else:
                    return None
            nxt = w[end] if end < len(w) else ""
            if nxt and (self.lex.is_word(nxt, "direction") or nxt in ("to", "left", "right")):
                return None
            return self._unit("straight", p, end, ["U"], "sym.continue"), end
        return None

    def _modifier(self, p: int, after_verb: bool):
        w = self._w
        for category, kind in (
            ("repeat", "repeat"),
            ("negation", "negation"),
            ("before", "before"),
            ("after", "after"),
        ):
            found = self.lex.match(w, p, category)
            if found is None:
                continue
            if kind in ("before", "after"):
                if w[p] not in ("before", "after"):
                    return None
                nxt = w[found.end] if found.end < len(w) else ""
                if not (nxt and self.lex.is_word(nxt, "clause_subject")):
                    return None
            value = int(found.rule.value) if kind == "repeat" else 0
            return self._unit(kind, p, found.end, [], f"sym.{kind}", value=value), found.end
        found = self.lex.match(w, p, "again")
        if found is not None:  # "left again": part of the phrase before it, if any
            return self._unit("tail", p, found.end, [], "sym.again"), found.end
        return None

    # -- helpers -------------------------------------------------------------------------------------
    def _unit(self, kind: str, p: int, end: int, symbols: list[str], rule: str, value: int = 0) -> Unit:
        return Unit(kind, self._words[p].i, self._words[end - 1].i, symbols, rule, value)

    def _is_verb(self, p: int) -> bool:
        return self.lex.is_word(self._w[p], "turn_verb", "motion_verb") or (
            self.lex.match(self._w, p, ("turn_verb", "motion_verb")) is not None
        )

    def _is_filler_word(self, p: int) -> bool:
        return self._w[p] in ("a", "an", "the", "your", "to", "you", "then") or self.lex.is_word(
            self._w[p], "turn_adjective"
        )

    def _is_boundary(self, p: int) -> bool:
        return self._words[p].punct or self.lex.is_word(self._w[p], "boundary")

    def _noun_phrase(self, q: int) -> tuple[int, int] | None:
        """The landmark after a preposition: determiner + up to four words, not a path or count noun."""
        w = self._w
        start = q
        if q < len(w) and self.lex.is_word(w[q], "determiner"):
            q += 1
        first = q
        while q < len(w) and q - first < 4 and not self._ends_noun_phrase(q):
            q += 1
        if q == first:
            return None
        while q + 1 < len(w) and w[q] in ("and", "or") and self.lex.is_word(w[q + 1], "determiner"):
            r = q + 2  # "past the bookshop and the food court": one landmark
            while r < len(w) and r - q < 6 and not self._ends_noun_phrase(r):
                r += 1
            if r == q + 2:
                break
            q = r
        if self.lex.is_word(w[q - 1], "path_noun", "count_noun") or w[q - 1] in ("end", "way"):
            return None
        return start, q

    def _ends_noun_phrase(self, q: int) -> bool:
        word = self._w[q]
        return (
            self._is_boundary(q)
            or self.lex.is_word(word, "direction", "place_prep", "landmark_prep", "turn_verb", "motion_verb")
            or self.lex.is_word(word, "negation", "before", "after", "copula", "along_prep")
            or word
            in ("on", "of", "in", "and", "then", "you", "it", "which", "that", "where", "i", "till", "until")
            or word == "end"  # "go up to the end there": the end of a corridor is no landmark
        )

    # -- sentence-level rules ----------------------------------------------------------------------
    @staticmethod
    def _clauses(units: list[Unit]) -> list[list[int]]:
        """Indices of the units of each clause (between boundaries)."""
        clauses: list[list[int]] = [[]]
        for n, u in enumerate(units):
            if u.kind == "boundary":
                clauses.append([])
            else:
                clauses[-1].append(n)
        return clauses

    def _apply_negation(self, units: list[Unit], hints: list) -> list[Unit]:
        """A negation drops the next action of its clause, and the ones joined to it by "or"/"nor"."""
        out = list(units)
        ors: list[int] | None = None  # token indices of "or"/"nor" in this sentence, built when needed
        for clause in self._clauses(units):
            # Before clause position ``resume`` an earlier negation left no action standing: the next
            # negation need not look there again (keeps "don't don't don't ... turn left" linear).
            resume = 0
            for pos, n in enumerate(clause):
                if out[n].kind != "negation":
                    continue
                negated: Unit | None = None
                q = max(pos + 1, resume)
                while q < len(clause):
                    m = clause[q]
                    if not (out[m].symbols or out[m].kind == "bare_ordinal"):
                        q += 1
                        continue
                    if negated is not None:
                        if ors is None:
                            ors = [w.i for w in self._words if w.text in ("or", "nor")]
                        if not _any_between(ors, negated.last, out[m].first):
                            break  # "don't take the first left or the second": both negated
                    turns = [s for s in out[m].symbols if s in ("L", "R")]
                    if turns:
                        insort(hints, (out[m].last, turns[-1]))
                    negated = out[m] = replace(out[m], kind="negated", symbols=[])
                    q += 1
                resume = q
        return out

    def _inherit_bare_ordinals(self, units: list[Unit], hints: list) -> list[Unit]:
        """ "the second one" takes the direction of the last negated or repaired-away turn before it."""
        out = []
        for u in units:
            if u.kind == "bare_ordinal":
                before = bisect_left(hints, (u.first,))  # hints are sorted: those before token u.first
                if before:
                    direction = hints[before - 1][1]
                    u = replace(u, kind="ordinal_turn", symbols=["U"] * (u.value - 1) + [direction])
            out.append(u)
        return out

    def _merge(self, units: list[Unit]) -> list[Unit]:
        out: list[Unit] = []
        # Index in ``out`` of the last unit that is not a comma (everything after it is commas), kept as
        # ``out`` grows so that looking back past commas costs nothing (a text of commas stays linear).
        last = -1
        for u in units:
            prev = out[-1] if out else None
            if prev is not None and prev.symbols and u.symbols:
                merged = self._merge_pair(prev, u)
                if merged is not None:
                    out[-1] = merged
                    last = len(out) - 1
                    continue
            if self._elaborates(out, last, u):
                # "head straight along the concourse, past the shops, all the way to the end": one U*;
                # "go straight for about forty metres, past four junctions": the count replaces the U;
                # "walk all the way down this corridor, past the toilets, right to the end": one U*
                while out[-1].kind == "boundary":
                    out.pop()
                out[-1] = replace(u, first=out[-1].first)
                last = len(out) - 1
                continue
            place = last if last >= 0 and out[last].kind == "location" else None
            if place is not None and u.kind in ("turn", "ordinal_turn", "turn_around"):
                # "at the end (of the hall), turn left" = U* L; "after the first intersection, turn left"
                # = U L: one action phrase, whose place comes first
                del out[place + 1 :]
                out[place] = replace(
                    u,
                    kind="located_turn",
                    symbols=out[place].symbols + u.symbols,
                    rule=out[place].rule,
                    first=out[place].first,
                )
                last = place
                continue
            out.append(u)
            if not _is_comma(u):
                last = len(out) - 1
        # "at the end" without a turn is where a place is ("the lab is at the end"), not an instruction
        return [replace(u, symbols=[]) if u.kind == "location" and u.symbols == ["U*"] else u for u in out]

    @staticmethod
    def _elaborates(out: list[Unit], j: int, u: Unit) -> bool:
        """Whether ``u`` (an end or a count) only elaborates the straight phrase ``out[j]`` before it, past
        commas (``j`` is the last unit of ``out`` that is not a comma)."""
        if j == len(out) - 1 or j < 0:
            return False
        return (u.kind in ("end", "count") and out[j].kind == "straight") or (u.kind == out[j].kind == "end")

    @staticmethod
    def _merge_pair(a: Unit, b: Unit) -> Unit | None:
        span = {"first": min(a.first, b.first), "last": max(a.last, b.last)}
        if a.kind in STRAIGHT_KINDS and b.kind in STRAIGHT_KINDS:
            # U* wins; a count replaces the phrase's single U; two plain U are one.
            if "end" in (a.kind, b.kind):
                keep = a if a.kind == "end" else b
            elif "count" in (a.kind, b.kind):
                keep = a if a.kind == "count" else b
            else:
                keep = a
            return replace(keep, **span)
        if a.kind == "straight" and b.kind == "location" and b.symbols != ["U*"]:
            return replace(b, **span)  # "go straight to the second intersection"
        if a.kind in ("turn", "ordinal_turn") and b.kind == "location":
            # "turn left at the end" / "turn left at the second intersection": the place comes first
            return replace(a, kind="located_turn", symbols=b.symbols + a.symbols, rule=b.rule, **span)
        if a.kind == "location" and b.kind == "turn":
            return replace(b, kind="located_turn", symbols=a.symbols + b.symbols, rule=a.rule, **span)
        return None

    def _repeat(self, units: list[Unit]) -> list[Unit]:
        """ "twice"/"three times" repeat the last action of their clause. A second count of the same
        action replaces the first ("turn left twice three times": a self-correction, L L L); counts never
        multiply, so a run of them cannot blow the symbols up."""
        out: list[Unit] = []
        target: Unit | None = None  # the last unit with symbols since the last boundary
        for u in units:
            if u.kind == "repeat":
                if target is not None:
                    own = target.symbols[: len(target.symbols) // target.times]
                    if target.times == 1:
                        target.rule = target.rule + "+sym.repeat"
                    target.times = max(u.value, 1)
                    target.symbols = own * target.times
                    target.last = max(target.last, u.last)
                continue
            out.append(u)
            if u.kind == "boundary":
                target = None
            elif u.symbols:
                target = u
        return out

    def _reorder(self, units: list[Unit]) -> list[Unit]:
        """Fronted "before you X, Y" -> Y X; "Y after you X" -> X Y."""
        clauses = self._clauses(units)
        order: list[list[int]] = [list(c) for c in clauses]
        for c, clause in enumerate(clauses):
            kinds = [units[n].kind for n in clause]
            if "before" in kinds and kinds.index("before") == self._first_content(units, clause):
                k = kinds.index("before")
                actions = [pos for pos in range(k + 1, len(clause)) if units[clause[pos]].symbols]
                if len(actions) >= 2:  # "before you turn right you must go straight": one clause
                    cut = actions[0] + 1
                    order[c] = clause[cut:] + clause[:cut]
                elif c + 1 < len(clauses):
                    order[c], order[c + 1] = order[c + 1], order[c]
                break
            if "after" in kinds:
                k = kinds.index("after")
                head = [n for n in clause[:k] if units[n].symbols]
                if head:
                    order[c] = clause[k:] + clause[:k]
                elif (
                    k == self._first_content(units, clause)
                    and c > 0
                    and any(units[n].symbols for n in order[c - 1])
                    and sum(1 for n in clause if units[n].symbols) == 1
                ):  # "turn right, after you go straight"; not "then after you walk ahead bear left"
                    order[c - 1], order[c] = order[c], order[c - 1]
                    break
        return [units[n] for clause in order for n in clause]

    @staticmethod
    def _first_content(units: list[Unit], clause: list[int]) -> int:
        for pos, n in enumerate(clause):
            if units[n].kind != "skip":
                return pos
        return -1


def _is_comma(u: Unit) -> bool:
    return u.kind == "boundary" and u.rule == ","


def _any_between(positions: list[int], a: int, b: int) -> bool:
    """Whether a sorted list of token indices holds one strictly between ``a`` and ``b``."""
    k = bisect_right(positions, a)
    return k < len(positions) and positions[k] < b
