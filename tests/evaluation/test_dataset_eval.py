"""lang2sym.evaluation.lang2sym_dataset.evaluate against a fake symbolizer whose answers are set per text."""

from __future__ import annotations

import pytest
from dataset_fixtures import FakeSymbolizer, good_entries, write_dataset

import lang2sym
from lang2sym import datasets as ds
from lang2sym.evaluation.lang2sym_dataset import evaluate


def _text(entry_id: str) -> str:
    return next(e["text"] for e in good_entries() if e["id"] == entry_id)


@pytest.fixture()
def root(tmp_path):
    return write_dataset(tmp_path / "data")


def test_gold_answers_score_perfectly(root):
    result = evaluate(ds.load(path=root), FakeSymbolizer(), path=root)
    assert result["n"] == 6
    for key in ("symbols_exact", "confidence_exact", "task_success"):
        assert result[key] == 1.0
    assert result["tau_h_mae"] == 0.0
    assert result["failures"] == []
    assert result["by_origin"]["template"]["n"] == 1
    assert result["by_phenomenon"]["no_direction"]["task_success"] == 1.0


def test_mixed_answers(root):
    answers = {
        _text("grid-w001"): (["U*", "L"], [1.0, 1.0]),  # other symbols, same end node
        _text("grid-w002"): (["L", "U"], [0.75, 1.0]),  # right symbols, hesitation missed
        _text("grid-w003"): (["R", "L"], [0.5, 0.5]),  # misleading gold: ends at the real target instead
        _text("grid-w004"): (["R"], [1.0]),  # symbols where the gold has none
        _text("ring-t0001"): (["D"], [1.0]),  # cannot be executed: no branch behind
    }
    result = evaluate(ds.load(path=root), FakeSymbolizer(answers), path=root)
    assert result["n"] == 6
    assert result["symbols_exact"] == round(2 / 6, 4)
    assert result["confidence_exact"] == round(1 / 6, 4)
    assert result["tau_h_mae"] == round((0.1875 + 1.0) / 6, 4)
    assert result["task_success"] == 0.5
    assert result["by_origin"]["template"] == {
        "n": 1, "symbols_exact": 0.0, "confidence_exact": 0.0, "tau_h_mae": 0.0, "task_success": 0.0,
    }  # fmt: skip
    assert result["by_origin"]["written"]["task_success"] == 0.6
    assert result["by_phenomenon"]["repair"]["symbols_exact"] == 1.0
    assert result["by_phenomenon"]["repair"]["confidence_exact"] == 0.0
    assert result["by_phenomenon"]["no_direction"]["tau_h_mae"] == 1.0
    assert "twice" not in result["by_phenomenon"]
    failures = {f["id"]: f for f in result["failures"]}
    assert set(failures) == {"grid-w001", "grid-w002", "grid-w003", "grid-w004", "ring-t0001"}
    assert failures["grid-w001"]["task_success"] is True
    assert failures["grid-w003"]["task_success"] is False
    assert failures["grid-w002"]["gold"]["confidence"] == [0.375, 1.0]
    assert failures["grid-w002"]["predicted"] == {
        "symbols": ["L", "U"],
        "confidence": [0.75, 1.0],
        "tau_h": 0.875,
    }
    assert failures["grid-w004"]["text"] == _text("grid-w004")


def test_tau_h_error_leaves_out_entries_where_both_are_none(root):
    answers = {_text("grid-w003"): (["R"], [1.0])}  # tau_h 1.0 against 0.5
    result = evaluate(ds.load(path=root), FakeSymbolizer(answers), path=root)
    # Five entries have a tau_h; the no-direction entry (both None) is not averaged in.
    assert result["tau_h_mae"] == 0.1


def test_confidence_within_tolerance_is_exact(root):
    answers = {_text("grid-w002"): (["L", "U"], [0.375 + 1e-9, 1.0])}
    result = evaluate(ds.load(path=root), FakeSymbolizer(answers), path=root)
    assert result["confidence_exact"] == 1.0


def test_empty_prediction_for_a_route_fails_the_task(root):
    answers = {_text("ring-w001"): ([], [])}
    result = evaluate(ds.load("test", path=root), FakeSymbolizer(answers), path=root)
    assert result["task_success"] == 0.5
    assert result["tau_h_mae"] == 0.5  # exactly one tau_h is None: error 1.0, over 2 entries


def test_symbolizer_returning_too_few_results(root):
    class Short(FakeSymbolizer):
        def pipe(self, texts):
            return list(super().pipe(texts))[:-1]

    with pytest.raises(ValueError, match="5 results for 6 texts"):
        evaluate(ds.load(path=root), Short(), path=root)


def test_default_symbolizer_is_lang2sym_symbolizer(root, monkeypatch):
    monkeypatch.setattr(lang2sym, "Symbolizer", FakeSymbolizer, raising=False)
    result = evaluate(ds.load(path=root), path=root)
    assert result["confidence_exact"] == 1.0
