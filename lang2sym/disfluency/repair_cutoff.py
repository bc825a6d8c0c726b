"""Cut-off words: a word broken off ("j--", "perpen--") is a restart; the fragment is the reparandum, and a
restart that repeats what came before the fragment drops that too ("go str-- go straight")."""

from __future__ import annotations

from ..symbolizer.classes import CUTOFF
from .base import RawRepair
from .repair_context import RepairContext


def cutoffs(ctx: RepairContext, word_ids: list[int], used: set[int]) -> list[RawRepair]:
    """The cut-off repairs among the words ``word_ids`` (token indices), none in ``used``."""
    repairs = []
    words, sent_start, masks, heads = ctx.words, ctx.sent_start, ctx.masks, ctx.features.heads
    for n, i in enumerate(word_ids):
        if not (masks[i] | heads[i]) & CUTOFF or i in used:
            continue
        found = ctx.lexicon.match(words, i, "cutoff")
        if found is None or n + 1 >= len(word_ids):
            continue
        nxt = word_ids[n + 1]
        start = i
        scope = found.rule.scope
        reach = scope.max_scope if scope is not None and scope.max_scope else 3  # words the restart repeats
        for back in range(n - 1, max(n - reach - 1, -1), -1):
            j = word_ids[back]
            if j in used or sent_start[j] != sent_start[i]:
                break
            if words[j] == words[nxt]:
                start = j
                break
        repairs.append(RawRepair("repair", (start, i + 1), (nxt, nxt + 1), None, found.rule.id))
    return repairs
