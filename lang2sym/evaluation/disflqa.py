"""Disfl-QA: does ``fluent_text`` give back the fluent question?

Each item has a disfluent question (with a speech repair, often with fillers) and the original fluent
one. Two scores, both on normalised text (:func:`~.metrics.normalize`): exact match of ``fluent_text``
with the fluent question, and precision/recall/F1 of the removed words (the words of the disfluent
question that the fluent one leaves out, found by alignment). The do-nothing baseline returns the
disfluent question unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .corpora import corpus_files, read_jsonl
from .metrics import PRF, normalize, removed_word_prf, words
from .runner import symbolize_all

DEFAULT = "disfluency/disflqa.jsonl"
#: Source artefacts that are not questions (Disfl-QA dev has a few "#VALUE!" lines): run, not scored.
ARTEFACTS = {"#VALUE!"}


@dataclass
class Item:
    """One Disfl-QA question: the disfluent form and the fluent original."""

    id: str
    disfluent: str
    fluent: str


@dataclass
class Failure:
    """A question whose ``fluent_text`` is not the fluent one."""

    id: str
    disfluent: str
    gold: str
    predicted: str


@dataclass
class DisflQAReport:
    """Scores over the scored items; the baseline is the disfluent question left as it is."""

    n: int = 0
    skipped: int = 0
    exact: int = 0
    baseline_exact: int = 0
    removed: PRF = field(default_factory=PRF)
    baseline_removed: PRF = field(default_factory=PRF)
    crashes: list[tuple[str, str]] = field(default_factory=list)
    failures: list[Failure] = field(default_factory=list)
    texts_per_second: float = 0.0

    @property
    def exact_match(self) -> float:
        return self.exact / self.n if self.n else 0.0

    @property
    def baseline_exact_match(self) -> float:
        return self.baseline_exact / self.n if self.n else 0.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "corpus": "disflqa",
            "n": self.n,
            "skipped": self.skipped,
            "exact_match": round(self.exact_match, 4),
            "removed_words": self.removed.to_dict(),
            "baseline": {
                "exact_match": round(self.baseline_exact_match, 4),
                "removed_words": self.baseline_removed.to_dict(),
            },
            "crashes": [{"id": i, "error": e} for i, e in self.crashes],
            "texts_per_second": round(self.texts_per_second, 1),
            "failures": [vars(f) for f in self.failures],
        }


def load(path: str | Path | None = None, limit: int | None = None) -> list[Item]:
    """The Disfl-QA items of ``path`` (default: the shared sample), the first ``limit`` of them."""
    items = []
    for file in corpus_files(path, DEFAULT):
        for row in read_jsonl(file):
            items.append(Item(str(row["id"]), str(row["disfluent"]), str(row["fluent"])))
    return items[:limit] if limit is not None else items


def evaluate(symbolizer, items: list[Item], failures: int = 0) -> DisflQAReport:
    """Score ``symbolizer`` on ``items``; keep up to ``failures`` items whose fluent text is wrong."""
    report = DisflQAReport()
    run = symbolize_all(symbolizer, [item.disfluent for item in items])
    report.texts_per_second = run.texts_per_second
    report.crashes = [(items[k].id, error) for k, error in run.crashes]
    for item, guidance in zip(items, run.results, strict=True):
        if item.disfluent.strip() in ARTEFACTS:
            report.skipped += 1
            continue
        predicted = guidance.fluent_text if guidance is not None else item.disfluent
        source, gold = words(item.disfluent), words(item.fluent)
        report.n += 1
        report.exact += normalize(predicted) == normalize(item.fluent)
        report.baseline_exact += normalize(item.disfluent) == normalize(item.fluent)
        report.removed += removed_word_prf(source, gold, words(predicted))
        report.baseline_removed += removed_word_prf(source, gold, source)
        if normalize(predicted) != normalize(item.fluent) and len(report.failures) < failures:
            report.failures.append(Failure(item.id, item.disfluent, item.fluent, predicted))
    return report
