"""Every stage is linear in the text's length: work (Python lines executed inside lang2sym, a deterministic
count) grows in proportion to the text for each stress shape. Times are for benchmarks/adversarial.py.

Compiled modules run no Python lines, so when the engine is compiled the counts come from a child process
running the pure-Python engine (``LANG2SYM_PURE=1``): the same code, line for line.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import lang2sym
from lang2sym import _engine

PACKAGE = str(Path(lang2sym.__file__).parent)

# Repeated units that each made some stage quadratic (or worse) before, and ordinary guidance.
SHAPES = [
    ",",  # the parser's back-scan past commas
    "(),.;:!?\"'",
    "at the end, , , , , , , , turn left, ",
    "turn left no right ",  # the repair window walked to the sentence start per editing term
    "go left I mean right ",
    "go straight actually left ",
    "hello sorry ",
    "so well no ",
    "what uh who uh ",
    "what is it no what is ",
    "take the the second left no the third ",  # a pass over all phrases per repair cue
    "Sorry, right. ",
    "turn left. sorry, ",
    "I think maybe ",  # sentence end and scope ends searched per hedge
    "turn left I think ",
    # (not "I think you go left then ": since "then" makes each copy a new action rather than a repetition,
    # N hedges in one unpunctuated sentence each change every later symbol, so that output is N^2 long)
    "I think you go left. ",
    "I think you go left then right. ",
    "go left then uh go straight then uh turn right and ",  # a pass over all phrases per hesitation
    "uh um ",
    "the uh ",
    "the ",
    "don't never not do not never don't not ",  # each negation scanned the rest of its clause
    "don't turn left or right or ",
    "don't take the first left take the second one ",
    "at the intersection twice ",
    "turn left twice three times four times ",  # counts multiplied: exponential
    "a-no-b-",  # reparanda reaching back over one long hyphenated word
    "the second third fourth fifth ",
    "one two three 4 5 6 ",
    "go past 100 blocks twice ",
    "go <pause .6> left ",
    "Go straight and err take the second left. It's probably the first right. ",
]


def _work(symbolizer, text: str) -> int:
    """Lines of lang2sym code executed while symbolizing ``text``."""
    lines = 0

    def local(frame, event, arg):
        nonlocal lines
        if event == "line":
            lines += 1
        return local

    def on_call(frame, event, arg):
        return local if frame.f_code.co_filename.startswith(PACKAGE) else None

    previous = sys.gettrace()
    sys.settrace(on_call)
    try:
        symbolizer(text)
    finally:
        sys.settrace(previous)
    return lines


def _works(symbolizer, unit: str) -> tuple[int, int, int]:
    """Work at k, 2k and 4k copies of the unit (about 1,000 to 4,000 characters)."""
    k = 1000 // len(unit)
    symbolizer(unit * 4 * k)  # fill the per-word caches first, so every count sees them warm
    w1, w2, w4 = (_work(symbolizer, unit * m * k) for m in (1, 2, 4))
    return w1, w2, w4


@pytest.fixture(scope="module")
def works(symbolizer) -> dict[str, tuple[int, int, int]]:
    """The work of every shape, counted in this process on the pure-Python engine, else in a child on it."""
    if _engine.ENGINE == "pure":
        return {unit: _works(symbolizer, unit) for unit in SHAPES}
    child = subprocess.run(
        [sys.executable, __file__],
        env={**os.environ, "LANG2SYM_PURE": "1"},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert child.returncode == 0, child.stderr
    return {unit: tuple(w) for unit, w in json.loads(child.stdout).items()}


def test_the_counts_come_from_python_code(works):
    assert all(w1 > 0 for w1, _, _ in works.values())


@pytest.mark.parametrize("unit", SHAPES)
def test_work_grows_in_proportion_to_the_text(works, unit):
    """Work w at k, 2k and 4k copies of the unit: for w = a + b*n the second step costs twice the first; a
    quadratic term makes it up to four times (a fixed cost cancels)."""
    w1, w2, w4 = works[unit]
    growth = (w4 - w2) / (w2 - w1)
    assert growth < 2.15, f"doubling the text again costs {growth:.2f}x the first doubling: not linear"


def test_counts_replace_each_other_instead_of_multiplying(sym):
    assert sym("turn left twice") == ["L", "L"]
    assert sym("turn left twice three times") == ["L", "L", "L"]  # a self-correction: the last count
    # Multiplying, these 31 words gave 2*3*4*2*3 ** 3 symbols (over 10**6); now the last count holds.
    assert sym("turn left" + " twice three times four times 2 times 3 times" * 3) == ["L"] * 3
    assert sym("turn left twice, three times") == ["L", "L"]  # after a comma the count has no action


if __name__ == "__main__":  # the child of ``works``: the counts of every shape, as JSON
    assert _engine.ENGINE == "pure" and not _engine.loaded_compiled()
    one = lang2sym.Symbolizer()
    print(json.dumps({unit: _works(one, unit) for unit in SHAPES}))
    assert not _engine.loaded_compiled()
