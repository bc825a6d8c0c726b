"""Score a symbolizer against the Lang2Sym gold labels: symbols, confidences, tau_h and task success."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from lang2sym.datasets import ORIGINS, PHENOMENA, load_floorplan
from lang2sym.floorplan import ExecutionError, FloorPlan
from lang2sym.trust import CONFIDENCE_TOLERANCE

if TYPE_CHECKING:
    import pandas


@dataclass(frozen=True)
class _Scored:
    """One entry's outcome."""

    symbols_exact: bool
    confidence_exact: bool
    tau_error: float | None  # None when neither gold nor prediction has a tau_h
    task_success: bool


def _float(value: Any) -> float | None:
    return None if value is None else float(value)


def _ends_where(plan: FloorPlan, symbols: Sequence[str], start: str, heading: str) -> str | None:
    """The node the symbols end on, or None when they cannot be executed."""
    try:
        return plan.execute(symbols, start, heading).end
    except (ExecutionError, ValueError):
        return None


def _score(row: dict, predicted: Any, plan: FloorPlan) -> tuple[_Scored, list[str], list[float]]:
    directions = [s.direction for s in predicted.symbols]
    confidences = [float(s.confidence) for s in predicted.symbols]
    gold, gold_conf = list(row["symbols"]), list(row["confidence"])
    symbols_exact = directions == gold
    confidence_exact = symbols_exact and all(
        abs(p - g) <= CONFIDENCE_TOLERANCE for p, g in zip(confidences, gold_conf, strict=True)
    )
    gold_tau, tau = _float(row["tau_h"]), _float(predicted.tau_h)
    if gold_tau is None and tau is None:
        tau_error = None
    elif gold_tau is None or tau is None:
        tau_error = 1.0
    else:
        tau_error = abs(tau - gold_tau)
    if not gold:
        success = not directions
    else:
        gold_end = _ends_where(plan, gold, row["start"], row["heading"])
        success = (
            gold_end is not None and _ends_where(plan, directions, row["start"], row["heading"]) == gold_end
        )
    return _Scored(symbols_exact, confidence_exact, tau_error, success), directions, confidences


def _figures(scored: Sequence[_Scored]) -> dict[str, Any]:
    n = len(scored)
    taus = [s.tau_error for s in scored if s.tau_error is not None]

    def fraction(values: list[bool]) -> float | None:
        return round(sum(values) / n, 4) if n else None

    return {
        "n": n,
        "symbols_exact": fraction([s.symbols_exact for s in scored]),
        "confidence_exact": fraction([s.confidence_exact for s in scored]),
        "tau_h_mae": round(sum(taus) / len(taus), 4) if taus else None,
        "task_success": fraction([s.task_success for s in scored]),
    }


def evaluate(
    df: pandas.DataFrame, symbolizer: Any = None, path: str | os.PathLike | None = None
) -> dict[str, Any]:
    """Run ``symbolizer`` over ``df.text`` and compare it with the gold labels of ``df``.

    ``df`` comes from :func:`lang2sym.datasets.load`. ``symbolizer`` is any object whose ``pipe(texts)``
    yields, per text, an object with ``.symbols`` (each with ``.direction`` and ``.confidence``) and
    ``.tau_h``; by default ``lang2sym.Symbolizer()``. Floor plans are read from ``path`` (see
    :mod:`lang2sym.datasets`), by default the shipped data.

    Figures (fractions rounded to 4 decimals; None when there is nothing to average):

    - ``symbols_exact``: the predicted directions equal the gold symbols.
    - ``confidence_exact``: the symbols match and every confidence is within 1e-6 of gold.
    - ``tau_h_mae``: mean absolute tau_h error. Entries where gold and prediction both have a tau_h count
      their difference; entries where exactly one of them is None count as an error of 1.0; entries where both
      are None (no symbols, correctly) are left out of the mean.
    - ``task_success``: the predicted symbols, executed on the entry's floor plan from its start and
      heading, end on the node where the gold symbols end (for misleading entries: ``leads_to``, not the
      target); a prediction that cannot be executed fails. When the gold has no symbols (``no_direction``),
      success means the prediction is empty too.

    The result has ``n`` and these figures overall, the same figures ``by_phenomenon`` (entries carrying each
    tag that occurs) and ``by_origin``, and ``failures``: one dict (``id``, ``text``, ``gold``,
    ``predicted``, ``task_success``) per entry whose symbols or confidences are not exact.
    """
    if symbolizer is None:
        from lang2sym.pipeline.api import Symbolizer

        symbolizer = Symbolizer()
    rows = df.to_dict("records")
    predictions = list(symbolizer.pipe([row["text"] for row in rows]))
    if len(predictions) != len(rows):
        raise ValueError(f"the symbolizer returned {len(predictions)} results for {len(rows)} texts")

    plans: dict[str, FloorPlan] = {}
    scored: list[_Scored] = []
    failures = []
    for row, predicted in zip(rows, predictions, strict=True):
        if row["floorplan"] not in plans:
            plans[row["floorplan"]] = load_floorplan(row["floorplan"], path)
        outcome, directions, confidences = _score(row, predicted, plans[row["floorplan"]])
        scored.append(outcome)
        if not outcome.confidence_exact:
            failures.append(
                {
                    "id": row["id"],
                    "text": row["text"],
                    "gold": {
                        "symbols": list(row["symbols"]),
                        "confidence": list(row["confidence"]),
                        "tau_h": row["tau_h"],
                    },
                    "predicted": {
                        "symbols": directions,
                        "confidence": confidences,
                        "tau_h": _float(predicted.tau_h),
                    },
                    "task_success": outcome.task_success,
                }
            )

    by_phenomenon = {}
    for tag in PHENOMENA:
        subset = [s for s, row in zip(scored, rows, strict=True) if tag in row["phenomena"]]
        if subset:
            by_phenomenon[tag] = _figures(subset)
    by_origin = {}
    for origin in ORIGINS:
        subset = [s for s, row in zip(scored, rows, strict=True) if row["origin"] == origin]
        if subset:
            by_origin[origin] = _figures(subset)
    return {**_figures(scored), "by_phenomenon": by_phenomenon, "by_origin": by_origin, "failures": failures}
