"""The golden output of the symbolizer: ``Guidance.to_dict()`` for every dataset entry, every line of the
bundled example guidance and every line of the public evaluation corpora, recorded before a refactor so that
the refactor can prove it changes nothing (``tests/symbolizer/test_golden.py``).

    python tests/golden_outputs.py record      # rewrite tests/golden/guidance.jsonl.gz from the current code

Our own data is stored whole. The corpora's text stays out of the repository (R2R and Map Task forbid
copying it): their records keep ids, spans, symbols, confidences and rule ids, with every text field dropped,
and a SHA-256 of the whole record, which the test compares exactly.
"""

from __future__ import annotations

import gzip
import hashlib
import json
import sys
from collections.abc import Iterator
from pathlib import Path

from eval_corpora import EVAL

ROOT = Path(__file__).parents[1]
GOLDEN = Path(__file__).parent / "golden" / "guidance.jsonl.gz"
#: corpus files under EVAL and the field holding their text
CORPORA = {
    "disfluency/disflqa.jsonl": "disfluent",
    "disfluency/ami_disfluency.jsonl": "text",
    "disfluency/ami_repairs.jsonl": "text",
    "routes/r2r.jsonl": "text",
    "routes/maptask.jsonl": "text",
    "routes/scout.jsonl": "text",
}
_TEXT_FIELDS = ("text", "fluent_text")


def own_inputs() -> Iterator[tuple[str, str, str]]:
    """(set, id, text) of the dataset entries and the bundled example guidance."""
    from lang2sym import datasets

    for entry in datasets.iter_entries():
        yield "dataset", entry["id"], entry["text"]
    examples = ROOT / "datasets" / "examples" / "guidance.txt"
    for number, line in enumerate(examples.read_text(encoding="utf-8").split("\n"), 1):
        if line.strip():
            yield "examples", str(number), line


def corpus_inputs(name: str) -> Iterator[tuple[str, str, str]]:
    """(set, id, text) of one corpus file (every line, with its line number as id)."""
    from lang2sym.evaluation import read_jsonl

    field = CORPORA[name]
    for number, row in enumerate(read_jsonl(EVAL / name), 1):
        yield name, str(number), str(row.get(field, ""))


def golden_record(kind: str, ident: str, output: dict) -> dict:
    """What the golden file keeps of one output: all of it for our data; for a corpus, the record without
    its text fields and the hash of the whole."""
    if kind in ("dataset", "examples"):
        return {"set": kind, "id": ident, "record": output}
    canonical = json.dumps(output, sort_keys=True, ensure_ascii=False)
    return {
        "set": kind,
        "id": ident,
        "sha256": hashlib.sha256(canonical.encode("utf-8")).hexdigest(),
        "record": _without_text(output),
    }


def _without_text(value):
    if isinstance(value, dict):
        return {k: _without_text(v) for k, v in value.items() if k not in _TEXT_FIELDS}
    if isinstance(value, list):
        return [_without_text(v) for v in value]
    return value


def outputs(symbolizer, items: list[tuple[str, str, str]]) -> list[dict]:
    """The golden records of ``items``, symbolized in one batch."""
    guidance = symbolizer.pipe([text for _, _, text in items])
    return [
        golden_record(kind, ident, g.to_dict()) for (kind, ident, _), g in zip(items, guidance, strict=True)
    ]


def load() -> list[dict]:
    with gzip.open(GOLDEN, "rt", encoding="utf-8") as f:
        return [json.loads(line) for line in f]


def record() -> int:
    from lang2sym import Symbolizer

    items = list(own_inputs())
    for name in CORPORA:
        items.extend(corpus_inputs(name))
    records = outputs(Symbolizer(), items)
    GOLDEN.parent.mkdir(exist_ok=True)
    # mtime=0: the same outputs give the same bytes
    with open(GOLDEN, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as gz:
        for rec in records:
            gz.write((json.dumps(rec, ensure_ascii=False, sort_keys=True) + "\n").encode("utf-8"))
    return len(records)


if __name__ == "__main__":  # pragma: no cover - a maintainer's command
    if sys.argv[1:] != ["record"]:
        sys.exit("usage: python tests/golden_outputs.py record")
    print(f"{GOLDEN}: {record()} records")
