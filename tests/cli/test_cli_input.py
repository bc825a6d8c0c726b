"""`lang2sym symbolize --input`: bad records give error records, undecodable files are refused up front."""

import codecs
import json
import re
import subprocess
import sys

import pytest
from lang2sym.cli.app import app
from typer.testing import CliRunner

runner = CliRunner()


def run(*args, input=None):
    return runner.invoke(app, ["symbolize", *args], input=input)


def records(text):
    return [json.loads(line) for line in text.split("\n") if line.strip()]


@pytest.mark.parametrize("bom", [b"", codecs.BOM_UTF8])
def test_a_late_bad_byte_is_refused_before_any_output_with_its_true_position(tmp_path, bom):
    head = bom + "turn left é\n".encode() * 3000
    src = tmp_path / "in.txt"
    src.write_bytes(head + b"go \xff right\n")
    result = run("--input", str(src))
    assert result.exit_code == 2
    assert result.stdout == ""
    assert f"not UTF-8 text: invalid start byte at byte offset {len(head) + 3} (line 3001)" in result.stderr


def test_a_bad_byte_on_a_pipe_is_refused_before_any_output():
    data = b"turn left\n" * 3000 + b"\xe9\n"
    proc = subprocess.run(
        [sys.executable, "-m", "lang2sym.cli.app", "symbolize", "--input", "-"],
        input=data,
        capture_output=True,
    )
    assert proc.returncode == 2 and proc.stdout == b""
    assert b"stdin: is not UTF-8 text" in proc.stderr and b"byte offset 30000 (line 3001)" in proc.stderr


def test_a_nul_byte_after_the_first_8kb_is_binary(tmp_path):
    src = tmp_path / "in.txt"
    src.write_bytes(b"turn left\n" * 2000 + b"\x00\n")
    result = run("--input", str(src))
    assert result.exit_code == 2 and result.stdout == ""
    assert "binary file" in result.stderr and "byte offset 20000" in result.stderr


@pytest.mark.parametrize("encoding", ["utf-16", "utf-32"])
def test_utf16_and_utf32_input_with_a_byte_order_mark_is_read(tmp_path, encoding):
    src = tmp_path / "in.jsonl"
    src.write_bytes('{"text": "turn left"}\n{"text": "go straight"}\n'.encode(encoding))
    result = run("--input", str(src))
    assert result.exit_code == 0
    assert [r["symbols"] for r in records(result.stdout)] == [["L"], ["U"]]


def test_lone_surrogates_give_error_records_and_the_batch_goes_on(tmp_path):
    src = tmp_path / "in.jsonl"
    src.write_text(
        '{"text": "go \\ud800"}\n{"text": "turn left", "note": "\\udfff"}\n{"text": "\\udc00 x"}\n'
        '{"text": "\\ud83d\\ude00 go straight"}\n'
    )
    result = run("--input", str(src))
    assert result.exit_code == 1
    recs = records(result.stdout)
    assert recs[0]["line"] == 1 and "lone surrogate U+D800 at index 3" in recs[0]["error"]
    assert recs[1]["symbols"] == ["L"]  # a carried field with a lone surrogate is written escaped
    assert "U+DC00 at index 0" in recs[2]["error"]
    assert recs[3]["symbols"] == ["U"]  # a surrogate pair is a character
    assert "4 records, 2 bad" in result.stderr


def test_csv_fields_longer_than_the_csv_modules_default_limit(tmp_path):
    from lang2sym.cli.records import CSV_FIELD_LIMIT

    src = tmp_path / "in.csv"
    src.write_text(
        f'id,text\n1,"{"go left " * 25_000}"\n2,turn left\n3,{"x" * (CSV_FIELD_LIMIT + 1)}\n4,go back\n'
    )
    result = run("--input", str(src))
    assert result.exit_code == 1
    recs = records(result.stdout)
    assert recs[0]["line"] == 2 and "error" not in recs[0]  # long: read in parts, not refused
    assert "read in 10 parts" in recs[0]["notes"][0]
    assert recs[1]["symbols"] == ["L"]
    assert recs[2]["line"] == 4 and "CSV row cannot be read" in recs[2]["error"]
    assert recs[3]["symbols"] == ["D"]


def test_csv_rows_are_numbered_by_the_line_they_start_on(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text('id,text\n\n1,"turn\nleft"\n2\n3,go back\n')
    recs = records(run("--input", str(src)).stdout)
    assert [r["line"] for r in recs if "error" in r] == [5]
    assert [r["symbols"] for r in recs if "error" not in r] == [["L"], ["D"]]


def test_a_fault_inside_the_symbolizer_costs_only_its_own_record(symbolizer):
    from lang2sym.cli.batch import symbolize_chunks
    from lang2sym.cli.records import Record

    class Faulty:
        """The real symbolizer, except that it breaks on one text, alone or in a batch."""

        def __call__(self, text):
            if "boom" in text:
                raise RuntimeError("kaput")
            return symbolizer(text)

        def pipe(self, texts):
            return [self(text) for text in texts]

    recs = [Record(n, {}, text) for n, text in enumerate(["turn left", "boom", "go back"], 1)]
    out = [r for chunk in symbolize_chunks(Faulty(), recs) for r in chunk]
    assert [r.get("symbols") for r in out] == [["L"], None, ["D"]]
    assert out[1] == {"line": 2, "error": out[1]["error"]}
    assert "internal error" in out[1]["error"] and "RuntimeError: kaput" in out[1]["error"]


@pytest.mark.parametrize(
    ("text", "where"), [("a\ud800", "U+D800 at index 1"), ("\udc80 go", "U+DC80 at index 0")]
)
def test_the_api_refuses_lone_surrogates_clearly(symbolizer, text, where):
    from lang2sym import symbolize

    for run_one in (symbolize, symbolizer, lambda t: list(symbolizer.pipe([t]))):
        with pytest.raises(ValueError, match=re.escape(f"lone surrogate {where}")):
            run_one(text)
