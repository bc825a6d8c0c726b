"""Plain lists of what the lang2sym components read from a Doc's tokens, built once per Doc.

Making a spaCy Token object costs more than most of our rule lookups, and every component reads the
same few attributes, so the first component to ask builds these lists and keeps them on ``doc._.l2s_view``.

Sentence boundaries come from the Doc (a sentencizer, a parser). A Doc without any gets the ones spaCy's
default sentencizer would set, for the components' own use (the Doc is left as it is), so the components
give the same result in any pipeline, with or without a sentencizer before them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

from spacy.pipeline import Sentencizer
from spacy.tokens import Doc

from .lexicon import norm


class Tok(NamedTuple):
    """The token attributes the detectors read, as a plain tuple (cheap to index, unlike a spaCy Token)."""

    i: int
    text: str
    is_punct: bool
    is_space: bool
    is_alpha: bool
    whitespace_: str
    is_sent_start: bool


@dataclass(frozen=True)
class DocView:
    """Per-token texts, flags and character offsets of one Doc."""

    text: str
    texts: list[str]
    norms: list[str]
    punct: list[bool]
    space: list[bool]
    starts: list[int]
    whitespace: list[str]
    sent_start: list[int]  # index of the first token of each token's sentence (0 without sentences)
    tokens: list[Tok]
    own_sentences: bool  # the Doc had no sentence boundaries: these are the default sentencizer's

    def __len__(self) -> int:
        return len(self.texts)

    def end(self, i: int) -> int:
        """Character offset just after token ``i``."""
        return self.starts[i] + len(self.texts[i])

    def chars(self, a: int, b: int) -> tuple[int, int]:
        """Character span of tokens ``a:b`` (b exclusive, b > a)."""
        return self.starts[a], self.end(b - 1)

    def span_text(self, a: int, b: int) -> str:
        start, end = self.chars(a, b)
        return self.text[start:end]


if not Doc.has_extension("l2s_view"):
    Doc.set_extension("l2s_view", default=None)

_SENTENCIZER = Sentencizer()  # spaCy's defaults, as build_pipeline adds it


def view(doc: Doc) -> DocView:
    """The Doc's :class:`DocView`, built on first use (again if the Doc got sentences since)."""
    cached = doc._.l2s_view
    if cached is not None and len(cached) == len(doc):
        if not (cached.own_sentences and doc.has_annotation("SENT_START")):
            return cached
    texts, punct, space, starts, whitespace, sent_start, tokens = [], [], [], [], [], [], []
    has_sents = doc.has_annotation("SENT_START")
    guessed = None if has_sents else _SENTENCIZER.predict([doc])[0]
    current = 0
    for token in doc:
        texts.append(token.text)
        punct.append(token.is_punct)
        space.append(token.is_space)
        starts.append(token.idx)
        whitespace.append(token.whitespace_)
        opens = bool(token.is_sent_start) if guessed is None else guessed[token.i]
        if opens:
            current = token.i
        sent_start.append(current)
        tokens.append(Tok(token.i, token.text, punct[-1], space[-1], token.is_alpha, whitespace[-1], opens))
    norms = [norm(t) for t in texts]
    own = not has_sents
    built = DocView(doc.text, texts, norms, punct, space, starts, whitespace, sent_start, tokens, own)
    doc._.l2s_view = built
    return built


def last_before(n: int, keep: Callable[[int], bool]) -> list[int]:
    """A prefix array over positions ``0..n``: ``[i]`` = the last ``j < i`` with ``keep(j)``, or -1."""
    out, last = [], -1
    for j in range(n):
        out.append(last)
        if keep(j):
            last = j
    out.append(last)
    return out


def first_from(n: int, keep: Callable[[int], bool]) -> list[int]:
    """A suffix array over positions ``0..n``: ``[i]`` = the first ``j >= i`` with ``keep(j)``, or ``n``."""
    out = [n] * (n + 1)
    for j in range(n - 1, -1, -1):
        out[j] = j if keep(j) else out[j + 1]
    return out
