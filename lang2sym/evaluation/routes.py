"""Route instructions nobody here wrote (R2R, HCRC Map Task, ARL SCOUT): robustness, not accuracy.

Most lines have no gold labels, so the report counts what the symbolizer does: the share of instructions with
at least one symbol, with at least one unresolved motion (a motion no symbol says), with either, and with at
least one cue, cues by type, crashes (there must be none) and throughput (texts per second of
:meth:`Symbolizer.pipe`). Lines 1-100 of Map Task and SCOUT have blind gold labels: :mod:`.routes_gold`.
Two transcription conventions are checked on their own:

- ``<pause 0.56>`` / ``<pause>`` marks (SCOUT) must be read as pauses: a hesitation cue when at least
  ``min_pause_s`` long or of unknown length, otherwise dropped silently; never left in ``fluent_text``;
- words cut off with ``--`` (Map Task: "j--", "perpen--") and followed by a restart must be read as repairs
  (a repair cue covers them); a cut-off that ends the text has nothing to repair it and is only counted.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .corpora import corpus_files, read_jsonl
from .routes_gold import GoldReport, load_gold, score
from .runner import symbolize_all

DEFAULT = "routes"
# Found independently of the shipped rules, so that the check does not grade the rules against themselves.
PAUSE = re.compile(r"<\s*pause(?:\s+(\d*\.?\d+))?\s*>", re.IGNORECASE)
CUTOFF = re.compile(r"(?<![\w-])[A-Za-z]+--(?=\s|$)")
MARKUP = re.compile(r"<[^<>]*>")


@dataclass
class Item:
    """One route instruction and the corpus it comes from."""

    id: str
    source: str
    text: str


@dataclass
class SourceCounts:
    """What the symbolizer did on one source: instructions, with a symbol, with a cue, cues by type."""

    n: int = 0
    with_symbol: int = 0
    with_cue: int = 0
    with_unresolved: int = 0  # at least one motion no symbol says (the record is not complete)
    said_something: int = 0  # a symbol or an unresolved motion: the robot acts, or knows to ask again
    cues: Counter = field(default_factory=Counter)

    def to_dict(self) -> dict[str, Any]:
        def share(k: int) -> float:
            return round(k / self.n, 4) if self.n else 0.0

        return {
            "n": self.n,
            "with_symbol": share(self.with_symbol),
            "with_cue": share(self.with_cue),
            "with_unresolved": share(self.with_unresolved),
            "symbol_or_unresolved": share(self.said_something),
            "cues": dict(sorted(self.cues.items())),
        }


@dataclass
class RoutesReport:
    """Counts by source, crashes, throughput, and the pause-mark and cut-off checks."""

    sources: dict[str, SourceCounts] = field(default_factory=dict)
    crashes: list[tuple[str, str]] = field(default_factory=list)
    texts_per_second: float = 0.0
    pause_marks: int = 0
    pauses_as_hesitation: int = 0
    pauses_short_dropped: int = 0
    cutoffs: int = 0
    cutoffs_read: int = 0
    cutoffs_abandoned: int = 0
    markup_left: int = 0
    failures: list[dict[str, str]] = field(default_factory=list)
    gold: GoldReport | None = None  # the scores on the lines with blind gold labels (Map Task, SCOUT)

    @property
    def total(self) -> SourceCounts:
        out = SourceCounts()
        for counts in self.sources.values():
            out.n += counts.n
            out.with_symbol += counts.with_symbol
            out.with_cue += counts.with_cue
            out.with_unresolved += counts.with_unresolved
            out.said_something += counts.said_something
            out.cues.update(counts.cues)
        return out

    @property
    def pauses_read(self) -> float:
        """Share of the pause marks read as pauses (a hesitation, or dropped when too short)."""
        read = self.pauses_as_hesitation + self.pauses_short_dropped
        return read / self.pause_marks if self.pause_marks else 1.0

    @property
    def cutoffs_read_share(self) -> float:
        return self.cutoffs_read / self.cutoffs if self.cutoffs else 1.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "corpus": "routes",
            "all": self.total.to_dict(),
            **{name: counts.to_dict() for name, counts in self.sources.items()},
            "crashes": [{"id": i, "error": e} for i, e in self.crashes],
            "texts_per_second": round(self.texts_per_second, 1),
            "pause_marks": {
                "n": self.pause_marks,
                "as_hesitation": self.pauses_as_hesitation,
                "short_dropped": self.pauses_short_dropped,
                "read": round(self.pauses_read, 4),
            },
            "cutoffs": {
                "n": self.cutoffs,
                "read_as_repair": self.cutoffs_read,
                "read": round(self.cutoffs_read_share, 4),
                "abandoned_at_end": self.cutoffs_abandoned,
            },
            "markup_left_in_fluent_text": self.markup_left,
            "failures": self.failures,
            "gold": None if self.gold is None else self.gold.to_dict(),
        }


def load(path: str | Path | None = None, limit: int | None = None) -> list[Item]:
    """The instructions of ``path`` (a file, or a folder's ``*.jsonl``); the first ``limit`` of each file."""
    items = []
    for file in corpus_files(path, DEFAULT):
        rows = list(read_jsonl(file))[:limit]
        items.extend(Item(str(r["id"]), str(r.get("source") or file.stem), str(r["text"])) for r in rows)
    return items


def evaluate(symbolizer, items: list[Item], failures: int = 0, gold: bool = True) -> RoutesReport:
    """Run ``symbolizer`` over ``items`` and count; keep up to ``failures`` examples of what went wrong
    (crashes, misread pauses and cut-offs, markup left in the text) and of instructions without symbols.
    With ``gold``, the items that have a shipped gold label (:mod:`.routes_gold`) are scored against it."""
    report = RoutesReport()
    run = symbolize_all(symbolizer, [item.text for item in items])
    report.texts_per_second = run.texts_per_second
    report.crashes = [(items[k].id, error) for k, error in run.crashes]
    min_pause = symbolizer.config.min_pause_s
    no_symbol: list[dict[str, str]] = []

    def fail(item: Item, problem: str) -> None:
        if len(report.failures) < failures:
            report.failures.append({"id": item.id, "problem": problem, "text": item.text})

    for item, guidance in zip(items, run.results, strict=True):
        counts = report.sources.setdefault(item.source, SourceCounts())
        counts.n += 1
        if guidance is None:
            fail(item, "crash")
            continue
        counts.with_symbol += bool(guidance.symbols)
        counts.with_cue += bool(guidance.cues)
        counts.with_unresolved += bool(guidance.unresolved)
        counts.said_something += bool(guidance.symbols or guidance.unresolved)
        counts.cues.update(c.type for c in guidance.cues)
        if not guidance.symbols and len(no_symbol) < failures:
            no_symbol.append({"id": item.id, "problem": "no symbol", "text": item.text})
        hesitations = {(c.start, c.end) for c in guidance.cues if c.type == "hesitation"}
        for mark in PAUSE.finditer(item.text):
            report.pause_marks += 1
            seconds = float(mark.group(1)) if mark.group(1) else None
            if seconds is None or seconds >= min_pause:
                ok = (mark.start(), mark.end()) in hesitations
                report.pauses_as_hesitation += ok
            else:
                ok = not any(s < mark.end() and mark.start() < e for s, e in hesitations)
                report.pauses_short_dropped += ok
            if not ok:
                fail(item, f"pause mark {mark.group(0)!r} not read as a pause")
        repairs = [(c.start, c.end) for c in guidance.cues if c.type == "repair"]
        for cut in CUTOFF.finditer(item.text):
            if not re.search(r"\w", item.text[cut.end() :]):
                report.cutoffs_abandoned += 1
                continue
            report.cutoffs += 1
            if any(s <= cut.start() and cut.end() <= e for s, e in repairs):
                report.cutoffs_read += 1
            else:
                fail(item, f"cut-off {cut.group(0)!r} not read as a repair")
        if MARKUP.search(guidance.fluent_text):
            report.markup_left += 1
            fail(item, "markup left in fluent_text")
    report.failures.extend(no_symbol[: max(0, failures - len(report.failures))])
    if gold:
        labels = load_gold()
        pairs = [(labels[i.id], i.text, g) for i, g in zip(items, run.results, strict=True) if i.id in labels]
        report.gold = score(pairs, failures) if pairs else None
    return report
