"""The dataset's schema (docs/dataset-format.md): the fields of an entry in their order, the value each field
may hold, and the closed vocabularies (splits, origins, styles, phenomena tags; the cue types are
:data:`lang2sym.trust.CUE_TYPES`)."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from typing import Any

from lang2sym.floorplan import HEADINGS, SYMBOLS

# Field order of docs/dataset-format.md; `landmarks` and `unresolved` are the optional fields.
FIELDS = (
    "id", "floorplan", "start", "heading", "target", "text", "symbols", "confidence", "tau_h", "cues",
    "landmarks", "unresolved", "phenomena", "style", "origin", "split", "misleading", "leads_to",
)  # fmt: skip
OPTIONAL_FIELDS = frozenset({"landmarks", "unresolved"})
#: The kinds of an unresolved span: motions no symbol says (spec section 1, "Unresolved").
UNRESOLVED_KINDS = ("angle", "map", "floor", "around")
UNRESOLVED_KEYS = frozenset({"start", "end", "text", "kind"})
SPLITS = ("train", "dev", "test")
ORIGINS = ("written", "template")
STYLES = ("terse", "chatty", "lost", "confident", "spoken", "hedged", "non_native", "asr")
PHENOMENA = (
    "straight", "turn", "ordinal", "count", "twice", "end", "turn_around", "reorder", "elliptical", "again",
    "nth_intersection", "negation", "side_location", "landmark", "right_adverb", "no_direction", "distance",
    "hesitation", "repair", "repetition", "uncertainty_pre", "uncertainty_post", "booster", "but", "asr_slip",
)  # fmt: skip

#: The id of an entry is ``<floorplan>`` followed by this, by origin: ``museum-w012``, ``museum-t0042``.
ID_PATTERN = {"written": r"-w\d{3}", "template": r"-t\d{4}"}


# -- the value each field may hold: a check returns what is wrong, or None --------------------------------
def is_int(value: Any) -> bool:
    """An integer that is not a bool (JSON true/false load as bools, which are ints in Python)."""
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _one_of(options: Sequence[str]):
    def check(value: Any) -> str | None:
        return None if value in options else f"is {value!r}, not one of {', '.join(options)}"

    return check


def _nonempty_str(value: Any) -> str | None:
    return None if isinstance(value, str) and value.strip() else f"must be a non-empty string, got {value!r}"


def _list_of(options: Sequence[str], unique: bool = False):
    def check(value: Any) -> str | None:
        if not isinstance(value, list):
            return f"must be a list, got {type(value).__name__}"
        bad = [v for v in value if v not in options]
        if bad:
            return f"has {bad!r}, not in {', '.join(options)}"
        if unique and len(set(value)) != len(value):
            return f"repeats {sorted(k for k, n in Counter(value).items() if n > 1)!r}"
        return None

    return check


def _confidence_list(value: Any) -> str | None:
    if not isinstance(value, list) or not all(_is_number(v) for v in value):
        return f"must be a list of numbers, got {value!r}"
    if any(not 0 < v <= 1 for v in value):
        return f"has values outside (0, 1]: {value!r}"
    return None


def _dict_list(value: Any) -> str | None:
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        return f"must be a list of objects, got {value!r}"
    return None


#: field -> its check (the type and vocabulary of its value; what the value says is checked in validation.py)
FIELD_CHECKS: dict[str, Callable[[Any], str | None]] = {
    "id": _nonempty_str,
    "floorplan": _nonempty_str,
    "start": _nonempty_str,
    "heading": _one_of(HEADINGS),
    "target": _nonempty_str,
    "text": _nonempty_str,
    "symbols": _list_of(SYMBOLS),
    "confidence": _confidence_list,
    "tau_h": lambda v: None if v is None or _is_number(v) else f"must be a number or null, got {v!r}",
    "cues": _dict_list,
    "landmarks": _dict_list,
    "unresolved": _dict_list,
    "phenomena": _list_of(PHENOMENA, unique=True),
    "style": _one_of(STYLES),
    "origin": _one_of(ORIGINS),
    "split": _one_of(SPLITS),
    "misleading": lambda v: None if isinstance(v, bool) else f"must be true or false, got {v!r}",
    "leads_to": lambda v: None if v is None or isinstance(v, str) else f"must be a string or null, got {v!r}",
}
