"""Where the public evaluation corpora are, and the skip (or, in CI, the failure) when one is missing.

The corpora are read from ``../shared/eval`` next to the repository (or ``$LANG2SYM_EVAL_DIR``); they are not
copied into the repository. ``LANG2SYM_REQUIRE_EVAL=1`` (CI sets it) turns a missing corpus into a failure.
"""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]
EVAL = Path(os.environ.get("LANG2SYM_EVAL_DIR") or ROOT / ".." / "shared" / "eval")
REQUIRE_CORPORA = os.environ.get("LANG2SYM_REQUIRE_EVAL") == "1"


def corpus(*names: str) -> list[Path]:
    """The corpus files ``names`` (paths under EVAL); skip the test when one is missing, or fail under
    ``LANG2SYM_REQUIRE_EVAL=1``."""
    missing = [name for name in names if not (EVAL / name).is_file()]
    if missing:
        reason = (
            f"public evaluation corpora missing: {', '.join(str(EVAL / m) for m in missing)}. They are the "
            "shared/eval folder beside the repository (see docs/evaluation.md); set LANG2SYM_EVAL_DIR to the "
            "folder holding disfluency/ and routes/"
        )
        if REQUIRE_CORPORA:
            pytest.fail(reason + " (LANG2SYM_REQUIRE_EVAL=1: a missing corpus is a failure)")
        pytest.skip(reason)
    return [EVAL / name for name in names]
