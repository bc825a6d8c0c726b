"""The Doc contract: every ``Doc._`` field and ``doc.spans`` key the lang2sym components read or write,
declared once, with its type and what it holds.

| field | type | written by | read by |
|---|---|---|---|
| ``l2s_features`` | :class:`~lang2sym.pipeline.features.TokenFeatures` | the first component | all components
|
| ``l2s_markup`` | ``list[RawCue]`` | lang2sym_hesitation | repair, uncertainty, symbolizer |
| ``l2s_hesitations`` | ``list[RawCue]`` | lang2sym_hesitation | repair, uncertainty, symbolizer |
| ``l2s_repairs`` | ``list[RawRepair]`` | lang2sym_repair | symbolizer |
| ``l2s_scope_cues`` | ``list[RawCue]`` | lang2sym_uncertainty | symbolizer |
| ``l2s_guidance`` | :class:`~lang2sym.guidance.Guidance` | lang2sym_symbolizer | the user |

``doc.spans["lang2sym_cues"]`` (label: the cue type) and ``doc.spans["lang2sym_phrases"]`` (label: the
phrase's symbols) are written by lang2sym_symbolizer, for displaCy's span view and spaCy's scorer. No
``Token._`` or ``Span._`` field is used: per-token values live in ``l2s_features``. A field left unset reads
as None.

:func:`get` and :func:`put` read and write a field in the slot of ``doc.user_data`` that ``doc._.<name>`` uses
(a ``doc._`` access builds an object and costs a few microseconds; the components make a dozen per Doc). When
spaCy keys that slot another way, they fall back to ``doc._``.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any, Final

from spacy.tokens import Doc
from spacy.tokens.underscore import Underscore

from ..frozen import reduce_frozen

FEATURES: Final = "l2s_features"
MARKUP: Final = "l2s_markup"
HESITATIONS: Final = "l2s_hesitations"
REPAIRS: Final = "l2s_repairs"
SCOPE_CUES: Final = "l2s_scope_cues"
GUIDANCE: Final = "l2s_guidance"
#: ``doc.spans`` keys
CUE_SPANS: Final = "lang2sym_cues"
PHRASE_SPANS: Final = "lang2sym_phrases"
UNRESOLVED_SPANS: Final = "lang2sym_unresolved"


@dataclass(frozen=True)
class DocField:
    """One ``Doc._`` field of the contract."""

    name: str
    type: str
    holds: str

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)


FIELDS: Final = {
    f.name: f
    for f in (
        DocField(
            FEATURES, "TokenFeatures", "texts, norms, category masks, offsets and sentences of the tokens"
        ),
        DocField(
            MARKUP, "list[RawCue]", "transcription markup (<laughter>, short pauses): neither words nor cues"
        ),
        DocField(HESITATIONS, "list[RawCue]", "fillers (category 'filler') and silent pauses ('pause')"),
        DocField(REPAIRS, "list[RawRepair]", "repairs and repetitions, in token ranges"),
        DocField(
            SCOPE_CUES,
            "list[RawCue]",
            "what the uncertainty detector finds: hedges ('uncertainty'), the words that end their scope "
            "('booster', 'scope_end') and discourse markers ('discourse_marker', no affect)",
        ),
        DocField(GUIDANCE, "Guidance", "symbols, confidences, tau_h and cues of the whole Doc"),
    )
}


def _slot(name: str) -> tuple:
    return ("._.", name, None, None)


def _fast_access() -> bool:
    """Whether ``doc._.name`` lives at ``doc.user_data[_slot(name)]`` in this spaCy (true from 2.0 to 3.8)."""
    try:
        probe: Any = SimpleNamespace(_start=None, _end=None)
        return Underscore._get_key(probe, "x") == _slot("x")
    except Exception:  # another spaCy: go through doc._
        return False


_FAST: Final = _fast_access()
#: the user_data key of each field (made once: a key tuple per lookup was a tenth of the lookup)
_SLOTS: Final = {name: _slot(name) for name in FIELDS}


def get(doc: Doc, name: str) -> Any:
    """``doc._.<name>`` (None when unset)."""
    if _FAST:
        data: dict[Any, Any] = doc.user_data
        return data.get(_SLOTS.get(name) or _slot(name))
    return doc._.get(name)


def put(doc: Doc, name: str, value: Any) -> None:
    """``doc._.<name> = value``."""
    if _FAST:
        data: dict[Any, Any] = doc.user_data
        data[_SLOTS.get(name) or _slot(name)] = value
    else:
        doc._.set(name, value)


def register() -> None:
    """Register the ``Doc._`` fields (once; registering again changes nothing)."""
    for name in FIELDS:
        if not Doc.has_extension(name):
            Doc.set_extension(name, default=None)


register()
