"""Sentence passes that make one action of several phrases (spec section 1, the 2026-12-22 revision), run
after :func:`lang2sym.symbolizer.passes.merge`:

- :func:`join_turn_arounds`: turn-around phrases joined by nothing, a comma or "and" are one ``D`` ("turn
  round and head back"); "again" makes two; "go back down the corridor" is one ``D`` (the corridor is the
  way back);
- :func:`turn_into_way`: a turn followed by "down the corridor" is that turn ("turn left down the hall" = L);
- :func:`straight_to_end`: a straight phrase followed by "at the end" in its sentence is one ``U*`` ("head
  straight, and at the end go right" = U* R);
- :func:`skip_then_ordinal`: a skip count followed by an ordinal over the same turns counts once ("skip two
  turns and take the third right" = U U R).
"""

from __future__ import annotations

from collections.abc import Callable

from .segments import Segment


def join_turn_arounds(segments: list[Segment], joiners: frozenset[str]) -> list[Segment]:
    """One ``D`` for turn-around phrases in a row joined by ``joiners`` (a comma, "and") or nothing, and for
    a turn-around followed right away by a way along a corridor."""
    out: list[Segment] = []
    last_d = -1  # index in ``out`` of a turn-around that the next one may join, else -1
    for s in segments:
        if last_d >= 0:
            between = out[last_d + 1 :]
            joined = all(b.kind == "boundary" and b.rule in joiners and b.first == b.last for b in between)
            if joined and not out[last_d].again:
                if s.kind == "turn_around" or (
                    not between and s.kind == "straight" and s.rule == "sym.along"
                ):
                    d = out[last_d]
                    out[last_d] = d.replaced(last=max(d.last, s.last))
                    out[last_d].again = s.again
                    out[last_d].tail = max(d.tail, s.tail)
                    del out[last_d + 1 :]
                    continue
        if s.kind == "turn_around":
            last_d = len(out)
        elif s.kind != "boundary" and (s.symbols or s.kind == "negation"):
            last_d = -1
        out.append(s)
    return out


def turn_into_way(segments: list[Segment], verb_at: Callable[[int], bool]) -> list[Segment]:
    """A turn followed right away by a way along a corridor is that turn: "turn left down the main hallway",
    "take a left up the little corridor" = L (the corridor is the one turned into); not when a verb of its
    own opens the way ("go left go along the corridor": two phrases). ``verb_at(token)``: is it a verb?"""
    out: list[Segment] = []
    for s in segments:
        comma = bool(out) and out[-1].kind == "boundary" and out[-1].rule == ","  # "the first right, down to"
        prev = out[-2] if comma and len(out) > 1 else (out[-1] if out else None)
        if (
            prev is not None
            and s.kind == "straight"
            and s.rule == "sym.along"
            and prev.kind in ("turn", "ordinal_turn", "located_turn")
            and not verb_at(s.first)
        ):
            if comma:
                out.pop()
            out[-1] = prev.replaced(last=max(prev.last, s.last))
            out[-1].again = prev.again
            continue
        out.append(s)
    return out


def straight_to_end(segments: list[Segment]) -> list[Segment]:
    """A plain straight phrase before "at the end" in the same sentence is one ``U*``: with a turn there
    ("head straight, and at the end go right" = U* R) or without ("straight on, and they're at the end")."""
    out: list[Segment] = []
    for s in segments:
        if s.kind == "location" and s.rule == "sym.end" and not s.symbols:  # merge() emptied it
            # after a boundary only: "straight on again at the far end of the shops" goes straight *there*
            j = len(out) - 1
            while j >= 0 and out[j].kind == "boundary":
                j -= 1
            if 0 <= j < len(out) - 1 and _joins_end(out, j):
                out[j] = out[j].replaced(
                    kind="end", symbols=["U*"], rule="sym.end", last=max(out[j].last, s.last)
                )
                continue
        if s.kind == "located_turn" and s.symbols and s.symbols[0] == "U*":
            j = len(out) - 1
            while j >= 0 and out[j].kind == "boundary":
                j -= 1
            if j >= 0 and (_joins_end(out, j) or out[j].kind == "end"):
                first = out[j].first  # "all the way, and at the end hang a left": one U*
                del out[j:]
                out.append(s.replaced(first=min(first, s.first)))
                continue
        out.append(s)
    return out


def _joins_end(out: list[Segment], j: int) -> bool:
    """Whether ``out[j]`` is a plain straight phrase that an "at the end" after it joins: not one inside an
    "after"/"before" clause, which is executed elsewhere ("turn right after you go straight up to the top
    corridor, and it's the door at the very end")."""
    if out[j].kind != "straight" or out[j].symbols != ["U"]:
        return False
    k = j - 1
    while k >= 0 and out[k].kind != "boundary":
        if out[k].kind in ("after", "before"):
            return False
        k -= 1
    return True


def skip_then_ordinal(segments: list[Segment]) -> list[Segment]:
    """A skip count of N followed (past boundaries) by an ordinal turn beyond N: the ordinal decides."""
    out: list[Segment] = []
    for s in segments:
        if s.kind == "ordinal_turn" and s.value > 0:
            j = len(out) - 1
            while j >= 0 and out[j].kind == "boundary":
                j -= 1
            if j >= 0 and out[j].kind == "count" and 0 < -out[j].value < s.value:
                out[j] = out[j].replaced(kind="skip_counted", symbols=[])
        out.append(s)
    return out
