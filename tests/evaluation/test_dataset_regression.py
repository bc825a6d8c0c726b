"""Regression floor: the symbolizer's figures on the Lang2Sym test split may not slide back.

The floors are the figures reached when they were last raised (`lang2sym dataset eval --split test --json`
with `--origin written` / `--origin template`). Raise them when the symbolizer improves; lowering one needs
a reason in the commit message. Note that the rules were developed looking at the written entries,
so their written figures are not a blind measure (see docs/dataset.md).
"""

import pytest

from lang2sym import datasets
from lang2sym.evaluation import lang2sym_dataset

FLOORS = {
    # origin: (symbols_exact, confidence_exact, task_success, tau_h_mae ceiling)
    "written": (1.0, 1.0, 1.0, 0.0005),
    "template": (1.0, 1.0, 1.0, 0.0005),
}


@pytest.fixture(scope="module")
def test_split():
    return datasets.load("test")


@pytest.mark.parametrize("origin", sorted(FLOORS))
def test_test_split_figures_do_not_drop(test_split, symbolizer, origin):
    symbols, confidence, task, mae = FLOORS[origin]
    rows = test_split[test_split["origin"] == origin]
    result = lang2sym_dataset.evaluate(rows, symbolizer)
    assert result["n"] == len(rows) > 100
    assert result["symbols_exact"] >= symbols
    assert result["confidence_exact"] >= confidence
    assert result["task_success"] >= task
    assert result["tau_h_mae"] <= mae + 1e-9
