"""Evaluation on public corpora (lang2sym.evaluation, ``lang2sym eval``): the metrics, the command, and a
regression floor on a fixed slice of each corpus so that the figures of docs/evaluation.md cannot slide back.

The corpora are read from ``../shared/eval`` next to the repository (or ``$LANG2SYM_EVAL_DIR``); they are
not copied into the repository. Without them the corpus tests skip, saying how to get them; with
``LANG2SYM_REQUIRE_EVAL=1`` (CI sets it) a missing corpus fails instead. Floors are the figures reached on the
slice minus 0.01: raise them when the detectors improve.
"""

import json

import pytest
from eval_corpora import EVAL, corpus
from lang2sym.cli.eval_cmd import eval_app
from typer.testing import CliRunner

from lang2sym.evaluation import CorpusError, ami, disflqa, routes
from lang2sym.evaluation.metrics import PRF, normalize, removed_word_prf, removed_words, span_prf, words

SLICE = 150  # first lines of each corpus file
MARGIN = 0.01
CORPUS_FILES = [
    "disfluency/disflqa.jsonl",
    "disfluency/ami_disfluency.jsonl",
    "disfluency/ami_repairs.jsonl",
    "routes/r2r.jsonl",
    "routes/maptask.jsonl",
    "routes/scout.jsonl",
]


# -- metrics -------------------------------------------------------------------------------------------
def test_normalize_drops_case_punctuation_and_escapes():
    assert normalize('A 60-minute \\"Question Time\\" takes place at what time? ') == (
        "a 60 minute question time takes place at what time"
    )
    assert normalize("Agrippina's  NAME?") == normalize("agrippinas name") == "agrippinas name"


def test_span_matching_is_by_overlap_on_each_side():
    counts = span_prf(pred=[(0, 3), (10, 12), (20, 25)], gold=[(2, 6), (11, 15), (30, 33)])
    assert (counts.pred, counts.pred_correct, counts.gold, counts.gold_found) == (3, 2, 3, 2)
    assert counts.precision == pytest.approx(2 / 3) and counts.recall == pytest.approx(2 / 3)
    # one prediction over two gold spans finds both; touching spans do not overlap
    assert span_prf([(0, 10)], [(0, 2), (5, 7)]).recall == 1.0
    assert span_prf([(0, 3)], [(3, 5)]).precision == 0.0


def test_removed_words_by_alignment():
    source = words("How many soldiers were in uh each Tumen?")
    assert removed_words(source, words("How many soldiers were in each Tumen?")) == {5}
    counts = removed_word_prf(source, gold_kept=words("How many were in each Tumen?"), pred_kept=source[:-1])
    assert (counts.pred, counts.pred_correct, counts.gold) == (1, 0, 2)


def test_empty_counts_score_zero():
    assert (PRF().precision, PRF().recall, PRF().f1) == (0.0, 0.0, 0.0)


def test_ami_gold_kinds():
    dsfl = [
        {"type": "hesit", "start": 0, "end": 2},
        {
            "type": "repeat",
            "children": [
                {"type": "reparandum", "start": 3, "end": 6},
                {"type": "hesit", "start": 7, "end": 9},
            ],
        },
        {
            "type": "restart",
            "children": [{"type": "reparandum", "start": 10, "end": 14}, {"type": "reparans"}],
        },
        {"type": "dm", "start": 20, "end": 22},
        {"type": "omiss", "has_extension": True},
    ]
    gold = ami.gold_spans(dsfl)
    assert gold["hesitation"] == [(0, 2), (7, 9)]
    assert gold["repetition"] == [(3, 6)]
    assert gold["correction"] == [(10, 14)]
    assert gold["reparandum"] == [(3, 6), (10, 14)]
    assert ami.dm_spans(dsfl) == [(20, 22)]


def test_a_crash_is_pinned_to_its_line_and_the_rest_still_runs():
    from lang2sym.evaluation.runner import symbolize_all

    class Fragile:
        def __call__(self, text):
            if text == "boom":
                raise RuntimeError("bad input")
            return text.upper()

        def pipe(self, texts, batch_size):
            return (self(t) for t in texts)

    run = symbolize_all(Fragile(), ["a", "boom", "c", "d"], batch_size=2)
    assert run.results == ["A", None, "C", "D"]
    assert run.crashes == [(1, "RuntimeError: bad input")]


# -- the command ---------------------------------------------------------------------------------------------
runner = CliRunner()


@pytest.mark.parametrize("command", ["disflqa", "ami", "routes"])
def test_a_missing_corpus_is_a_one_line_error(tmp_path, command):
    missing = tmp_path / "nothing.jsonl"
    result = runner.invoke(eval_app, [command, "--data", str(missing)])
    assert result.exit_code == 2
    assert str(missing) in result.output and "not found" in result.output
    assert len(result.output.strip().splitlines()) == 1


def test_eval_dir_comes_from_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("LANG2SYM_EVAL_DIR", str(tmp_path))
    with pytest.raises(CorpusError, match=str(tmp_path)):
        disflqa.load()
    result = runner.invoke(eval_app, ["routes"])
    assert result.exit_code == 2 and str(tmp_path) in result.output


def test_a_bad_line_names_file_and_line(tmp_path):
    path = tmp_path / "bad.jsonl"
    path.write_text('{"id": "1", "disfluent": "a", "fluent": "a"}\nnot json\n', encoding="utf-8")
    result = runner.invoke(eval_app, ["disflqa", "--data", str(path)])
    assert result.exit_code == 2 and f"{path}:2" in result.output


def test_json_report_and_failures(tmp_path):
    path = tmp_path / "q.jsonl"
    rows = [
        {"id": "a", "disfluent": "What city or uh which town is it?", "fluent": "Which town is it?"},
        {"id": "b", "disfluent": "Who wrote it no sorry who read it?", "fluent": "Who printed it?"},
    ]
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    result = runner.invoke(eval_app, ["disflqa", "--data", str(path), "--json", "--failures", "5"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["n"] == 2 and report["exact_match"] == 0.5 and report["baseline"]["exact_match"] == 0.0
    assert [f["id"] for f in report["failures"]] == ["b"]
    text = runner.invoke(eval_app, ["disflqa", "--data", str(path), "--failures", "1"]).output
    assert "do-nothing baseline" in text and "[b]" in text


# -- the corpora: no crash anywhere, and figures on a fixed slice ----------------------------------------
@pytest.fixture(scope="module")
def slice_reports(symbolizer):
    corpus(*CORPUS_FILES)
    return {
        "disflqa": disflqa.evaluate(symbolizer, disflqa.load(EVAL / "disfluency" / "disflqa.jsonl", SLICE)),
        "ami": ami.evaluate(symbolizer, ami.load(EVAL / "disfluency", SLICE)),
        "routes": routes.evaluate(symbolizer, routes.load(EVAL / "routes", SLICE)),
    }


def test_every_corpus_file_is_there_and_not_empty():
    assert all(path.stat().st_size > 0 for path in corpus(*CORPUS_FILES))


@pytest.mark.parametrize("name", CORPUS_FILES)
def test_no_crash_on_any_line(symbolizer, name):
    from lang2sym.evaluation import read_jsonl
    from lang2sym.evaluation.runner import symbolize_all

    (path,) = corpus(name)
    rows = list(read_jsonl(path))
    texts = [str(r.get("text", r.get("disfluent", ""))) for r in rows]
    run = symbolize_all(symbolizer, texts)
    assert run.crashes == []
    assert len(run.results) == len(rows) and all(g is not None for g in run.results)


def test_disflqa_slice(slice_reports):
    report = slice_reports["disflqa"]
    assert report.n == SLICE - 1 and report.skipped == 1  # one "#VALUE!" source artefact in the slice
    assert report.exact_match >= 0.671 - MARGIN
    assert report.removed.f1 >= 0.858 - MARGIN
    assert report.removed.precision >= 0.936 - MARGIN
    assert report.baseline_exact_match == 0.0 and report.baseline_removed.f1 == 0.0


def test_ami_slice(slice_reports):
    scores = slice_reports["ami"].scores
    assert slice_reports["ami"].n == 2 * SLICE
    assert scores["hesitation"].recall >= 0.971 - MARGIN
    assert scores["hesitation"].precision >= 0.944 - MARGIN
    assert scores["repetition"].f1 >= 0.891 - MARGIN
    assert scores["reparandum"].f1 >= 0.645 - MARGIN
    assert scores["correction"].f1 >= 0.032 - MARGIN
    assert slice_reports["ami"].markers > 0 and slice_reports["ami"].markers_as_hesitation == 0


def test_routes_slice(slice_reports):
    report = slice_reports["routes"]
    total = report.total
    assert total.n == 3 * SLICE and report.crashes == []
    # lowered from 0.796 on purpose: a motion no symbol says (angles, map, floor, around) now gives no symbol
    # but an unresolved span (spec 2026-12-22), so "a symbol or an unresolved span" is the share to hold
    assert total.with_symbol / total.n >= 0.644 - MARGIN
    assert total.said_something / total.n >= 0.940 - MARGIN
    assert report.pause_marks > 0 and report.pauses_read == 1.0
    assert report.cutoffs > 0 and report.cutoffs_read_share >= 1.0 - MARGIN
    assert report.markup_left == 0
