"""A tiny Lang2Sym dataset (two floor plans, six entries) and a fake symbolizer for the dataset tool tests.

Every entry is labelled by hand following the spec; ``write_dataset`` lays it out like the shipped data
(``floorplans/``, ``guidance/``, ``splits.json``) so the tools can be pointed at it with ``path=``.
"""

from __future__ import annotations

import copy
import json
from dataclasses import dataclass
from pathlib import Path

from lang2sym.trust import tau_h_of

# grid: a 3 x 3 block of corridors.   g - h - i
#                                     |   |   |
#                                     d - e - f
#                                     |   |   |
#                                     a - b - c
GRID = {
    "name": "grid",
    "kind": "office",
    "description": "Three by three corridors.",
    "nodes": {"a": [0, 0], "b": [2, 0], "c": [4, 0], "d": [0, 2], "e": [2, 2], "f": [4, 2],
              "g": [0, 4], "h": [2, 4], "i": [4, 4]},
    "edges": [["a", "b"], ["b", "c"], ["d", "e"], ["e", "f"], ["g", "h"], ["h", "i"],
              ["a", "d"], ["d", "g"], ["b", "e"], ["e", "h"], ["c", "f"], ["f", "i"]],
    "places": {"stairs": "a", "lift": "b", "office": "c", "toilets": "f", "kitchen": "g", "cafe": "h",
               "lab": "i"},
}  # fmt: skip

# ring: a square loop with a dead end to the east of q.   s - r
#                                                         |   |
#                                                         p - q - t
RING = {
    "name": "ring",
    "kind": "mall",
    "description": "A loop with one dead end.",
    "nodes": {"p": [0, 0], "q": [3, 0], "r": [3, 3], "s": [0, 3], "t": [6, 0]},
    "edges": [["p", "q"], ["q", "r"], ["r", "s"], ["s", "p"], ["q", "t"]],
    "places": {"gate_1": "r", "info": "s", "shop": "t"},
}

SPLITS = {"_comment": "fixture", "train": ["grid"], "dev": [], "test": ["ring"]}


def _entry(**fields) -> dict:
    base = {"cues": [], "landmarks": [], "misleading": False, "leads_to": None, "origin": "written"}
    entry = {**base, **fields}
    entry["split"] = "train" if entry["floorplan"] == "grid" else "test"
    return entry


def _span(text: str, part: str, after: int = 0) -> tuple[int, int]:
    start = text.index(part, after)
    return start, start + len(part)


def _repair_entry() -> dict:
    text = "Take a right uhh I mean take a left and go straight"
    rep_start, rep_end = _span(text, "Take a right")
    filler = _span(text, "uhh")
    return _entry(
        id="grid-w002", floorplan="grid", start="b", heading="E", target="cafe", text=text,
        symbols=["L", "U"], confidence=[0.375, 1.0], tau_h=0.6875,
        cues=[
            {"type": "repair", "start": rep_start, "end": rep_end, "text": "Take a right",
             "interregnum": list(_span(text, "uhh I mean")), "repair": list(_span(text, "take a left")),
             "symbols": [0]},
            {"type": "hesitation", "start": filler[0], "end": filler[1], "text": "uhh", "symbols": [0]},
        ],
        phenomena=["turn", "straight", "repair", "hesitation"], style="spoken",
    )  # fmt: skip


def _hedged_entry() -> dict:
    text = "It's probably the first right"
    start, end = _span(text, "probably")
    return _entry(
        id="grid-w003", floorplan="grid", start="e", heading="N", target="lab", text=text,
        symbols=["R"], confidence=[0.5], tau_h=0.5,
        cues=[{"type": "uncertainty", "start": start, "end": end, "text": "probably", "symbols": [0]}],
        phenomena=["ordinal", "turn", "uncertainty_pre"], style="hedged",
        misleading=True, leads_to="toilets",
    )  # fmt: skip


def good_entries() -> list[dict]:
    """Six valid entries: plain, repair + hesitation, hedged and misleading, no direction, template, ring."""
    text = "The lab is on your right"
    return copy.deepcopy([
        _entry(id="grid-w001", floorplan="grid", start="b", heading="N", target="kitchen",
               text="Go straight and take the second left", symbols=["U", "U", "L"],
               confidence=[1.0, 1.0, 1.0], tau_h=1.0, phenomena=["straight", "ordinal", "turn"],
               style="confident"),
        _repair_entry(),
        _hedged_entry(),
        _entry(id="grid-w004", floorplan="grid", start="a", heading="N", target="lab", text=text,
               symbols=[], confidence=[], tau_h=None, phenomena=["side_location", "no_direction"],
               style="terse", landmarks=[{"text": "The lab", "start": 0, "end": 7}]),
        _entry(id="ring-t0001", floorplan="ring", start="p", heading="E", target="shop",
               text="Go to the end of the hall", symbols=["U*"], confidence=[1.0], tau_h=1.0,
               phenomena=["end"], style="confident", origin="template"),
        _entry(id="ring-w001", floorplan="ring", start="p", heading="S", target="shop",
               text="Turn left and go straight", symbols=["L", "U"], confidence=[1.0, 1.0], tau_h=1.0,
               phenomena=["turn", "straight"], style="terse"),
    ])  # fmt: skip


def by_id(entries: list[dict], entry_id: str) -> dict:
    """The entry called ``entry_id`` (to break it in place)."""
    return next(e for e in entries if e["id"] == entry_id)


def write_dataset(root: Path, entries: list[dict] | None = None, splits: dict | None = None) -> Path:
    """Write the fixture under ``root``: template entries in template.jsonl, others in written_x.jsonl."""
    entries = good_entries() if entries is None else entries
    (root / "floorplans").mkdir(parents=True)
    (root / "guidance").mkdir()
    for plan in (GRID, RING):
        (root / "floorplans" / f"{plan['name']}.json").write_text(json.dumps(plan), encoding="utf-8")
    (root / "splits.json").write_text(json.dumps(SPLITS if splits is None else splits), encoding="utf-8")
    for name, is_template in (("written_x.jsonl", False), ("template.jsonl", True)):
        lines = [json.dumps(e) for e in entries if (e.get("origin") == "template") == is_template]
        (root / "guidance" / name).write_text("\n".join(lines) + "\n", encoding="utf-8")
    return root


@dataclass(frozen=True)
class FakeSymbol:
    direction: str
    confidence: float


@dataclass(frozen=True)
class FakeGuidance:
    symbols: tuple[FakeSymbol, ...]
    tau_h: float | None


class FakeSymbolizer:
    """Answers each text with the given (directions, confidences); unknown texts get the gold labels."""

    def __init__(self, answers: dict[str, tuple[list[str], list[float]]] | None = None):
        self.answers = {e["text"]: (e["symbols"], e["confidence"]) for e in good_entries()}
        self.answers.update(answers or {})

    def pipe(self, texts):
        for text in texts:
            directions, confidences = self.answers[text]
            symbols = tuple(FakeSymbol(d, c) for d, c in zip(directions, confidences, strict=True))
            yield FakeGuidance(symbols, tau_h_of(confidences))
