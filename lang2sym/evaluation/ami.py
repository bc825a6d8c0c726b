"""AMI Meeting Corpus: hesitation, repetition and correction spans against the gold disfluency layer.

Which AMI ``dsfl`` types count as what (decision, see docs/evaluation.md):

- **hesitation** = ``hesit`` (filled pauses: uh, um, mm-hmm...), at any depth of nesting;
- **repetition** = the ``reparandum`` child of a ``repeat`` (in "our our brief", the first "our");
- **correction** = the ``reparandum`` child of every other repair type: ``replace``, ``mistake``,
  ``restart``, ``insert``, ``order``, ``other``.

Not scored: ``dm`` (discourse markers, which are not hesitations in our spec), ``eet`` (editing terms),
``disrupt`` (an abandoned utterance: no reparandum is marked), ``stutter`` and ``sot`` (a broken-off
sound such as "th", spelled without a cut-off mark), ``omiss``. Items without a character span (AMI
``extension`` children) are skipped.

Our side: cues of type ``hesitation`` against hesitation; ``repetition`` cues against repetition; ``repair``
cues (editing-term repairs, rough copies and cut-offs) against correction. Spans match by overlap
(:mod:`.metrics`). The ``reparandum`` row pools repetitions and corrections on both sides. Discourse
markers are checked on their own: a gold ``dm`` span ("so", "well", "you know") read as a hesitation is
counted.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import Any

from .corpora import corpus_files, read_jsonl
from .metrics import PRF, Span, overlaps, span_prf
from .runner import symbolize_all

DEFAULT = "disfluency"
PATTERN = "ami_*.jsonl"
KINDS = ("hesitation", "repetition", "correction", "reparandum")
CORRECTION_TYPES = frozenset({"replace", "mistake", "restart", "insert", "order", "other"})
_CUE_KIND = {"hesitation": "hesitation", "repetition": "repetition", "repair": "correction"}
_WORD = re.compile(r"[\w']+")


@dataclass
class Item:
    """One AMI dialogue act with its gold spans by kind and its discourse-marker spans."""

    id: str
    text: str
    gold: dict[str, list[Span]]
    markers: list[Span] = field(default_factory=list)


@dataclass
class Error:
    """A span we missed or added: ``kind``, ``miss`` or ``extra``, the span's text, the utterance."""

    id: str
    kind: str
    error: str
    span: str
    text: str


@dataclass
class AMIReport:
    """Overlap-matched counts by kind (:data:`KINDS`), the discourse-marker check and the baseline."""

    n: int = 0
    scores: dict[str, PRF] = field(default_factory=lambda: {k: PRF() for k in KINDS})
    crashes: list[tuple[str, str]] = field(default_factory=list)
    errors: list[Error] = field(default_factory=list)
    markers: int = 0
    markers_as_hesitation: int = 0
    naive_repetition: PRF = field(default_factory=PRF)

    def to_dict(self) -> dict[str, Any]:
        return {
            "corpus": "ami",
            "n": self.n,
            **{kind: self.scores[kind].to_dict() for kind in KINDS},
            "discourse_markers": {"n": self.markers, "read_as_hesitation": self.markers_as_hesitation},
            "baseline_adjacent_repeats": self.naive_repetition.to_dict(),
            "crashes": [{"id": i, "error": e} for i, e in self.crashes],
            "failures": [vars(e) for e in self.errors],
        }


def gold_spans(disfluencies: list[dict]) -> dict[str, list[Span]]:
    """The gold spans of one dialogue act, by kind (see the module docstring)."""
    out: dict[str, list[Span]] = {k: [] for k in KINDS}
    for node, parent in _walk(disfluencies, None):
        if "start" not in node or "end" not in node:
            continue
        span = (int(node["start"]), int(node["end"]))
        if node["type"] == "hesit":
            out["hesitation"].append(span)
        elif node["type"] == "reparandum" and parent is not None:
            if parent == "repeat":
                out["repetition"].append(span)
            elif parent in CORRECTION_TYPES:
                out["correction"].append(span)
    out["reparandum"] = sorted(out["repetition"] + out["correction"])
    return out


def dm_spans(disfluencies: list[dict]) -> list[Span]:
    """The gold discourse-marker spans of one dialogue act."""
    return [
        (int(n["start"]), int(n["end"]))
        for n, _ in _walk(disfluencies, None)
        if n["type"] == "dm" and "start" in n
    ]


def _walk(nodes: list[dict], parent: str | None) -> Iterator[tuple[dict, str | None]]:
    for node in nodes:
        yield node, parent
        yield from _walk(node.get("children", []), node.get("type"))


def predicted_spans(guidance) -> dict[str, list[Span]]:
    """Our cue spans of one text, by kind."""
    out: dict[str, list[Span]] = {k: [] for k in KINDS}
    for cue in guidance.cues:
        kind = _CUE_KIND.get(cue.type)
        if kind is not None:
            out[kind].append((cue.start, cue.end))
    out["reparandum"] = sorted(out["repetition"] + out["correction"])
    return out


def adjacent_repeats(text: str) -> list[Span]:
    """The baseline: every word followed by the same word (case aside) is a repetition reparandum."""
    found = list(_WORD.finditer(text))
    return [(a.start(), a.end()) for a, b in pairwise(found) if a.group().lower() == b.group().lower()]


def load(path: str | Path | None = None, limit: int | None = None) -> list[Item]:
    """The AMI dialogue acts of ``path`` (a file, or a folder's ``ami_*.jsonl``); ``limit`` per file."""
    items = []
    for file in corpus_files(path, DEFAULT, PATTERN):
        rows = list(read_jsonl(file))[:limit]
        for r in rows:
            dsfl = r.get("disfluencies", [])
            items.append(Item(str(r["id"]), str(r["text"]), gold_spans(dsfl), dm_spans(dsfl)))
    return items


def evaluate(symbolizer, items: list[Item], failures: int = 0) -> AMIReport:
    """Score ``symbolizer``'s cue spans on ``items``; keep up to ``failures`` misses and false alarms."""
    report = AMIReport()
    run = symbolize_all(symbolizer, [item.text for item in items])
    report.crashes = [(items[k].id, error) for k, error in run.crashes]
    for item, guidance in zip(items, run.results, strict=True):
        report.n += 1
        predicted = predicted_spans(guidance) if guidance is not None else {k: [] for k in KINDS}
        report.naive_repetition += span_prf(adjacent_repeats(item.text), item.gold["repetition"])
        report.markers += len(item.markers)
        report.markers_as_hesitation += sum(
            any(overlaps(m, h) for h in predicted["hesitation"]) for m in item.markers
        )
        for kind in KINDS:
            report.scores[kind] += span_prf(predicted[kind], item.gold[kind])
            if kind == "reparandum" or len(report.errors) >= failures:
                continue
            for error, mine, theirs in (
                ("miss", item.gold[kind], predicted[kind]),
                ("extra", predicted[kind], item.gold[kind]),
            ):
                for span in mine:
                    if not any(overlaps(span, other) for other in theirs) and len(report.errors) < failures:
                        report.errors.append(Error(item.id, kind, error, item.text[slice(*span)], item.text))
    return report
