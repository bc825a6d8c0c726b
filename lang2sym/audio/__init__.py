"""The audio front end: WAV/FLAC/OGG recordings -> Guidance with silent and filled pauses as hesitation cues.

>>> from lang2sym.audio import analyze_audio  # doctest: +SKIP
>>> g = analyze_audio("guidance.wav", transcript="go straight then take the second left")  # doctest: +SKIP
>>> g.audio.pauses  # doctest: +SKIP

Needs the ``audio`` extra (soundfile, soxr, pocketsphinx); each is imported only when it is used.
See docs/audio.md.
"""

from .analyze import analyze_audio, analyze_many
from .types import AudioError, AudioRequest

__all__ = ["AudioError", "AudioRequest", "analyze_audio", "analyze_many"]
