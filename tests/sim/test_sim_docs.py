"""docs/sim.md's "From Python" example gives what the page says it gives (it had drifted from the env)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

pytest.importorskip("gymnasium")

PAGE = Path(__file__).parents[2] / "docs" / "sim.md"


def _example() -> tuple[str, dict[str, str]]:
    """The example's code, and what its comments say each shown expression is."""
    block = re.search(r"From Python:\s*```python\n(.*?)```", PAGE.read_text(), re.S).group(1)
    code, shown, current = [], {}, None
    for line in block.splitlines():
        expression, _, comment = line.partition("#")
        if expression.strip():
            current = expression.strip()
            code.append(expression.rstrip())
            if current.startswith("info["):
                shown[current] = comment.strip()
        elif current in shown:  # a comment continuing the one above
            shown[current] += " " + comment.strip()
    return "\n".join(code), shown


def test_the_from_python_example_shows_what_runs():
    code, shown = _example()
    namespace: dict = {}
    runnable = code.replace('info["heard"]\n', "").replace('info["why"]\n', "")
    exec(compile(runnable, str(PAGE), "exec"), namespace)
    info = namespace["info"]
    assert info["heard"] == ast.literal_eval(shown['info["heard"]'])
    why = shown['info["why"]']
    assert info["why"] == ast.literal_eval(why[why.index("{") :])
