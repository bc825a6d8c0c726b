"""`lang2sym` options and messages: -o with one TEXT, --format, carried fields, affects, rules, --version."""

import json

import pytest
import typer
from lang2sym.cli.app import app
from typer.testing import CliRunner

from lang2sym import symbolize

runner = CliRunner()


def run(*args, input=None):
    return runner.invoke(app, [str(a) for a in args], input=input)


def records(text):
    return [json.loads(line) for line in text.split("\n") if line.strip()]


def confidences(*args):
    result = run("symbolize", *args, "--format", "json")
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)["confidence"]


# -- one TEXT, --format, messages ----------------------------------------------------------------------------
def test_one_text_goes_to_output_when_given(tmp_path):
    out = tmp_path / "one.json"
    result = run("symbolize", "turn left", "-o", out)
    assert result.exit_code == 0 and result.stdout == ""
    assert json.loads(out.read_text())["symbols"] == ["L"]
    assert run("symbolize", "turn left", "-o", out, "--format", "table").exit_code == 0
    assert out.read_text().startswith("text      turn left\n")


def test_format_with_input(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("turn left\n")
    result = run("symbolize", "--input", src, "--format", "json")
    assert result.exit_code == 0 and records(result.stdout)[0]["symbols"] == ["L"]
    result = run("symbolize", "--input", src, "--format", "table")
    assert result.exit_code == 2 and result.stdout == ""
    assert "lang2sym symbolize: error: --format table is for one TEXT" in result.stderr
    result = run("symbolize", "turn left", "--input-format", "csv")
    assert result.exit_code == 2 and "--input-format is for --input" in result.stderr


@pytest.mark.parametrize(
    ("lines", "summary", "code"),
    [("turn left\n", "1 record", 0), ("turn left\ngo back\n", "2 records", 0)],
)
def test_summary_is_plural_only_when_it_should_be(tmp_path, lines, summary, code):
    src = tmp_path / "in.txt"
    src.write_text(lines)
    result = run("symbolize", "--input", src)
    assert result.exit_code == code and result.stderr == f"lang2sym symbolize: {summary}\n"
    jsonl = tmp_path / "in.jsonl"
    jsonl.write_text('{"text": "turn left"}\n{}\n')
    assert run("symbolize", "--input", jsonl).stderr == "lang2sym symbolize: 2 records, 1 bad\n"


def test_version_names_the_engine():
    from lang2sym import __version__, _engine

    result = run("--version")
    assert result.exit_code == 0 and result.stdout == f"lang2sym {__version__} ({_engine.ENGINE} engine)\n"


@pytest.mark.parametrize(
    ("args", "prefix"),
    [
        (("symbolize", "--input", "/no/such.txt"), "lang2sym symbolize: error: /no/such.txt: no such file"),
        (("dataset", "stats", "--path", "/no/such"), "lang2sym dataset stats: error: dataset path /no/such"),
        (("dataset", "eval", "--split", "x"), "lang2sym dataset eval: error: --split 'x'"),
        (("eval", "ami", "--data", "/no/such.jsonl"), "lang2sym eval ami: error: /no/such.jsonl"),
        (("analyze", "/no/such.wav"), "lang2sym analyze: error: /no/such.wav: no such file"),
        (
            ("sim", "evaluate", "--policy", "x"),
            "lang2sym sim evaluate: error: --policy x: unknown policy 'x'",
        ),
    ],
)
def test_every_command_says_errors_the_same_way(args, prefix):
    result = run(*args)
    assert result.exit_code == 2
    assert result.stderr.startswith(prefix) and result.stderr.count("\n") == 1


@pytest.mark.parametrize("command", ["disflqa", "ami", "routes"])
@pytest.mark.parametrize(("content", "words"), [(b"\n", "no items to evaluate"), (b"\xff\n", "not UTF-8")])
def test_eval_on_an_empty_or_undecodable_corpus_exits_2(tmp_path, command, content, words):
    corpus = tmp_path / "corpus.jsonl"
    corpus.write_bytes(content)
    result = run("eval", command, "--data", corpus)
    assert result.exit_code == 2
    assert f"lang2sym eval {command}: error: {corpus}" in result.stderr and words in result.stderr


def test_a_closed_pipe_ends_any_command_with_141(monkeypatch):
    def closed_pipe(*args, **kwargs):
        raise BrokenPipeError(32, "Broken pipe")

    monkeypatch.setattr(typer, "echo", closed_pipe)
    result = run("dataset", "validate")
    assert result.exit_code == 141 and result.output == ""


# -- carried fields ------------------------------------------------------------------------------------------
def test_input_fields_are_carried_under_input_and_never_collide(tmp_path):
    src = tmp_path / "in.jsonl"
    clash = {"symbols": ["X"], "tau_h": 9, "phrases": 1, "error": "not mine", "line": 99, "input": 0}
    src.write_text(json.dumps({"text": "turn left", **clash}) + "\n")
    result = run("symbolize", "--input", src)
    assert result.exit_code == 0, result.output
    (rec,) = records(result.stdout)
    assert rec["line"] == 1 and "error" not in rec and rec["input"] == clash
    assert rec["symbols"] == ["L"] and rec["tau_h"] == 1.0


def test_the_cli_reads_its_own_output_back(tmp_path):
    breaks = ["\u2028", "\u2029", "\x85", "\x0b", "\x0c", "\x1c", "\r"]
    texts = [f"turn left{b}go straight" for b in breaks] + ["go back"]
    src = tmp_path / "in.txt"
    src.write_text("".join(t + "\n" for t in texts), newline="")
    first = run("symbolize", "--input", src, "-o", tmp_path / "once.jsonl")
    again = run("symbolize", "--input", tmp_path / "once.jsonl", "-o", tmp_path / "twice.jsonl")
    assert first.exit_code == 0 and again.exit_code == 0, again.output
    once = records((tmp_path / "once.jsonl").read_text(encoding="utf-8"))
    twice = records((tmp_path / "twice.jsonl").read_text(encoding="utf-8"))
    assert [r["text"] for r in twice] == [r["text"] for r in once] == [t.removesuffix("\r") for t in texts]
    assert [r["line"] for r in twice] == list(range(1, len(texts) + 1))
    assert [r["symbols"] for r in twice] == [symbolize(t).directions for t in texts]
    assert twice[0]["input"]["symbols"] == once[0]["symbols"]


# -- affects and rules ---------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("option", "text"),
    [("--a-hes", "uh turn left"), ("--a-rep", "turn right no left"), ("--a-unc", "I think turn left")],
)
def test_affect_options_reach_the_confidences(option, text):
    assert confidences(text) != [0.3]
    assert confidences(text, option, "0.3") == [0.3]


def test_a_bad_affect_names_the_option():
    result = run("symbolize", "uh turn left", "--a-hes", "0")
    assert result.exit_code == 2 and "--a-hes must be a number in (0, 1]" in result.stderr


def write_rules(path, *rules):
    path.write_text("".join(json.dumps(r) + "\n" for r in rules))
    return path


HEDGE = {"id": "unc.supposedly", "category": "uncertainty", "words": ["supposedly"]}


def test_rules_replaces_the_shipped_rules_and_warns_when_that_leaves_no_lexicon(tmp_path):
    rules = write_rules(tmp_path / "one.jsonl", HEDGE)
    result = run("symbolize", "turn left", "--rules", rules, "--format", "json")
    assert result.exit_code == 0
    assert json.loads(result.stdout)["symbols"] == []
    assert "warning: --rules" in result.stderr and "no direction-lexicon rules" in result.stderr
    assert "no cue" not in result.stderr


def test_add_rules_adds_to_the_shipped_rules(tmp_path):
    rules = write_rules(tmp_path / "more.jsonl", HEDGE)
    assert confidences("supposedly turn left") == [1.0]
    assert confidences("supposedly turn left", "--add-rules", rules) == [0.5]


def test_remove_rule_drops_a_shipped_rule_and_can_make_room_for_a_new_one(tmp_path):
    assert confidences("I think turn left") == [0.5]
    assert confidences("I think turn left", "--remove-rule", "unc.i_think") == [1.0]
    again = write_rules(tmp_path / "again.jsonl", {**HEDGE, "id": "unc.i_think"})
    result = run("symbolize", "x", "--add-rules", again)
    assert result.exit_code == 2 and "'unc.i_think' is already in the shipped rules" in result.stderr
    args = ("--remove-rule", "unc.i_think", "--add-rules", again)
    assert confidences("I think supposedly turn left", *args) == [0.5]


def test_an_unknown_rule_id_is_an_error():
    result = run("symbolize", "turn left", "--remove-rule", "unc.nope")
    assert result.exit_code == 2
    assert "--remove-rule unc.nope: no rule with this id in the shipped rules" in result.stderr


@pytest.mark.parametrize("option", ["--rules", "--add-rules"])
def test_an_undecodable_rule_file_is_one_error_naming_it(tmp_path, option):
    rules = tmp_path / "latin1.jsonl"
    rules.write_bytes(json.dumps(HEDGE).encode() + b"\n" + '{"id": "unc.caf\xe9"}\n'.encode("latin-1"))
    result = run("symbolize", "turn left", option, rules)
    assert result.exit_code == 2
    assert f"error: {rules}: is not UTF-8 text: invalid continuation byte at byte offset" in result.stderr
    assert "(line 2)" in result.stderr
