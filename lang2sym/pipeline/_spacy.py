"""Importing spaCy without torch.

thinc (spaCy's ML layer) imports torch at start-up whenever it is installed, which triples the import time
(about 0.7 s -> 2.1 s here) although lang2sym uses no neural model. When torch is not imported yet, we hide it
while spaCy loads, so thinc runs without its torch shims in this process. Set LANG2SYM_ALLOW_TORCH=1 to let
thinc see torch (e.g. to run a torch-based spaCy model in the same process).

The first import, and the first pipeline built (:data:`LOCK`), happen in one thread at a time: spaCy's modules
import each other in a circle, and two threads importing them at once got a partially initialised module
(``cannot import name 'Language' from partially initialized module 'spacy.language'``).
"""

from __future__ import annotations

import os
import sys
import threading
from types import ModuleType

#: Held while spaCy is imported and while a pipeline is built (re-entrant: building imports spaCy).
LOCK = threading.RLock()
_imported: list[ModuleType] = []  # spaCy once its import has finished (sys.modules has it before)


def import_spacy() -> ModuleType:
    """``import spacy``, keeping torch out of the import unless it is already loaded or allowed."""
    if _imported:
        return _imported[0]
    with LOCK:
        if not _imported:
            _imported.append(_import())
    return _imported[0]


def _import() -> ModuleType:
    if "spacy" in sys.modules and "spacy.language" in sys.modules:  # imported by someone else: finished,
        import spacy  # since another thread's import would have held the module lock

        return spacy
    hide = "torch" not in sys.modules and os.environ.get("LANG2SYM_ALLOW_TORCH") != "1"
    if hide:
        sys.modules["torch"] = None  # type: ignore[assignment]  # `import torch` now raises ImportError
    try:
        import spacy
        import spacy.language  # noqa: F401  (the whole of spaCy's import cycle, done here)
    finally:
        if hide and sys.modules.get("torch", False) is None:
            del sys.modules["torch"]
    return spacy
