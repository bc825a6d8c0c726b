"""Symbolize a text column of a pandas DataFrame, on one machine or on a dask cluster.

:func:`symbolize_frame` is a plain function of one pandas frame, so it runs unchanged as
``ddf.map_partitions(symbolize_frame, ..., meta=symbolize_meta(ddf))``. On a worker it builds its
:class:`~lang2sym.pipeline.api.Symbolizer` once per process (and thread), from ``config`` and ``rules``, which
are small to send with each task; a Symbolizer object itself is never shipped. See docs/scaling.md.
"""

from __future__ import annotations

import math
import os
import threading
from typing import TYPE_CHECKING, Any

import pandas as pd

from .pipeline.api import Symbolizer
from .trust import TrustConfig

if TYPE_CHECKING:  # pragma: no cover
    from .guidance import Guidance

#: The added columns (each takes ``prefix``): the symbols, their confidences, tau_h (NaN without symbols),
#: the number of symbols, the cues as the CLI record gives them, and the reason a row was not symbolized.
OUTPUT_COLUMNS = ("symbols", "confidence", "tau_h", "n_symbols", "cues", "error")
_DTYPES = {"tau_h": "float64", "n_symbols": "int64"}  # the others hold lists, dicts or None: object

_cache = threading.local()  # per thread: the engine keeps per-call state, so threads must not share one
_CACHE_SIZE = 4


def symbolize_frame(
    df: pd.DataFrame,
    text: str = "text",
    symbolizer: Symbolizer | None = None,
    *,
    config: TrustConfig | None = None,
    rules: str | os.PathLike | None = None,
    prefix: str = "",
    batch_size: int = 256,
) -> pd.DataFrame:
    """A copy of ``df`` with the columns of :data:`OUTPUT_COLUMNS` added (named ``prefix + name``).

    ``text`` names the column of guidance. The values are those of the CLI's JSON record
    (:meth:`~lang2sym.guidance.Guidance.to_dict`): ``symbols`` a list of str, ``confidence`` a list of float,
    ``tau_h`` a float (NaN when there are no symbols: pandas' null, never 0), ``n_symbols`` an int, ``cues``
    a list of dicts (as in the dataset's ``cues`` column). A row whose text is missing or not a string gets
    the reason in ``error`` (None otherwise), empty lists, tau_h NaN and
    n_symbols 0; the other rows go on. The input frame is not changed; its index and columns are kept.

    ``symbolizer`` is used as given (one process). Otherwise a Symbolizer is built from ``config`` and
    ``rules`` (a rule file or directory path; default: the shipped rules) once per process and thread and
    reused: the way to run on dask workers. An added column that already exists is a ValueError (pass
    ``prefix``, e.g. ``"pred_"``, to keep both, as for the dataset's gold ``symbols``).
    """
    names = _output_names(df, text, prefix)
    if symbolizer is not None and (config is not None or rules is not None):
        raise ValueError("symbolize_frame: give either symbolizer or config/rules, not both")
    values = df[text].tolist()
    problems = [_problem(v) for v in values]
    good = [v for v, p in zip(values, problems, strict=True) if p is None]
    results: list[Guidance | str] = []
    if good:
        results = _symbolize(symbolizer or cached_symbolizer(config, rules), good, batch_size)
    records = iter(results)
    columns: dict[str, list[Any]] = {name: [] for name in OUTPUT_COLUMNS}
    for problem in problems:
        result = problem if problem is not None else next(records)
        _append(columns, result)
    out = df.copy()
    for name in OUTPUT_COLUMNS:
        out[names[name]] = pd.Series(columns[name], index=df.index, dtype=_DTYPES.get(name, object))
    return out


def symbolize_meta(df: Any, text: str = "text", prefix: str = "") -> pd.DataFrame:
    """The empty frame that :func:`symbolize_frame` returns for ``df``'s columns: dask's ``meta``.

    ``df`` is a pandas frame or a dask DataFrame (its ``_meta``, the empty pandas frame dask keeps).
    """
    meta = getattr(df, "_meta", df)
    return symbolize_frame(meta.iloc[:0], text, prefix=prefix)


def cached_symbolizer(
    config: TrustConfig | None = None, rules: str | os.PathLike | None = None
) -> Symbolizer:
    """The Symbolizer for ``config`` and ``rules`` of this process and thread, built on first use."""
    if rules is not None and not isinstance(rules, str | os.PathLike):
        raise TypeError(
            f"symbolize_frame: rules must be a path, got {type(rules).__name__} (a RuleSet is not sent to "
            "workers; for one process pass symbolizer=Symbolizer(rules=...))"
        )
    key = (config or TrustConfig(), None if rules is None else os.fspath(rules))
    built: dict = getattr(_cache, "symbolizers", None) or {}
    _cache.symbolizers = built
    if key not in built:
        if len(built) >= _CACHE_SIZE:
            built.pop(next(iter(built)))
        built[key] = Symbolizer(*key)
    return built[key]


def _output_names(df: pd.DataFrame, text: str, prefix: str) -> dict[str, str]:
    found = list(df.columns).count(text)
    if found != 1:
        columns = ", ".join(map(str, df.columns)) or "none"
        what = "no column" if found == 0 else f"{found} columns named"
        raise ValueError(f"symbolize_frame: {what} {text!r} (columns: {columns}); pass text=COLUMN")
    names = {name: prefix + name for name in OUTPUT_COLUMNS}
    clashes = [n for n in names.values() if n in df.columns]
    if clashes:
        raise ValueError(
            f"symbolize_frame: the frame already has column(s) {', '.join(clashes)}; pass prefix= "
            f"(e.g. prefix='pred_') to add {', '.join('pred_' + n for n in OUTPUT_COLUMNS)} instead"
        )
    return names


def _problem(value: object) -> str | None:
    """Why a cell cannot be symbolized, or None."""
    if isinstance(value, str):
        return None  # a long text is read in parts (lang2sym.pipeline.text_input), not refused
    if value is None or value is pd.NA or (isinstance(value, float) and math.isnan(value)):
        return "text is missing"
    return f"text must be a string, got {type(value).__name__}"


def _symbolize(symbolizer: Symbolizer, texts: list[str], batch_size: int) -> list[Guidance | str]:
    """Guidance per text; should the engine refuse a text we let through, that row alone gets its message."""
    try:
        return list(symbolizer.pipe(texts, batch_size=batch_size))
    except (TypeError, ValueError):
        pass
    results: list[Guidance | str] = []
    for t in texts:
        try:
            results.append(symbolizer(t))
        except (TypeError, ValueError) as exc:
            results.append(str(exc))
    return results


def _append(columns: dict[str, list[Any]], result: Guidance | str) -> None:
    if isinstance(result, str):
        row: dict[str, Any] = {"symbols": [], "confidence": [], "tau_h": math.nan, "cues": []}
        row["error"] = result
    else:
        record = result.to_dict()
        tau = record["tau_h"]
        row = {
            "symbols": record["symbols"],
            "confidence": record["confidence"],
            "tau_h": math.nan if tau is None else tau,
            "cues": record["cues"],
            "error": None,
        }
    row["n_symbols"] = len(row["symbols"])
    for name in OUTPUT_COLUMNS:
        columns[name].append(row[name])
