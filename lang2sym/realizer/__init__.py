"""Realizer: symbols + a cue plan -> natural route guidance with its exact gold labels.

``realize(["U", "U", "L"], CuePlan(hesitation=0.5))`` may say "Go straight and, um, take the second left" and
returns, by construction, the gold symbols, per-symbol confidences, tau_h, the cues with their character
spans and the symbols they affect (the cue format of ``docs/dataset-format.md``), phenomenon tags, landmark
spans and the fluent text (reparanda, editing terms and fillers removed). The labels follow the spec
(``shared/spec/symbols.md``): a filler hedges the next action phrase, a repair's replacement gets ``A_rep``,
a pre-positioned hedge covers the rest of its sentence unless "but" or a booster ends it, a post-positioned
hedge covers the one phrase before it. Every choice comes from the ``rng``, so a seed fixes the output.

The text is made in three steps: group the symbols into action phrases (:mod:`.phrases`: "take the second
left" is one phrase with the symbols U L), plan the clauses that say them, with their connectives and cues
(:mod:`.plan`), then render the words (:mod:`.render`, with :mod:`.surface` forms, :mod:`.cues` and
:mod:`.remarks`) into a builder that records every span (:mod:`.builder`). The gold confidences are computed
from what was rendered (cue positions, sentence ends, scope enders: :mod:`.gold`), so the labels cannot drift
from the text. The words are data (:mod:`.lexicon`). :mod:`.templates` makes the dataset's template entries.
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from typing import Any

from lang2sym.config import TrustConfig
from lang2sym.datasets.schema import PHENOMENA
from lang2sym.floorplan import SYMBOLS

from .gold import Realization
from .plan import CuePlan
from .render import Renderer

__all__ = ["PHENOMENA", "VOICES", "CuePlan", "Realization", "realize"]

VOICES = ("plain", "terse", "chatty", "confident", "lost", "non_native", "asr")
_NO_CUES = CuePlan()


def _allowed_voice(voice: str) -> str:
    if voice not in VOICES:
        raise ValueError(f"voice {voice!r} is not one of {', '.join(VOICES)}")
    return voice


def _trust_config(config: Any) -> TrustConfig:
    """A TrustConfig from ``config``: None, a TrustConfig, a mapping or an object with a_hes/a_rep/a_unc."""
    if config is None or isinstance(config, TrustConfig):
        return config or TrustConfig()
    names = ("a_hes", "a_rep", "a_unc")
    if isinstance(config, Mapping):
        return TrustConfig(**{n: config[n] for n in names if n in config})
    return TrustConfig(**{n: getattr(config, n) for n in names if hasattr(config, n)})


def realize(
    symbols: Sequence[str],
    plan: CuePlan = _NO_CUES,
    rng: random.Random | int | None = None,
    config: Any = None,
    places: Mapping[int, Sequence[str]] | None = None,
    *,
    voice: str = "plain",
) -> Realization:
    """Turn ``symbols`` into guidance text with its gold labels.

    ``plan`` sets how often each cue is used; ``rng`` (a ``random.Random`` or a seed) makes the output
    reproducible; ``config`` is anything with ``a_hes``, ``a_rep``, ``a_unc`` (attributes or mapping keys;
    missing ones are ``TrustConfig()``'s); ``places`` maps a symbol index to the names of the places at the
    node that symbol brings the robot to (the last symbol's places are named as the destination; key ``-1``
    names the place for guidance without symbols). They only add landmark remarks, never symbols. ``voice``
    is one of :data:`VOICES` and shapes the wording ("terse" is short, "asr" lowercase without punctuation).
    Pass ``"U*"`` for a straight run that reaches the end of the corridor ("go to the end of the hall").
    """
    symbols = list(symbols)
    for index, symbol in enumerate(symbols):
        if symbol not in SYMBOLS:
            raise ValueError(f"symbols[{index}] is {symbol!r}, not one of {', '.join(SYMBOLS)}")
    if not isinstance(plan, CuePlan):
        raise TypeError(f"plan must be a CuePlan, got {type(plan).__name__}")
    if not isinstance(rng, random.Random):
        rng = random.Random(rng)
    config = _trust_config(config)
    text = Renderer(symbols, plan, rng, places or {}, _allowed_voice(voice)).render()
    return text.realization(symbols, config)
