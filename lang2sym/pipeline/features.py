"""Per-document token features, computed once and shared by every lang2sym component.

Making a spaCy Token object costs more than most rule lookups, and every component reads the same few things
of each token, so the first component to ask reads the Doc's arrays once (the word, its trailing space, its
offset, its sentence start: from spaCy's structs through :mod:`lang2sym.pipeline._doc_arrays` when it was
built for this spaCy, else ``doc.to_array``) and looks each word up once in the lexicon's memo of
``(text, norm, mask, heads)`` (:meth:`lang2sym.rules.lexicon.Lexicon.token`). The result is kept on the Doc
(``doc._.l2s_features``, see :mod:`lang2sym.pipeline.extensions`).

Sentence boundaries come from the Doc (a sentencizer, a parser). A Doc without any gets the ones spaCy's
default sentencizer would set, for the components' own use (the Doc is left as it is), so the components give
the same result in any pipeline, with or without a sentencizer before them.
"""

from __future__ import annotations

from typing import Any, Final, cast

from spacy.about import __version__ as spacy_version
from spacy.attrs import IDX, ORTH, SENT_START, SPACY
from spacy.tokens import Doc

from .. import _engine
from ..rules.lexicon import PUNCT, SENT_CHAR, Lexicon
from . import extensions

_ATTRS: Final = [ORTH, SPACY, IDX, SENT_START]


def _struct_reader() -> Any:
    """:mod:`lang2sym.pipeline._doc_arrays` when the compiled engine runs and that helper was built against
    the spaCy that runs (it reads spaCy's C structs, whose layout is the build's); else None:
    ``doc.to_array``."""
    if _engine.ENGINE != "compiled":
        return None
    try:
        from . import _doc_arrays
    except Exception:  # not built (ImportError), or built for a spaCy whose types differ (ValueError)
        return None
    return _doc_arrays if _doc_arrays.SPACY_VERSION == spacy_version else None


#: the Doc reader of the token features, or None (see :func:`_struct_reader`)
DOC_READER: Final = _struct_reader()


def doc_columns(doc: Doc) -> list[list[int]]:
    """``doc.to_array([ORTH, SPACY, IDX, SENT_START]).T.tolist()``: each token's word, trailing space,
    offset and sentence start."""
    if DOC_READER is not None:
        return cast("list[list[int]]", DOC_READER.columns(doc))
    return doc.to_array(_ATTRS).T.tolist() if len(doc) else [[], [], [], []]


def has_sentences(doc: Doc) -> bool:
    """``doc.has_annotation("SENT_START")``."""
    if DOC_READER is not None:
        return bool(DOC_READER.has_sentences(doc))
    return bool(doc.has_annotation("SENT_START"))


class TokenFeatures:
    """Per-token texts, normalised texts, masks (rule categories and flags, see
    :mod:`lang2sym.rules.lexicon`), trailing spaces, character offsets and sentence starts of one Doc, as
    plain lists."""

    __slots__ = (
        "text",
        "texts",
        "norms",
        "masks",
        "heads",
        "spaces",
        "starts",
        "sent_start",
        "own_sentences",
        "present",
        "lexicon",
    )

    def __init__(self, doc: Doc, lexicon: Lexicon):
        n = len(doc)
        orths, spaces, starts, opens = doc_columns(doc)
        # One pass over the tokens, each looked up once. Compiled, a value typed int is unboxed when read and
        # boxed again (a new Python int: the masks are large) when stored, so the words' entries are read
        # as objects and go into the lists as they are; this loop was most of the features' cost.
        known = cast("dict[object, tuple[str, str, object, object]]", lexicon.known_tokens)
        texts: list[str] = []
        norms: list[str] = []
        masks: list[object] = []
        heads: list[object] = []
        parts: list[str] = []  # the text's pieces: each token and its trailing space
        present = 0
        orth_objects = cast("list[object]", orths)
        for i in range(n):
            orth = orth_objects[i]
            info = known.get(orth)
            if info is None:
                info = cast("tuple[str, str, object, object]", lexicon.token(cast(int, orth), doc.vocab))
            text, word, mask, head = info
            texts.append(text)
            norms.append(word)
            masks.append(mask)
            heads.append(head)
            parts.append(text)
            if spaces[i]:
                parts.append(" ")
            present |= cast(int, mask) | cast(int, head)
        self.texts: list[str] = texts
        self.norms: list[str] = norms
        self.masks: list[int] = cast("list[int]", masks)
        self.heads: list[int] = cast("list[int]", heads)
        self.spaces: list[int] = spaces  # 1 where the token has a trailing space
        self.starts: list[int] = starts
        self.text: str = "".join(parts)
        #: the categories and flags of any token, and the categories any phrase may start with
        self.present: int = present
        self.lexicon = lexicon
        # 1 = opens a sentence, -1 (as an unsigned 64-bit number) = does not, 0 = not set
        self.own_sentences = n > 1 and not any(opens[1:]) and "sents" not in doc.user_hooks
        if self.own_sentences:
            self.sent_start = self._default_sentences()
        else:
            self.sent_start = []
            current = 0
            for i, value in enumerate(opens):
                if value == 1:
                    current = i
                self.sent_start.append(current)

    def _default_sentences(self) -> list[int]:
        """Sentence starts as spaCy's default sentencizer sets them: after a sentence-final character, at the
        first token that is neither punctuation nor such a character."""
        n = len(self.masks)
        if not self.present & SENT_CHAR:
            return [0] * n
        out, current, seen = [], 0, False
        for i, mask in enumerate(self.masks):
            if seen and not mask & (PUNCT | SENT_CHAR):
                current, seen = i, False
            elif mask & SENT_CHAR:
                seen = True
            out.append(current)
        return out

    @property
    def whitespace(self) -> list[str]:
        """Each token's trailing whitespace, as spaCy's ``Token.whitespace_``."""
        return [" " if s else "" for s in self.spaces]

    def __len__(self) -> int:
        return len(self.texts)

    def end(self, i: int) -> int:
        """Character offset just after token ``i``."""
        return self.starts[i] + len(self.texts[i])

    def chars(self, a: int, b: int) -> tuple[int, int]:
        """Character span of tokens ``a:b`` (b exclusive, b > a)."""
        return self.starts[a], self.starts[b - 1] + len(self.texts[b - 1])

    def span_text(self, a: int, b: int) -> str:
        start, end = self.chars(a, b)
        return self.text[start:end]


def features(doc: Doc, lexicon: Lexicon, sentences: bool = True) -> TokenFeatures:
    """The Doc's :class:`TokenFeatures`, built on first use (again if the Doc got other tokens since, or if
    another lexicon asks, or, unless the caller reads no sentences (``sentences=False``), if the Doc got
    sentences since)."""
    cached: TokenFeatures | None = extensions.get(doc, extensions.FEATURES)
    if (
        cached is not None
        and cached.lexicon is lexicon
        and len(cached) == len(doc)
        and not (sentences and cached.own_sentences and has_sentences(doc))
    ):
        return cached
    built = TokenFeatures(doc, lexicon)
    extensions.put(doc, extensions.FEATURES, built)
    return built


def pick(values: list[int], idx: list[int]) -> list[int]:
    """``[values[i] for i in idx]``, the items copied as objects: compiled, each int item would be unboxed
    and then boxed again into a new Python int (masks are large numbers)."""
    items = cast("list[object]", values)
    return cast("list[int]", [items[i] for i in idx])


def last_before(keep: list[bool]) -> list[int]:
    """A prefix array over positions ``0..n`` (n = len(keep)): ``[i]`` = the last ``j < i`` with ``keep[j]``,
    or -1. The flags come as a list, not a function, so compiled callers build them without a call each."""
    out, last = [], -1
    for j, kept in enumerate(keep):
        out.append(last)
        if kept:
            last = j
    out.append(last)
    return out


def first_from(keep: list[bool]) -> list[int]:
    """A suffix array over positions ``0..n`` (n = len(keep)): ``[i]`` = the first ``j >= i`` with
    ``keep[j]``, or ``n``."""
    n = len(keep)
    out = [n] * (n + 1)
    for j in range(n - 1, -1, -1):
        out[j] = j if keep[j] else out[j + 1]
    return out
