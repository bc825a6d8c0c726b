"""`lang2sym symbolize`: one text, files of texts, bad input, atomic output."""

import json
import subprocess
import sys

import pytest
from lang2sym.cli.app import app
from typer.testing import CliRunner

runner = CliRunner()


def run(*args, input=None):
    return runner.invoke(app, ["symbolize", *args], input=input)


def records(text):
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def test_one_text_as_json():
    result = run("Go straight and err take the second left", "--format", "json")
    assert result.exit_code == 0
    (rec,) = records(result.stdout)
    assert rec["symbols"] == ["U", "U", "L"] and rec["tau_h"] == 0.6667


def test_one_text_as_table():
    result = run("Take a right uhh I mean take a left and go straight", "--format", "table")
    assert result.exit_code == 0
    assert "tau_h     0.6875" in result.stdout
    assert "repair" in result.stdout and "'Take a right'" in result.stdout
    assert "fluent    take a left and go straight" in result.stdout


def test_txt_file(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("turn left\nThe lab is on your right\n\ngo straight, um, then right\n")
    out = tmp_path / "out.jsonl"
    result = run("--input", str(src), "--output", str(out))
    assert result.exit_code == 0
    recs = records(out.read_text())
    assert [r["symbols"] for r in recs] == [["L"], [], [], ["U", "R"]]
    assert recs[1]["tau_h"] is None
    assert recs[3]["confidence"] == [1.0, 0.5]


def test_jsonl_carries_other_fields_and_reports_bad_lines(tmp_path):
    src = tmp_path / "in.jsonl"
    src.write_text(
        '{"id": 7, "text": "turn left", "speaker": "ann"}\nnot json\n{"id": 8}\n'
        '{"id": 9, "text": 5}\n["text"]\n{"id": 10, "text": "go straight"}\n'
    )
    out = tmp_path / "out.jsonl"
    result = run("--input", str(src), "--output", str(out))
    assert result.exit_code == 1
    recs = records(out.read_text())
    assert recs[0]["input"] == {"id": 7, "speaker": "ann"} and recs[0]["symbols"] == ["L"]
    assert recs[0]["line"] == 1 and "error" not in recs[0]
    assert recs[1] == {"line": 2, "error": "not valid JSON: Expecting value at column 1"}
    assert recs[2] == {"line": 3, "error": "record has no field 'text'", "input": {"id": 8}}
    assert "not a string" in recs[3]["error"] and recs[3]["input"] == {"id": 9}
    assert "JSON object" in recs[4]["error"]
    assert recs[5]["input"] == {"id": 10} and recs[5]["symbols"] == ["U"]
    assert "6 records, 4 bad" in result.stderr


def test_csv_file(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text('id,text\n1,"turn left, then right"\n2,take the second left\n')
    result = run("--input", str(src))
    assert result.exit_code == 0
    recs = records(result.stdout)
    assert [(r["input"], r["symbols"]) for r in recs] == [
        ({"id": "1"}, ["L", "R"]),
        ({"id": "2"}, ["U", "L"]),
    ]


def test_csv_without_text_column(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text("id,words\n1,left\n")
    result = run("--input", str(src))
    assert result.exit_code == 2
    assert "no 'text' column" in result.stderr


def test_stdin_to_stdout():
    result = run("--input", "-", input="turn left\ngo back\n")
    assert result.exit_code == 0
    assert [r["symbols"] for r in records(result.stdout)] == [["L"], ["D"]]


def test_a_text_over_the_limit_is_read_in_parts_with_a_note(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("turn left\n" + "go left. " * 5000 + "\n")
    result = run("--input", str(src))
    assert result.exit_code == 0
    recs = records(result.stdout)
    assert recs[0]["symbols"] == ["L"]
    assert recs[1]["line"] == 2 and recs[1]["symbols"] == ["L"] * 5000
    assert "read in 3 parts" in recs[1]["notes"][0]


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda p: None, "no such file"),
        (lambda p: p.write_bytes(b"\x00\x01\x02binary"), "binary"),
        (lambda p: p.write_bytes(b"turn left\n\xff\xfe bad\n"), "not UTF-8"),
        (lambda p: p.mkdir(), "directory"),
    ],
)
def test_unreadable_input_is_one_line_and_exit_2(tmp_path, make, message):
    src = tmp_path / "in.txt"
    make(src)
    result = run("--input", str(src))
    assert result.exit_code == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr + result.stdout


def test_output_file_gets_the_usual_mode(tmp_path):
    import os

    src = tmp_path / "in.txt"
    src.write_text("turn left\n")
    out = tmp_path / "out.jsonl"
    assert run("--input", str(src), "--output", str(out)).exit_code == 0
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask


def test_failed_run_never_clobbers_existing_output(tmp_path):
    src = tmp_path / "in.txt"
    src.write_bytes(b"turn left\n" * 2000 + b"\xff bad utf-8\n")
    out = tmp_path / "out.jsonl"
    out.write_text("precious\n")
    result = run("--input", str(src), "--output", str(out))
    assert result.exit_code == 2
    assert out.read_text() == "precious\n"
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_text_and_input_together_is_an_error(tmp_path):
    result = run("turn left", "--input", str(tmp_path / "x.txt"))
    assert result.exit_code == 2
    assert result.stderr == "lang2sym symbolize: error: give TEXT or --input FILE, not both\n"
    result = run()
    assert result.exit_code == 2
    assert result.stderr == "lang2sym symbolize: error: give TEXT or --input FILE\n"


def test_unknown_extension_is_an_error(tmp_path):
    src = tmp_path / "in.docx"
    src.write_text("turn left")
    result = run("--input", str(src))
    assert result.exit_code == 2 and "--input-format" in result.stderr


def test_console_script_help_does_not_import_heavy_modules():
    code = (
        "import sys; from lang2sym.cli.app import app; "
        "heavy = [m for m in ('spacy', 'torch', 'librosa', 'pocketsphinx', 'pandas', 'matplotlib') "
        "if m in sys.modules]; print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out == "[]\n"


def test_output_to_a_device_or_symlink_is_written_through(tmp_path):
    import os
    import stat

    src = tmp_path / "in.txt"
    src.write_text("turn left\n")
    assert run("--input", str(src), "--output", "/dev/null").exit_code == 0
    assert stat.S_ISCHR(os.lstat("/dev/null").st_mode)
    target = tmp_path / "real.jsonl"
    target.write_text("old\n")
    link = tmp_path / "link.jsonl"
    link.symlink_to(target)
    assert run("--input", str(src), "--output", str(link)).exit_code == 0
    assert link.is_symlink() and records(target.read_text())[0]["symbols"] == ["L"]


def test_existing_output_keeps_its_mode(tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("turn left\n")
    out = tmp_path / "out.jsonl"
    out.write_text("old\n")
    out.chmod(0o640)
    assert run("--input", str(src), "--output", str(out)).exit_code == 0
    assert out.stat().st_mode & 0o777 == 0o640
    assert records(out.read_text())[0]["symbols"] == ["L"]


def test_n_process_gives_the_same_records_in_the_same_order(tmp_path):
    src = tmp_path / "in.txt"
    lines = ["turn left", "um go straight, then right", "", "take the second left, no, the third"] * 40
    src.write_text("\n".join(lines) + "\n", encoding="utf-8")
    one, two = tmp_path / "one.jsonl", tmp_path / "two.jsonl"
    assert run("--input", str(src), "--output", str(one)).exit_code == 0
    result = run("--input", str(src), "--output", str(two), "--n-process", "2")
    assert result.exit_code == 0, result.output
    expected = records(one.read_text())
    assert records(two.read_text()) == expected and len(expected) == len(lines)
    assert run("go left", "--n-process", "2").exit_code == 2  # one TEXT: nothing to spread
