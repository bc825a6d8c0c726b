"""Trust (spec sections 2-3): the affect values and the pause threshold (:class:`TrustConfig`), the cue
categories, the per-symbol confidence product, tau_h, and the gold labels the dataset stores (per-symbol
confidences from gold cues, tau_h rounded to 4 decimals). The affect defaults live here only."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass

#: Cue types as they appear in output, and the affect category each one multiplies by.
CUE_CATEGORY = {"hesitation": "hes", "repair": "rep", "repetition": "rep", "uncertainty": "unc"}
#: The cue types of the output and the dataset, in the order of ``CUE_CATEGORY``.
CUE_TYPES = tuple(CUE_CATEGORY)
#: Two confidences closer than this are equal (a product of affects computed in another order differs in the
#: last bits).
CONFIDENCE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class TrustConfig:
    """Affect values (spec section 2) and the minimum silent pause that counts as hesitation.

    Each value must lie in (0, 1]: a cue can only lower confidence, and never to zero.
    """

    a_hes: float = 0.5
    a_rep: float = 0.75
    a_unc: float = 0.5
    min_pause_s: float = 0.5

    def __post_init__(self) -> None:
        for name in ("a_hes", "a_rep", "a_unc"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float) or not 0 < value <= 1:
                raise ValueError(f"TrustConfig.{name} must be a number in (0, 1], got {value!r}")
        if (
            isinstance(self.min_pause_s, bool)
            or not isinstance(self.min_pause_s, int | float)
            or not 0 <= self.min_pause_s < math.inf  # NaN too: every comparison with it is false
        ):
            problem = f"must be a finite number >= 0, got {self.min_pause_s!r}"
            raise ValueError(f"TrustConfig.min_pause_s {problem}")

    def affect(self, cue_type: str) -> float:
        """The multiplier of one cue type (repair and repetition share A_rep)."""
        try:
            return getattr(self, "a_" + CUE_CATEGORY[cue_type])
        except KeyError:
            raise ValueError(f"unknown cue type {cue_type!r}; known: {', '.join(CUE_CATEGORY)}") from None

    def to_dict(self) -> dict[str, float]:
        """The four values by field name (what the spaCy config section ``lang2sym.TrustConfig.v1`` takes)."""
        return asdict(self)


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
