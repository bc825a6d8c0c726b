"""Rough copies: a clause or phrase begun again, the same way and then another ("we should we must", "it's
not uh it isn't", "you're going round that you're going round the"), or a question begun again with another
wh-word ("Which is What is"). The first attempt is the reparandum."""

from __future__ import annotations

from typing import Final

from ..rules.lexicon import WH
from .base import RawRepair
from .repair_context import RepairContext

ROUGH_MAX: Final = (
    5  # longest reparandum of a rough copy, in words ("you're going round that | you're going round the")
)
# What a rough copy's reparandum may open with: a clause or noun phrase begun again ("we should we must", "the
# first the second"); besides these classes, the words of the category rough_opener (if, there). Not
# prepositions: "the door to the left of the painting of a man" chains, it does not restart.
_ROUGH_OPENER_CLASSES: Final = frozenset({"pronoun", "wh", "aux", "det"})


def rough_copies(ctx: RepairContext, word_ids: list[int]) -> list[RawRepair]:
    """The rough copies among the words ``word_ids`` (token indices)."""
    words = ctx.norms_of(word_ids)
    repairs = []
    resume = 0  # rough copies do not overlap
    for n in _candidates(ctx, words, word_ids):
        if n < resume:
            continue
        hit = _rough_copy_at(ctx, words, word_ids, n)
        if hit is None:
            continue
        second, same = hit
        repairs.append(
            RawRepair(
                "repair",
                (word_ids[n], word_ids[second - 1] + 1),
                (word_ids[second], word_ids[second + same - 1] + 1),
                None,
                "rep.rough_copy",
            )
        )
        resume = second
    return repairs


def _candidates(ctx: RepairContext, words: list[str], word_ids: list[int]) -> list[int]:
    """Where a rough copy may start: at a word said again 2 to ROUGH_MAX words on, or at a wh-word with
    another one there (every other start fails the first test of :func:`_rough_copy_at`)."""
    nxt = ctx.next_same(word_ids, words)
    out = set()
    last = len(words)
    for n in range(last):
        j = nxt[n]
        # the repair starts with the same word, 2 to ROUGH_MAX words on; from 4 on, its second word is the
        # same too (at most two words may differ)
        while j < last and j - n <= ROUGH_MAX:
            if 2 <= j - n <= 3 or (j - n >= 4 and j + 1 < last and words[n + 1] == words[j + 1]):
                out.add(n)
                break
            j = nxt[j]
    if ctx.features.present & WH:
        wh = [k for k, i in enumerate(word_ids) if ctx.masks[i] & WH]
        for j, a in enumerate(wh):
            if any(2 <= b - a <= ROUGH_MAX for b in wh[j + 1 : j + ROUGH_MAX]):
                out.add(a)
    return sorted(out)


def _rough_copy_at(
    ctx: RepairContext, words: list[str], word_ids: list[int], n: int
) -> tuple[int, int] | None:
    """``(start of the repair, words it shares)`` when the words from ``n`` are said again from their
    start and then differently: "we should we must", "you're going round that you're going round the".

    The reparandum opens a clause or noun phrase (a pronoun, wh-word, auxiliary, determiner, "if",
    "there"), differs in at most two words, holds no clause boundary or direction, and an interruption
    shows: a filler or a broken-off word before the repair, or words of one class where the two part
    ("that"/"the", "'s"/"is"). A question begun with another wh-word needs no more: "Which is What is"."""
    i = word_ids[n]
    word_class = ctx.word_class
    opens = words[n] in ctx.lists.rough_opener or word_class(words[n]) in _ROUGH_OPENER_CLASSES
    if not opens or (i > 0 and not ctx.spaces[i - 1]):
        return None  # not a clause or phrase start, or a clitic ("'re" of "you're")
    for size in range(2, ROUGH_MAX + 1):
        second = n + size
        if second >= len(words):
            break
        # A question begun with another wh-word: "Which is What is the name", "What did Who did".
        swap = words[n] != words[second] and word_class(words[second]) == "wh" == word_class(words[n])
        same = int(swap)
        while same < size and second + same < len(words) and words[n + same] == words[second + same]:
            same += 1
        if swap and same == size and ctx.one_stretch(word_ids, n, second + same - 1, commas=second):
            return second, same
        if same == 0 or same == size or swap or size - same > 2 or second + same >= len(words):
            continue
        if not ctx.one_stretch(word_ids, n, second + same, commas=second):
            return None
        clause_word = ctx.lists.clause_word
        if any(w in clause_word or word_class(w) == "direction" for w in words[n:second]):
            return None
        old, new = words[n + same], words[second + same]
        marked = ctx.filler_between(word_ids, second) or ctx.is_fragment(words, second - 1, same)
        kind = word_class(old)
        if (
            marked
            or _uncontracted(ctx, old) == _uncontracted(ctx, new)
            or (kind is not None and kind == word_class(new))
        ):
            return second, same
    return None


def _uncontracted(ctx: RepairContext, word: str) -> str:
    """The word a clitic stands for ("'s" -> "is", rules of category contraction), else the word."""
    value = ctx.lexicon.word_value(word, "contraction")
    return word if value is None else str(value)
