"""Prefix and suffix arrays over a Doc's tokens, for the assembler's look back and ahead from a cue."""

from __future__ import annotations

from ..pipeline.features import TokenFeatures, first_from, last_before
from ..rules.lexicon import PUNCT, SPACE


class TokenIndex:
    """Prefix and suffix arrays over a Doc's tokens (``removed`` ones aside), each built on first use, so
    that every cue's look back or ahead costs O(1) however long the text is. Each has ``len(f) + 1``
    entries, for token positions ``0..len(f)``. (Not ``functools.cached_property``: in a class compiled by
    mypyc it computes on every access, which made assembly quadratic.)"""

    def __init__(self, f: TokenFeatures, removed: set[int], clause_words: frozenset[str]):
        self.features, self.removed, self.clause_words = f, removed, clause_words
        self._sentence_end: list[int] | None = None
        self._last_boundary: list[int] | None = None
        self._last_word: list[int] | None = None
        self._next_kept: list[int] | None = None
        self._next_unremoved: list[int] | None = None

    @property
    def sentence_end(self) -> list[int]:
        """[i] = the index just after the last token of token ``i``'s sentence (where the next one opens)."""
        if self._sentence_end is None:
            f = self.features
            opens = first_from([start == j for j, start in enumerate(f.sent_start)])
            self._sentence_end = [*opens[1:], len(f)]
        return self._sentence_end

    @property
    def last_boundary(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is punctuation or a clause word, or -1."""
        if self._last_boundary is None:
            f, removed, clause_words = self.features, self.removed, self.clause_words
            self._last_boundary = last_before(
                [
                    j not in removed and bool(mask & PUNCT or f.norms[j] in clause_words)
                    for j, mask in enumerate(f.masks)
                ]
            )
        return self._last_boundary

    @property
    def last_word(self) -> list[int]:
        """[i] = the last kept token before ``i`` that is not punctuation, or -1."""
        if self._last_word is None:
            f, removed = self.features, self.removed
            self._last_word = last_before(
                [j not in removed and not mask & PUNCT for j, mask in enumerate(f.masks)]
            )
        return self._last_word

    @property
    def next_kept(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept and not whitespace, or ``len(f)``."""
        if self._next_kept is None:
            f, removed = self.features, self.removed
            self._next_kept = first_from(
                [j not in removed and not mask & SPACE for j, mask in enumerate(f.masks)]
            )
        return self._next_kept

    @property
    def next_unremoved(self) -> list[int]:
        """[i] = the first token from ``i`` on that is kept, or ``len(f)``."""
        if self._next_unremoved is None:
            self._next_unremoved = first_from([j not in self.removed for j in range(len(self.features))])
        return self._next_unremoved
