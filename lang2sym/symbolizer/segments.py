"""What the direction parser makes of a sentence: segments while it reads, action phrases at the end."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Final

#: Segment kinds of straight-on actions, which merge with each other ("go straight past two intersections").
STRAIGHT_KINDS: Final = ("straight", "end", "count")
#: Segment kinds that carry no action of their own, whatever symbols they hold.
NOT_ACTIONS: Final = ("boundary", "negation", "repeat", "before", "after")


@dataclass(slots=True)
class Segment:
    """A piece of a sentence: an action (with symbols), a modifier (negation, "twice", a "before"/"after"
    clause), a boundary ("and", "then", a comma) or a non-action (a side location, a landmark, "right" as an
    adverb). ``first``/``last`` are Doc token indices."""

    kind: str
    first: int
    last: int
    symbols: list[str] = field(default_factory=list)
    rule: str = ""
    value: int = 0
    tail: int = -1  # last token of the phrase with a distance after it ("go straight about 50 m")
    times: int = 1  # how often the phrase's own symbols are repeated ("twice"): symbols = own * times

    def __init__(
        self,
        kind: str,
        first: int,
        last: int,
        symbols: list[str] | None = None,
        rule: str = "",
        value: int = 0,
        tail: int = -1,
        times: int = 1,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        self.kind = kind
        self.first = first
        self.last = last
        self.symbols = [] if symbols is None else symbols
        self.rule = rule
        self.value = value
        self.tail = tail
        self.times = times

    def replaced(
        self,
        *,
        kind: str | None = None,
        first: int | None = None,
        last: int | None = None,
        symbols: list[str] | None = None,
        rule: str | None = None,
    ) -> Segment:
        """A copy with the fields given changed, as ``dataclasses.replace`` makes (which, compiled, runs
        as interpreted Python)."""
        return Segment(
            self.kind if kind is None else kind,
            self.first if first is None else first,
            self.last if last is None else last,
            self.symbols if symbols is None else symbols,
            self.rule if rule is None else rule,
            self.value,
            self.tail,
            self.times,
        )


@dataclass(frozen=True, slots=True)
class Phrase:
    """An action phrase: its symbols in execution order and the Doc tokens it spans."""

    symbols: tuple[str, ...]
    first: int
    last: int
    rule: str
    tail: int = -1

    def __init__(
        self,
        symbols: tuple[str, ...],
        first: int,
        last: int,
        rule: str,
        tail: int = -1,
    ) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        object.__setattr__(self, "symbols", symbols)
        object.__setattr__(self, "first", first)
        object.__setattr__(self, "last", last)
        object.__setattr__(self, "rule", rule)
        object.__setattr__(self, "tail", tail)

    @property
    def end(self) -> int:
        """Last token including a trailing distance."""
        return max(self.last, self.tail)


@dataclass
class ParseResult:
    """What the parser gives the assembler: the action phrases in execution order and the landmark spans."""

    phrases: list[Phrase]
    landmarks: list[tuple[int, int]]

    def __init__(self, phrases: list[Phrase], landmarks: list[tuple[int, int]]) -> None:
        # written out for the compiled engine: see lang2sym/frozen.py
        self.phrases = phrases
        self.landmarks = landmarks
