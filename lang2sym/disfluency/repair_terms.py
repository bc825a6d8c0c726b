"""Repairs with an interregnum: an editing term ("take a left, no, a right"), or a filler alone before a word
that replaces the one before it ("Germany er Bavaria") or before a question begun again ("What is er when
are...").

The editing term (and any fillers and discourse markers next to it: "oh no", "yeah sorry") is the
interregnum; the repair starts at the first word after it. Where the reparandum starts is found the way
listeners find it, by the repair's first word (spec section 2, "Repairs"):

1. *rough copy*: the same word earlier in the clause ("take a right uh I mean take a left");
2. *same class*: a word that can stand in its place (left/right, second/third, who/what, go/turn), with the
   words of that class right before it ("San Jose no Tymnet");
3. a question begun again ("Sophocles demonstrated or uh why does..."): from the start of the sentence;
4. otherwise the content words just before the editing term, no more of them than the repair has.
"""

from __future__ import annotations

from bisect import bisect_right
from typing import Final

from ..pipeline.features import last_before
from ..rules.categories import Scope
from ..rules.lexicon import CAPITAL, WH, Match
from ..symbolizer.classes import DISCOURSE_MARKER, EDITING_TERM
from .base import RawRepair
from .repair_context import TERM_SCOPE, RepairContext

# Word classes a filler alone can mark as replaced ("Germany er Bavaria"); a direction after a filler is the
# next action ("go straight, um, left"), not a replacement.
_SUBSTITUTABLE: Final = frozenset({"name", "number"})
# Word classes of route talk, where a repair replaces the nearest word of its class.
_ROUTE_CLASSES: Final = frozenset({"direction", "ordinal"})
# Words whose presence before "actually" shows an action phrase was said.
_ACTION_CATEGORIES: Final = ("direction", "straight", "turn_around", "end", "ordinal")


def editing_term_repairs(ctx: RepairContext, word_ids: list[int]) -> list[RawRepair]:
    """The repairs with an interregnum among the words ``word_ids`` (token indices)."""
    return _TermSearch(ctx, word_ids).find()


class _TermSearch:
    """One search over one Doc's words (``words[k]`` is the norm of token ``word_ids[k]``)."""

    def __init__(self, ctx: RepairContext, word_ids: list[int]):
        self.ctx, self.lexicon = ctx, ctx.lexicon
        self.word_ids = word_ids
        self.words = ctx.norms_of(word_ids)
        self._last_wh: list[int] | None = None

    def candidates(self) -> list[int]:
        """Word positions where a repair may start its interregnum: an editing term's first word, or, right
        after a filler, a wh-word (a question begun again), a name or a number (a substitution). Every other
        position is passed over by :meth:`find` at once."""
        ctx, ids = self.ctx, self.word_ids
        masks, heads = ctx.masks, ctx.features.heads
        out = {k for k, i in enumerate(ids) if (masks[i] | heads[i]) & EDITING_TERM}
        for filler in ctx.fillers:
            k = bisect_right(ids, filler)
            if 0 < k < len(ids) and (
                masks[ids[k]] & (WH | CAPITAL) or ctx.word_class(self.words[k]) == "number"
            ):
                out.add(k)
        return sorted(out)

    def find(self) -> list[RawRepair]:
        ctx, words, word_ids = self.ctx, self.words, self.word_ids
        repairs: list[RawRepair] = []
        floor = 0  # index into word_ids before which words belong to an earlier repair
        candidates = self.candidates()
        c = 0  # next candidate to look at
        k = 0
        while True:
            while c < len(candidates) and candidates[c] < k:
                c += 1
            if c == len(candidates):
                break
            k = candidates[c]
            found = self.lexicon.match(words, k, "editing_term")
            scope = TERM_SCOPE
            if found is not None and self.term_applies(found, k):
                end, rule, scope = self.interregnum_end(found.end), found.rule.id, found.rule.scope or scope
                k = self.absorb_markers(k, floor)
            elif self.filler_restart(k, floor):
                # "What chess uh who established...": the filler alone is the interregnum
                end, rule = k, "rep.filler_restart"
            elif self.filler_substitution(k, floor):
                end, rule = k, "rep.filler_substitution"  # "the border of Germany er uh Bavaria"
            else:
                k += 1
                continue
            if end >= len(word_ids):
                break
            onset = end
            start = self.reparandum_start(k, onset, floor, scope)
            if start is not None and ctx.opens_sentence(word_ids, k) and not self.gives_direction(onset):
                start = None  # "...then right? Sorry, I've only just got here.": an apology, not a repair
            if start is None:
                k = max(end, k + 1)
                continue
            # never back into the previous repair: reparanda do not overlap
            first_token = ctx.whole_word_start(word_ids[start], word_ids[floor] if repairs else 0)
            inter_start = ctx.extend_back_over_fillers(word_ids[k])
            inter_end = word_ids[end - 1] + 1 if end > k else inter_start
            inter_end = ctx.extend_over_fillers(inter_end, word_ids[onset])
            repair_end = ctx.clause_end(word_ids, onset, k - start)
            repairs.append(
                RawRepair(
                    "repair",
                    (first_token, word_ids[k - 1] + 1),
                    (word_ids[onset], repair_end),
                    (inter_start, inter_end) if inter_end > inter_start else None,
                    rule,
                )
            )
            floor = onset
            k = onset
        return repairs

    # -- the interregnum ----------------------------------------------------------------------------------
    def interregnum_end(self, end: int) -> int:
        """Where a chain of editing terms ends: "no sorry", "uh no wait", "or no make that", "no, tell me",
        with a discourse marker inside it when more of the term or a new question follows ("or well what")."""
        words = self.words
        while end < len(words):
            more = self.lexicon.match(words, end, "editing_term")
            if (
                more is None
                and self.lexicon.is_word(words[end], "discourse_marker")
                and self.restarts(end + 1)
            ):
                end += 1
                continue
            if more is None:
                break
            end = more.end
        return end

    def term_applies(self, found: Match, k: int) -> bool:
        words, word_ids, ctx = self.words, self.word_ids, self.ctx
        rule = found.rule
        prev = words[k - 1] if k > 0 and not ctx.new_sentence(word_ids, k) else ""
        nxt = words[found.end] if found.end < len(words) else ""
        if nxt in rule.not_before and not self.preposition_after_mean(found.end):
            return False
        if prev in rule.not_after and not self.restarts(found.end):
            return False  # "there is no lift"; but "When was no what date was...": a new question follows
        if rule.next_to_term == "after":
            return False  # only inside a chain, right after another editing term ("no, tell me who...")
        if rule.next_to_term == "before":
            # "or" announces a repair only with a term, a filler or a new question
            after = word_ids[found.end] if found.end < len(word_ids) else len(ctx.words)
            filler = any(i in ctx.fillers for i in range(word_ids[found.end - 1] + 1, after))
            after_marker = self.lexicon.is_word(nxt, "discourse_marker") and self.restarts(found.end + 1)
            return filler or after_marker or self.restarts(found.end)
        if rule.requires == "phrase_before":
            first = ctx.window_floor(word_ids, k, scope=rule.scope or TERM_SCOPE)
            return any(self.lexicon.match(words, j, _ACTION_CATEGORIES) for j in range(first, k))
        return True

    def preposition_after_mean(self, end: int) -> bool:
        """Whether the term ends in the verb "mean" and a "to" opening a place or a direction follows: "mean"
        takes no such phrase, so the corrected words start there ("go left I mean to the right"). A "to"
        before a verb is the verb's own ("I meant to tell you"): no repair."""
        words = self.words
        return (
            words[end - 1] in ("mean", "meant")
            and end + 1 < len(words)
            and words[end] == "to"
            and self.lexicon.is_word(words[end + 1], "determiner", "direction", "ordinal")
        )

    def restarts(self, i: int) -> bool:
        """Whether another editing term or a new question starts at word ``i``."""
        words = self.words
        if i >= len(words) or words[i] == words[i - 1]:
            return False  # "or or": a repetition
        return self.lexicon.match(words, i, "editing_term") is not None or self.starts_question(i)

    def absorb_markers(self, k: int, floor: int) -> int:
        """Interregnum start, with discourse markers right before the term ("oh no", "yeah sorry")."""
        words, word_ids, ctx = self.words, self.word_ids, self.ctx
        while (
            k - 1 >= floor
            and not ctx.new_sentence(word_ids, k)
            and words[k - 1] != "like"  # "like" is also a preposition: "a place like no other"
            and ctx.masks[word_ids[k - 1]] & DISCOURSE_MARKER
        ):
            k -= 1
        return k

    # -- a filler alone -------------------------------------------------------------------------------------
    def filler_substitution(self, k: int, floor: int) -> bool:
        """A filler alone between two names or two numbers: the second replaces the first."""
        words, word_ids, ctx = self.words, self.word_ids, self.ctx
        if k - 1 < floor or k == 0 or ctx.new_sentence(word_ids, k) or not ctx.filler_between(word_ids, k):
            return False
        if words[k] == words[k - 1]:
            return False  # "two uh two": a repetition
        kind = ctx.word_class(words[k], word_ids[k])
        return kind in _SUBSTITUTABLE and ctx.word_class(words[k - 1], word_ids[k - 1]) == kind

    def filler_restart(self, k: int, floor: int) -> bool:
        """A question begun again after a filler: a wh-word right after a filler, with a wh-word earlier in
        the same sentence and no clause boundary between ("What is er when are subject committees...")."""
        words, word_ids, ctx = self.words, self.word_ids, self.ctx
        if k == 0 or ctx.word_class(words[k]) != "wh" or ctx.new_sentence(word_ids, k):
            return False
        if words[k] == words[k - 1]:
            return False  # "how uh how": a repetition
        if not ctx.filler_between(word_ids, k):
            return False
        first = max(ctx.window_floor(word_ids, k, limit=False), floor)
        return self.wh_before(k) >= first

    def wh_before(self, k: int) -> int:
        """Index of the last wh-word before word ``k`` (-1 if none), from a prefix array built once."""
        if self._last_wh is None:
            words, word_class = self.words, self.ctx.word_class
            self._last_wh = last_before([word_class(w) == "wh" for w in words])
        return self._last_wh[k]

    # -- the repair --------------------------------------------------------------------------------------
    def starts_question(self, onset: int) -> bool:
        """Whether the repair opens with a wh-word, or a preposition and one: "in what districts"."""
        words, word_class = self.words, self.ctx.word_class
        if word_class(words[onset]) == "wh":
            return True
        nxt = words[onset + 1] if onset + 1 < len(words) else ""
        return word_class(words[onset]) == "prep" and word_class(nxt) == "wh"

    def gives_direction(self, onset: int) -> bool:
        """Whether the sentence from word ``onset`` on has a word of an action phrase (a turn...)."""
        words, word_ids, sent_start = self.words, self.word_ids, self.ctx.sent_start
        sent = sent_start[word_ids[onset]]
        j = onset
        while j < len(words) and sent_start[word_ids[j]] == sent:
            if self.lexicon.match(words, j, _ACTION_CATEGORIES) is not None:
                return True
            j += 1
        return False

    def has_verb(self, onset: int) -> bool:
        """Whether an auxiliary follows a repair's wh-word ("what date was", "why does")."""
        return any(self.ctx.word_class(w) == "aux" for w in self.words[onset + 1 : onset + 5])

    # -- the reparandum --------------------------------------------------------------------------------
    def reparandum_start(self, k: int, onset: int, floor: int, scope: Scope) -> int | None:
        words, word_ids, ctx = self.words, self.word_ids, self.ctx
        target = words[onset]
        target_class = ctx.word_class(target, word_ids[onset])
        question = self.starts_question(onset)
        # A question begun again ("What is the basic, no, tell me, in what districts are...") may reach back
        # to the start of its sentence; other repairs look a window of words back. A wh-word with no verb
        # after it asks in place ("centered around Olive, sorry, which theatre?") and replaces only the words
        # before the term.
        restart = question and self.has_verb(onset)
        first = max(ctx.window_floor(word_ids, k, limit=not restart, scope=scope), floor)
        if first >= k:
            return None  # nothing before the editing term: "Sorry, it's the second left"
        if question and target_class == "prep":
            target_class = "wh"  # "ruled when, or actually, by whom?": the wh-word is what is replaced
        # 1. a rough copy (the same word), else 2. a word of the same class. Directions and ordinals take
        # whichever is nearer the term: "the second right, my bad, left" replaces "right", not everything
        # back to an earlier "left"; elsewhere the copy is the better sign ("the words X, no no, the words").
        copy = next((j for j in range(k - 1, first - 1, -1) if words[j] == target), None)
        same = None
        if target_class:
            same = next((j for j in range(k - 1, first - 1, -1) if self.same_class(j, target_class)), None)
        nearer_wins = target_class in _ROUTE_CLASSES
        if copy is not None and (same is None or not nearer_wins or copy >= same):
            return self.with_preposition(copy, first, restart)
        if same is not None:
            j = same  # with the run of that class it ends ("Bank of America", "forty five")
            while j - 1 >= first and ctx.word_class(words[j - 1], word_ids[j - 1]) == target_class:
                j -= 1
            return self.with_preposition(j, first, restart)
        if restart:
            return first  # 3. the whole question is begun again: "Sophocles demonstrated or uh why does..."
        return self.content_run_start(k, onset, first)

    def content_run_start(self, k: int, onset: int, first: int) -> int | None:
        """4. The content words right before the term (and a preposition after them: "examples of, no,
        ..."), at most as many as the repair has after its function words."""
        words, ctx, is_word = self.words, self.ctx, self.lexicon.is_word
        end = k
        if end - 1 > first and ctx.word_class(words[end - 1]) == "prep":
            end -= 1
        run = 0  # content words: not function words, markers or prepositions ("centered around Olive")
        while (
            end - run - 1 >= first
            and not is_word(words[end - run - 1], "function_word", "discourse_marker")
            and ctx.word_class(words[end - run - 1]) != "prep"
        ):
            run += 1
        lead = ctx.content_from(words, onset)
        repair_run = 0  # counted up to ``run`` only: no more can be used
        while (
            repair_run < run
            and lead + repair_run < len(words)
            and not is_word(words[lead + repair_run], "function_word")
        ):
            repair_run += 1
        size = min(run, max(repair_run, 1))
        return end - size if size else None

    def same_class(self, j: int, target_class: str) -> bool:
        words = self.words
        if self.ctx.word_class(words[j], self.word_ids[j]) != target_class:
            return False
        # "make a left turn, scratch that, walk", "the first turn on the left, sorry, go right": after an
        # article, a direction or an ordinal, "turn" is a noun, not the verb a repair restarts
        if target_class != "motion" or j == 0:
            return True
        prev = words[j - 1]
        return not (prev in ("a", "an", "the", "left", "right") or self.ctx.word_class(prev) == "ordinal")

    def with_preposition(self, j: int, first: int, restart: bool) -> int:
        """A restarted question's wh-word takes along the preposition that opens the sentence: "In what
        country is..., or rather, what country does..." drops "In" too (but "a member of what government, no,
        what parliament" keeps "of")."""
        words, word_class = self.words, self.ctx.word_class
        if restart and j - 1 >= first and word_class(words[j]) == "wh":
            if word_class(words[j - 1]) == "prep" and self.ctx.opens_sentence(self.word_ids, j - 1):
                return j - 1
        return j
