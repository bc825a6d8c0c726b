"""What the repair search knows of one Doc, and the tests every repair shape shares (word classes, sentence
starts, fillers between words, runs of speech).

A :class:`RepairContext` is made for each Doc, so the detector itself keeps no state between calls (two
threads may run it at once). The arrays that only some texts need are built on first use.
"""

from __future__ import annotations

from bisect import bisect_left
from typing import Final

from ..pipeline.features import TokenFeatures, first_from, last_before
from ..rules.categories import Scope, default_scope
from ..rules.lexicon import CAPITAL, PUNCT, SPACE, Lexicon, bits

#: The scope of an editing term whose rule declares none, and of a filler alone as interregnum.
TERM_SCOPE: Final = default_scope("editing_term")


class RepairWords:
    """The one-word categories the repair search reads, from one lexicon."""

    def __init__(self, lexicon: Lexicon):
        words = lexicon.words
        self.hyphen = words("hyphen")
        self.one_letter_word = words("one_letter_word")
        self.pause_punct = words("pause_punct")
        self.rough_opener = words("rough_opener")
        self.clause_word = words("clause_word")


def next_same(words: list[str]) -> list[int]:
    """``[n]`` = the position of the next occurrence of ``words[n]`` after ``n``, or ``len(words)``."""
    out = [len(words)] * len(words)
    seen: dict[str, int] = {}
    for n in range(len(words) - 1, -1, -1):
        out[n] = seen.get(words[n], len(words))
        seen[words[n]] = n
    return out


class RepairContext:
    """One Doc's tokens (``f``), its fillers and the tokens no repair may hold words of (``skip``)."""

    def __init__(
        self, lexicon: Lexicon, words: RepairWords, f: TokenFeatures, fillers: set[int], skip: set[int]
    ):
        self.lexicon = lexicon
        self.lists = words
        self.features = f
        self.texts, self.words, self.masks, self.spaces = f.texts, f.norms, f.masks, f.spaces
        self.sent_start = f.sent_start
        self.fillers, self.skip = fillers, skip
        # prefix/suffix arrays, built on first use (most texts need none of them)
        self._stops: dict[tuple[str, ...], set[int]] = {}  # terminated_by -> the tokens of those phrases
        self._last_content: list[int] | None = None
        self._next_content: list[int] | None = None
        self._next_same: tuple[list[int], list[int]] | None = None  # (word ids, next_same of their words)
        self._norms: tuple[list[int], list[str]] | None = None  # (word ids, their norms)

    # -- words ----------------------------------------------------------------------------------------
    def word_class(self, word: str, i: int | None = None) -> str | None:
        """The word's class (the value of its ``word_class`` rule: wh, det, prep...), or "name" for a
        capitalised word inside a sentence (token ``i``; not "I")."""
        value = self.lexicon.word_value(word, "word_class")
        if value is not None:
            return str(value)
        if i is None or self.sent_start[i] == i or word == "i":
            return None
        return "name" if self.masks[i] & CAPITAL else None

    def is_fragment(self, words: list[str], k: int, size: int) -> bool:
        """Whether ``words[k]`` is a word broken off before a restart: a prefix of the word the restart
        goes on with ("who wou who would"), or a lone letter that is not a word ("a h a required")."""
        word, after = words[k], words[k + 1 + size] if k + 1 + size < len(words) else ""
        if not word.isalpha() or self.lexicon.is_word(word, "direction"):
            return False
        if len(word) == 1:
            return word not in self.lists.one_letter_word
        return len(word) < len(after) and after.startswith(word)

    def clitic_after(self, i: int) -> str:
        """The clitic attached to token ``i`` ("'s" of "that's", "n't" of "don't"), or ""."""
        if i + 1 < len(self.texts) and not self.spaces[i]:
            text = self.texts[i + 1].lower()
            if text.startswith(("'", "\u2019")) or text == "n't":
                return text
        return ""

    def content_from(self, words: list[str], i: int) -> int:
        """The first word from ``i`` on that is not a function word (``len(words)`` if none), from a
        suffix array built once (the editing-term search passes one word list per Doc): "no, the the the
        ..." is not walked again for every term."""
        if self._next_content is None:
            is_word = self.lexicon.is_word
            self._next_content = first_from([not is_word(w, "function_word") for w in words])
        return self._next_content[i]

    def norms_of(self, word_ids: list[int]) -> list[str]:
        """The norms of the tokens ``word_ids``, kept for the next shape that asks about the same list (the
        shapes search one word list per Doc unless a repair took words from it)."""
        if self._norms is None or self._norms[0] is not word_ids:
            self._norms = (word_ids, [self.words[i] for i in word_ids])
        return self._norms[1]

    def next_same(self, word_ids: list[int], words: list[str]) -> list[int]:
        """:func:`next_same` of ``words`` (the norms of ``word_ids``), kept for the next shape that asks
        about the same word list."""
        if self._next_same is None or self._next_same[0] is not word_ids:
            self._next_same = (word_ids, next_same(words))
        return self._next_same[1]

    # -- sentences and clauses --------------------------------------------------------------------------
    def new_sentence(self, word_ids: list[int], k: int) -> bool:
        """Whether word ``k`` is in a later sentence than word ``k - 1``."""
        return self.sent_start[word_ids[k]] > word_ids[k - 1]

    def opens_sentence(self, word_ids: list[int], k: int) -> bool:
        """Whether word ``k`` opens its sentence (after punctuation and fillers only)."""
        if self._last_content is None:  # the last token before each that is no punctuation or filler
            masks, fillers = self.masks, self.fillers
            self._last_content = last_before(
                [not (mask & PUNCT or j in fillers) for j, mask in enumerate(masks)]
            )
        return self._last_content[word_ids[k]] < self.sent_start[word_ids[k]]

    def stops(self, categories: tuple[str, ...]) -> set[int]:
        """Tokens of the phrases of ``categories`` (clause connectives: "then", "after that"), which a
        reparandum does not reach past."""
        found_stops = self._stops.get(categories)
        if found_stops is None:
            found_stops = self._stops[categories] = set()
            words, masks, heads, mask = self.words, self.masks, self.features.heads, bits(*categories)
            for i in range(len(words)):
                if (masks[i] | heads[i]) & mask:
                    found = self.lexicon.match(words, i, categories)
                    if found is not None:
                        found_stops.update(range(found.start, found.end))
        return found_stops

    def window_floor(self, word_ids: list[int], k: int, limit: bool = True, scope: Scope = TERM_SCOPE) -> int:
        """First word index the reparandum may start at: this sentence, or the previous one when the
        editing term opens a sentence ("Turn left. Sorry, turn right."); unless ``limit`` is false, no more
        than the term's ``max_scope`` words back and not past a phrase of its ``terminated_by`` categories."""
        sent = self.sent_start[word_ids[k]]
        if self.opens_sentence(word_ids, k):
            sent = self.sent_start[sent - 1] if sent > 0 else 0
        if not limit:
            return bisect_left(word_ids, sent, 0, k)  # word_ids ascend: the sentence's first word
        first, lowest = k, max(k - (scope.max_scope or k), 0)
        stops = self.stops(scope.terminated_by) if scope.terminated_by else ()
        while first > lowest and word_ids[first - 1] >= sent:
            if word_ids[first - 1] in stops:
                break  # "go left and then left, sorry, right" repairs only the last action
            first -= 1
        return first

    # -- between words ------------------------------------------------------------------------------------
    def filler_between(self, word_ids: list[int], k: int) -> bool:
        """Fillers, and no punctuation, between word ``k - 1`` and word ``k``."""
        between = range(word_ids[k - 1] + 1, word_ids[k])
        return any(i in self.fillers for i in between) and not any(self.masks[i] & PUNCT for i in between)

    def one_stretch(self, word_ids: list[int], first: int, last: int, commas: int) -> bool:
        """Whether words ``first..last`` are one run of speech: one sentence, nothing but fillers between
        them (and commas from word ``commas`` on: "it's not, it isn't"), no word of another repair."""
        if self.sent_start[word_ids[last]] > word_ids[first]:
            return False
        for k in range(first, last):
            for i in range(word_ids[k] + 1, word_ids[k + 1]):
                pause = self.texts[i] in self.lists.pause_punct and k + 1 >= commas
                if not (self.masks[i] & SPACE or i in self.skip or pause):
                    return False
        return True

    def whole_word_start(self, i: int, stop: int) -> int:
        """Token ``i``, or the start of the hyphenated word it ends ("al-Qaeda", "non-temperate"), not
        before token ``stop``."""
        texts, spaces, masks, hyphens = self.texts, self.spaces, self.masks, self.lists.hyphen
        while i - 2 >= stop and texts[i - 1] in hyphens and not spaces[i - 1] and not spaces[i - 2]:
            if masks[i - 2] & (PUNCT | SPACE):
                break
            i -= 2
        return i

    def extend_back_over_fillers(self, i: int) -> int:
        while i > 0 and (i - 1) in self.fillers:
            i -= 1
        return i

    def extend_over_fillers(self, i: int, stop: int) -> int:
        """End of the interregnum after the fillers that follow it ("or uh what"), before token ``stop``."""
        j = i
        while j < stop and (j in self.fillers or self.masks[j] & (PUNCT | SPACE)):
            j += 1
        while j > i and (j - 1) not in self.fillers:
            j -= 1  # no trailing commas
        return j

    def clause_end(self, word_ids: list[int], onset: int, size: int) -> int:
        """End token of a repair of ``size`` words from ``word_ids[onset]``, stopping at punctuation."""
        end = word_ids[onset] + 1
        for j in range(onset + 1, min(onset + max(size, 1), len(word_ids))):
            if any(self.masks[t] & PUNCT for t in range(end, word_ids[j])):
                break
            end = word_ids[j] + 1
        return end
