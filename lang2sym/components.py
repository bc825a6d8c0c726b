"""spaCy factories of the lang2sym pipeline components; importing this module registers them.

Each works on ``spacy.blank("en")`` and inside any pipeline, with the same results: sentence-scoped rules use
the Doc's sentences, or, on a Doc without any, those of spaCy's default sentencizer (``docview``).
Results go on ``Doc._``: ``l2s_hesitations``, ``l2s_repairs``, ``l2s_hedges``, ``l2s_guidance``.
Every component takes ``rules``: a JSONL file or directory of rules (default: the shipped ones), and
supports ``to_disk``/``from_disk`` of those rules.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from pathlib import Path

from spacy.language import Language

from .config import TrustConfig
from .disfluency.base import register_extensions
from .disfluency.hesitation import HesitationDetector
from .disfluency.repair import RepairDetector
from .disfluency.uncertainty import UncertaintyDetector
from .lexicon import Lexicon
from .rules import RuleSet
from .symbolizer.component import SymbolizerComponent
from .tokenizer import create_tokenizer  # noqa: F401  (registers lang2sym.Tokenizer.v1)

register_extensions()
_RULES_FILE = "rules.jsonl"


def _phrase_tokenizer(nlp: Language):
    """Split rule phrases the way the pipeline's tokenizer would, faster: an alphabetic word that is not a
    tokenizer special case ("gonna") is always one token, so only the other words go through the tokenizer.
    Compiling the rules is part of every cold start (``lang2sym symbolize "go left"``)."""
    special = set(getattr(nlp.tokenizer, "rules", None) or ())

    def tokenize(text: str) -> list[str]:
        out: list[str] = []
        for chunk in text.split():
            if chunk.isalpha() and chunk not in special and chunk.lower() not in special:
                out.append(chunk)
            else:
                out.extend(t.text for t in nlp.tokenizer(chunk))
        return out

    return tokenize


class _RuleComponent(ABC):
    """Shared by all components: the rules, compiled with the pipeline's tokenizer, and their I/O."""

    def __init__(self, nlp: Language, rules: str | None, config: TrustConfig):
        self._tokenize = _phrase_tokenizer(nlp)
        self.config = config
        # The four components of one pipeline read the same rules: load and compile them once per pipeline.
        cache = nlp.__dict__.setdefault("_lang2sym_rules", {})
        if rules not in cache:
            ruleset = RuleSet.from_disk(rules) if rules else RuleSet.default()
            cache[rules] = (ruleset, Lexicon(ruleset, self._tokenize))
        self.use_rules(*cache[rules])

    def use_rules(self, rules: RuleSet, lexicon: Lexicon | None = None) -> None:
        """Replace the rules (e.g. after ``add``/``remove`` on a RuleSet)."""
        self.rules = rules
        self.lexicon = lexicon or Lexicon(rules, self._tokenize)
        self._build()

    @abstractmethod
    def _build(self) -> None:
        """Build ``self.worker`` from ``self.lexicon``."""

    def __call__(self, doc):
        return self.worker(doc)

    def to_disk(self, path, exclude=()) -> None:
        path = Path(path)
        path.mkdir(parents=True, exist_ok=True)
        self.rules.to_disk(path / _RULES_FILE)

    def from_disk(self, path, exclude=()):
        self.use_rules(RuleSet.from_disk(Path(path) / _RULES_FILE))
        return self


class HesitationComponent(_RuleComponent):
    def _build(self) -> None:
        self.worker = HesitationDetector(self.lexicon, self.config)


class RepairComponent(_RuleComponent):
    def _build(self) -> None:
        self.worker = RepairDetector(self.lexicon)


class UncertaintyComponent(_RuleComponent):
    def _build(self) -> None:
        self.worker = UncertaintyDetector(self.lexicon)


class SymbolizerPipe(_RuleComponent):
    def _build(self) -> None:
        self.worker = SymbolizerComponent(self.lexicon, self.config)


_TRUST_DEFAULTS = TrustConfig()


@Language.factory(
    "lang2sym_hesitation", default_config={"rules": None, "min_pause_s": _TRUST_DEFAULTS.min_pause_s}
)
def make_hesitation(nlp: Language, name: str, rules: str | None, min_pause_s: float) -> HesitationComponent:
    """Fillers (uh, um, er...) and transcribed pauses of at least ``min_pause_s`` seconds."""
    return HesitationComponent(nlp, rules, TrustConfig(min_pause_s=min_pause_s))


@Language.factory("lang2sym_repair", default_config={"rules": None})
def make_repair(nlp: Language, name: str, rules: str | None) -> RepairComponent:
    """Speech repairs with editing terms, repetitions and cut-off words. Run after lang2sym_hesitation."""
    return RepairComponent(nlp, rules, _TRUST_DEFAULTS)


@Language.factory("lang2sym_uncertainty", default_config={"rules": None})
def make_uncertainty(nlp: Language, name: str, rules: str | None) -> UncertaintyComponent:
    """Hedges, boosters and scope ends. Run after lang2sym_hesitation."""
    return UncertaintyComponent(nlp, rules, _TRUST_DEFAULTS)


@Language.factory(
    "lang2sym_symbolizer",
    default_config={"rules": None, "a_hes": 0.5, "a_rep": 0.75, "a_unc": 0.5},
)
def make_symbolizer(
    nlp: Language, name: str, rules: str | None, a_hes: float, a_rep: float, a_unc: float
) -> SymbolizerPipe:
    """Symbols, per-symbol confidence and tau_h in ``doc._.l2s_guidance``. Run after the detectors."""
    return SymbolizerPipe(nlp, rules, TrustConfig(a_hes=a_hes, a_rep=a_rep, a_unc=a_unc))


PIPE_NAMES = ("lang2sym_hesitation", "lang2sym_repair", "lang2sym_uncertainty", "lang2sym_symbolizer")
