"""A transcript as tokens: the words as written, their character spans, and their dictionary forms.

Markup (``<pause 0.5>``, ``<laugh>``, ``[noise]``) is no word: it stays in the text for the symbolizer to
read and is never aligned. Numbers and symbols are said as words, each with the readings people use:
"500" is "five hundred" or "five zero zero" (or "five oh oh"), "2nd" "second", "3:15" "three fifteen",
"3:05" "three oh five", "&" "and", "%" "percent"; the aligner lets the audio pick the reading.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_MARKUP = r"<[^<>]*>|\[[^\[\]]*\]"
_WORD = r"\d+\.\d+(?![\w.])|[^\W_]+(?:['\u2019\-][^\W_]+)*"
_SYMBOLS = {"&": ("and",), "%": ("percent",), "+": ("plus",), "@": ("at",), "#": ("number",)}
_TOKEN = re.compile(rf"(?P<markup>{_MARKUP})|(?P<word>{_WORD})|(?P<symbol>[&%+@#])")

_ONES = "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen "
_ONES += "sixteen seventeen eighteen nineteen"
ONES = _ONES.split()
TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()
_ORD = {
    "one": "first",
    "two": "second",
    "three": "third",
    "five": "fifth",
    "eight": "eighth",
    "nine": "ninth",
}
_ORD_SUFFIX = re.compile(r"^(\d+)(st|nd|rd|th)$")


@dataclass(frozen=True)
class Token:
    """A word of the transcript as written (``text``, span ``start:end``) and the ways it is said: the
    first reading is the usual one."""

    text: str
    start: int
    end: int
    readings: tuple[tuple[str, ...], ...]

    @property
    def words(self) -> tuple[str, ...]:
        """The usual reading."""
        return self.readings[0]


def tokenize(text: str) -> list[Token]:
    """The words of ``text`` in order, markup skipped; each with its spoken dictionary forms."""
    tokens = []
    for match in _TOKEN.finditer(text):
        if match.group("symbol"):
            tokens.append(Token(match.group(), match.start(), match.end(), (_SYMBOLS[match.group()],)))
        elif match.group("word"):
            said = readings(match.group("word"))
            if said[0]:
                tokens.append(Token(match.group("word"), match.start(), match.end(), said))
    return tokens


def spoken_words(word: str) -> tuple[str, ...]:
    """``word`` lower-cased, with digits said as words: "2" -> ("two",), "3rd" -> ("third",)."""
    return readings(word)[0]


def readings(word: str) -> tuple[tuple[str, ...], ...]:
    """Every way ``word`` is said, the usual first: "500" -> ("five hundred", "five zero zero", ...)."""
    word = word.lower().replace("\u2019", "'")
    ordinal = _ORD_SUFFIX.match(word)
    if ordinal:
        said = number_words(int(ordinal.group(1)))
        return ((*said[:-1], ordinal_word(said[-1])),)
    whole, point, fraction = word.partition(".")
    if point and whole.isdigit() and fraction.isdigit():  # "28.8": "twenty eight point eight"
        return tuple(r + ("point",) + tuple(ONES[int(d)] for d in fraction) for r in readings(whole))
    if not word.isdigit():
        return ((word,),)
    n = int(word)
    out = [number_words(n)]
    if " and " in f" {' '.join(out[0])} ":  # "three hundred five", as American speakers say it
        out.append(tuple(w for w in out[0] if w != "and"))
    if len(word) > 1 and (n >= 100 or word[0] == "0"):  # digit by digit: "five zero zero", "oh five"
        digits = [ONES[int(d)] for d in word]
        oh = tuple("oh" if d == "zero" else d for d in digits)
        out[:0] = [oh] if word[0] == "0" and n > 0 else []  # "05" in "3:05" is "oh five"
        out += [tuple(digits), oh]
    if len(word) == 2 and n == 0:
        out.insert(0, ("o'clock",))
    if len(word) == 4 and n % 100 != 0 and word[0] != "0":  # "1234": "twelve thirty four"
        out.append(number_words(n // 100) + number_words(n % 100))
    return tuple(dict.fromkeys(out))


def number_words(n: int) -> tuple[str, ...]:
    """A number as people say it: "forty two", "five hundred", "one thousand two hundred and five"."""
    if n < 20:
        return (ONES[n],)
    if n < 100:
        return (TENS[n // 10],) if n % 10 == 0 else (TENS[n // 10], ONES[n % 10])
    for size, name in ((10**9, "billion"), (10**6, "million"), (1000, "thousand"), (100, "hundred")):
        if n >= size:
            head, rest = divmod(n, size)
            if head >= 1000 and size < 1000:
                break
            tail: tuple[str, ...] = ()
            if rest:
                tail = (("and",) if rest < 100 else ()) + number_words(rest)
            return number_words(head) + (name,) + tail
    return tuple(ONES[int(d)] for d in str(n))


def ordinal_word(word: str) -> str:
    """ "two" -> "second", "twenty" -> "twentieth", "seven" -> "seventh"."""
    if word in _ORD:
        return _ORD[word]
    if word.endswith("y"):
        return word[:-1] + "ieth"
    if word.endswith("ve"):
        return word[:-2] + "fth"
    return word + "th"


def normalize(text: str) -> list[str]:
    """The spoken words of ``text`` (for language-model text and word error rates): the usual reading,
    but numbers of three digits and more digit by digit, as room numbers are read ("room 104")."""
    out: list[str] = []
    for token in tokenize(text):
        digits = token.text.isdigit() and len(token.text) >= 3
        out.extend(tuple(ONES[int(d)] for d in token.text) if digits else token.words)
    return out
