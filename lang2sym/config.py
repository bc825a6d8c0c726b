"""The old path of :class:`lang2sym.trust.TrustConfig` and :data:`lang2sym.trust.CUE_CATEGORY`, kept so that
existing imports work."""

from lang2sym.trust import CUE_CATEGORY, TrustConfig

__all__ = ["CUE_CATEGORY", "TrustConfig"]
