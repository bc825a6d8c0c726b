"""Importing spaCy without torch.

thinc (spaCy's ML layer) imports torch at start-up whenever it is installed, which triples the import time
(about 0.7 s -> 2.1 s here) although lang2sym uses no neural model. When torch is not imported yet, we hide it
while spaCy loads, so thinc runs without its torch shims in this process. Set LANG2SYM_ALLOW_TORCH=1 to let
thinc see torch (e.g. to run a torch-based spaCy model in the same process).
"""

from __future__ import annotations

import os
import sys
from types import ModuleType


def import_spacy() -> ModuleType:
    """``import spacy``, keeping torch out of the import unless it is already loaded or allowed."""
    if "spacy" in sys.modules:
        return sys.modules["spacy"]
    hide = "torch" not in sys.modules and os.environ.get("LANG2SYM_ALLOW_TORCH") != "1"
    if hide:
        sys.modules["torch"] = None  # type: ignore[assignment]  # `import torch` now raises ImportError
    try:
        import spacy
    finally:
        if hide and sys.modules.get("torch", False) is None:
            del sys.modules["torch"]
    return spacy
