"""Intervals and trust metrics for TrustNav evaluations.

- :func:`wilson`: the 95% Wilson score interval of a success rate (one run, independent episodes).
- :func:`bootstrap_mean`: the 95% percentile interval of a mean over training seeds x episodes, resampling
  both (a crossed two-way bootstrap: every seed meets the same episodes, so seeds and episodes are drawn
  independently); with one seed it is the ordinary bootstrap over episodes.
- :func:`bootstrap_difference`: the same for a paired difference a - b on the same episodes.
- :func:`trust_metrics`: how the robot's follow decisions and tau_r relate to the heard tau_h and to whether
  the guidance was right, over every gateway decision with guidance (``info["decision"]``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

Z95 = 1.959963984540054
BOOTSTRAP_DRAWS = 2000
#: Heard tau_h below this is "low" (the issue's follow_rate_low_tau_h).
LOW_TAU_H = 0.3


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of ``successes`` out of ``n``."""
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def _crossed_means(values: np.ndarray, draws: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    n_seeds, n_episodes = values.shape
    out = np.empty(draws)
    for k in range(draws):
        rows = rng.integers(n_seeds, size=n_seeds) if n_seeds > 1 else np.zeros(1, dtype=int)
        cols = rng.integers(n_episodes, size=n_episodes)
        out[k] = values[rows][:, cols].mean()
    return out


def bootstrap_mean(
    values: Sequence[Sequence[float]], draws: int = BOOTSTRAP_DRAWS, seed: int = 0
) -> tuple[float, float]:
    """95% interval of the mean of ``values[seed][episode]`` (every row the same episodes)."""
    array = np.asarray(values, dtype=float)
    if array.ndim != 2 or array.size == 0:
        raise ValueError("values must be a non-empty seeds x episodes table")
    means = _crossed_means(array, draws, seed)
    return float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def bootstrap_difference(
    a: Sequence[Sequence[float]], b: Sequence[Sequence[float]], draws: int = BOOTSTRAP_DRAWS, seed: int = 0
) -> tuple[float, float, float]:
    """(mean, low, high) of a - b, paired by episode. ``a`` and ``b`` are seeds x episodes tables with the
    same episodes; a one-row ``b`` (a baseline with no training seed) is compared with every row of ``a``."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if y.shape[0] == 1:
        y = np.repeat(y, x.shape[0], axis=0)
    if x.shape != y.shape:
        raise ValueError(f"a and b must have the same seeds x episodes shape, got {x.shape} and {y.shape}")
    means = _crossed_means(x - y, draws, seed)
    return float((x - y).mean()), float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def roc_auc(scores: Sequence[float], labels: Sequence[bool]) -> float | None:
    """Area under the ROC curve of ``scores`` for ``labels`` (ties count a half); None without both
    classes."""
    s, y = np.asarray(scores, dtype=float), np.asarray(labels, dtype=bool)
    n_pos, n_neg = int(y.sum()), int((~y).sum())
    if not n_pos or not n_neg:
        return None
    order = np.argsort(s, kind="mergesort")
    ranks = np.empty(len(s))
    sorted_s = s[order]
    i = 0
    while i < len(s):  # average ranks over ties
        j = i
        while j + 1 < len(s) and sorted_s[j + 1] == sorted_s[i]:
            j += 1
        ranks[order[i : j + 1]] = (i + j) / 2 + 1
        i = j + 1
    return float((ranks[y].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def _rate(flags: list[bool]) -> float | None:
    return sum(flags) / len(flags) if flags else None


def trust_metrics(decisions: list[dict[str, Any]]) -> dict[str, Any]:
    """Follow rates for right, wrong and low-tau_h guidance; the ROC AUC for "S[t] is right" of the follow
    decision, of the heard tau_h itself and (learned policies) of the policy's probability of following;
    the Pearson correlation of tau_r with tau_h (None where undefined); how many decisions, and the share
    of them where S[t] was right."""
    followed = [d["followed"] for d in decisions]
    right = [d["right"] for d in decisions]
    tau_h = [d["tau_h"] for d in decisions]
    tau_r = [d["tau_r"] for d in decisions]
    graded = [d["p_follow"] for d in decisions if "p_follow" in d]
    corr = None
    if len(decisions) > 1 and np.std(tau_r) > 0 and np.std(tau_h) > 0:
        corr = float(np.corrcoef(tau_r, tau_h)[0, 1])
    return {
        "follow_rate_right": _rate([f for f, r in zip(followed, right, strict=True) if r]),
        "follow_rate_wrong": _rate([f for f, r in zip(followed, right, strict=True) if not r]),
        "follow_rate_low_tau_h": _rate([f for f, t in zip(followed, tau_h, strict=True) if t < LOW_TAU_H]),
        "auc_follow_right": roc_auc([float(f) for f in followed], right),
        "auc_tau_h_right": roc_auc(tau_h, right),
        # a learned policy's probability of executing S[t], as a graded follow decision
        "auc_p_follow_right": roc_auc(graded, right) if len(graded) == len(decisions) else None,
        "corr_tau_r_tau_h": corr,
        "decisions": len(decisions),
        "right_share": _rate(right),
    }
