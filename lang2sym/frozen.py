"""What the frozen dataclasses of the compiled engine share."""

from __future__ import annotations

from dataclasses import fields
from typing import Any


def reduce_frozen(record: Any) -> tuple:
    """``__reduce__`` of a frozen dataclass: rebuild it through ``__init__``. Pickle's default sets the fields
    one by one, which a frozen class compiled by mypyc refuses (spaCy's ``n_process`` pickles the Docs, and
    with them the Guidance)."""
    return type(record), tuple(getattr(record, f.name) for f in fields(record))
