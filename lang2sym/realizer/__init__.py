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

from .gold import Realization
from .plan import CuePlan
from .render import VOICES, realize

__all__ = ["VOICES", "CuePlan", "Realization", "realize"]
