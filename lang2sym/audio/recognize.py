"""Recognition without a transcript: pocketsphinx with the route-guidance language model."""

from __future__ import annotations

import numpy as np

from . import sphinx
from .align import Heard


@sphinx.per_thread
def recognizer():
    """The decoder with the domain LM and its dictionary (built and cached on first use; see
    :mod:`.domain_lm`). Its search settings are pocketsphinx's defaults: none of language weight, insertion
    penalty, beams or filler/silence probabilities did better on the dev set (docs/audio.md)."""
    from pocketsphinx import Decoder

    from .domain_lm import dictionary_for, model_path

    model = model_path()
    return Decoder(lm=str(model), dict=str(dictionary_for(model)), dither=True, seed=1, loglevel="FATAL")


def recognize(samples: np.ndarray) -> list[Heard]:
    """The words (fillers included) recognised in ``samples`` at 16 kHz, each its own token."""
    words = sphinx.decode(recognizer(), samples) or []
    return [Heard(w.word, w.start, w.end, k) for k, w in enumerate(words)]
