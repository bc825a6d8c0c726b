"""``lang2sym eval routes`` on the shipped blind gold (Map Task and SCOUT lines 1-100): the scores, the join
of Map Task's text from the corpus, and a floor under the figures of docs/evaluation.md.

The Map Task text is not in the repository (CC BY-NC-SA): the corpus comes from ``$LANG2SYM_EVAL_DIR`` (see
tests/eval_corpora.py; CI sets LANG2SYM_REQUIRE_EVAL=1, so a missing corpus fails there).
"""

import json

import pytest
from eval_corpora import EVAL, corpus
from lang2sym.cli.eval_cmd import eval_app
from typer.testing import CliRunner

from lang2sym.evaluation import CorpusError, routes
from lang2sym.evaluation.routes_gold import GoldLine, check_join, load_gold, score

#: measured after the fixes (docs/evaluation.md), minus a margin: raise them when the rules improve
FLOORS = {"symbols_exact": 0.86, "confidence_exact": 0.57, "complete_agreement": 0.93, "unresolved_f1": 0.85}


@pytest.fixture(scope="module")
def report(symbolizer):
    corpus("routes/maptask.jsonl", "routes/scout.jsonl")
    items = routes.load(EVAL / "routes" / "maptask.jsonl") + routes.load(EVAL / "routes" / "scout.jsonl")
    return routes.evaluate(symbolizer, items).gold


def test_the_shipped_gold_covers_lines_1_to_100_and_keeps_map_task_text_out():
    gold = load_gold()
    assert len(gold) == 200
    for source in ("maptask", "scout"):
        lines = sorted(g.line for g in gold.values() if g.source == source)
        assert lines == list(range(1, 101))
    assert all(g.text is None for g in gold.values() if g.source == "maptask")
    assert all(g.text for g in gold.values() if g.source == "scout")


def test_the_scores_do_not_drop_below_the_floors(report):
    total = report.total
    figures = total.to_dict()
    assert total.lines == 200 and total.decidable == 174 and total.with_symbols == 74
    assert figures["symbols_exact"] >= FLOORS["symbols_exact"]
    assert figures["confidence_exact"] >= FLOORS["confidence_exact"]
    assert figures["complete_agreement"] >= FLOORS["complete_agreement"]
    assert total.span_total.f1 >= FLOORS["unresolved_f1"]
    assert set(report.sources) == {"maptask", "scout"}


def test_spans_match_by_kind_and_overlap():
    line = GoldLine("x", "scout", 1, [], [], [(0, 10, "angle"), (20, 30, "map")], False, True, text="t" * 40)

    class Heard:
        directions, confidences = [], []
        complete = False
        unresolved = [
            type("U", (), {"start": 5, "end": 8, "kind": "angle"})(),  # overlaps, same kind: right
            type("U", (), {"start": 22, "end": 25, "kind": "floor"})(),  # overlaps, other kind: wrong
        ]

    counts = score([(line, "t" * 40, Heard())]).total
    assert (counts.spans["angle"].pred_correct, counts.spans["angle"].gold_found) == (1, 1)
    assert counts.spans["map"].gold_found == 0 and counts.spans["floor"].pred_correct == 0
    assert counts.span_total.precision == 0.5 and counts.span_total.recall == 0.5
    assert counts.complete_agree == 1  # both say incomplete


def test_a_changed_corpus_is_an_error_naming_the_line():
    line = GoldLine("maptask_x", "maptask", 1, [], [], [(0, 50, "map")], False, True)
    with pytest.raises(CorpusError, match="maptask_x: gold map span 0:50 is outside"):
        check_join(line, "too short")


def test_the_command_reports_the_gold_as_text_and_json():
    corpus("routes/maptask.jsonl", "routes/scout.jsonl")
    runner = CliRunner()
    result = runner.invoke(eval_app, ["routes", "--data", str(EVAL / "routes" / "scout.jsonl"), "--json"])
    assert result.exit_code == 0, result.output
    gold = json.loads(result.stdout)["gold"]
    assert set(gold) >= {"all", "scout", "match", "misses"} and "maptask" not in gold
    assert gold["all"]["decidable"] == 85
    text = runner.invoke(eval_app, ["routes", "--data", str(EVAL / "routes" / "scout.jsonl")]).stdout
    assert "Blind gold" in text and "unresolved spans match when of the same kind and overlapping" in text
