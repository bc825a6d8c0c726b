"""Gold labels for real spoken route guidance (Map Task and SCOUT lines, labelled blind; see
``data/routes_gold/PROVENANCE.md``) and the scores against them.

- **symbols exact**: the predicted symbols equal the gold ones, on the *decidable* lines whose gold has
  symbols (a line the spec does not decide has no single right answer);
- **confidence exact**: the symbols and every confidence (within 1e-6) equal, on the same lines;
- **unresolved-span F1**, on all decidable lines: a predicted span is correct when it shares a character
  with a gold span of the **same kind**, and a gold span is found when a predicted span of its kind overlaps
  it (the matching of :func:`lang2sym.evaluation.metrics.span_prf`, as for AMI); summed over kinds and lines;
- **complete agreement**: the share of decidable lines whose ``complete`` flag matches the gold.

Map Task's licence (CC BY-NC-SA) keeps its text out of the repository: its gold lines hold ids and offsets
only, and the text is joined by id from the corpus at evaluation time. A gold line whose corpus line is
missing, or whose spans do not fit the joined text, is an error naming it (the corpus changed).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from importlib import resources
from typing import Any

from lang2sym.io.jsonl import file_lines, json_objects

from .corpora import CorpusError
from .metrics import PRF, span_prf, total

GOLD_FILES = ("maptask_gold.jsonl", "scout_gold.jsonl")
KINDS = ("angle", "map", "floor", "around")
TOLERANCE = 1e-6


@dataclass
class GoldLine:
    """The gold labels of one corpus line."""

    id: str
    source: str
    line: int
    symbols: list[str]
    confidence: list[float]
    unresolved: list[tuple[int, int, str]]  # (start, end, kind)
    complete: bool
    decidable: bool
    text: str | None = None  # SCOUT keeps its text; Map Task's is joined from the corpus


def load_gold(files: Sequence[str] = GOLD_FILES) -> dict[str, GoldLine]:
    """The shipped gold lines by id."""
    out: dict[str, GoldLine] = {}
    folder = resources.files("lang2sym.evaluation").joinpath("data", "routes_gold")
    for name in files:
        where = f"lang2sym/evaluation/data/routes_gold/{name}"
        for row in json_objects(file_lines(folder.joinpath(name), where, CorpusError), CorpusError):
            out[str(row["id"])] = GoldLine(
                id=str(row["id"]),
                source=str(row["source"]),
                line=int(row["line"]),
                symbols=list(row["symbols"]),
                confidence=[float(c) for c in row["confidence"]],
                unresolved=[(int(u["start"]), int(u["end"]), str(u["kind"])) for u in row["unresolved"]],
                complete=bool(row["complete"]),
                decidable=bool(row["decidable"]),
                text=row.get("text"),
            )
    return out


def check_join(gold: GoldLine, text: str) -> None:
    """The gold spans must fit the corpus text they were labelled on (else the corpus changed)."""
    if gold.text is not None and gold.text != text:
        raise CorpusError(f"{gold.id}: the corpus text differs from the text the gold was labelled on")
    for start, end, kind in gold.unresolved:
        if not 0 <= start < end <= len(text):
            raise CorpusError(f"{gold.id}: gold {kind} span {start}:{end} is outside the corpus text")


@dataclass
class GoldCounts:
    """The scores of one source (or all): see the module docstring."""

    lines: int = 0
    decidable: int = 0
    with_symbols: int = 0  # decidable lines whose gold has symbols
    symbols_exact: int = 0
    confidence_exact: int = 0
    complete_agree: int = 0
    spans: dict[str, PRF] = field(default_factory=lambda: {kind: PRF() for kind in KINDS})

    @property
    def span_total(self) -> PRF:
        return total(self.spans.values())

    def add(self, other: GoldCounts) -> None:
        for name in (
            "lines",
            "decidable",
            "with_symbols",
            "symbols_exact",
            "confidence_exact",
            "complete_agree",
        ):
            setattr(self, name, getattr(self, name) + getattr(other, name))
        for kind in KINDS:
            self.spans[kind] += other.spans[kind]

    def to_dict(self) -> dict[str, Any]:
        def share(k: int, n: int) -> float:
            return round(k / n, 4) if n else 0.0

        return {
            "lines": self.lines,
            "decidable": self.decidable,
            "decidable_with_symbols": self.with_symbols,
            "symbols_exact": share(self.symbols_exact, self.with_symbols),
            "confidence_exact": share(self.confidence_exact, self.with_symbols),
            "complete_agreement": share(self.complete_agree, self.decidable),
            "unresolved": self.span_total.to_dict(),
            "unresolved_by_kind": {
                kind: prf.to_dict() for kind, prf in self.spans.items() if prf.gold or prf.pred
            },
        }


@dataclass
class GoldReport:
    """Scores by source and the lines that missed, for ``--failures``."""

    sources: dict[str, GoldCounts] = field(default_factory=dict)
    misses: list[dict[str, Any]] = field(default_factory=list)

    @property
    def total(self) -> GoldCounts:
        out = GoldCounts()
        for counts in self.sources.values():
            out.add(counts)
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "match": "unresolved spans: same kind and at least one shared character",
            "all": self.total.to_dict(),
            **{name: counts.to_dict() for name, counts in self.sources.items()},
            "misses": self.misses,
        }


def score(pairs: Sequence[tuple[GoldLine, str, Any]], failures: int = 0) -> GoldReport:
    """Score (gold line, corpus text, Guidance or None after a crash) triples; keep up to ``failures``
    examples of decidable lines the symbolizer got wrong (SCOUT with its text, Map Task by id only)."""
    report = GoldReport()
    for gold, text, guidance in pairs:
        check_join(gold, text)
        counts = report.sources.setdefault(gold.source, GoldCounts())
        counts.lines += 1
        if not gold.decidable:
            continue
        counts.decidable += 1
        symbols = list(guidance.directions) if guidance is not None else []
        confidence = list(guidance.confidences) if guidance is not None else []
        pred_spans = [(u.start, u.end, u.kind) for u in guidance.unresolved] if guidance is not None else []
        complete = guidance is not None and guidance.complete
        counts.complete_agree += complete == gold.complete
        right_symbols = right_confidence = True
        if gold.symbols:
            counts.with_symbols += 1
            right_symbols = symbols == gold.symbols
            right_confidence = right_symbols and all(
                abs(a - b) <= TOLERANCE for a, b in zip(confidence, gold.confidence, strict=True)
            )
            counts.symbols_exact += right_symbols
            counts.confidence_exact += right_confidence
        spans_right = True
        for kind in KINDS:
            found = span_prf(
                [(a, b) for a, b, k in pred_spans if k == kind],
                [(a, b) for a, b, k in gold.unresolved if k == kind],
            )
            counts.spans[kind] += found
            spans_right = spans_right and found.pred_correct == found.pred and found.gold_found == found.gold
        if not (right_symbols and right_confidence and spans_right) and len(report.misses) < failures:
            miss: dict[str, Any] = {
                "id": gold.id,
                "gold": {
                    "symbols": gold.symbols,
                    "confidence": gold.confidence,
                    "unresolved": gold.unresolved,
                },
                "ours": {"symbols": symbols, "confidence": confidence, "unresolved": pred_spans},
            }
            if gold.text is not None:  # CC0: the text may be shown
                miss["text"] = text
            report.misses.append(miss)
    return report
