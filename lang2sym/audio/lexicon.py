"""The pronunciation dictionary pocketsphinx ships (CMUdict, 135k words), looked up without loading it.

A decoder built on the whole dictionary costs 0.1 s (alignment) to 1 s (recognition with a language model)
of start-up; the decoders here start from an empty dictionary and get only the words they need. The file
is sorted by word, so a word's pronunciations are found by binary search in the memory-mapped file.
"""

from __future__ import annotations

import mmap
import re
from functools import lru_cache
from pathlib import Path

_ALT = re.compile(rb"\(\d+\)$")  # "the(2)": the second pronunciation of "the"


def dictionary_path() -> Path:
    """The shipped dictionary file (one ``word PH ON ES`` a line, alternates as ``word(2)``)."""
    from pocketsphinx import get_model_path

    return Path(get_model_path()) / "en-us" / "cmudict-en-us.dict"


@lru_cache(maxsize=1)
def _mapped() -> mmap.mmap:
    with open(dictionary_path(), "rb") as f:
        return mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)


def _line_from(buf: mmap.mmap, pos: int) -> tuple[int, bytes]:
    """The first line starting at or after ``pos``: (its start, its text); (len, b"") past the end."""
    if pos > 0:
        newline = buf.find(b"\n", pos - 1)
        if newline < 0:
            return len(buf), b""
        pos = newline + 1
    end = buf.find(b"\n", pos)
    return pos, buf[pos : len(buf) if end < 0 else end]


def _word(line: bytes) -> bytes:
    return _ALT.sub(b"", line.split(b" ", 1)[0])


def pronunciations(word: str) -> tuple[str, ...]:
    """Every pronunciation of ``word`` (lower case) in the dictionary, as phone strings; () if it has none."""
    key = word.encode("utf-8")
    if not key or b" " in key or b"\n" in key:
        return ()
    buf = _mapped()
    lo, hi = 0, len(buf)
    while lo < hi:  # the first line whose word sorts at or after the key
        mid = (lo + hi) // 2
        start, line = _line_from(buf, mid)
        if start >= len(buf) or _word(line) >= key:
            hi = mid
        else:
            lo = mid + 1
    out = []
    start, line = _line_from(buf, lo)
    while line and _word(line) == key:
        out.append(line.split(b" ", 1)[1].strip().decode("ascii"))
        start, line = _line_from(buf, start + len(line) + 1)
    return tuple(out)
