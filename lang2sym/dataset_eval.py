"""The old path of :mod:`lang2sym.evaluation.lang2sym_dataset`, kept so that existing imports work."""

from lang2sym.evaluation.lang2sym_dataset import evaluate
from lang2sym.trust import CONFIDENCE_TOLERANCE

__all__ = ["CONFIDENCE_TOLERANCE", "evaluate"]
