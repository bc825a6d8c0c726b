"""The sentence passes of the direction parser, run in this order on a sentence's segments:

1. :func:`negate`: a negation drops the next action of its clause, remembering its direction for "the second
   one";
2. :func:`inherit_bare_ordinals`: "the second one" takes the direction of a negated or repaired-away turn;
3. :func:`merge`: adjacent straight actions merge ("go straight past two intersections" = U U, "go to the
   end" = U*), and a place after a turn moves before it ("turn left at the end" = U* L);
4. :func:`repeat`: "twice"/"three times" repeat the action before them;
5. :func:`reorder`: "before you X, Y" and "Y after you X" are put in execution order.

Each takes the segments (and what else it needs) and returns the new list.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right, insort
from collections.abc import Sequence

from .segments import STRAIGHT_KINDS, Segment, ordinal_symbols


def clauses(segments: list[Segment]) -> list[list[int]]:
    """Indices of the segments of each clause (between boundaries)."""
    out: list[list[int]] = [[]]
    for n, s in enumerate(segments):
        if s.kind == "boundary":
            out.append([])
        else:
            out[-1].append(n)
    return out


def negate(
    segments: list[Segment],
    hints: list,
    idx: Sequence[int],
    words: Sequence[str],
    ors: frozenset[str],
    complements: frozenset[str] = frozenset(),
) -> list[Segment]:
    """A negation drops the next action of its clause, and the ones joined to it by "or"/"nor" (``ors``),
    unless a word of ``complements`` follows it ("not too far": it negates no direction). The turns it drops
    go into ``hints`` (sorted (token, direction) pairs); a dropped turn keeps, as its value, the gateway it
    stood for ("this right" = 1), from which "the next one" counts. ``idx``/``words``: the sentence's
    tokens."""
    out = list(segments)
    joins: list[int] | None = None  # token indices of "or"/"nor" in this sentence, built when needed
    for clause in clauses(segments):
        # Before clause position ``resume`` an earlier negation left no action standing: the next
        # negation need not look there again (keeps "don't don't don't ... turn left" linear).
        resume = 0
        for pos, n in enumerate(clause):
            if out[n].kind != "negation":
                continue
            after = bisect_right(idx, out[n].last)
            if after < len(words) and words[after] in complements:
                continue  # "it's not too far go straight": nothing negated
            negated: Segment | None = None
            q = max(pos + 1, resume)
            while q < len(clause):
                m = clause[q]
                if not (out[m].symbols or out[m].kind == "bare_ordinal"):
                    q += 1
                    continue
                if negated is not None:
                    if joins is None:
                        joins = [i for i, w in zip(idx, words, strict=True) if w in ors]
                    if not _any_between(joins, negated.last, out[m].first):
                        break  # "don't take the first left or the second": both negated
                turns = [s for s in out[m].symbols if s in ("L", "R")]
                if turns:
                    insort(hints, (out[m].last, turns[-1]))
                gateway = 0 if "U*" in out[m].symbols else out[m].symbols.count("U") + 1
                negated = out[m] = out[m].replaced(kind="negated", symbols=[], value=gateway)
                q += 1
            resume = q
    return out


def inherit_bare_ordinals(segments: list[Segment], hints: list) -> list[Segment]:
    """ "the second one" takes the direction of the last negated or repaired-away turn before it; "the next
    one" (value 0) right after a negated turn of its sentence counts from it ("not this right but the next
    one" = U R)."""
    out = []
    negated_at = 0  # the gateway of the last negated turn of the sentence, 0 if none
    for s in segments:
        if s.kind == "negated" and s.value > 0:
            negated_at = s.value
        if s.kind == "bare_ordinal":
            before = bisect_left(hints, (s.first,))  # hints are sorted: those before token s.first
            if before:
                direction = hints[before - 1][1]
                if s.value == 0:
                    symbols = ["U"] * negated_at + [direction]
                else:
                    symbols = ordinal_symbols(s.value, direction)
                s = s.replaced(kind="ordinal_turn", symbols=symbols)
        out.append(s)
    return out


def merge(segments: list[Segment]) -> list[Segment]:
    """Straight actions that follow each other become one; a place and its turn become one located turn."""
    out: list[Segment] = []
    # Index in ``out`` of the last segment that is not a comma (everything after it is commas), kept as
    # ``out`` grows so that looking back past commas costs nothing (a text of commas stays linear).
    last = -1
    for s in segments:
        prev = out[-1] if out else None
        if prev is not None and prev.symbols and s.symbols:
            merged = _merge_pair(prev, s)
            if merged is not None:
                out[-1] = merged
                last = len(out) - 1
                continue
        if _elaborates(out, last, s):
            # "head straight along the concourse, past the shops, all the way to the end": one U*;
            # "go straight for about forty metres, past four junctions": the count replaces the U;
            # "walk all the way down this corridor, past the toilets, right to the end": one U*
            while out[-1].kind == "boundary":
                out.pop()
            out[-1] = s.replaced(first=out[-1].first)
            last = len(out) - 1
            continue
        place = last if last >= 0 and out[last].kind == "location" else None
        if place is not None and s.kind in ("turn", "ordinal_turn", "turn_around"):
            # "at the end (of the hall), turn left" = U* L; "after the first intersection, turn left"
            # = U L: one action phrase, whose place comes first
            del out[place + 1 :]
            out[place] = s.replaced(
                kind="located_turn",
                symbols=out[place].symbols + s.symbols,
                rule=out[place].rule,
                first=out[place].first,
            )
            last = place
            continue
        out.append(s)
        if not _is_comma(s):
            last = len(out) - 1
    # "at the end" without a turn is where a place is ("the lab is at the end"), not an instruction
    return [s.replaced(symbols=[]) if s.kind == "location" and s.symbols == ["U*"] else s for s in out]


def _elaborates(out: list[Segment], j: int, s: Segment) -> bool:
    """Whether ``s`` (an end or a count) only elaborates the straight phrase ``out[j]`` before it, past
    commas (``j`` is the last segment of ``out`` that is not a comma)."""
    if j == len(out) - 1 or j < 0:
        return False
    return (s.kind in ("end", "count") and out[j].kind == "straight") or (s.kind == out[j].kind == "end")


def _merge_pair(a: Segment, b: Segment) -> Segment | None:
    first, last = min(a.first, b.first), max(a.last, b.last)
    if a.kind in STRAIGHT_KINDS and b.kind in STRAIGHT_KINDS:
        # U* wins; a count replaces the phrase's single U; two plain U are one.
        if "end" in (a.kind, b.kind):
            keep = a if a.kind == "end" else b
        elif "count" in (a.kind, b.kind):
            keep = a if a.kind == "count" else b
        else:
            keep = a
        return keep.replaced(first=first, last=last)
    if a.kind == "straight" and b.kind == "location" and b.symbols != ["U*"]:
        return b.replaced(first=first, last=last)  # "go straight to the second intersection"
    if a.kind in ("turn", "ordinal_turn") and b.kind == "location" and "U*" not in a.symbols:
        # "turn left at the end" / "turn left at the second intersection": the place comes first
        return a.replaced(
            kind="located_turn", symbols=b.symbols + a.symbols, rule=b.rule, first=first, last=last
        )
    if a.kind == "location" and b.kind == "turn":
        return b.replaced(
            kind="located_turn", symbols=a.symbols + b.symbols, rule=a.rule, first=first, last=last
        )
    return None


def repeat(segments: list[Segment]) -> list[Segment]:
    """ "twice"/"three times" repeat the last action of their clause. A second count of the same action
    replaces the first ("turn left twice three times": a self-correction, L L L); counts never multiply, so a
    run of them cannot blow the symbols up."""
    out: list[Segment] = []
    target: Segment | None = None  # the last segment with symbols since the last boundary
    for s in segments:
        if s.kind == "repeat":
            if target is not None:
                own = target.symbols[: len(target.symbols) // target.times]
                if target.times == 1:
                    target.rule = target.rule + "+sym.repeat"
                target.times = max(s.value, 1)
                target.symbols = own * target.times
                target.last = max(target.last, s.last)
            continue
        out.append(s)
        if s.kind == "boundary":
            target = None
        elif s.symbols:
            target = s
    return out


def reorder(segments: list[Segment]) -> list[Segment]:
    """Fronted "before you X, Y" -> Y X; "Y after you X" -> X Y."""
    parts = clauses(segments)
    order: list[list[int]] = [list(c) for c in parts]
    for c, clause in enumerate(parts):
        kinds = [segments[n].kind for n in clause]
        if "before" in kinds and kinds.index("before") == _first_content(segments, clause):
            k = kinds.index("before")
            actions = [pos for pos in range(k + 1, len(clause)) if segments[clause[pos]].symbols]
            if len(actions) >= 2:  # "before you turn right you must go straight": one clause
                cut = actions[0] + 1
                order[c] = clause[cut:] + clause[:cut]
            elif not actions and len(later := [d for d in range(c + 1, len(parts)) if parts[d]][:2]) == 2:
                # "before you, um, turn left, go straight": a filler's commas cut the clause in two
                x, y = later
                order[c], order[x], order[y] = order[y], order[c], order[x]
            elif c + 1 < len(parts):
                order[c], order[c + 1] = order[c + 1], order[c]
            break
        if "after" in kinds:
            k = kinds.index("after")
            head = [n for n in clause[:k] if segments[n].symbols]
            if head:
                order[c] = clause[k:] + clause[:k]
            elif (
                k == _first_content(segments, clause)
                and c > 0
                and _attached(segments, clause[0])
                and sum(1 for n in clause if segments[n].symbols) == 1
            ):  # "turn right, after you go straight"; not "then after you walk ahead bear left", nor "walk
                # ahead and after you turn left" (no main clause after it: "after" means afterwards)
                pc = c - 1
                while pc > 0 and not parts[pc]:
                    pc -= 1  # "turning left, but only after you've walked": past the comma's empty clause
                if any(segments[n].symbols for n in order[pc]):
                    order[pc], order[c] = order[c], order[pc]
                    break
    return [segments[n] for clause in order for n in clause]


def _first_content(segments: list[Segment], clause: list[int]) -> int:
    for pos, n in enumerate(clause):
        if segments[n].kind != "skip":
            return pos
    return -1


def _attached(segments: list[Segment], n: int) -> bool:
    """Whether the clause starting at segment ``n`` hangs on the one before it: only a comma, or a comma and
    "but", between ("turn right, after you go straight", "turning left, but only after you've walked"); an
    "and" or "then" joins a new step ("walk ahead and after you turn left": "after" means afterwards)."""
    k = n - 1
    words = []
    while k >= 0 and segments[k].kind == "boundary":
        words.append(segments[k].rule)
        k -= 1
    return bool(words) and words[-1] == "," and all(w in (",", "but") for w in words)


def _is_comma(s: Segment) -> bool:
    return s.kind == "boundary" and s.rule == ","


def _any_between(positions: list[int], a: int, b: int) -> bool:
    """Whether a sorted list of token indices holds one strictly between ``a`` and ``b``."""
    k = bisect_right(positions, a)
    return k < len(positions) and positions[k] < b
