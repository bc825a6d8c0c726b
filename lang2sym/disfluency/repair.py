"""Repair detector: speech repairs with an editing term, repetitions, rough copies and cut-off words.

A repair is reparandum + interregnum + repair ("take a left, no, a right"). The editing term (and any
fillers and discourse markers next to it: "oh no", "yeah sorry") is the interregnum; the repair starts at the
first word after it. Where the reparandum starts is found the way listeners find it, by the repair's first
word (spec section 2, "Repairs"):

1. *rough copy*: the same word earlier in the clause ("take a right uh I mean take a left");
2. *same class*: a word that can stand in its place (left/right, second/third, who/what, go/turn), with the
   words of that class right before it ("San Jose no Tymnet");
3. a question begun again ("Sophocles demonstrated or uh why does..."): from the start of the sentence;
4. otherwise the content words just before the editing term, no more of them than the repair has.

Without an editing term, three more shapes are repairs: a filler between two words of a class that replace
each other ("Germany er Bavaria", "in 1759 er 1758") or before a new question ("What is er when are..."); a
*rough copy* whose repair repeats the reparandum's first words and then goes another way ("we should we
must", "it's not uh it isn't"); and a cut-off word ("j--"). Repetitions ("the the", "you kn you know",
"for the, for the") are found last.
"""

from __future__ import annotations

from bisect import bisect_left

from spacy.tokens import Doc

from ..docview import first_from, last_before, view
from ..lexicon import Lexicon
from .base import RawRepair, covered, word_indices

WINDOW = 8  # words searched back for the reparandum's start
REPEAT_MAX = 6  # longest repeated stretch, in words ("I like the feel of it, I like the feel of it")
# longest reparandum of a rough copy, in words ("you're going round that | you're going round the")
ROUGH_MAX = 5
# Word classes a filler alone can mark as replaced ("Germany er Bavaria"); a direction after a filler is the
# next action ("go straight, um, left"), not a replacement.
_SUBSTITUTABLE = frozenset({"name", "number"})
# Word classes of route talk, where a repair replaces the nearest word of its class.
_ROUTE_CLASSES = frozenset({"direction", "ordinal"})
# Contracted forms of one word, so that a rough copy sees "it's" and "it is" as the same start.
_CONTRACTIONS = {
    "'s": "is",
    "'re": "are",
    "'ve": "have",
    "'ll": "will",
    "'m": "am",
    "'d": "would",
    "n't": "not",
}
_HYPHENS = frozenset({"-", "\u2010", "\u2011"})
_CLAUSE_WORDS = frozenset({"and", "then", "but", "so", "or", "because"})
# Words whose presence before "actually" shows an action phrase was said.
_ACTION_CATEGORIES = ("direction", "straight", "turn_around", "end", "ordinal")


class RepairDetector:
    """Finds repairs, cut-offs, repetitions and rough copies; writes ``doc._.l2s_repairs``."""

    def __init__(self, lexicon: Lexicon):
        self.lexicon = lexicon

    def __call__(self, doc: Doc) -> Doc:
        fillers = covered(doc._.l2s_hesitations)
        skip = covered(doc._.l2s_markup) | fillers
        v = view(doc)
        self._doc, self._words = v.tokens, v.norms  # plain token tuples: indexed many times per word
        self._connectives = self._connective_tokens()
        self._fillers, self._skip = fillers, skip
        self._sent_start = v.sent_start
        self._v = v
        # prefix/suffix arrays, built on first use (most texts need none of them)
        self._last_content: list[int] | None = None
        self._next_content: list[int] | None = None
        self._last_wh: list[int] | None = None
        word_ids = word_indices(doc, skip)
        repairs = self._editing_term_repairs(word_ids)
        used = {i for r in repairs for a, b in _ranges(r) for i in range(a, b)}
        repairs += self._cutoffs(word_ids, used)
        used = {i for r in repairs for a, b in _ranges(r) for i in range(a, b)}
        repairs += self._repetitions([i for i in word_ids if i not in used])
        repairs += self._repeats_into_reparanda(word_ids, repairs)
        # A rough copy may start at another repair's repair: "we we should we must", "you j-- you're
        # going round that you're going round the".
        dropped = {i for r in repairs for i in range(r.reparandum[0], r.repair[0])}
        repairs += self._rough_copies([i for i in word_ids if i not in dropped])
        doc._.l2s_repairs = sorted(repairs, key=lambda r: r.reparandum[0])
        return doc

    # -- editing terms ------------------------------------------------------------------------------
    def _editing_term_repairs(self, word_ids: list[int]) -> list[RawRepair]:
        words = [self._words[i] for i in word_ids]
        repairs: list[RawRepair] = []
        floor = 0  # index into word_ids before which words belong to an earlier repair
        k = 0
        while k < len(word_ids):
            found = self.lexicon.match(words, k, "editing_term")
            if found is not None and self._term_applies(found, words, word_ids, k):
                end, rule = self._interregnum_end(words, found.end), found.rule.id
                k = self._absorb_markers(words, word_ids, k, floor)
            elif self._filler_restart(words, word_ids, k, floor):
                # "What chess uh who established...": the filler alone is the interregnum
                end, rule = k, "rep.filler_restart"
            elif self._filler_substitution(words, word_ids, k, floor):
                end, rule = k, "rep.filler_substitution"  # "the border of Germany er uh Bavaria"
            else:
                k += 1
                continue
            if end >= len(word_ids):
                break
            onset = end
            start = self._reparandum_start(words, word_ids, k, onset, floor)
            if (
                start is not None
                and self._opens_sentence(word_ids, k)
                and not self._gives_direction(words, word_ids, onset)
            ):
                start = None  # "...then right? Sorry, I've only just got here.": an apology, not a repair
            if start is None:
                k = max(end, k + 1)
                continue
            # never back into the previous repair: reparanda do not overlap
            first_token = self._whole_word_start(word_ids[start], word_ids[floor] if repairs else 0)
            inter_start = self._extend_back_over_fillers(word_ids[k])
            inter_end = word_ids[end - 1] + 1 if end > k else inter_start
            inter_end = self._extend_over_fillers(inter_end, word_ids[onset])
            size = k - start
            repair_end = self._clause_end(word_ids, onset, size)
            repairs.append(
                RawRepair(
                    "repair",
                    (first_token, word_ids[k - 1] + 1),
                    (word_ids[onset], repair_end),
                    (inter_start, inter_end) if inter_end > inter_start else None,
                    rule,
                )
            )
            floor = onset
            k = onset
        return repairs

    def _interregnum_end(self, words: list[str], end: int) -> int:
        """Where a chain of editing terms ends: "no sorry", "uh no wait", "or no make that", "no, tell me",
        with a discourse marker inside it when more of the term or a new question follows ("or well what")."""
        while end < len(words):
            more = self.lexicon.match(words, end, "editing_term")
            if (
                more is None
                and self.lexicon.is_word(words[end], "discourse_marker")
                and self._restarts(words, end + 1)
            ):
                end += 1
                continue
            if more is None:
                break
            end = more.end
        return end

    def _whole_word_start(self, i: int, stop: int) -> int:
        """Token ``i``, or the start of the hyphenated word it ends ("al-Qaeda", "non-temperate"), not
        before token ``stop``."""
        doc = self._doc
        while (
            i - 2 >= stop
            and doc[i - 1].text in _HYPHENS
            and not doc[i - 1].whitespace_
            and not doc[i - 2].whitespace_
        ):
            if doc[i - 2].is_punct or doc[i - 2].is_space:
                break
            i -= 2
        return i

    def _term_applies(self, found, words: list[str], word_ids: list[int], k: int) -> bool:
        rule = found.rule
        prev = words[k - 1] if k > 0 and not self._new_sentence(word_ids, k) else ""
        nxt = words[found.end] if found.end < len(words) else ""
        if nxt in rule.not_before and not self._preposition_after_mean(words, found.end):
            return False
        if prev in rule.not_after and not self._restarts(words, found.end):
            return False  # "there is no lift"; but "When was no what date was...": a new question follows
        if rule.next_to_term == "after":
            return False  # only inside a chain, right after another editing term ("no, tell me who...")
        if rule.next_to_term == "before":
            # "or" announces a repair only with a term, a filler or a new question
            after = word_ids[found.end] if found.end < len(word_ids) else len(self._doc)
            filler = any(i in self._fillers for i in range(word_ids[found.end - 1] + 1, after))
            after_marker = self.lexicon.is_word(nxt, "discourse_marker") and self._restarts(
                words, found.end + 1
            )
            return filler or after_marker or self._restarts(words, found.end)
        if rule.requires == "phrase_before":
            first = self._window_floor(word_ids, k)
            return any(self.lexicon.match(words, j, _ACTION_CATEGORIES) for j in range(first, k))
        return True

    def _preposition_after_mean(self, words: list[str], end: int) -> bool:
        """Whether the term ends in the verb "mean" and a "to" opening a place or a direction follows: "mean"
        takes no such phrase, so the corrected words start there ("go left I mean to the right"). A "to"
        before a verb is the verb's own ("I meant to tell you"): no repair."""
        return (
            words[end - 1] in ("mean", "meant")
            and end + 1 < len(words)
            and words[end] == "to"
            and self.lexicon.is_word(words[end + 1], "determiner", "direction", "ordinal")
        )

    def _restarts(self, words: list[str], i: int) -> bool:
        """Whether another editing term or a new question starts at word ``i``."""
        if i >= len(words) or words[i] == words[i - 1]:
            return False  # "or or": a repetition
        return self.lexicon.match(words, i, "editing_term") is not None or self._starts_question(words, i)

    def _absorb_markers(self, words: list[str], word_ids: list[int], k: int, floor: int) -> int:
        """Interregnum start, with discourse markers right before the term ("oh no", "yeah sorry")."""
        while (
            k - 1 >= floor
            and not self._new_sentence(word_ids, k)
            and words[k - 1] != "like"  # "like" is also a preposition: "a place like no other"
            and self.lexicon.is_word(words[k - 1], "discourse_marker")
        ):
            k -= 1
        return k

    def _filler_substitution(self, words: list[str], word_ids: list[int], k: int, floor: int) -> bool:
        """A filler alone between two names or two numbers: the second replaces the first."""
        if (
            k - 1 < floor
            or k == 0
            or self._new_sentence(word_ids, k)
            or not self._filler_between(word_ids, k)
        ):
            return False
        if words[k] == words[k - 1]:
            return False  # "two uh two": a repetition
        kind = self._word_class(words[k], self._doc[word_ids[k]])
        return kind in _SUBSTITUTABLE and self._word_class(words[k - 1], self._doc[word_ids[k - 1]]) == kind

    def _filler_between(self, word_ids: list[int], k: int) -> bool:
        """Fillers, and no punctuation, between word ``k - 1`` and word ``k``."""
        between = range(word_ids[k - 1] + 1, word_ids[k])
        return any(i in self._fillers for i in between) and not any(self._doc[i].is_punct for i in between)

    def _filler_restart(self, words: list[str], word_ids: list[int], k: int, floor: int) -> bool:
        """A question begun again after a filler: a wh-word right after a filler, with a wh-word earlier in
        the same sentence and no clause boundary between ("What is er when are subject committees...")."""
        if k == 0 or self._word_class(words[k], None) != "wh" or self._new_sentence(word_ids, k):
            return False
        if words[k] == words[k - 1]:
            return False  # "how uh how": a repetition
        if not self._filler_between(word_ids, k):
            return False
        first = max(self._window_floor(word_ids, k, limit=False), floor)
        return self._wh_before(words, k) >= first

    def _wh_before(self, words: list[str], k: int) -> int:
        """Index of the last wh-word before word ``k`` (-1 if none), from a prefix array built once."""
        if self._last_wh is None:
            self._last_wh = last_before(len(words), lambda j: self._word_class(words[j], None) == "wh")
        return self._last_wh[k]

    def _starts_question(self, words: list[str], onset: int) -> bool:
        """Whether the repair opens with a wh-word, or a preposition and one: "in what districts"."""
        if self._word_class(words[onset], None) == "wh":
            return True
        nxt = words[onset + 1] if onset + 1 < len(words) else ""
        return self._word_class(words[onset], None) == "prep" and self._word_class(nxt, None) == "wh"

    def _opens_sentence(self, word_ids: list[int], k: int) -> bool:
        """Whether word ``k`` opens its sentence (after punctuation and fillers only)."""
        if self._last_content is None:  # the last token before each that is no punctuation or filler
            punct, fillers = self._v.punct, self._fillers
            self._last_content = last_before(len(punct), lambda j: not (punct[j] or j in fillers))
        return self._last_content[word_ids[k]] < self._sent_start[word_ids[k]]

    def _gives_direction(self, words: list[str], word_ids: list[int], onset: int) -> bool:
        """Whether the sentence from word ``onset`` on has a word of an action phrase (a turn...)."""
        sent = self._sent_start[word_ids[onset]]
        j = onset
        while j < len(words) and self._sent_start[word_ids[j]] == sent:
            if self.lexicon.match(words, j, _ACTION_CATEGORIES) is not None:
                return True
            j += 1
        return False

    def _new_sentence(self, word_ids: list[int], k: int) -> bool:
        return self._sent_start[word_ids[k]] > word_ids[k - 1]

    def _window_floor(self, word_ids: list[int], k: int, limit: bool = True) -> int:
        """First word index the reparandum may start at: this sentence, or the previous one when the
        editing term opens a sentence ("Turn left. Sorry, turn right."); no more than WINDOW words back
        unless ``limit`` is false."""
        sent = self._sent_start[word_ids[k]]
        if self._opens_sentence(word_ids, k):
            sent = self._sent_start[sent - 1] if sent > 0 else 0
        if not limit:
            return bisect_left(word_ids, sent, 0, k)  # word_ids ascend: the sentence's first word
        first, lowest = k, max(k - WINDOW, 0)
        while first > lowest and word_ids[first - 1] >= sent:
            if word_ids[first - 1] in self._connectives:
                break  # "go left and then left, sorry, right" repairs only the last action
            first -= 1
        return first

    def _reparandum_start(self, words, word_ids, k: int, onset: int, floor: int) -> int | None:
        target = words[onset]
        target_class = self._word_class(target, self._doc[word_ids[onset]])
        question = self._starts_question(words, onset)
        # A question begun again ("What is the basic, no, tell me, in what districts are...") may reach back
        # to the start of its sentence; other repairs look WINDOW words back. A wh-word with no verb after it
        # asks in place ("centered around Olive, sorry, which theatre?") and replaces only the words before
        # the term.
        restart = question and self._has_verb(words, onset)
        first = max(self._window_floor(word_ids, k, limit=not restart), floor)
        if first >= k:
            return None  # nothing before the editing term: "Sorry, it's the second left"
        if question and target_class == "prep":
            target_class = "wh"  # "ruled when, or actually, by whom?": the wh-word is what is replaced
        # 1. a rough copy (the same word), else 2. a word of the same class. Directions and ordinals take
        # whichever is nearer the term: "the second right, my bad, left" replaces "right", not everything
        # back to an earlier "left"; elsewhere the copy is the better sign ("the words X, no no, the words").
        copy = next((j for j in range(k - 1, first - 1, -1) if words[j] == target), None)
        same = None
        if target_class:
            same = next(
                (
                    j
                    for j in range(k - 1, first - 1, -1)
                    if self._same_class(words, word_ids, j, target_class)
                ),
                None,
            )
        nearer_wins = target_class in _ROUTE_CLASSES
        if copy is not None and (same is None or not nearer_wins or copy >= same):
            return self._with_preposition(words, word_ids, copy, first, restart)
        if same is not None:
            j = same  # with the run of that class it ends ("Bank of America", "forty five")
            while (
                j - 1 >= first and self._word_class(words[j - 1], self._doc[word_ids[j - 1]]) == target_class
            ):
                j -= 1
            return self._with_preposition(words, word_ids, j, first, restart)
        if restart:
            return first  # 3. the whole question is begun again: "Sophocles demonstrated or uh why does..."
        # 4. the content words right before the term (and a preposition after them: "examples of, no, ..."),
        # at most as many as the repair has after its function words
        end = k
        if end - 1 > first and self._word_class(words[end - 1], None) == "prep":
            end -= 1
        run = 0  # content words: not function words, markers or prepositions ("centered around Olive")
        while (
            end - run - 1 >= first
            and not self.lexicon.is_word(words[end - run - 1], "function_word", "discourse_marker")
            and self._word_class(words[end - run - 1], None) != "prep"
        ):
            run += 1
        lead = self._content_from(words, onset)
        repair_run = 0  # counted up to ``run`` only: no more can be used
        while (
            repair_run < run
            and lead + repair_run < len(words)
            and not self.lexicon.is_word(words[lead + repair_run], "function_word")
        ):
            repair_run += 1
        size = min(run, max(repair_run, 1))
        return end - size if size else None

    def _content_from(self, words: list[str], i: int) -> int:
        """The first word from ``i`` on that is not a function word (``len(words)`` if none), from a
        suffix array built once per Doc: "no, the the the ..." is not walked again for every term."""
        if self._next_content is None:
            is_word = self.lexicon.is_word
            self._next_content = first_from(len(words), lambda j: not is_word(words[j], "function_word"))
        return self._next_content[i]

    def _same_class(self, words: list[str], word_ids: list[int], j: int, target_class: str) -> bool:
        if self._word_class(words[j], self._doc[word_ids[j]]) != target_class:
            return False
        # "make a left turn, scratch that, walk", "the first turn on the left, sorry, go right": after an
        # article, a direction or an ordinal, "turn" is a noun, not the verb a repair restarts
        if target_class != "motion" or j == 0:
            return True
        prev = words[j - 1]
        return not (prev in ("a", "an", "the", "left", "right") or self._word_class(prev, None) == "ordinal")

    def _connective_tokens(self) -> set[int]:
        """Tokens of clause connectives ("then", "after that"), which a reparandum does not reach past."""
        out: set[int] = set()
        for i in range(len(self._words)):
            found = self.lexicon.match(self._words, i, "clause_connective")
            if found is not None:
                out.update(range(found.start, found.end))
        return out

    def _with_preposition(
        self, words: list[str], word_ids: list[int], j: int, first: int, restart: bool
    ) -> int:
        """A restarted question's wh-word takes along the preposition that opens the sentence: "In what
        country is..., or rather, what country does..." drops "In" too (but "a member of what government, no,
        what parliament" keeps "of")."""
        if restart and j - 1 >= first and self._word_class(words[j], None) == "wh":
            if self._word_class(words[j - 1], None) == "prep" and self._opens_sentence(word_ids, j - 1):
                return j - 1
        return j

    def _has_verb(self, words: list[str], onset: int) -> bool:
        """Whether an auxiliary follows a repair's wh-word ("what date was", "why does")."""
        return any(self._word_class(w, None) == "aux" for w in words[onset + 1 : onset + 5])

    def _word_class(self, word: str, token) -> str | None:
        value = self.lexicon.word_value(word, "word_class")
        if value is not None:
            return str(value)
        if token is None or token.is_sent_start or token.text.lower() == "i":
            return None
        if token.text[:1].isupper():
            return "name"
        return None

    def _extend_back_over_fillers(self, i: int) -> int:
        while i > 0 and (i - 1) in self._fillers:
            i -= 1
        return i

    def _extend_over_fillers(self, i: int, stop: int) -> int:
        """End of the interregnum after the fillers that follow it ("or uh what"), before token ``stop``."""
        j = i
        while j < stop and (j in self._fillers or self._doc[j].is_punct or self._doc[j].is_space):
            j += 1
        while j > i and (j - 1) not in self._fillers:
            j -= 1  # no trailing commas
        return j

    def _clause_end(self, word_ids: list[int], onset: int, size: int) -> int:
        """End token of a repair of ``size`` words from ``word_ids[onset]``, stopping at punctuation."""
        end = word_ids[onset] + 1
        for j in range(onset + 1, min(onset + max(size, 1), len(word_ids))):
            if any(self._doc[t].is_punct for t in range(end, word_ids[j])):
                break
            end = word_ids[j] + 1
        return end

    # -- cut-off words ------------------------------------------------------------------------------
    def _cutoffs(self, word_ids: list[int], used: set[int]) -> list[RawRepair]:
        repairs = []
        for n, i in enumerate(word_ids):
            if i in used:
                continue
            found = self.lexicon.match(self._words, i, "cutoff")
            if found is None or n + 1 >= len(word_ids):
                continue
            nxt = word_ids[n + 1]
            start = i
            # a restart that repeats what came before the fragment drops that too: "go str-- go straight"
            for back in range(n - 1, max(n - 4, -1), -1):
                j = word_ids[back]
                if j in used or self._sent_start[j] != self._sent_start[i]:
                    break
                if self._words[j] == self._words[nxt]:
                    start = j
                    break
            repairs.append(RawRepair("repair", (start, i + 1), (nxt, nxt + 1), None, found.rule.id))
        return repairs

    # -- repetitions --------------------------------------------------------------------------------
    def _repetitions(self, word_ids: list[int]) -> list[RawRepair]:
        words = [self._words[i] for i in word_ids]
        repairs = []
        n = 0
        while n < len(word_ids):
            hit = self._repeat_at(words, word_ids, n)
            if hit is None:
                n += 1
                continue
            size, starts = hit
            last = starts[-1]
            repairs.append(
                RawRepair(
                    "repetition",
                    (word_ids[n], word_ids[last - 1] + 1),
                    (word_ids[last], word_ids[last + size - 1] + 1),
                    None,
                    "rep.repetition",
                )
            )
            n = last + size
        return repairs

    def _repeats_into_reparanda(self, word_ids: list[int], repairs: list[RawRepair]) -> list[RawRepair]:
        """A word said twice whose second copy opens a reparandum: "take the the second left, no, the
        third". The repair drops the second copy; the first is a repetition of it and goes too."""
        out = []
        position = {i: n for n, i in enumerate(word_ids)}
        in_reparandum = {i for x in repairs for i in range(*x.reparandum)}
        for r in repairs:
            n = position.get(r.reparandum[0])
            if r.type != "repair" or not n:
                continue
            prev = word_ids[n - 1]
            between = range(prev + 1, word_ids[n])
            if self._words[prev] == self._words[word_ids[n]] and all(i in self._fillers for i in between):
                if prev not in in_reparandum:
                    out.append(
                        RawRepair(
                            "repetition",
                            (prev, prev + 1),
                            (word_ids[n], word_ids[n] + 1),
                            None,
                            "rep.repetition",
                        )
                    )
        return out

    def _repeat_at(self, words, word_ids, n: int) -> tuple[int, list[int]] | None:
        """``(size, start of every copy)`` of the longest stretch repeated at word ``n``, if any."""
        first = words[n]
        for size in range(REPEAT_MAX, 0, -1):
            # a copy starts with the same word, right after this stretch or after one fragment
            if not (
                (n + size < len(words) and words[n + size] == first)
                or (n + size + 1 < len(words) and words[n + size + 1] == first)
            ):
                continue
            starts = [n]
            while (nxt := self._next_copy(words, word_ids, starts[-1], size)) is not None:
                starts.append(nxt)
            if len(starts) > 1:
                return size, starts
        return None

    def _next_copy(self, words, word_ids, n: int, size: int) -> int | None:
        """Where the copy of ``words[n:n+size]`` that follows it starts: right after it, or after one
        broken-off fragment ("you kn you know", "on t on the")."""
        second = n + size
        if self._copy_follows(words, word_ids, n, second, size):
            return second
        if (
            second < len(words)
            and self._is_fragment(words, second, size)
            and (self._copy_follows(words, word_ids, n, second + 1, size))
        ):
            return second + 1
        return None

    def _is_fragment(self, words, k: int, size: int) -> bool:
        """Whether ``words[k]`` is a word broken off before a restart: a prefix of the word the restart
        goes on with ("who wou who would"), or a lone letter that is not a word ("a h a required")."""
        word, after = words[k], words[k + 1 + size] if k + 1 + size < len(words) else ""
        if not word.isalpha() or self.lexicon.is_word(word, "direction"):
            return False
        if len(word) == 1:
            return word not in _ONE_LETTER_WORDS
        return len(word) < len(after) and after.startswith(word)

    def _copy_follows(self, words, word_ids, n: int, second: int, size: int) -> bool:
        if second + size > len(words) or words[n : n + size] != words[second : second + size]:
            return False
        if self._not_repetition(words, n, second, size):
            return False
        if size == 1 and words[n].isdigit():
            return False  # "1 1" is read out, not stuttered
        if self._clitic_after(word_ids[second + size - 1]) != self._clitic_after(word_ids[n + size - 1]):
            return False  # "after that, that's the library": "that" and "that's" are different words
        copies = [i for k in (n, second) for i in range(word_ids[k], word_ids[k + size - 1] + 1)]
        if any(self._doc[i].is_punct for i in copies):
            return False
        # Between the copies: nothing, fillers or a comma ("for the, for the", "the, uh, the"); never the
        # end of a sentence. A comma between copies with a direction word makes two actions ("left, left").
        between = range(word_ids[n + size - 1] + 1, word_ids[second])
        fragment = {word_ids[k] for k in range(n + size, second)}
        if any(
            not (self._doc[i].is_punct or self._doc[i].is_space or i in self._skip or i in fragment)
            for i in between
        ):
            return False  # another repair's words lie between: "and turn left, scratch that, turn right, and"
        puncts = [self._doc[i].text for i in between if self._doc[i].is_punct]
        if any(p not in _PAUSE_PUNCT for p in puncts) or self._sent_start[word_ids[second]] > word_ids[n]:
            return False
        return not (puncts and any(self._word_class(w, None) == "direction" for w in words[n : n + size]))

    def _clitic_after(self, i: int) -> str:
        """The clitic attached to token ``i`` ("'s" of "that's", "n't" of "don't"), or ""."""
        doc = self._doc
        if i + 1 < len(doc) and not doc[i].whitespace_:
            text = doc[i + 1].text.lower()
            if text.startswith(("'", "\u2019")) or text == "n't":
                return text
        return ""

    def _not_repetition(self, words, n: int, second: int, size: int) -> bool:
        """Whether a ``not_repetition`` phrase covers both copies: "bye bye", or a doubled word in a context
        that makes it grammar ("I think that that is it")."""
        if second != n + size:
            return False
        for start in range(max(0, n - 2), n + 1):
            found = self.lexicon.match(words, start, "not_repetition")
            if found is not None and found.end >= second + size:
                return True
        return False

    # -- rough copies -------------------------------------------------------------------------------
    def _rough_copies(self, word_ids: list[int]) -> list[RawRepair]:
        words = [self._words[i] for i in word_ids]
        repairs = []
        n = 0
        while n < len(word_ids):
            hit = self._rough_copy_at(words, word_ids, n)
            if hit is None:
                n += 1
                continue
            second, same = hit
            repairs.append(
                RawRepair(
                    "repair",
                    (word_ids[n], word_ids[second - 1] + 1),
                    (word_ids[second], word_ids[second + same - 1] + 1),
                    None,
                    "rep.rough_copy",
                )
            )
            n = second
        return repairs

    def _rough_copy_at(self, words, word_ids, n: int) -> tuple[int, int] | None:
        """``(start of the repair, words it shares)`` when the words from ``n`` are said again from their
        start and then differently: "we should we must", "you're going round that you're going round the".

        The reparandum opens a clause or noun phrase (a pronoun, wh-word, auxiliary, determiner, "if",
        "there"), differs in at most two words, holds no clause boundary or direction, and an interruption
        shows: a filler or a broken-off word before the repair, or words of one class where the two part
        ("that"/"the", "'s"/"is"). A question begun with another wh-word needs no more: "Which is What is"."""
        i = word_ids[n]
        opens = words[n] in _ROUGH_OPENERS or self._word_class(words[n], None) in _ROUGH_OPENER_CLASSES
        if not opens or (i > 0 and not self._doc[i - 1].whitespace_):
            return None  # not a clause or phrase start, or a clitic ("'re" of "you're")
        for size in range(2, ROUGH_MAX + 1):
            second = n + size
            if second >= len(words):
                break
            # A question begun with another wh-word: "Which is What is the name", "What did Who did".
            swap = words[n] != words[second] and self._word_class(
                words[second], None
            ) == "wh" == self._word_class(words[n], None)
            same = int(swap)
            while same < size and second + same < len(words) and words[n + same] == words[second + same]:
                same += 1
            if (
                swap
                and same == size
                and self._one_stretch(words, word_ids, n, second + same - 1, commas=second)
            ):
                return second, same
            if same == 0 or same == size or swap or size - same > 2 or second + same >= len(words):
                continue
            if not self._one_stretch(words, word_ids, n, second + same, commas=second):
                return None
            reparandum = words[n:second]
            if any(w in _CLAUSE_WORDS or self._word_class(w, None) == "direction" for w in reparandum):
                return None
            old, new = words[n + same], words[second + same]
            marked = self._filler_between(word_ids, second) or self._is_fragment(words, second - 1, same)
            kind = self._word_class(old, None)
            if (
                marked
                or _CONTRACTIONS.get(old, old) == _CONTRACTIONS.get(new, new)
                or (kind is not None and kind == self._word_class(new, None))
            ):
                return second, same
        return None

    def _one_stretch(self, words, word_ids, first: int, last: int, commas: int) -> bool:
        """Whether words ``first..last`` are one run of speech: one sentence, nothing but fillers between
        them (and commas from word ``commas`` on: "it's not, it isn't"), no word of another repair."""
        if self._sent_start[word_ids[last]] > word_ids[first]:
            return False
        for k in range(first, last):
            for i in range(word_ids[k] + 1, word_ids[k + 1]):
                token = self._doc[i]
                pause = token.text in _PAUSE_PUNCT and k + 1 >= commas
                if not (token.is_space or i in self._skip or pause):
                    return False
        return True


# What a rough copy's reparandum may open with: a clause or noun phrase begun again ("we should we must", "the
# first the second"). Not prepositions: "the door to the left of the painting of a man" chains, it does not
# restart.
_ROUGH_OPENER_CLASSES = frozenset({"pronoun", "wh", "aux", "det"})
_ROUGH_OPENERS = frozenset({"if", "there"})
_ONE_LETTER_WORDS = frozenset({"a", "i", "o"})  # "o" as in "o clock"; any other lone letter is broken off
_PAUSE_PUNCT = frozenset({",", "-", "--", "...", "\u2026", "\u2014", "\u2013"})


def _ranges(repair: RawRepair):
    yield repair.reparandum
    yield repair.repair
    if repair.interregnum:
        yield repair.interregnum
