"""`lang2sym dataset ...` commands, run with Typer's CliRunner on the fixture dataset."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from dataset_fixtures import FakeSymbolizer, by_id, good_entries, write_dataset
from typer.testing import CliRunner

import lang2sym
from lang2sym import datasets as ds

try:  # installed: the CLI lives in lang2sym.cli; in a source checkout it is the top-level cli package
    from lang2sym.cli import dataset_cmd
except ModuleNotFoundError:
    from cli import dataset_cmd

runner = CliRunner()
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture()
def root(tmp_path):
    return write_dataset(tmp_path / "data")


def run(*args: str):
    return runner.invoke(dataset_cmd.dataset_app, [str(a) for a in args])


def test_validate_clean(root):
    result = run("validate", root)
    assert result.exit_code == 0, result.output
    assert "OK: 6 entries, no problems" in result.output


def test_validate_lists_problems_with_ids_and_exits_1(tmp_path):
    entries = good_entries()
    by_id(entries, "grid-w001")["symbols"] = ["U", "U", "R"]
    by_id(entries, "ring-w001")["tau_h"] = 0.5
    result = run("validate", write_dataset(tmp_path / "data", entries))
    assert result.exit_code == 1
    lines = result.output.strip().splitlines()
    assert any(line.startswith("grid-w001 (written_x.jsonl:1): gold symbols U U R") for line in lines)
    assert any(line.startswith("ring-w001 (written_x.jsonl:5): tau_h 0.5") for line in lines)
    assert lines[-1] == "2 problem(s): 2 of 6 entries"


def test_validate_counts_file_problems(tmp_path):
    root = write_dataset(tmp_path / "data")
    (root / "floorplans" / "extra.json").write_text("{}", encoding="utf-8")
    result = run("validate", root)
    assert result.exit_code == 1
    assert "floorplans/extra.json: missing key 'name'" in result.output
    last = result.output.strip().splitlines()[-1]
    assert last == "1 problem(s): 0 of 6 entries, 1 in floor plan or split files"


def test_validate_missing_path(tmp_path):
    result = run("validate", tmp_path / "nothing")
    assert result.exit_code == 2
    assert "nothing" in result.output


def test_stats_json_is_the_stats(root):
    result = run("stats", "--json", "--path", root)
    assert result.exit_code == 0, result.output
    assert json.loads(result.output) == ds.stats(ds.load(path=root))


def test_stats_tables(root):
    result = run("stats", "--path", root)
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("entries 6  floor plans 2  with cue 2  misleading 1")
    for title in ("split", "origin", "phenomenon", "cue type (cues)", "floor plan", "style"):
        assert any(line.split("  ")[0].strip() == title for line in lines), title
    assert any(line.split() == ["grid", "4", "66.7%"] for line in lines)


def test_eval_json(root, monkeypatch):
    answers = {by_id(good_entries(), "ring-w001")["text"]: (["R", "U"], [1.0, 1.0])}
    monkeypatch.setattr(lang2sym, "Symbolizer", lambda: FakeSymbolizer(answers), raising=False)
    result = run("eval", "--json", "--path", root)
    assert result.exit_code == 0, result.output
    figures = json.loads(result.output)
    assert figures["n"] == 2  # the test split: ring-t0001 and ring-w001
    assert figures["symbols_exact"] == 0.5
    assert figures["failures_total"] == 1
    assert figures["failures"][0]["id"] == "ring-w001"


def test_eval_table_with_filters(root, monkeypatch):
    monkeypatch.setattr(lang2sym, "Symbolizer", FakeSymbolizer, raising=False)
    result = run("eval", "--split", "all", "--origin", "written", "--failures", "0", "--path", root)
    assert result.exit_code == 0, result.output
    assert "split=all origin=written      5" in result.output
    assert "failures: 0 (showing 0)" in result.output


@pytest.mark.parametrize(
    ("args", "words"),
    [(("--split", "val"), "--split 'val'"), (("--origin", "crowd"), "--origin 'crowd'")],
)
def test_eval_bad_filters(root, args, words):
    result = run("eval", *args, "--path", root)
    assert result.exit_code == 2
    assert words in result.output


def test_eval_no_entries(root):
    result = run("eval", "--split", "dev", "--path", root)
    assert result.exit_code == 2
    assert "no entries with split 'dev'" in result.output


@pytest.mark.parametrize("entry_id", ["grid-w002", "grid-w003", "grid-w004"])
def test_show_entry_writes_a_png(root, tmp_path, entry_id):
    out = tmp_path / f"{entry_id}.png"
    result = run("show", entry_id, "--out", out, "--path", root)
    assert result.exit_code == 0, result.output
    assert out.read_bytes().startswith(PNG_MAGIC)
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_show_floorplan_svg(root, tmp_path):
    out = tmp_path / "grid.svg"
    result = run("show", "--floorplan", "grid", "--out", out, "--path", root)
    assert result.exit_code == 0, result.output
    assert "<svg" in out.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (("grid-w999",), "no entry with id 'grid-w999'"),
        (("--floorplan", "castle"), "unknown floor plan 'castle'"),
        ((), "either an entry ID or --floorplan"),
        (("grid-w001", "--floorplan", "grid"), "either an entry ID or --floorplan"),
    ],
)
def test_show_errors(root, tmp_path, args, words):
    out = tmp_path / "x.png"
    result = run("show", *args, "--out", out, "--path", root)
    assert result.exit_code == 2
    assert words in result.output
    assert not out.exists()


def test_show_unknown_image_format(root, tmp_path):
    result = run("show", "--floorplan", "grid", "--out", tmp_path / "x.docx", "--path", root)
    assert result.exit_code == 2
    assert "cannot write 'docx'" in result.output


def test_module_import_stays_light():
    # lang2sym --help imports this module: pandas, matplotlib and spacy must wait for the commands.
    code = (
        f"import sys; import {dataset_cmd.__name__}; "
        "print([m for m in ('pandas', 'matplotlib', 'spacy') if m in sys.modules])"
    )
    source_root = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(source_root), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    assert done.stdout.strip() == "[]"


COMMANDS = [
    ("validate", "{path}"),
    ("stats", "--path", "{path}"),
    ("eval", "--split", "all", "--path", "{path}"),
]


def _run_on(command, path):
    return run(*(str(path) if a == "{path}" else a for a in command))


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
@pytest.mark.parametrize(
    ("damage", "fault", "words"),
    [
        (b"\xe9t\xe9\n", 0, "is not UTF-8 text: invalid continuation byte"),
        (b"x" * 9000 + b"\x00\n", 9000, "looks like a binary file, not text (a NUL character"),
    ],
    ids=["latin1", "late-nul"],
)
def test_undecodable_dataset_files_are_one_clear_error(root, command, damage, fault, words):
    path = root / "guidance" / "written_x.jsonl"
    size = path.stat().st_size
    with path.open("ab") as f:
        f.write(damage)
    result = _run_on(command, root)
    assert result.exit_code == 2, result.output
    assert f"written_x.jsonl: {words} at byte offset {size + fault}" in result.output
    assert isinstance(result.exception, SystemExit)  # a clean exit, not a traceback


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
def test_an_empty_dataset_is_an_error(tmp_path, command):
    empty = tmp_path / "empty.jsonl"
    empty.write_text("\n")
    result = _run_on(command, empty)
    assert result.exit_code == 2
    assert "no entries" in result.output


def test_a_utf16_dataset_file_with_a_byte_order_mark_is_read(root):
    path = root / "guidance" / "written_x.jsonl"
    path.write_bytes(path.read_text(encoding="utf-8").encode("utf-16"))
    result = run("validate", root)
    assert result.exit_code == 0, result.output
    assert "OK: 6 entries, no problems" in result.output
