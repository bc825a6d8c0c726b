"""spaCy's English tokenizer, kept linear in the text's length on long runs without whitespace.

spaCy strips a run's prefixes and suffixes one at a time and searches the whole rest of the run for a suffix
each time, so a run of n characters without whitespace costs O(n^2): 20,000 commas take about a minute. No
word is that long, so a run of more than ``MAX_RUN`` characters is cut every ``MAX_RUN`` characters and the
pieces are tokenized apart. Any other text is tokenized exactly as spaCy does it. The pipeline built by
:func:`lang2sym.build_pipeline` uses it; in a config it is ``@tokenizers = "lang2sym.Tokenizer.v1"``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator
from functools import lru_cache

from spacy.tokens import Doc
from spacy.util import registry

#: Longest run of non-whitespace characters tokenized in one piece (the longest English words have ~45).
MAX_RUN = 50
#: ``spacy.blank("en", config=CONFIG)`` makes a pipeline with this tokenizer.
CONFIG = {"nlp": {"tokenizer": {"@tokenizers": "lang2sym.Tokenizer.v1"}}}


class RunCuttingTokenizer:
    """Wraps a spaCy tokenizer; everything but ``__call__`` (rules, serialisation...) is the wrapped one's."""

    def __init__(self, tokenizer, max_run: int = MAX_RUN):
        self.tokenizer = tokenizer
        self.max_run = max_run
        self._find_long_run = _long_run(max_run).search

    def __call__(self, text: str) -> Doc:
        if len(text) <= self.max_run or not self._find_long_run(text):  # most texts: no long run
            return self.tokenizer(text)
        cuts = _cuts(text, self.max_run)
        bounds = [0, *cuts, len(text)]
        pieces = [self.tokenizer(text[a:b]) for a, b in zip(bounds, bounds[1:], strict=False)]
        return Doc.from_docs(pieces, ensure_whitespace=False)

    def pipe(self, texts: Iterable[str], batch_size: int = 1000) -> Iterator[Doc]:
        for text in texts:
            yield self(text)

    def to_disk(self, path, **kwargs) -> None:
        self.tokenizer.to_disk(path, **kwargs)

    def from_disk(self, path, **kwargs) -> RunCuttingTokenizer:
        self.tokenizer.from_disk(path, **kwargs)
        return self

    def to_bytes(self, **kwargs) -> bytes:
        return self.tokenizer.to_bytes(**kwargs)

    def from_bytes(self, data: bytes, **kwargs) -> RunCuttingTokenizer:
        self.tokenizer.from_bytes(data, **kwargs)
        return self

    def __getattr__(self, name: str):
        if name == "tokenizer":  # not set yet (unpickling): no recursion
            raise AttributeError(name)
        return getattr(self.tokenizer, name)


@lru_cache(maxsize=4)
def _long_run(max_run: int) -> re.Pattern:
    return re.compile(rf"\S{{{max_run + 1}}}")


def _cuts(text: str, max_run: int) -> list[int]:
    """Character offsets that cut every run of more than ``max_run`` non-whitespace characters into
    pieces of ``max_run`` (whitespace as ``str.isspace``, which is what spaCy splits on). Called for a text
    that has such a run (``_long_run`` finds them)."""
    cuts: list[int] = []
    start = 0  # start of the current run
    for i, char in enumerate(text):
        if char.isspace():
            start = i + 1
        elif i - start == max_run:
            cuts.append(i)
            start = i
    return cuts


@registry.tokenizers("lang2sym.Tokenizer.v1")
def create_tokenizer() -> Callable:
    """spaCy's default tokenizer for the language, with long runs cut (see the module docstring)."""
    make_default = registry.tokenizers.get("spacy.Tokenizer.v1")()

    def make(nlp) -> RunCuttingTokenizer:
        return RunCuttingTokenizer(make_default(nlp))

    return make
