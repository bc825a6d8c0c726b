"""spaCy factories of the lang2sym pipeline components; importing this module registers them (an installed
lang2sym also declares them as ``spacy_factories`` entry points, so ``spacy.load`` finds them by itself).

Each works on ``spacy.blank("en")`` and inside any pipeline, with the same results: sentence-scoped rules use
the Doc's sentences, or, on a Doc without any, those of spaCy's default sentencizer
(:mod:`lang2sym.pipeline.features`).
What they read and write on the Doc is declared in :mod:`lang2sym.pipeline.extensions`. The rules are each
component's own data: the shipped ones unless ``initialize(rules=...)``, ``add_rules``, ``remove_rule`` or
``use_rules`` say otherwise (a change on one lang2sym component is made on all of the pipeline's), saved by
each in ``<component>/rules.jsonl`` and loaded back by each, so that ``exclude`` may leave out any of them;
the same rules are compiled once (:mod:`lang2sym.rules.compiled`). The affect values travel through the
config whole, as ``trust = {"@misc": "lang2sym.TrustConfig.v1", ...}``.

No ``from __future__ import annotations`` here: spaCy 3.7 reads the factories' annotations as objects.
"""

from collections.abc import Iterable

from spacy import util
from spacy.language import Language
from spacy.scorer import Scorer
from spacy.util import registry

from ..disfluency.hesitation import HesitationDetector
from ..disfluency.repair import RepairDetector
from ..disfluency.uncertainty import UncertaintyDetector
from ..rules.compiled import compiled, rules_from_bytes, rules_to_bytes, shipped_rules
from ..rules.lexicon import Lexicon
from ..rules.ruleset import Rule, RuleSet
from ..symbolizer.component import GuidanceBuilder
from ..trust import TrustConfig
from . import extensions
from .tokenizer import create_tokenizer  # noqa: F401  (registers lang2sym.Tokenizer.v1)

extensions.register()
PIPE_NAMES = ("lang2sym_hesitation", "lang2sym_repair", "lang2sym_uncertainty", "lang2sym_symbolizer")


@registry.misc("lang2sym.TrustConfig.v1")
def make_trust_config(
    a_hes: float = TrustConfig.a_hes,
    a_rep: float = TrustConfig.a_rep,
    a_unc: float = TrustConfig.a_unc,
    min_pause_s: float = TrustConfig.min_pause_s,
) -> TrustConfig:
    """A :class:`TrustConfig` from the config:
    ``trust = {"@misc": "lang2sym.TrustConfig.v1", "a_hes": 0.5}``."""
    return TrustConfig(a_hes=a_hes, a_rep=a_rep, a_unc=a_unc, min_pause_s=min_pause_s)


def trust_config(config: TrustConfig) -> dict:
    """The config section that makes ``config`` (for ``nlp.add_pipe(..., config={"trust": ...})``)."""
    return {"@misc": "lang2sym.TrustConfig.v1", **config.to_dict()}


_DEFAULT_TRUST = {"trust": {"@misc": "lang2sym.TrustConfig.v1"}}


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


class RuleComponent:
    """What all lang2sym components share: their rules (this component's own data), the rules' I/O, and a
    worker (the detector or the guidance builder) made from the compiled rules, again whenever they change.
    The worker keeps no state of a Doc."""

    def __init__(self, nlp: Language, name: str, config: TrustConfig):
        self.nlp, self.name, self.config = nlp, name, config
        self._tokenize = _phrase_tokenizer(nlp)
        self._rules: RuleSet | None = None  # None: the shipped rules, read on first use
        self._lexicon: Lexicon | None = None
        self.worker = None

    def _make_worker(self, lexicon: Lexicon):
        raise NotImplementedError

    def __call__(self, doc):
        return self._current_worker()(doc)

    def _current_worker(self):
        """The worker for the current rules (made on the first Doc after they changed)."""
        worker = self.worker
        if worker is None:
            worker = self.worker = self._make_worker(self.lexicon)
        return worker

    @property
    def rules(self) -> RuleSet:
        """This component's rules. Change them with ``add_rules``, ``remove_rule`` or ``use_rules``: a rule
        set changed in place is not compiled again."""
        if self._rules is None:
            self._rules = shipped_rules()
        return self._rules

    @property
    def lexicon(self) -> Lexicon:
        """The compiled rules (shared with every component whose rules are the same)."""
        lexicon = self._lexicon
        if lexicon is None:
            lexicon = self._lexicon = compiled(self.rules, self.nlp.tokenizer, self._tokenize)
        return lexicon

    def _set_rules(self, rules: RuleSet) -> None:
        """Use ``rules`` in this component from the next Doc on."""
        self._rules, self._lexicon, self.worker = rules, None, None

    # -- the rules --------------------------------------------------------------------------------------
    # The lang2sym components of a pipeline read one rule set (the symbolizer looks up the scope of the cues
    # the detectors found by their rule ids), so a change made on any of them is made on all of them. Each
    # still saves and loads its own copy, so that any of them can be left out of a save or a load.
    def _pipeline_components(self) -> list["RuleComponent"]:
        found = [proc for _, proc in self.nlp.pipeline if isinstance(proc, RuleComponent)]
        return found if self in found else [*found, self]

    def initialize(self, get_examples=None, *, nlp: Language | None = None, rules=None) -> None:
        """``nlp.initialize()``: ``rules`` (rule dicts, :class:`Rule` s or a :class:`RuleSet`) replace the
        pipeline's rules; without them the rules stay as they are."""
        if rules is not None:
            self.use_rules(rules if isinstance(rules, RuleSet) else RuleSet(_rules(rules)))

    def use_rules(self, rules: RuleSet) -> None:
        """Replace the rules of the pipeline's lang2sym components."""
        for component in self._pipeline_components():
            component._set_rules(rules)

    def add_rules(self, rules: Iterable[Rule | dict]) -> None:
        """Add rules to the pipeline's rules (their ids must be new)."""
        updated = RuleSet(self.rules)
        for rule in _rules(rules):
            updated.add(rule)
        self.use_rules(updated)

    def remove_rule(self, rule_id: str) -> Rule:
        """Remove a rule from the pipeline's rules and return it."""
        updated = RuleSet(self.rules)
        removed = updated.remove(rule_id)
        self.use_rules(updated)
        return removed

    # -- serialisation: the rules as this component's data, as spaCy's rulers keep their patterns -----------
    def to_disk(self, path, *, exclude=()) -> None:
        """``path/rules.jsonl`` (unless ``exclude`` names ``"rules"``)."""
        serializers = {"rules": lambda p: self.rules.to_disk(p.with_suffix(".jsonl"))}
        util.to_disk(path, serializers, exclude)

    def from_disk(self, path, *, exclude=()):
        """The rules of ``path/rules.jsonl`` (unless ``exclude`` names ``"rules"``), for this component."""
        readers = {"rules": lambda p: self._set_rules(RuleSet.from_disk(p.with_suffix(".jsonl")))}
        util.from_disk(path, readers, exclude)
        return self

    def to_bytes(self, *, exclude=()) -> bytes:
        return util.to_bytes({"rules": lambda: rules_to_bytes(self.rules)}, exclude)

    def from_bytes(self, data: bytes, *, exclude=()):
        where = f"<{self.name} bytes>"
        util.from_bytes(data, {"rules": lambda b: self._set_rules(rules_from_bytes(b, where))}, exclude)
        return self


def _rules(rules: Iterable[Rule | dict]) -> list[Rule]:
    return [r if isinstance(r, Rule) else Rule.from_dict(r, "<rule dict>") for r in rules]


class HesitationComponent(RuleComponent):
    """lang2sym_hesitation: fillers and transcribed pauses -> ``doc._.l2s_hesitations`` (and markup)."""

    def _make_worker(self, lexicon):
        return HesitationDetector(lexicon, self.config)


class RepairComponent(RuleComponent):
    """lang2sym_repair: repairs and repetitions -> ``doc._.l2s_repairs``."""

    def _make_worker(self, lexicon):
        return RepairDetector(lexicon)


class UncertaintyComponent(RuleComponent):
    """lang2sym_uncertainty: hedges, boosters, scope ends, discourse markers -> ``doc._.l2s_scope_cues``."""

    def _make_worker(self, lexicon):
        return UncertaintyDetector(lexicon)


class SymbolizerComponent(RuleComponent):
    """lang2sym_symbolizer: ``doc._.l2s_guidance``, and the cues and phrases as ``doc.spans``."""

    def __init__(self, nlp: Language, name: str, config: TrustConfig, cues_key, phrases_key):
        super().__init__(nlp, name, config)
        self.cues_key, self.phrases_key = cues_key, phrases_key

    def _make_worker(self, lexicon):
        return GuidanceBuilder(lexicon, self.config, self.cues_key, self.phrases_key)

    def __call__(self, doc, spans: bool = True):
        """``spans=False`` (per call: ``nlp.pipe(texts, component_cfg={name: {"spans": False}})``) leaves the
        span groups out, for a caller that only reads the Guidance, as :class:`lang2sym.Symbolizer` does."""
        return self._current_worker()(doc, spans)

    def score(self, examples, **kwargs) -> dict:
        """Precision, recall and F1 of the cue and phrase spans against ``example.reference.spans``
        (``spans_lang2sym_cues_f`` ...), labelled, overlaps allowed."""
        scores: dict = {}
        for key in filter(None, (self.cues_key, self.phrases_key)):
            scores.update(
                Scorer.score_spans(
                    examples,
                    f"spans_{key}",
                    getter=lambda doc, attr, key=key: doc.spans.get(key, []),
                    has_annotation=lambda doc, key=key: key in doc.spans,
                    labeled=True,
                    allow_overlap=True,
                    **kwargs,
                )
            )
        return scores


@Language.factory("lang2sym_hesitation", default_config=_DEFAULT_TRUST)
def make_hesitation(nlp: Language, name: str, trust: TrustConfig) -> HesitationComponent:
    """Fillers (uh, um, er...) and transcribed pauses of at least ``trust.min_pause_s`` seconds."""
    return HesitationComponent(nlp, name, trust)


@Language.factory("lang2sym_repair")
def make_repair(nlp: Language, name: str) -> RepairComponent:
    """Speech repairs with editing terms, repetitions and cut-off words. Run after lang2sym_hesitation."""
    return RepairComponent(nlp, name, TrustConfig())


@Language.factory("lang2sym_uncertainty")
def make_uncertainty(nlp: Language, name: str) -> UncertaintyComponent:
    """Hedges, boosters and scope ends. Run after lang2sym_hesitation."""
    return UncertaintyComponent(nlp, name, TrustConfig())


@Language.factory(
    "lang2sym_symbolizer",
    default_config={
        **_DEFAULT_TRUST,
        "cues_key": extensions.CUE_SPANS,
        "phrases_key": extensions.PHRASE_SPANS,
    },
    default_score_weights={
        f"spans_{extensions.CUE_SPANS}_f": 1.0,
        f"spans_{extensions.CUE_SPANS}_p": 0.0,
        f"spans_{extensions.CUE_SPANS}_r": 0.0,
        f"spans_{extensions.PHRASE_SPANS}_f": 1.0,
        f"spans_{extensions.PHRASE_SPANS}_p": 0.0,
        f"spans_{extensions.PHRASE_SPANS}_r": 0.0,
    },
)
def make_symbolizer(
    nlp: Language, name: str, trust: TrustConfig, cues_key: str | None, phrases_key: str | None
) -> SymbolizerComponent:
    """Symbols, per-symbol confidence and tau_h in ``doc._.l2s_guidance``; the cues (label: their type) in
    ``doc.spans[cues_key]`` and the action phrases (label: their symbols) in ``doc.spans[phrases_key]``
    (None: not written). Run after the detectors."""
    return SymbolizerComponent(nlp, name, trust, cues_key, phrases_key)
