"""Rules as data: the cue lexicon and the direction lexicon, loaded from JSONL with a strict schema.

One rule a line::

    {"id": "unc.i_think", "category": "uncertainty", "words": ["I think"]}
    {"id": "hes.filler", "category": "filler", "regex": "^u+h+$"}
    {"id": "lex.ordinal.2", "category": "ordinal", "words": ["second", "2nd"], "value": 2}

``words`` are phrases matched on lower-cased tokens; ``regex`` matches one lower-cased token. A cue rule may
declare its scope: ``direction`` (forward, backward, bidirectional, terminate, pseudo), ``max_scope`` and
``terminated_by`` (see :mod:`lang2sym.rules.categories` and docs/api.md). An unknown key, a missing key or a
bad value is a :class:`RuleError` naming the file, the line and the key.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Final

from ..frozen import reduce_frozen
from ..io.jsonl import file_lines, json_error
from .categories import CATEGORIES, DIRECTIONS, NEXT_TO_TERM, REQUIRES, SCOPED, Scope

_SCHEMA: Final[dict[str, tuple[type | tuple[type, ...], bool]]] = {
    "id": (str, True),
    "category": (str, True),
    "words": (list, False),
    "regex": (str, False),
    "value": ((str, int, float), False),
    "requires": (str, False),
    "next_to_term": (str, False),
    "not_before": (list, False),
    "not_after": (list, False),
    "direction": (str, False),
    "max_scope": (int, False),
    "terminated_by": (list, False),
    "comment": (str, False),
}
_ID: Final = re.compile(r"^[a-z][a-z0-9_]*(\.[a-z0-9_*]+)*$")


class RuleError(ValueError):
    """A rule that breaks the schema; the message names the source, line and key."""


@dataclass(frozen=True)
class Rule:
    """One rule. See the module docstring for the JSON form."""

    id: str
    category: str
    words: tuple[str, ...] = ()
    regex: str | None = None
    value: str | int | float | None = None
    requires: str | None = None
    next_to_term: str | None = None
    not_before: tuple[str, ...] = ()
    not_after: tuple[str, ...] = ()
    direction: str | None = None
    max_scope: int | None = None
    terminated_by: tuple[str, ...] | None = None
    comment: str = ""
    pattern: re.Pattern | None = field(default=None, compare=False, repr=False)

    def __reduce__(self) -> tuple:
        return reduce_frozen(self)

    @classmethod
    def from_dict(cls, data: Any, where: str = "<rule>") -> Rule:
        """Validate ``data`` against the schema; errors name ``where`` (file:line) and the key."""
        if not isinstance(data, dict):
            raise RuleError(f"{where}: a rule must be a JSON object, got {type(data).__name__}")
        for key in data:
            if key not in _SCHEMA:
                raise RuleError(f"{where}: unknown key {key!r} (allowed: {', '.join(_SCHEMA)})")
        for key, (kind, required) in _SCHEMA.items():
            if key not in data:
                if required:
                    raise RuleError(f"{where}: missing key {key!r}")
                continue
            if not isinstance(data[key], kind) or isinstance(data[key], bool):
                raise RuleError(
                    f"{where}: key {key!r} has type {_json_type(data[key])}, expected {_name(kind)}"
                )
        if not _ID.match(data["id"]):
            raise RuleError(
                f"{where}: key 'id' {data['id']!r} must look like 'unc.i_think' (lower case, dots)"
            )
        if data["category"] not in CATEGORIES:
            raise RuleError(
                f"{where}: key 'category' {data['category']!r} is unknown "
                f"(known: {', '.join(sorted(CATEGORIES))})"
            )
        if ("words" in data) == ("regex" in data):
            raise RuleError(f"{where}: give exactly one of the keys 'words' or 'regex'")
        for key in ("words", "not_before", "not_after"):
            values = data.get(key, [])
            if any(not isinstance(w, str) or not w.strip() for w in values):
                raise RuleError(f"{where}: key {key!r} must be a list of non-empty strings")
        if "words" in data and not data["words"]:
            raise RuleError(f"{where}: key 'words' must not be empty")
        pattern = None
        if "regex" in data:
            try:
                pattern = re.compile(data["regex"])
            except re.error as exc:
                raise RuleError(f"{where}: key 'regex' is not a valid regular expression: {exc}") from exc
        if "next_to_term" in data and data["next_to_term"] not in NEXT_TO_TERM:
            raise RuleError(
                f"{where}: key 'next_to_term' {data['next_to_term']!r} is unknown "
                f"(known: {', '.join(NEXT_TO_TERM)})"
            )
        if "requires" in data and data["requires"] not in REQUIRES:
            raise RuleError(
                f"{where}: key 'requires' {data['requires']!r} is unknown (known: {', '.join(REQUIRES)})"
            )
        _check_scope(data, where)
        return cls(
            id=data["id"],
            category=data["category"],
            words=tuple(w.strip() for w in data.get("words", ())),
            regex=data.get("regex"),
            value=data.get("value"),
            requires=data.get("requires"),
            next_to_term=data.get("next_to_term"),
            not_before=tuple(w.lower() for w in data.get("not_before", ())),
            not_after=tuple(w.lower() for w in data.get("not_after", ())),
            direction=data.get("direction"),
            max_scope=data.get("max_scope"),
            terminated_by=tuple(data["terminated_by"]) if "terminated_by" in data else None,
            comment=data.get("comment", ""),
            pattern=pattern,
        )

    @property
    def scope(self) -> Scope | None:
        """The scope the rule declares, with its category's defaults for what it leaves out (None for a
        category without scope: the direction lexicon, word classes...)."""
        category = CATEGORIES.get(self.category)
        default = category.scope if category is not None else None
        if default is None:
            return None
        return Scope(
            self.direction or default.direction,
            self.max_scope if self.max_scope is not None else default.max_scope,
            self.terminated_by if self.terminated_by is not None else default.terminated_by,
        )

    def to_json(self) -> str:
        """The rule as one JSONL line (without its line feed)."""
        return json.dumps(self.to_dict(), ensure_ascii=False)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"id": self.id, "category": self.category}
        if self.regex is not None:
            out["regex"] = self.regex
        else:
            out["words"] = list(self.words)
        for key in ("value", "requires", "next_to_term"):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        for key in ("not_before", "not_after"):
            if getattr(self, key):
                out[key] = list(getattr(self, key))
        for key in ("direction", "max_scope"):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        if self.terminated_by is not None:
            out["terminated_by"] = list(self.terminated_by)
        if self.comment:
            out["comment"] = self.comment
        return out


def _check_scope(data: dict, where: str) -> None:
    """The scope keys: only on cue categories with a scope, with a direction that category can have, a
    positive ``max_scope`` where the scope has a reach, and known categories in ``terminated_by``."""
    keys = [key for key in ("direction", "max_scope", "terminated_by") if key in data]
    if not keys:
        return
    category = data["category"]
    default, allowed = CATEGORIES[category].scope, CATEGORIES[category].directions
    if default is None:
        raise RuleError(
            f"{where}: key {keys[0]!r} is for the categories with a scope ({', '.join(SCOPED)}), "
            f"not {category!r}"
        )
    direction = data.get("direction", default.direction)
    if direction not in allowed:
        known = "" if direction in DIRECTIONS else f" (directions: {', '.join(DIRECTIONS)})"
        raise RuleError(
            f"{where}: key 'direction' {direction!r} is not one a {category} rule can have "
            f"({', '.join(allowed)}){known}"
        )
    if "max_scope" in data:
        if direction in ("terminate", "pseudo"):
            raise RuleError(f"{where}: key 'max_scope' means nothing for direction {direction!r}")
        if data["max_scope"] < 1:
            raise RuleError(f"{where}: key 'max_scope' must be at least 1, got {data['max_scope']}")
    for name in data.get("terminated_by", ()):
        if not isinstance(name, str) or name not in CATEGORIES:
            raise RuleError(
                f"{where}: key 'terminated_by' names {name!r}, not a category "
                f"(known: {', '.join(sorted(CATEGORIES))})"
            )


def _name(kind: type | tuple[type, ...]) -> str:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(
        {"str": "string", "list": "list", "int": "integer", "float": "number"}[k.__name__] for k in kinds
    )


def _json_type(value: Any) -> str:
    names = {bool: "boolean", str: "string", list: "list", dict: "object", int: "integer", float: "number"}
    return "null" if value is None else names.get(type(value), type(value).__name__)


def read_rules(path: str | Path) -> list[Rule]:
    """Read a JSONL rule file (blank lines and lines starting with ``//`` are skipped)."""
    return list(parse_lines(file_lines(path, str(path), RuleError)))


def parse_lines(lines: Iterable[tuple[str, str]]) -> Iterator[Rule]:
    """Rules from ``(file:N, line)`` pairs (lang2sym.io.jsonl.file_lines)."""
    for where, line in lines:
        if not line.strip() or line.lstrip().startswith("//"):
            continue
        try:
            data = json.loads(line)
        except json.JSONDecodeError as exc:
            raise RuleError(f"{where}: {json_error(exc)}") from exc
        yield Rule.from_dict(data, where)


class RuleSet:
    """An ordered collection of rules with unique ids; what the detectors and the parser read."""

    def __init__(self, rules: Iterable[Rule] = ()):
        self._rules: dict[str, Rule] = {}
        for rule in rules:
            self.add(rule)

    @classmethod
    def default(cls) -> RuleSet:
        """The rules shipped with lang2sym (cue lexicon and direction lexicon)."""
        rules: list[Rule] = []
        for package, name in (
            ("lang2sym.disfluency", "cues.jsonl"),
            ("lang2sym.symbolizer", "lexicon.jsonl"),
        ):
            resource = resources.files(package).joinpath("data", name)
            rules.extend(parse_lines(file_lines(resource, f"{package}/data/{name}", RuleError)))
        return cls(rules)

    @classmethod
    def from_disk(cls, path: str | Path) -> RuleSet:
        """Rules from one JSONL file, or from every ``*.jsonl`` file of a directory (in name order)."""
        path = Path(path)
        files = sorted(path.glob("*.jsonl")) if path.is_dir() else [path]
        if not files:
            raise RuleError(f"{path}: no *.jsonl rule files in this directory")
        return cls(rule for file in files for rule in read_rules(file))

    def to_disk(self, path: str | Path) -> None:
        """Write all rules to one JSONL file (atomically for a regular file: see
        lang2sym.io.atomic.atomic_write)."""
        from ..io.atomic import atomic_write

        with atomic_write(path) as out:
            out.writelines(rule.to_json() + "\n" for rule in self)

    def add(self, rule: Rule | dict) -> None:
        """Add a rule (a :class:`Rule` or its JSON dict). Its id must be new."""
        if isinstance(rule, dict):
            rule = Rule.from_dict(rule)
        if rule.id in self._rules:
            raise RuleError(f"rule id {rule.id!r} is defined twice")
        self._rules[rule.id] = rule

    def remove(self, rule_id: str) -> Rule:
        """Remove and return the rule with this id."""
        try:
            return self._rules.pop(rule_id)
        except KeyError:
            raise KeyError(f"no rule with id {rule_id!r}") from None

    def __getitem__(self, rule_id: str) -> Rule:
        return self._rules[rule_id]

    def __contains__(self, rule_id: object) -> bool:
        return rule_id in self._rules

    def __iter__(self) -> Iterator[Rule]:
        return iter(self._rules.values())

    def __len__(self) -> int:
        return len(self._rules)

    def category(self, *categories: str) -> list[Rule]:
        """The rules of the given categories, in order."""
        return [r for r in self if r.category in categories]
