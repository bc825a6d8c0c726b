"""Gold labels: the records kept while the text is written (cues, landmarks, tags, where each phrase and
pre-positioned hedge stands), and the labels computed from them once the text is done."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from lang2sym.datasets.schema import PHENOMENA
from lang2sym.trust import TrustConfig, expected_confidence, tau_h_of

from .builder import TextBuilder


@dataclass(frozen=True)
class Realization:
    """Guidance text and its gold labels, in the fields of a dataset entry (docs/dataset-format.md)."""

    text: str
    symbols: list[str]
    confidence: list[float]
    tau_h: float | None
    cues: list[dict]
    phenomena: list[str]
    fluent_text: str
    landmarks: list[dict] = field(default_factory=list)


class LabelledText:
    """The text being written (its builder ``b``) and every record its gold labels are computed from."""

    def __init__(self, builder: TextBuilder):
        self.b = builder
        self.cues: list[dict] = []
        self.landmarks: list[dict] = []
        self.tags: set[str] = set()
        self.phrase_starts: list[tuple[int, int, list[int]]] = []  # (text position, sentence, symbol indices)
        self.pre_hedges: list[tuple[int, int, int]] = []  # (cue index, position, sentence)
        self.scope_enders: list[tuple[int, int]] = []  # (position, sentence) of "but" and boosters

    def cue(self, kind: str, start: int, end: int, symbols: Sequence[int], **spans: Sequence[int]) -> None:
        """Record a gold cue over ``text[start:end]`` (dataset cue format) affecting ``symbols``."""
        cue = {
            "type": kind,
            "start": start,
            "end": end,
            "text": self.b.text[start:end],
            "symbols": list(symbols),
        }
        cue.update({key: list(span) for key, span in spans.items()})
        self.cues.append(cue)

    def landmark(self, words: str) -> None:
        """Write a place name and record it as a landmark span."""
        start, end = self.b.word(words)
        self.landmarks.append({"text": self.b.text[start:end], "start": start, "end": end})
        self.tags.add("landmark")

    def realization(self, symbols: Sequence[str], config: TrustConfig) -> Realization:
        """The text and its gold labels; the confidences follow from the cues under ``config``."""
        # A pre-positioned hedge covers the phrases after it in its sentence, up to a "but" or a booster.
        for cue_index, pos, sentence in self.pre_hedges:
            stop = min(
                (e for e, s in self.scope_enders if s == sentence and e > pos), default=len(self.b.text) + 1
            )
            covered = [
                i for at, s, idx in self.phrase_starts if s == sentence and pos < at < stop for i in idx
            ]
            self.cues[cue_index]["symbols"] = sorted(covered)
        confidence = expected_confidence(len(symbols), self.cues, config)
        cues = sorted(self.cues, key=lambda c: (c["start"], c["end"]))
        return Realization(
            text=self.b.text,
            symbols=list(symbols),
            confidence=confidence,
            tau_h=tau_h_of(confidence),
            cues=cues,
            phenomena=[t for t in PHENOMENA if t in self.tags],
            fluent_text=self.b.fluent,
            landmarks=sorted(self.landmarks, key=lambda lm: lm["start"]),
        )
