"""Counting the dataset: entries by split, origin, style, floor plan, phenomenon, cue type and symbol."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from lang2sym.floorplan import SYMBOLS
from lang2sym.trust import CUE_TYPES

from .schema import ORIGINS, PHENOMENA, SPLITS, STYLES

if TYPE_CHECKING:
    import pandas


def stats(df: pandas.DataFrame) -> dict[str, Any]:
    """Counts over a DataFrame from :func:`load` (plain ints, JSON-ready).

    ``entries``, ``floorplans`` (distinct plans), ``misleading``, ``with_cue`` (entries with at least one
    cue), ``no_direction``, ``symbols`` (total gold symbols), ``mean_tau_h`` (over entries that have one);
    entries ``by_origin``, ``by_split``, ``by_phenomenon``, ``by_floorplan``, ``by_style``, ``by_symbol``
    (symbol occurrences); ``by_cue_type`` counts cues (not entries); ``written`` repeats entries, with_cue,
    misleading and by_phenomenon for the hand-written entries only.
    """
    records = df.to_dict("records")

    def summary(rows: list[dict]) -> dict[str, Any]:
        tags = Counter(tag for row in rows for tag in row["phenomena"])
        return {
            "entries": len(rows),
            "with_cue": sum(1 for row in rows if len(row["cues"]) > 0),
            "misleading": sum(1 for row in rows if row["misleading"]),
            "by_phenomenon": {tag: tags[tag] for tag in PHENOMENA},
        }

    def count(key: str, keys: Sequence[str] | None = None) -> dict[str, int]:
        counts = Counter(row[key] for row in records)
        return {k: counts[k] for k in keys} if keys else dict(sorted(counts.items()))

    taus = [row["tau_h"] for row in records if row["tau_h"] is not None]
    symbol_counts = Counter(s for row in records for s in row["symbols"])
    cue_counts = Counter(cue["type"] for row in records for cue in row["cues"])
    overall = summary(records)
    return {
        "entries": overall["entries"],
        "floorplans": len({row["floorplan"] for row in records}),
        "misleading": overall["misleading"],
        "with_cue": overall["with_cue"],
        "no_direction": sum(1 for row in records if len(row["symbols"]) == 0),
        "symbols": sum(symbol_counts.values()),
        "mean_tau_h": round(sum(taus) / len(taus), 4) if taus else None,
        "by_origin": count("origin", ORIGINS),
        "by_split": count("split", SPLITS),
        "by_phenomenon": overall["by_phenomenon"],
        "by_cue_type": {kind: cue_counts[kind] for kind in CUE_TYPES},
        "by_floorplan": count("floorplan"),
        "by_style": count("style", STYLES),
        "by_symbol": {s: symbol_counts[s] for s in SYMBOLS},
        "written": summary([row for row in records if row["origin"] == "written"]),
    }
