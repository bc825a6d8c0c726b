"""The Python API: :class:`Symbolizer` and :func:`symbolize`, built on the spaCy components."""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from functools import lru_cache
from itertools import islice
from pathlib import Path

from ..guidance import Guidance
from ..rules.ruleset import RuleSet
from ..trust import TrustConfig
from ._spacy import LOCK, import_spacy
from .text_input import PART_CHARS, Prepared, assemble, prepare

#: Longest text read in one piece, in characters: a longer one is read in parts of at most this many, cut at
#: sentence ends (:mod:`lang2sym.pipeline.text_input`), with a note; none is refused for its length.
MAX_CHARS = PART_CHARS
#: A surrogate code point on its own: not text (it cannot be encoded), though a Python str may hold one.
_SURROGATE = re.compile("[\ud800-\udfff]")


def build_pipeline(config: TrustConfig | None = None, rules: RuleSet | str | Path | None = None):
    """A ``spacy.blank("en")`` pipeline with the four lang2sym components; its tokenizer cuts runs of over
    50 characters without whitespace first (:mod:`lang2sym.pipeline.tokenizer`). ``rules``: a :class:`RuleSet`
    or a JSONL file or directory of rules (default: the shipped ones).

    There is no sentencizer: the components split sentences themselves exactly as spaCy's default
    sentencizer would (:mod:`lang2sym.pipeline.features`), without writing them on the Doc, at a fraction of
    its cost. Add one (``nlp.add_pipe("sentencizer", first=True)``) to have ``doc.sents``; the results stay
    the same."""
    with LOCK:  # one thread at a time: the first build imports spaCy's language data (pipeline/_spacy.py)
        return _build_pipeline(import_spacy(), config or TrustConfig(), rules)


def _build_pipeline(spacy, config: TrustConfig, rules: RuleSet | str | Path | None):
    from . import components, tokenizer

    nlp = spacy.blank("en", config=tokenizer.CONFIG)
    trust = {"trust": components.trust_config(config)}
    nlp.add_pipe("lang2sym_hesitation", config=trust)
    nlp.add_pipe("lang2sym_repair")
    nlp.add_pipe("lang2sym_uncertainty")
    nlp.add_pipe("lang2sym_symbolizer", config=trust)
    if rules is not None:
        ruleset = rules if isinstance(rules, RuleSet) else RuleSet.from_disk(rules)
        nlp.get_pipe(components.PIPE_NAMES[0]).use_rules(ruleset)
    return nlp


def check_text(text: object) -> str:
    """The text as an exact ``str`` (a str subclass such as ``numpy.str_`` is copied: spaCy's tokenizer takes
    only ``str`` itself) if it is acceptable input; otherwise a TypeError/ValueError saying what is wrong."""
    if not isinstance(text, str):
        raise TypeError(f"guidance text must be a string, got {type(text).__name__}")
    if type(text) is not str:
        text = str.__str__(text)
    if not text.isascii() and (lone := _SURROGATE.search(text)):
        raise ValueError(
            f"guidance text has a lone surrogate U+{ord(lone.group()):04X} at index {lone.start()}: "
            "not a Unicode character (a broken escape like \\ud800 in JSON, or undecodable bytes)"
        )
    return text


def _plain(text: str) -> bool:
    """Whether ``text`` is read as it is, in one piece (:func:`.text_input.prepare` would change nothing)."""
    return len(text) <= PART_CHARS and text.isascii()


def _texts(prepared: Prepared) -> list[str]:
    return [part for _, part in prepared.parts]


class Symbolizer:
    """Turns guidance text into :class:`~lang2sym.guidance.Guidance`.

    ``config`` sets the affect values; ``rules`` is a :class:`~lang2sym.rules.ruleset.RuleSet` or a path to a
    JSONL rule file or directory (default: the shipped rules). ``self.nlp`` is the spaCy pipeline: a Doc it
    makes also has the cues and phrases as ``doc.spans``, which this class's own calls leave out (they return
    only the Guidance, which is the same either way).
    """

    def __init__(self, config: TrustConfig | None = None, rules: RuleSet | str | Path | None = None):
        self.config = config or TrustConfig()
        self.rules = rules
        self.nlp = build_pipeline(self.config, rules)
        from . import components  # after build_pipeline has imported spaCy without torch
        from .extensions import GUIDANCE, get

        self._guidance = lambda doc: get(doc, GUIDANCE)
        self._symbolizer_name = components.PIPE_NAMES[-1]

    def __call__(self, text: str) -> Guidance:
        """Symbolize one text (normalised and, when long, read in parts: :mod:`.text_input`)."""
        text = check_text(text)
        settings = self.component_cfg()
        if _plain(text):  # most texts
            return self._guidance(self.nlp(text, component_cfg=settings))
        prepared = prepare(text)
        parts = [self._guidance(self.nlp(part, component_cfg=settings)) for _, part in prepared.parts]
        return assemble(prepared, parts)

    def pipe(self, texts: Iterable[str], batch_size: int = 256, n_process: int = 1) -> Iterator[Guidance]:
        """Symbolize many texts, in order. ``n_process > 1`` spreads batches over worker processes, each
        with a pipeline of this config and these rules (a RuleSet is sent to them whole)."""
        if n_process > 1:
            with self.workers(n_process) as pool:
                yield from pool.pipe(texts, batch_size)
            return
        iterator = iter(texts)
        while chunk := [check_text(t) for t in islice(iterator, batch_size)]:
            yield from self._pipe_chunk([t if _plain(t) else prepare(t) for t in chunk], batch_size)

    def _pipe_chunk(self, chunk: list[str | Prepared], batch_size: int) -> Iterator[Guidance]:
        """The Guidance of each text (a plain str) or prepared text, its parts piped with the others."""
        parts = (p for item in chunk for p in ([item] if isinstance(item, str) else _texts(item)))
        docs = self.nlp.pipe(parts, batch_size=batch_size, component_cfg=self.component_cfg())
        results = map(self._guidance, docs)
        for item in chunk:
            if isinstance(item, str):
                yield next(results)
            else:
                yield assemble(item, [next(results) for _ in item.parts])

    def component_cfg(self) -> dict:
        """The ``component_cfg`` of this class's calls: no span groups, since it returns Guidance, not the
        Doc. A new dict each call, since spaCy's ``pipe`` adds its ``batch_size`` to the one it is given."""
        return {self._symbolizer_name: {"spans": False}}

    @contextmanager
    def workers(self, n_process: int) -> Iterator[WorkerPool]:
        """``with symbolizer.workers(4) as pool``: ``pool.pipe(texts)`` spreads batches over 4 processes
        that start once for all the calls (each builds the pipeline: about a second)."""
        with ProcessPoolExecutor(
            n_process, initializer=_init_worker, initargs=(self.config, self.rules)
        ) as pool:
            yield WorkerPool(self, pool, n_process)


class WorkerPool:
    """A :class:`Symbolizer`'s worker processes (see :meth:`Symbolizer.workers`): ``pipe`` over them, one
    text (``__call__``) in this process, with the same result."""

    def __init__(self, symbolizer: Symbolizer, executor: ProcessPoolExecutor, n_process: int):
        self.symbolizer, self._executor, self.n_process = symbolizer, executor, n_process

    def __call__(self, text: str) -> Guidance:
        return self.symbolizer(text)

    def pipe(self, texts: Iterable[str], batch_size: int = 256) -> Iterator[Guidance]:
        """The texts' Guidance in order, ``batch_size`` texts a task, ``n_process`` tasks at a time."""
        iterator = iter(texts)
        while chunk := [check_text(t) for t in islice(iterator, batch_size * self.n_process)]:
            parts = [chunk[i : i + batch_size] for i in range(0, len(chunk), batch_size)]
            for results in self._executor.map(_work, parts):
                yield from results


_worker: Symbolizer | None = None


def _init_worker(config: TrustConfig, rules: RuleSet | str | Path | None) -> None:
    global _worker
    _worker = Symbolizer(config, rules)


def _work(texts: list[str]) -> list[Guidance]:
    assert _worker is not None
    return list(_worker.pipe(texts))


@lru_cache(maxsize=8)
def _default_symbolizer(config: TrustConfig) -> Symbolizer:
    return Symbolizer(config)


def symbolize(text: str, config: TrustConfig | None = None) -> Guidance:
    """Symbolize one piece of guidance with the shipped rules (the pipeline is built once and reused)."""
    return _default_symbolizer(config or TrustConfig())(text)
