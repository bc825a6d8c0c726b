"""The rules of one spaCy pipeline: loaded and compiled once, shared by all its lang2sym components.

The rules are component data, as a SpanRuler's patterns are: set by ``initialize(rules=...)``, ``add_rules``
or ``use_rules``, and saved with the pipeline. ``nlp.to_disk(d)`` writes them once, as
``d/<first lang2sym component>/rules.jsonl``; every other lang2sym component writes ``rules.json`` naming that
folder, and ``from_disk`` reads the rules back from it. No path goes into ``config.cfg``, so the saved folder
is whole on its own.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

from ..io.atomic import atomic_write
from .lexicon import Lexicon
from .ruleset import Rule, RuleError, RuleSet, parse_lines

RULES_FILE = "rules.jsonl"
POINTER_FILE = "rules.json"


class RuleStore:
    """A pipeline's :class:`RuleSet` and its compiled :class:`Lexicon`. ``version`` changes with every change
    of the rules, so that the components rebuild their workers on their next call. The default rules are
    compiled on first use: a pipeline loaded from disk compiles only the rules it loads."""

    def __init__(self, tokenize: Callable[[str], Sequence[str]]):
        self.tokenize = tokenize
        self._rules: RuleSet | None = None
        self._lexicon: Lexicon | None = None
        self.version = 0
        self.source: Path | None = None  # the file the rules were last read from

    @property
    def rules(self) -> RuleSet:
        if self._rules is None:
            self._rules = RuleSet.default()
        return self._rules

    @property
    def lexicon(self) -> Lexicon:
        lexicon = self._lexicon
        if lexicon is None:
            lexicon = self._lexicon = Lexicon(self.rules, self.tokenize)
        return lexicon

    def use(self, rules: RuleSet, lexicon: Lexicon | None = None, source: Path | None = None) -> None:
        """Use these rules from now on (``lexicon``: their compiled form, if already at hand)."""
        self._rules, self._lexicon, self.source = rules, lexicon, source
        self.version += 1

    def add(self, rules: Iterable[Rule | dict]) -> None:
        """Add rules (:class:`Rule` objects or their JSON dicts); their ids must be new."""
        updated = RuleSet(self.rules)
        for rule in rules:
            updated.add(rule)
        self.use(updated)

    def remove(self, rule_id: str) -> Rule:
        """Remove the rule with this id and return it."""
        updated = RuleSet(self.rules)
        removed = updated.remove(rule_id)
        self.use(updated)
        return removed

    # -- serialisation ---------------------------------------------------------------------------------
    def to_bytes(self) -> bytes:
        return "".join(json.dumps(r.to_dict(), ensure_ascii=False) + "\n" for r in self.rules).encode("utf-8")

    def from_bytes(self, data: bytes, where: str = "<bytes>") -> None:
        lines = ((f"{where}:{n}", line) for n, line in enumerate(data.decode("utf-8").split("\n"), 1))
        self.use(RuleSet(parse_lines(lines)))

    def save(self, folder: Path, owner: str | None) -> None:
        """Write the rules into ``folder``, or, when another component (``owner``) writes them, a pointer."""
        folder.mkdir(parents=True, exist_ok=True)
        if owner is None:
            self.rules.to_disk(folder / RULES_FILE)
        else:
            with atomic_write(folder / POINTER_FILE) as out:
                out.write(json.dumps({"rules_in": owner}) + "\n")

    def load(self, folder: Path) -> None:
        """Read the rules saved by :meth:`save` into ``folder`` (or into the folder its pointer names)."""
        file = folder / RULES_FILE
        if not file.exists():
            pointer = folder / POINTER_FILE
            if not pointer.exists():
                raise RuleError(
                    f"{folder}: neither {RULES_FILE} nor {POINTER_FILE} (not a saved lang2sym component)"
                )
            file = folder.parent / json.loads(pointer.read_text(encoding="utf-8"))["rules_in"] / RULES_FILE
        if self.source is not None and self.source == file.resolve():
            return  # the component that owns the file read it already
        self.use(RuleSet.from_disk(file), source=file.resolve())


def store_of(nlp, tokenize: Callable[[str], Sequence[str]]) -> RuleStore:
    """The pipeline's rule store, made on first use."""
    store = nlp.__dict__.get("_lang2sym_rules")
    if store is None:
        store = nlp.__dict__["_lang2sym_rules"] = RuleStore(tokenize)
    return store
