"""The symbolizer reproduces its golden output exactly (``tests/golden_outputs.py``, recorded before the
engine rewrite): every dataset entry, every example line and every line of the evaluation corpora.

A deliberate change of output is re-recorded with ``python tests/golden_outputs.py record`` in its own
commit, which says why.
"""

import json
from collections import defaultdict

import pytest
from eval_corpora import corpus
from golden_outputs import CORPORA, corpus_inputs, load, outputs, own_inputs


@pytest.fixture(scope="module")
def golden():
    by_set = defaultdict(dict)
    for rec in load():
        by_set[rec["set"]][rec["id"]] = rec
    return by_set


def _differences(symbolizer, golden_set: dict, items: list) -> list[str]:
    assert {ident for _, ident, _ in items} == set(golden_set), "the inputs are not the recorded ones"
    diffs = []
    for new in outputs(symbolizer, items):
        old = golden_set[new["id"]]
        if new != old:
            diffs.append(
                f"{new['set']} {new['id']}:\n  was {json.dumps(old)[:600]}\n  now {json.dumps(new)[:600]}"
            )
    return diffs


def test_own_data_is_reproduced(symbolizer, golden):
    items = list(own_inputs())
    for kind in ("dataset", "examples"):
        part = [item for item in items if item[0] == kind]
        diffs = _differences(symbolizer, golden[kind], part)
        assert diffs == [], f"{len(diffs)} of {len(part)} {kind} outputs changed:\n" + "\n".join(diffs[:5])


@pytest.mark.parametrize("name", list(CORPORA))
def test_corpus_output_is_reproduced(symbolizer, golden, name):
    corpus(name)
    items = list(corpus_inputs(name))
    diffs = _differences(symbolizer, golden[name], items)
    assert diffs == [], f"{len(diffs)} of {len(items)} outputs changed:\n" + "\n".join(diffs[:5])


def test_no_corpus_text_is_in_the_golden_file(golden):
    """R2R and Map Task forbid copying their text: the file keeps spans and labels, never words."""
    corpus("routes/r2r.jsonl")
    texts = [text for _, _, text in corpus_inputs("routes/r2r.jsonl")]
    stored = json.dumps(golden["routes/r2r.jsonl"])
    assert not any(len(t) > 20 and t in stored for t in texts)
    assert all("sha256" in rec and "text" not in rec["record"] for rec in golden["routes/r2r.jsonl"].values())
