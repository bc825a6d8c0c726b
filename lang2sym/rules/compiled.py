"""Rules compiled once: the :class:`Lexicon` of a rule set, kept by the rules' content.

Each lang2sym component holds its own :class:`RuleSet` (component data, as a SpanRuler's patterns are) and
asks :func:`compiled` for its matcher. Components whose rules are the same (the four of a pipeline, most of
the time) get the same compiled :class:`Lexicon`, however their rules were set or loaded, because the cache
is keyed by what the rules say, not by where they came from. A phrase is split into tokens the way the
pipeline's tokenizer splits it, so the tokenizer is part of the key.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache
from typing import Any

from .lexicon import Lexicon
from .ruleset import Rule, RuleError, RuleSet, parse_lines

#: How many compiled rule sets are kept (each pipeline usually needs one).
CACHE_SIZE = 8
#: (the rules, id of the tokenizer) -> (the tokenizer, kept so that its id is not reused; the lexicon)
_CACHE: dict[tuple[tuple[Rule, ...], int], tuple[Any, Lexicon]] = {}


def compiled(rules: RuleSet, tokenizer: Any, tokenize: Callable[[str], Sequence[str]]) -> Lexicon:
    """The compiled form of ``rules`` for phrases split by ``tokenize`` (``tokenizer``'s way); compiled on
    the first request, the same object for every later one with rules of the same content."""
    key = (tuple(rules), id(tokenizer))
    found = _CACHE.get(key)
    if found is not None and found[0] is tokenizer:
        return found[1]
    lexicon = Lexicon(rules, tokenize)
    if len(_CACHE) >= CACHE_SIZE:
        del _CACHE[next(iter(_CACHE))]  # the oldest
    _CACHE[key] = (tokenizer, lexicon)
    return lexicon


@lru_cache(maxsize=1)
def _shipped() -> tuple[Rule, ...]:
    return tuple(RuleSet.default())


def shipped_rules() -> RuleSet:
    """The shipped rules, as a new :class:`RuleSet` (read from the package once per process)."""
    return RuleSet(_shipped())


def rules_to_bytes(rules: RuleSet) -> bytes:
    """The rules as JSONL bytes (what a component's ``to_bytes`` holds)."""
    return b"".join(rule.to_json().encode("utf-8") + b"\n" for rule in rules)


def rules_from_bytes(data: bytes, where: str) -> RuleSet:
    """The rules of :func:`rules_to_bytes`; a bad line is a :class:`RuleError` naming ``where`` and its
    line."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise RuleError(f"{where}: not UTF-8 ({exc})") from None
    return RuleSet(parse_lines((f"{where}:{n}", line) for n, line in enumerate(text.split("\n"), 1)))
