"""lang2sym.io.textfile (whole-file check before reading) and lang2sym.io.jsonl (lines end at \\n only)."""

import codecs
import io
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lang2sym.io import jsonl, textfile
from lang2sym.io.jsonl import file_lines, json_error, split_lines
from lang2sym.io.textfile import TextFileError, open_text

# Characters that are valid text: no surrogates, no NUL; line breaks of every kind on purpose.
CHARS = st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00") | st.sampled_from(
    "\n\r\u2028\u2029\x85\x0b\x0c\x1c"
)


class Unseekable(io.BytesIO):
    """Like stdin from a pipe."""

    def seekable(self):
        return False


def read(data: bytes, seekable: bool = True, chunk: int | None = None) -> tuple[str, list[str]]:
    """Encoding and lines of ``data``; ``chunk`` bytes (and characters) read at a time, if given."""
    raw = io.BytesIO(data) if seekable else Unseekable(data)
    with pytest.MonkeyPatch.context() as patch:
        if chunk:  # faults and lines straddle chunk boundaries
            patch.setattr(textfile, "CHUNK", chunk)
            patch.setattr(jsonl, "_CHUNK", chunk)
        with open_text(raw, "in.txt") as text:
            return text.encoding, list(split_lines(text.stream))


@settings(max_examples=60, deadline=None)
@given(
    chars=st.lists(CHARS, max_size=40),
    cut=st.integers(min_value=0),
    bad=st.sampled_from([b"\xff", b"\xc3", b"\x80", b"\xed\xa0\x80"]),
    bom=st.booleans(),
    chunk=st.integers(min_value=1, max_value=9),
    seekable=st.booleans(),
)
def test_a_bad_byte_is_reported_at_its_true_offset_and_line(chars, cut, bad, bom, chunk, seekable):
    cut %= len(chars) + 1
    head = (codecs.BOM_UTF8 if bom else b"") + "".join(chars[:cut]).encode()
    data = head + bad + "".join(chars[cut:]).encode()
    with pytest.raises(TextFileError) as caught:
        read(data, seekable, chunk)
    message = str(caught.value)
    assert message.startswith("in.txt: is not UTF-8 text")
    line = head.count(b"\n") + 1
    assert f"at byte offset {len(head)} (line {line})" in message


@settings(max_examples=60, deadline=None)
@given(
    chars=st.lists(CHARS, max_size=40),
    encoding=st.sampled_from(["utf-8", "utf-8-sig", "utf-16", "utf-16-be", "utf-32"]),
    chunk=st.integers(min_value=1, max_value=9),
    seekable=st.booleans(),
)
def test_valid_text_reads_back_split_at_line_feeds_only(chars, encoding, chunk, seekable):
    text = "".join(chars)
    data = text.encode(encoding)
    if encoding == "utf-16-be":
        data = codecs.BOM_UTF16_BE + data
    pieces = text.split("\n")
    if pieces[-1] == "":  # the file ends with a line feed: no line after it
        pieces.pop()
    expected = [line.removesuffix("\r") for line in pieces]
    assert read(data, seekable, chunk)[1] == expected


def test_nul_anywhere_is_binary_with_its_position():
    data = b"turn left\n" * 2000 + b"go\x00 on\n"
    with pytest.raises(TextFileError, match=r"binary file.*NUL character at byte offset 20002, line 2001"):
        read(data)


@pytest.mark.parametrize(
    ("encoding", "name"), [("utf-16", "utf-16"), ("utf-16-le", None), ("utf-32", "utf-32")]
)
def test_utf16_and_utf32_with_a_byte_order_mark_are_read(encoding, name):
    data = "turn left\r\ngo straight\n".encode(encoding)
    if name is None:  # no byte-order mark: the NUL bytes say binary, and the hint names the encoding
        with pytest.raises(TextFileError, match="iconv -f UTF-16LE -t UTF-8"):
            read(data)
    else:
        assert read(data) == (name, ["turn left", "go straight"])


def test_broken_utf16_names_the_encoding_and_position():
    data = "ab\n".encode("utf-16") + "\udc80".encode("utf-16-le", "surrogatepass")
    with pytest.raises(TextFileError, match=r"not valid UTF-16 text .*byte offset 8 \(line 2\)"):
        read(data)


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(TextFileError, match="no such file"):
        open_text(tmp_path / "nope.txt")
    with pytest.raises(TextFileError, match="is a directory"):
        open_text(tmp_path)


def test_file_lines_numbers_records_by_line_feeds(tmp_path):
    path = tmp_path / "x.jsonl"
    path.write_bytes('{"a": "x\u2028y"}\r\n\n{"b": "\x85"}'.encode())
    assert list(file_lines(path, "x.jsonl", ValueError)) == [
        ("x.jsonl:1", '{"a": "x\u2028y"}'),
        ("x.jsonl:2", ""),
        ("x.jsonl:3", '{"b": "\x85"}'),
    ]
    path.write_bytes(b"\xff")
    with pytest.raises(KeyError, match="x.jsonl: is not UTF-8"):
        list(file_lines(path, "x.jsonl", KeyError))


@pytest.mark.parametrize("line", ['{"a": "\x01"}', '{"a": "open', "[1, 2"])
def test_json_error_says_at_once(line):
    import json

    with pytest.raises(json.JSONDecodeError) as caught:
        json.loads(line)
    message = json_error(caught.value)
    assert not re.search(r"\bat at\b", message) and message.startswith("not valid JSON: ")
    assert re.search(r" at column \d+$", message)


def test_parse_object_says_what_is_wrong_with_a_line():
    assert jsonl.parse_object('{"a": [1, 2]}') == {"a": [1, 2]}
    with pytest.raises(ValueError, match=r"^not valid JSON: .* at column 7$"):
        jsonl.parse_object('{"a": ')
    with pytest.raises(ValueError, match=r"^expected a JSON object, got list$"):
        jsonl.parse_object("[1, 2]")


def test_json_objects_names_the_line_of_a_bad_record():
    lines = [("f.jsonl:1", '{"a": 1}'), ("f.jsonl:2", "  "), ("f.jsonl:3", "3")]
    found = jsonl.json_objects(lines, KeyError)
    assert next(found) == {"a": 1}
    with pytest.raises(KeyError, match="f.jsonl:3: expected a JSON object, got int"):
        next(found)
