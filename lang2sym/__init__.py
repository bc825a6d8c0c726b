"""lang2sym: route guidance -> direction symbols (U, L, R, D, U*), affective cues and the trust metric tau_h.

>>> from lang2sym import symbolize
>>> g = symbolize("Go straight and err take the second left")
>>> g.directions, [round(c, 2) for c in g.confidences], round(g.tau_h, 3)
(['U', 'U', 'L'], [1.0, 0.5, 0.5], 0.667)

Names are imported lazily so that ``import lang2sym`` (and the CLI's ``--help``) does not load spaCy.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING

from . import _engine  # noqa: F401  (first: it decides between the compiled and the pure-Python modules)

__version__ = "0.1.0"

_EXPORTS = {
    "symbolize": "pipeline.api",
    "Symbolizer": "pipeline.api",
    "build_pipeline": "pipeline.api",
    "MAX_CHARS": "pipeline.api",
    "TrustConfig": "trust",
    "Guidance": "guidance",
    "Symbol": "guidance",
    "Cue": "guidance",
    "Landmark": "guidance",
    "Unresolved": "guidance",
    "RuleSet": "rules.ruleset",
    "Rule": "rules.ruleset",
    "RuleError": "rules.ruleset",
    "FloorPlan": "floorplan",
    "analyze_audio": "audio",
}
__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:  # pragma: no cover
    from .audio import analyze_audio
    from .floorplan import FloorPlan
    from .guidance import Cue, Guidance, Landmark, Symbol, Unresolved
    from .pipeline.api import MAX_CHARS, Symbolizer, build_pipeline, symbolize
    from .rules.ruleset import Rule, RuleError, RuleSet
    from .trust import TrustConfig


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'lang2sym' has no attribute {name!r}")
