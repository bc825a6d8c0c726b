"""The human trust metric (spec sections 2-3): per-symbol confidence from the cue categories, tau_h, and the
gold labels the dataset stores (per-symbol confidences from gold cues, tau_h rounded to 4 decimals)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from .config import CUE_CATEGORY, TrustConfig

#: The cue types of the output and the dataset, in the order of ``CUE_CATEGORY``.
CUE_TYPES = tuple(CUE_CATEGORY)
#: Two confidences closer than this are equal (a product of affects computed in another order differs in the
#: last bits).
CONFIDENCE_TOLERANCE = 1e-6


def symbol_confidence(cue_types: Iterable[str], config: TrustConfig | None = None) -> float:
    """Confidence of one symbol: 1.0 times each affect *category* that applies, once.

    Repair and repetition share A_rep, so a symbol both repaired and repeated is multiplied once.
    """
    config = config or TrustConfig()
    confidence = 1.0
    for category in {CUE_CATEGORY[t] for t in cue_types}:
        confidence *= getattr(config, "a_" + category)
    return confidence


def tau_h(confidences: Sequence[float]) -> float | None:
    """The mean symbol confidence; None (not 0) when there are no symbols."""
    return sum(confidences) / len(confidences) if confidences else None


def expected_confidence(
    n_symbols: int, cues: Sequence[dict], config: TrustConfig | None = None
) -> list[float]:
    """Gold confidence per symbol from gold cues in the dataset's format (docs/dataset-format.md).

    Each cue category (hesitation; repair or repetition; uncertainty) that lists symbol i multiplies it once,
    by the affect of ``config`` (default: ``TrustConfig()``'s).
    """
    types: list[list[str]] = [[] for _ in range(n_symbols)]
    for cue in cues:
        for index in cue["symbols"]:
            types[index].append(cue["type"])
    return [symbol_confidence(kinds, config) for kinds in types]


def tau_h_of(confidence: Sequence[float]) -> float | None:
    """tau_h as the dataset stores it: the mean confidence rounded to 4 decimals, None without symbols."""
    mean = tau_h(confidence)
    return None if mean is None else round(mean, 4)
