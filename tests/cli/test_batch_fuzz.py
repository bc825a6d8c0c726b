"""Fuzz the batch path: random bad records among good ones, in .jsonl, .csv and .txt files.

Every good record must come out in order, equal to the single-text result of the same text, and every bad
one must be an error record carrying its line number; nothing stops the batch.
"""

import csv
import io
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lang2sym.cli import batch
from lang2sym.cli.records import read_records

from lang2sym import MAX_CHARS
from lang2sym.io.textfile import open_text

WORDS = ["turn", "left", "right", "go", "straight", "uh", "I think", "no", "sorry", "the", "second", "back"]
WORDS += ["then", "and", "é", "😀", "take", "probably", "um", "twice"]
SEPARATORS = [" ", ", ", ". ", " \u2028 ", " \u2029 ", "\x85", " \x0c ", "\t"]
LONG = "go left " * (MAX_CHARS // 8 + 1)

texts = st.builds(
    lambda words, seps: "".join(w + seps[k % len(seps)] for k, w in enumerate(words)).strip(),
    st.lists(st.sampled_from(WORDS), max_size=12),
    st.lists(st.sampled_from(SEPARATORS), min_size=1, max_size=4),
)

# Bad JSONL lines, written as they are.
BAD_JSONL = [
    "{oops",
    '{"text": "turn left"',
    "[1, 2]",
    '"turn left"',
    "3",
    "null",
    '{"id": 1}',
    '{"text": 5}',
    '{"text": null}',
    '{"text": ["turn left"]}',
    '{"text": "go \\ud800 left"}',
    '{"text": "\\udfff"}',
]


good = st.tuples(st.just("good"), texts)


def bad(kind):
    if kind == "jsonl":
        return st.tuples(st.just("bad"), st.sampled_from(BAD_JSONL))
    if kind == "csv":
        return st.tuples(st.just("bad"), st.sampled_from(["missing", "long"]))
    return st.tuples(st.just("bad"), st.just("long"))  # not bad: the one odd line a .txt file can have


def build(kind: str, items: list[tuple[str, str]]) -> tuple[bytes, list[tuple[int, str | None]]]:
    """The file's bytes and, per expected output record, (line, text) for a good one, (line, None) for a bad
    one. Blank lines are mixed in: records in .jsonl and .csv files skip them, .txt files keep them."""
    out, expected, line = io.StringIO(), [], 1
    if kind == "csv":
        writer = csv.writer(out)  # "\r\n" line ends; texts with line feeds are quoted over several lines
        writer.writerow(["id", "text"])
        line = 2
    for k, (what, value) in enumerate(items):
        if k % 5 == 4:  # a blank line now and then
            out.write("\n")
            if kind == "txt":
                expected.append((line, ""))
            line += 1
        if kind == "jsonl" and what == "good":  # every third carries a field with a lone surrogate, escaped
            fields = {"id": k, "text": value, **({"note": "\udc80"} if k % 3 == 0 else {})}
            row = json.dumps(fields, ensure_ascii=k % 3 == 0) + "\n"
        elif kind == "jsonl":
            row = value + "\n"
        elif kind == "csv":
            if what == "good" or value == "long":
                row_io = io.StringIO()
                csv.writer(row_io).writerow([k, value if what == "good" else LONG])
                row = row_io.getvalue()
            else:  # a row without the text column
                row = f"{k}\r\n"
        else:
            row = (value if what == "good" else LONG) + ("\r\n" if k % 2 else "\n")
        out.write(row)
        # a text over MAX_CHARS is read in parts, not refused: the record of the text alone
        expected.append((line, value if what == "good" else LONG if value == "long" else None))
        line += row.count("\n")
    return out.getvalue().encode("utf-8"), expected


@pytest.mark.parametrize("kind", ["jsonl", "csv", "txt"])
def test_good_records_survive_bad_ones(symbolizer, kind):
    @settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(items=st.lists(st.one_of(good, bad(kind)), max_size=14), chunk=st.integers(1, 6))
    def check(items, chunk):
        data, expected = build(kind, items)
        with pytest.MonkeyPatch.context() as patch, open_text(io.BytesIO(data), f"in.{kind}") as text:
            patch.setattr(batch, "CHUNK", chunk)  # records of one chunk symbolized together
            chunks = batch.symbolize_chunks(symbolizer, read_records(text.stream, kind, f"in.{kind}"))
            output = [record for part in chunks for record in part]
        assert len(output) == len(expected)
        for record, (line, source_text) in zip(output, expected, strict=True):
            assert record["line"] == line, (record, line)
            if source_text is None:
                assert isinstance(record["error"], str) and record["error"]
            else:
                assert "error" not in record
                single = symbolizer(source_text.removesuffix("\r")).to_dict()
                assert {k: v for k, v in record.items() if k not in ("line", "input")} == single
        for part in output:  # every record can be written as a line of JSON and read back
            assert json.loads(batch.dumps(part)) == part

    check()
