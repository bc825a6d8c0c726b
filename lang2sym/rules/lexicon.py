"""Compiled rules: multi-word phrases and token regexes matched on normalised token texts, and a bitmask of
rule categories per word, memoised, so that the components ask "is this word a direction?" with one ``&``.

A word's *mask* has the bit of every category the word alone is a phrase (or a regex match) of, plus the
token flags below; its *heads* have the bit of every category with a phrase that starts with the word.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Callable, Sequence
from typing import Final

from .categories import CATEGORIES, WORD_SETS
from .ruleset import Rule, RuleSet

_APOSTROPHES: Final = str.maketrans({"\u2019": "'", "\u2018": "'", "\u02bc": "'", "`": "'"})

#: One bit per rule category (``BIT["direction"]``) but the one-word ones, which are read as sets
#: (:meth:`Lexicon.words`)...
BIT: Final[dict[str, int]] = {
    name: 1 << k for k, name in enumerate(c for c in CATEGORIES if c not in WORD_SETS)
}
_FLAG: Final = len(BIT)
#: ...then the token flags: spaCy's is_punct, is_space, is_alpha; a character that ends a sentence for spaCy's
#: default sentencizer; a capital first letter; a number in digits ("12", "2.5"); a first character that is a
#: digit ("2nd"); a wh-word (its word_class is "wh").
PUNCT: Final = 1 << (_FLAG + 0)
SPACE: Final = 1 << (_FLAG + 1)
ALPHA: Final = 1 << (_FLAG + 2)
SENT_CHAR: Final = 1 << (_FLAG + 3)
CAPITAL: Final = 1 << (_FLAG + 4)
NUMERIC: Final = 1 << (_FLAG + 5)
DIGIT_START: Final = 1 << (_FLAG + 6)
WH: Final = 1 << (_FLAG + 7)
#: Memoised words per lexicon: enough for any vocabulary, bounded against endless junk words.
MAX_MEMO: Final = 200_000


def bits(*categories: str) -> int:
    """The mask of these categories."""
    out = 0
    for category in categories:
        out |= BIT[category]
    return out


def norm(text: str) -> str:
    """The form tokens are matched in: lower case, straight apostrophes."""
    return text.lower().translate(_APOSTROPHES)


def _sentence_chars() -> frozenset[str]:
    from spacy.pipeline import Sentencizer

    return frozenset(Sentencizer.default_punct_chars)


_SENTENCE_CHARS: frozenset[str] | None = None


class Match:
    """A rule matched on ``words[start:end]``. A plain class, not a NamedTuple: the scanner makes one per
    phrase looked up, and compiled, a class is several times cheaper to make than a tuple subclass."""

    __slots__ = ("rule", "start", "end")

    def __init__(self, rule: Rule, start: int, end: int) -> None:
        self.rule = rule
        self.start = start
        self.end = end

    def __repr__(self) -> str:
        return f"Match({self.rule.id!r}, {self.start}, {self.end})"

    @property
    def category(self) -> str:
        return self.rule.category


def _continues(words: list[str], i: int, phrase: list[str], size: int) -> bool:
    """Whether ``words[i:i + size] == phrase`` (``size`` = len(phrase)), without making the slice."""
    if i + size > len(words):
        return False
    for k in range(1, size):
        if words[i + k] != phrase[k]:
            return False
    return True


class Lexicon:
    """Fast lookup of the rules of a :class:`RuleSet`, with phrases split by the pipeline's tokenizer."""

    def __init__(self, rules: RuleSet, tokenize: Callable[[str], Sequence[str]]):
        self.rules = rules
        # first word -> category -> [(phrase words, rule, length)], longest phrase first. Indexed by category
        # so a lookup only looks at the phrases it may return.
        self._phrases: dict[str, dict[str, list[tuple[list[str], Rule, int]]]] = defaultdict(dict)
        self._single: dict[str, int] = defaultdict(int)  # word -> mask of categories it is a phrase of
        self._word_sets: dict[str, set[str]] = {name: set() for name in WORD_SETS}
        self._regexes: dict[str, list[Rule]] = defaultdict(list)
        self.text_regexes: list[Rule] = []
        for rule in rules:
            if rule.regex is not None:
                if rule.category in ("pause_mark", "markup"):
                    self.text_regexes.append(rule)
                else:
                    self._regexes[rule.category].append(rule)
                continue
            for phrase in rule.words:
                words = tuple(norm(w) for w in tokenize(phrase) if w.strip())
                if words:
                    self._phrases[words[0]].setdefault(rule.category, []).append(
                        (list(words), rule, len(words))
                    )
                    if len(words) == 1:
                        if rule.category in WORD_SETS:
                            self._word_sets[rule.category].add(words[0])
                        else:
                            self._single[words[0]] |= BIT[rule.category]
        for by_category in self._phrases.values():
            for entries in by_category.values():
                entries.sort(key=lambda e: -len(e[0]))
        self._heads = {
            word: bits(*(c for c in by_category if c not in WORD_SETS))
            for word, by_category in self._phrases.items()
        }
        self._regex_categories = frozenset(self._regexes)
        self._regex_cache: dict[tuple[str, tuple[str, ...]], Rule | None] = {}
        self._value_cache: dict[tuple[str, str], object | None] = {}
        #: ORTH -> (text, norm, mask, heads) of the tokens seen so far (see :meth:`token`)
        self.known_tokens: dict[int, tuple[str, str, int, int]] = {}

    # -- per word ------------------------------------------------------------------------------------
    def token(self, orth: int, vocab) -> tuple[str, str, int, int]:
        """``(text, norm, mask, heads)`` of the vocabulary entry ``orth`` (a token's ``ORTH``), memoised."""
        found = self.known_tokens.get(orth)
        if found is None:
            lexeme = vocab[orth]
            found = self.word(lexeme.orth_, lexeme.is_punct, lexeme.is_space, lexeme.is_alpha)
            if len(self.known_tokens) < MAX_MEMO:
                self.known_tokens[orth] = found
        return found

    def word(self, text: str, punct: bool, space: bool, alpha: bool) -> tuple[str, str, int, int]:
        """``(text, norm, mask, heads)`` of a token text with spaCy's flags (see the module docstring)."""
        global _SENTENCE_CHARS
        if _SENTENCE_CHARS is None:
            _SENTENCE_CHARS = _sentence_chars()
        word = norm(text)
        mask = self._single.get(word, 0)
        for category, rules in self._regexes.items():
            if any(rule.pattern is not None and rule.pattern.match(word) for rule in rules):
                mask |= BIT[category]
        for flag, on in (
            (PUNCT, punct),
            (SPACE, space),
            (ALPHA, alpha),
            (SENT_CHAR, text in _SENTENCE_CHARS),
            (CAPITAL, text[:1].isupper()),
            (NUMERIC, word.replace(".", "", 1).isdigit()),
            (DIGIT_START, word[:1].isdigit()),
            (WH, self.word_value(word, "word_class") == "wh"),
        ):
            if on:
                mask |= flag
        return text, word, mask, self._heads.get(word, 0)

    def words(self, category: str) -> frozenset[str]:
        """The words of a one-word category (see :data:`lang2sym.rules.categories.WORD_SETS`), normalised."""
        return frozenset(self._word_sets[category])

    def first_categories(self, word: str) -> int:
        """The mask of the categories that have a phrase starting with ``word`` (regex rules not included)."""
        return self._heads.get(word, 0)

    def is_word(self, word: str, *categories: str) -> bool:
        """Whether ``word`` alone is a phrase (or regex match) of one of ``categories``."""
        mask = bits(*categories)
        return bool(self._single.get(word, 0) & mask) or self._regex_rule(word, categories) is not None

    # -- phrases ---------------------------------------------------------------------------------------
    def match(self, words: list[str], i: int, categories: Sequence[str] | str) -> Match | None:
        """The longest rule of ``categories`` whose phrase starts at ``words[i]`` (the first category wins a
        tie); else the first one-token regex rule of ``categories`` that matches ``words[i]`` (a list)."""
        # Written for the compiler: typed locals and no slices (the scanner calls this ~15 times a text).
        cats: tuple[str, ...] = (categories,) if isinstance(categories, str) else tuple(categories)
        n = len(words)
        if i >= n:
            return None
        best: Rule | None = None
        best_size = 0
        by_category = self._phrases.get(words[i])
        if by_category:
            for category in cats:
                entries = by_category.get(category)
                if entries is None:
                    continue
                for phrase, rule, size in entries:
                    if size <= best_size:
                        break  # longest first: nothing longer in this category
                    # the first word is the key, so a one-word phrase has matched already
                    if size == 1 or _continues(words, i, phrase, size):
                        best, best_size = rule, size
                        break
        if best is not None:
            return Match(best, i, i + best_size)
        regex_categories = self._regex_categories
        for category in cats:
            if category in regex_categories:
                regex_rule = self._regex_rule(words[i], cats)
                return Match(regex_rule, i, i + 1) if regex_rule is not None else None
        return None

    def _regex_rule(self, word: str, categories: Sequence[str]) -> Rule | None:
        """The first one-token regex rule of ``categories`` matching ``word`` (memoised: words repeat)."""
        key = (word, tuple(categories))
        if key in self._regex_cache:
            return self._regex_cache[key]
        found = next(
            (
                rule
                for c in categories
                for rule in self._regexes.get(c, ())
                if rule.pattern is not None and rule.pattern.match(word)
            ),
            None,
        )
        if len(self._regex_cache) < MAX_MEMO:
            self._regex_cache[key] = found
        return found

    def word_value(self, word: str, category: str) -> object | None:
        """The ``value`` of the one-word ``category`` rule that ``word`` is, if any (memoised)."""
        key = (word, category)
        if key not in self._value_cache:
            found = self.match([word], 0, category)
            value = None if found is None or found.end != 1 else found.rule.value
            if len(self._value_cache) >= MAX_MEMO:
                return value
            self._value_cache[key] = value
        return self._value_cache[key]

    def value(self, words: list[str], i: int, category: str) -> tuple[object, int] | None:
        """``(rule value, match length)`` of a ``category`` phrase at ``words[i]``, if any."""
        found = self.match(words, i, category)
        return (found.rule.value, found.end - found.start) if found else None

    def text_matches(self, text: str, category: str) -> list[tuple[Rule, re.Match]]:
        """Matches of the text-level regex rules (pause marks, markup) of ``category`` on ``text``."""
        if "<" not in text:  # every transcription mark is a tag
            return []
        return [
            (rule, m)
            for rule in self.text_regexes
            if rule.category == category
            for m in (rule.pattern.finditer(text) if rule.pattern is not None else ())
        ]
