"""No command writes over one of its own inputs, and outputs are checked before any work is done.

The class: an output path that names an input file (the same path, a symlink to it, a hard link, or a file
inside an input folder), for every command that writes a file. Each is refused with exit 2 and one line
naming the option, and the input is left byte for byte as it was.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest
from lang2sym.cli.app import app
from typer.testing import CliRunner

runner = CliRunner()
WAV = Path(__file__).parents[2] / "datasets" / "examples" / "guidance.wav"
DATA = Path(__file__).parents[2] / "datasets"


def snapshot(paths: list[Path]) -> dict[Path, bytes]:
    return {p: p.read_bytes() for p in paths}


def _dataset(tmp: Path) -> Path:
    root = tmp / "ds"
    shutil.copytree(DATA / "floorplans", root / "floorplans")
    shutil.copy(DATA / "splits.json", root / "splits.json")
    (root / "guidance").mkdir()
    written = (DATA / "guidance" / "written_groupa.jsonl").read_text().splitlines()[:3]
    (root / "guidance" / "written.jsonl").write_text("\n".join(written) + "\n")
    return root


def _run(tmp: Path) -> Path:
    run = tmp / "run"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"profile": "office", "mode": "paper", "env": {}}))
    (run / "training_log.csv").write_text("timesteps,episode\n1,0\n")
    return run


# Each case: (the files it reads, the command line) built in tmp; the output is one of the files it reads.
def case_symbolize_same_path(tmp):
    src = tmp / "f.txt"
    src.write_text("turn left\n")
    return [src], ["symbolize", "--input", str(src), "--output", str(src)]


def case_symbolize_through_a_symlink(tmp):
    src = tmp / "f.txt"
    src.write_text("turn left\n")
    (tmp / "link.jsonl").symlink_to(src)
    return [src], ["symbolize", "--input", str(src), "--output", str(tmp / "link.jsonl")]


def case_symbolize_a_hard_link(tmp):
    src = tmp / "f.txt"
    src.write_text("turn left\n")
    os.link(src, tmp / "other.jsonl")
    return [src], ["symbolize", "--input", str(src), "-o", str(tmp / "other.jsonl")]


def case_symbolize_html_over_a_rule_file(tmp):
    rules = tmp / "rules"
    rules.mkdir()
    rule = rules / "mine.jsonl"
    rule.write_text("{}\n")  # refused before the rules are read
    return [rule], ["symbolize", "turn left", "--add-rules", str(rules), "--html", str(rule)]


def case_analyze_output_over_the_recording(tmp):
    wav = tmp / "rec.wav"
    shutil.copy(WAV, wav)
    return [wav], ["analyze", str(wav), "-t", "go straight", "-o", str(wav)]


def case_analyze_plot_over_the_words(tmp):
    wav, words = tmp / "rec.wav", tmp / "words.json"
    shutil.copy(WAV, wav)
    words.write_text(json.dumps([{"word": "go", "start": 0.1, "end": 0.4}]))
    return [wav, words], ["analyze", str(wav), "--words", str(words), "--plot", str(words)]


def case_analyze_output_over_the_transcript_file(tmp):
    wav, text = tmp / "rec.wav", tmp / "said.txt"
    shutil.copy(WAV, wav)
    text.write_text("go straight\n")
    return [wav, text], ["analyze", str(wav), "--transcript-file", str(text), "-o", str(text)]


def case_analyze_output_over_a_manifest_row(tmp):
    wav, manifest = tmp / "rec.wav", tmp / "m.jsonl"
    shutil.copy(WAV, wav)
    manifest.write_text(json.dumps({"audio": "rec.wav"}) + "\n")
    return [wav, manifest], ["analyze", "--manifest", str(manifest), "-o", str(wav)]


def case_analyze_output_over_the_manifest(tmp):
    wav, manifest = tmp / "rec.wav", tmp / "m.txt"
    shutil.copy(WAV, wav)
    manifest.write_text("rec.wav\n")
    return [wav, manifest], ["analyze", "--manifest", str(manifest), "-o", str(manifest)]


def case_dataset_show_over_a_dataset_file(tmp):
    root = _dataset(tmp)
    entry = json.loads((root / "guidance" / "written.jsonl").read_text().splitlines()[0])
    target = root / "guidance" / "written.jsonl"
    return [target], ["dataset", "show", entry["id"], "--path", str(root), "--out", str(target)]


def case_dataset_generate_over_the_splits(tmp):
    root = _dataset(tmp)
    target = root / "splits.json"
    return [target], ["dataset", "generate", "--n", "5", "--path", str(root), "--out", str(target)]


def case_sim_plot_over_the_training_log(tmp):
    pytest.importorskip("gymnasium")
    run = _run(tmp)
    return [run / "training_log.csv"], ["sim", "plot", str(run), "--out", str(run / "training_log.csv")]


CASES = [f for name, f in sorted(globals().items()) if name.startswith("case_")]


@pytest.mark.parametrize("case", CASES, ids=[f.__name__.removeprefix("case_") for f in CASES])
def test_an_output_that_is_an_input_is_refused_and_the_input_kept(tmp_path, case):
    inputs, args = case(tmp_path)
    before = snapshot(inputs)
    result = runner.invoke(app, args)
    assert result.exit_code == 2, result.output
    assert "is one of the input files" in result.stderr and len(result.stderr.splitlines()) == 1
    assert snapshot(inputs) == before
    assert not [p for p in tmp_path.rglob("*.tmp")]


def test_symbolize_stdout_redirected_into_its_input_is_refused(tmp_path):
    import subprocess
    import sys

    src = tmp_path / "f.txt"
    src.write_text("turn left\n")
    with open(src, "a") as out:  # `lang2sym symbolize --input f.txt >> f.txt`
        proc = subprocess.run(
            [sys.executable, "-m", "lang2sym.cli.app", "symbolize", "--input", str(src)],
            stdout=out,
            stderr=subprocess.PIPE,
            text=True,
        )
    assert proc.returncode == 2 and "stdout is redirected to one of the input files" in proc.stderr
    assert src.read_text() == "turn left\n"


@pytest.mark.parametrize(
    "args, message",
    [
        (["symbolize", "turn left", "--html", "{tmp}"], "--html {tmp} is a directory"),
        (["symbolize", "turn left", "--html", "{tmp}/no/such/page.html"], "directory {tmp}/no/such does not"),
        (["symbolize", "turn left", "-o", "{tmp}/a.json", "--html", "{tmp}/a.json"], "is also --output"),
        (["analyze", str(WAV), "-t", "go", "--plot", "{tmp}"], "--plot {tmp} is a directory"),
        (["dataset", "show", "--floorplan", "family_house", "--out", "{tmp}"], "--out {tmp} is a directory"),
    ],
)
def test_outputs_are_checked_before_anything_is_written(tmp_path, args, message):
    """`symbolize "turn left" --html DIR` printed the record and then failed: now nothing is printed."""
    result = runner.invoke(app, [a.format(tmp=tmp_path) for a in args])
    assert result.exit_code == 2 and message.format(tmp=tmp_path) in result.stderr
    assert result.stdout == ""
    assert sorted(tmp_path.iterdir()) == []
