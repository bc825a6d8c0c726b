"""Sentence passes that make one action of several phrases (spec section 1, the 2026-12-22 revision), run
after :func:`lang2sym.symbolizer.passes.merge`:

- :func:`join_turn_arounds`: turn-around phrases joined by nothing, a comma or "and" are one ``D`` ("turn
  round and head back"); "again" makes two; "go back down the corridor" is one ``D`` (the corridor is the
  way back);
- :func:`straight_to_end`: a straight phrase followed by "at the end" in its sentence is one ``U*`` ("head
  straight, and at the end go right" = U* R);
- :func:`skip_then_ordinal`: a skip count followed by an ordinal over the same turns counts once ("skip two
  turns and take the third right" = U U R).
"""

from __future__ import annotations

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
                if s.kind == "turn_around" or (not between and s.kind == "straight" and s.rule == "sym.along"):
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


def straight_to_end(segments: list[Segment]) -> list[Segment]:
    """A plain straight phrase before a turn "at the end" of the same sentence joins it: one ``U*``."""
    out: list[Segment] = []
    for s in segments:
        if s.kind == "located_turn" and s.symbols and s.symbols[0] == "U*":
            j = len(out) - 1
            while j >= 0 and out[j].kind == "boundary":
                j -= 1
            if j >= 0 and out[j].kind == "straight" and out[j].symbols == ["U"] and not out[j].again:
                first = out[j].first
                del out[j:]
                out.append(s.replaced(first=min(first, s.first)))
                continue
        out.append(s)
    return out


def skip_then_ordinal(segments: list[Segment]) -> list[Segment]:
    """A skip count of N followed (past boundaries) by an ordinal turn beyond N: the ordinal decides."""
    out: list[Segment] = []
    for s in segments:
        if s.kind == "ordinal_turn" and s.value > 0:
            j = len(out) - 1
            while j >= 0 and out[j].kind == "boundary":
                j -= 1
            if j >= 0 and out[j].kind == "count" and out[j].rule == "sym.count_skip" and s.value > out[j].value:
                out[j] = out[j].replaced(kind="skip_counted", symbols=[])
        out.append(s)
    return out
