"""What the dataclasses of the compiled engine share.

The records made for every text (segments, phrases, cues, symbols, Guidance...) write out their ``__init__``.
Compiled by mypyc, the ``__init__`` a dataclass generates runs as interpreted Python: 420 ns to make a frozen
record against 28 ns written out (docs/performance.md). ``tests/package/test_engine.py`` keeps it so. The
frozen ones set their fields with ``object.__setattr__``, which compiles to a direct store.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any


def reduce_frozen(record: Any) -> tuple:
    """``__reduce__`` of a frozen dataclass: rebuild it through ``__init__``. Pickle's default sets the fields
    one by one, which a frozen class compiled by mypyc refuses (spaCy's ``n_process`` pickles the Docs, and
    with them the Guidance)."""
    return type(record), tuple(getattr(record, f.name) for f in fields(record))
