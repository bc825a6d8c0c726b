"""Repetitions: the same word, or the same run of words, said again right away ("the the", "go go straight",
"for the, for the", "you kn you know"); the first copies are the reparandum, the last one stays."""

from __future__ import annotations

from typing import Final

from ..rules.lexicon import PUNCT, SPACE
from .base import RawRepair
from .repair_context import RepairContext

REPEAT_MAX: Final = 6  # longest repeated stretch, in words ("I like the feel of it, I like the feel of it")


def repetitions(ctx: RepairContext, word_ids: list[int]) -> list[RawRepair]:
    """The repetitions among the words ``word_ids`` (token indices)."""
    words = ctx.norms_of(word_ids)
    candidates = _candidates(words, ctx.next_same(word_ids, words))
    repairs = []
    resume = 0  # repetitions do not overlap
    for n in candidates:
        if n < resume:
            continue
        hit = _repeat_at(ctx, words, word_ids, n)
        if hit is None:
            continue
        size, starts = hit
        last = starts[-1]
        repairs.append(
            RawRepair(
                "repetition",
                (word_ids[n], word_ids[last - 1] + 1),
                (word_ids[last], word_ids[last + size - 1] + 1),
                None,
                "rep.repetition",
            )
        )
        resume = last + size
    return repairs


def _candidates(words: list[str], nxt: list[int]) -> list[int]:
    """Where a repetition may start: at a word said again ``d`` <= REPEAT_MAX + 1 words on, where a
    stretch of ``d`` words is repeated right away or one of ``d - 1`` after a fragment; when that stretch
    has two words or more, the word after each copy's first word is the same too."""
    out = []
    last = len(words)
    for n in range(last):
        j = nxt[n]
        while j < last and j - n <= REPEAT_MAX + 1:
            if j - n <= 2 or (j + 1 < last and words[n + 1] == words[j + 1]):
                out.append(n)
                break
            j = nxt[j]
    return out


def repeats_into_reparanda(
    ctx: RepairContext, word_ids: list[int], repairs: list[RawRepair]
) -> list[RawRepair]:
    """A word said twice whose second copy opens a reparandum: "take the the second left, no, the
    third". The repair drops the second copy; the first is a repetition of it and goes too."""
    if not repairs:
        return []
    out = []
    position = {i: n for n, i in enumerate(word_ids)}
    in_reparandum = {i for x in repairs for i in range(*x.reparandum)}
    for r in repairs:
        n = position.get(r.reparandum[0])
        if r.type != "repair" or not n:
            continue
        prev = word_ids[n - 1]
        between = range(prev + 1, word_ids[n])
        if ctx.words[prev] == ctx.words[word_ids[n]] and all(i in ctx.fillers for i in between):
            if prev not in in_reparandum:
                out.append(
                    RawRepair(
                        "repetition", (prev, prev + 1), (word_ids[n], word_ids[n] + 1), None, "rep.repetition"
                    )
                )
    return out


def _repeat_at(
    ctx: RepairContext, words: list[str], word_ids: list[int], n: int
) -> tuple[int, list[int]] | None:
    """``(size, start of every copy)`` of the longest stretch repeated at word ``n``, if any."""
    first = words[n]
    for size in range(REPEAT_MAX, 0, -1):
        # a copy starts with the same word, right after this stretch or after one fragment
        if not (
            (n + size < len(words) and words[n + size] == first)
            or (n + size + 1 < len(words) and words[n + size + 1] == first)
        ):
            continue
        starts = [n]
        while (nxt := _next_copy(ctx, words, word_ids, starts[-1], size)) is not None:
            starts.append(nxt)
        if len(starts) > 1:
            period = _period(words, n, size)
            if period < size:  # "turn left turn left turn left turn left": the copies are of "turn left"
                return _repeat_of(ctx, words, word_ids, n, period)
            return size, starts
    return None


def _period(words: list[str], n: int, size: int) -> int:
    """The shortest ``d`` dividing ``size`` of which ``words[n:n+size]`` is ``size // d`` copies in a row."""
    for d in range(1, size):
        if size % d == 0 and all(words[n + k] == words[n + k % d] for k in range(size)):
            return d
    return size


def _repeat_of(
    ctx: RepairContext, words: list[str], word_ids: list[int], n: int, size: int
) -> tuple[int, list[int]] | None:
    """``(size, start of every copy)`` of the stretch ``words[n:n+size]`` said again in a row."""
    starts = [n]
    while (nxt := _next_copy(ctx, words, word_ids, starts[-1], size)) is not None:
        starts.append(nxt)
    return (size, starts) if len(starts) > 1 else None


def _next_copy(ctx: RepairContext, words: list[str], word_ids: list[int], n: int, size: int) -> int | None:
    """Where the copy of ``words[n:n+size]`` that follows it starts: right after it, or after one
    broken-off fragment ("you kn you know", "on t on the")."""
    second = n + size
    if _copy_follows(ctx, words, word_ids, n, second, size):
        return second
    if (
        second < len(words)
        and _copy_follows(ctx, words, word_ids, n, second + 1, size)
        and ctx.is_fragment(words, second, size)
    ):
        return second + 1
    return None


def _copy_follows(
    ctx: RepairContext, words: list[str], word_ids: list[int], n: int, second: int, size: int
) -> bool:
    if second + size > len(words) or words[n : n + size] != words[second : second + size]:
        return False
    if _not_repetition(ctx, words, n, second, size):
        return False
    if size == 1 and words[n].isdigit():
        return False  # "1 1" is read out, not stuttered
    after = second + size
    if size == 1 and after < len(words) and words[n] in ctx.lists.adverb_right:
        if ctx.lexicon.is_word(words[after], "right_adverb_always", "right_adverb_next"):
            return False  # "hang a right right past the lifts": the second "right" is the adverb
    if ctx.clitic_after(word_ids[second + size - 1]) != ctx.clitic_after(word_ids[n + size - 1]):
        return False  # "after that, that's the library": "that" and "that's" are different words
    masks = ctx.masks
    copies = [i for k in (n, second) for i in range(word_ids[k], word_ids[k + size - 1] + 1)]
    if any(masks[i] & PUNCT for i in copies):
        return False
    # Between the copies: nothing, fillers or a comma ("for the, for the", "the, uh, the"); never the
    # end of a sentence. A comma between copies with a direction word makes two actions ("left, left").
    between = range(word_ids[n + size - 1] + 1, word_ids[second])
    fragment = {word_ids[k] for k in range(n + size, second)}
    if any(not (masks[i] & (PUNCT | SPACE) or i in ctx.skip or i in fragment) for i in between):
        return False  # another repair's words lie between: "and turn left, scratch that, turn right, and"
    puncts = [ctx.texts[i] for i in between if masks[i] & PUNCT]
    pause_punct = ctx.lists.pause_punct
    if any(p not in pause_punct for p in puncts) or ctx.sent_start[word_ids[second]] > word_ids[n]:
        return False
    classes = [ctx.word_class(w) for w in words[n : n + size]]
    if "direction" in classes and any(w in ctx.lists.clause_word for w in words[n : n + size]):
        return False  # "turn left then turn left then": each "then" makes a new action
    if not (puncts and "direction" in classes):
        return True
    # A comma between two bare direction words makes two actions ("left, left again"); a whole action
    # phrase said twice is one action with A_rep ("turn right, turn right"), unless "again" follows it.
    after = second + size
    again = after < len(words) and ctx.lexicon.is_word(words[after], "again")
    return "motion" in classes and not again


def _not_repetition(ctx: RepairContext, words: list[str], n: int, second: int, size: int) -> bool:
    """Whether a ``not_repetition`` phrase covers both copies: "bye bye", or a doubled word in a context
    that makes it grammar ("I think that that is it")."""
    if second != n + size:
        return False
    for start in range(max(0, n - 2), n + 1):
        found = ctx.lexicon.match(words, start, "not_repetition")
        if found is not None and found.end >= second + size:
            return True
    return False
