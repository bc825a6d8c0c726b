"""Which engine runs: the symbolizer's hot modules compiled by mypyc (``setup.py``), or the same modules as
pure Python.

The compiled modules are extension files beside their sources, and Python imports an extension before a
source of the same name. So when a source is edited in a checkout and not rebuilt, the edit would have no
effect. To rule that out, this module (imported first by ``lang2sym/__init__.py``) serves every one of these
modules from its source, with a warning, when any compiled file is older than its source, missing beside
compiled others, or left from an earlier build (compiled modules call each other directly, so they are used
all together or not at all).
``LANG2SYM_PURE=1`` asks for the pure-Python engine on purpose (the line-counting test needs it).
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import os
import sys
import warnings
from pathlib import Path

#: the modules setup.py compiles (it reads this list)
COMPILED = (
    "frozen",
    "rules.ruleset",
    "rules.categories",
    "guidance",
    "pipeline.extensions",
    "rules.lexicon",
    "pipeline.features",
    "symbolizer.assemble",
    "symbolizer.classes",
    "symbolizer.component",
    "symbolizer.joins",
    "symbolizer.parser",
    "symbolizer.passes",
    "symbolizer.scan",
    "symbolizer.scan_actions",
    "symbolizer.scan_places",
    "symbolizer.segments",
    "symbolizer.token_index",
    "symbolizer.unresolved",
    "symbolizer.unresolved_rules",
    "disfluency.base",
    "disfluency.hesitation",
    "disfluency.repair",
    "disfluency.repair_context",
    "disfluency.repair_cutoff",
    "disfluency.repair_repetition",
    "disfluency.repair_rough_copy",
    "disfluency.repair_terms",
    "disfluency.uncertainty",
)
#: compiled helpers that are not a compiled copy of a source (Cython; lang2sym.pipeline.features decides on
#: its own whether to use it)
HELPERS = ("pipeline._doc_arrays",)
PACKAGE = Path(__file__).parent
_SUFFIXES = tuple(importlib.machinery.EXTENSION_SUFFIXES)


def source(module: str, package: Path = PACKAGE) -> Path:
    """The ``.py`` file of a module in :data:`COMPILED`."""
    return package.joinpath(*module.split(".")).with_suffix(".py")


def extension(module: str, package: Path = PACKAGE) -> Path | None:
    """The compiled file of a module in :data:`COMPILED`, if there is one."""
    base = package.joinpath(*module.split("."))
    for suffix in _SUFFIXES:
        path = base.with_name(base.name + suffix)
        if path.exists():
            return path
    return None


def unusable(package: Path = PACKAGE) -> str | None:
    """Why the compiled files of ``package`` must not be used (None: there are none, or they are fine)."""
    built = {m: extension(m, package) for m in COMPILED}
    if not any(built.values()):
        return None
    missing = [m for m, path in built.items() if path is None]
    if missing:
        return f"lang2sym/{source(missing[0], package).relative_to(package)} has no compiled file beside it"
    helpers = {extension(h, package) for h in HELPERS}
    for folder in {source(m, package).parent for m in COMPILED}:
        for path in folder.iterdir():
            if path.name.endswith(_SUFFIXES) and path not in built.values() and path not in helpers:
                return f"lang2sym/{path.relative_to(package)} is left from an earlier build"
    if not (package.parent / "pyproject.toml").is_file():
        return None  # an installed package: its sources do not change (and pip's file times say nothing)
    for m, path in built.items():
        if path is not None and source(m, package).stat().st_mtime > path.stat().st_mtime:
            return f"lang2sym/{source(m, package).relative_to(package)} changed after it was compiled"
    return None


class _SourceFinder(importlib.abc.MetaPathFinder):
    """Finds every module of the package that is a ``.py`` file as that file, whatever lies beside it."""

    def find_spec(self, fullname, path=None, target=None):
        prefix = f"{__package__}."
        if not fullname.startswith(prefix):
            return None
        found = source(fullname[len(prefix) :])
        return importlib.util.spec_from_file_location(fullname, found) if found.is_file() else None


def _choose() -> str:
    """Install the source finder when the pure engine is asked for or the compiled one is stale."""
    asked = os.environ.get("LANG2SYM_PURE", "0") not in ("", "0")
    reason = None if asked else unusable()
    if asked or reason:
        if reason:
            warnings.warn(
                f"lang2sym: {reason}; running the pure-Python engine (same results, slower). Rebuild it "
                "with `pip install -e .` (the Makefile does), or set LANG2SYM_PURE=1 to silence this.",
                RuntimeWarning,
                stacklevel=3,
            )
        sys.meta_path.insert(0, _SourceFinder())
        return "pure"
    return "compiled" if extension(COMPILED[0]) is not None else "pure"


#: "compiled" or "pure": what this process runs
ENGINE = _choose()


def loaded_compiled() -> list[str]:
    """The modules of :data:`COMPILED` imported so far from compiled files (a check of :data:`ENGINE`)."""
    out = []
    for m in COMPILED:
        module = sys.modules.get(f"{__package__}.{m}")
        if module is not None and not str(getattr(module, "__file__", "")).endswith(".py"):
            out.append(m)
    return out
