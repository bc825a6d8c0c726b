"""An interpolated Kneser-Ney trigram model of a text, written in the ARPA back-off format pocketsphinx reads.

pocketsphinx's own builder (``pocketsphinx.lm.ArpaBoLM``) backs off with a fixed discount mass; on the
route-guidance dev set Kneser-Ney smoothing gave fewer word errors (benchmarks/audio.py, docs/audio.md).
Kneser-Ney (Chen & Goodman 1998): absolute discounting with one discount per order, D = n1 / (n1 + 2 n2)
(n1, n2: how many n-grams were seen once, twice), lower orders estimated from how many different words
precede an n-gram rather than how often it occurs, and every order interpolated with the one below. In
ARPA form a seen n-gram carries its interpolated probability and each context the weight its unseen
continuations back off with, so each conditional distribution sums to one.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable
from typing import TextIO

START, END = "<s>", "</s>"


def _discount(counts: Iterable[int]) -> float:
    values = list(counts)
    once, twice = values.count(1), values.count(2)
    # kept inside (0.1, 0.9) so that a tiny text still leaves mass for unseen words
    return min(0.9, max(0.1, once / (once + 2 * twice))) if once + twice else 0.5


class KneserNey:
    """The trigram model of ``sentences`` (each a list of words; <s> and </s> are added)."""

    def __init__(self, sentences: Iterable[list[str]]):
        self.trigrams: dict[tuple[str, str, str], int] = defaultdict(int)
        bigrams: dict[tuple[str, str], int] = defaultdict(int)
        for sentence in sentences:
            words = [START, *sentence, END]
            for i in range(1, len(words)):
                bigrams[words[i - 1], words[i]] += 1
                if i >= 2:
                    self.trigrams[words[i - 2], words[i - 1], words[i]] += 1
        # lower orders count the different words before an n-gram ("continuation counts"), except after
        # <s>, which nothing precedes
        preceded: dict[tuple[str, str], int] = defaultdict(int)
        for _, v, w in self.trigrams:
            preceded[v, w] += 1
        self.bigrams = {vw: (c if vw[0] == START else preceded[vw]) for vw, c in bigrams.items()}
        self.unigrams: dict[str, int] = defaultdict(int)
        for _, w in bigrams:
            self.unigrams[w] += 1
        self.vocabulary = sorted({START, *self.unigrams})
        self._estimate()

    def _estimate(self) -> None:
        d1, d2, d3 = (_discount(c.values()) for c in (self.unigrams, self.bigrams, self.trigrams))
        total = sum(self.unigrams.values())
        uniform = d1 * len(self.unigrams) / total / (len(self.vocabulary) - 1)  # <s> is never predicted
        self.p1 = {w: max(c - d1, 0) / total + uniform for w, c in self.unigrams.items()}
        self.p2, self.bow1 = self._interpolated(self.bigrams, d2, lambda vw: self.p1[vw[-1]])
        self.p3, self.bow2 = self._interpolated(self.trigrams, d3, self._bigram)

    @staticmethod
    def _interpolated(counts: dict, discount: float, lower) -> tuple[dict, dict]:
        """Interpolated probabilities of the seen n-grams and the back-off weight of each context."""
        context_total: dict[tuple, int] = defaultdict(int)
        context_types: dict[tuple, int] = defaultdict(int)
        for gram, c in counts.items():
            context_total[gram[:-1]] += c
            context_types[gram[:-1]] += 1
        weight = {ctx: discount * context_types[ctx] / total for ctx, total in context_total.items()}
        probs = {
            gram: max(c - discount, 0) / context_total[gram[:-1]] + weight[gram[:-1]] * lower(gram[1:])
            for gram, c in counts.items()
        }
        return probs, weight

    def _bigram(self, vw: tuple[str, str]) -> float:
        """P(w | v) for any v, w: seen, or backed off to the unigram."""
        seen = self.p2.get(vw)
        return seen if seen is not None else self.bow1.get(vw[:1], 1.0) * self.p1[vw[1]]

    def write_arpa(self, out: TextIO) -> None:
        def log(x: float) -> str:
            return f"{math.log10(x):.6f}"

        out.write(f"\\data\\\nngram 1={len(self.vocabulary)}\nngram 2={len(self.p2)}\n")
        out.write(f"ngram 3={len(self.p3)}\n\n\\1-grams:\n")
        for w in self.vocabulary:
            prob = "-99.000000" if w == START else log(self.p1[w])
            bow = self.bow1.get((w,))
            out.write(f"{prob}\t{w}" + (f"\t{log(bow)}" if bow else "") + "\n")
        out.write("\n\\2-grams:\n")
        for vw in sorted(self.p2):
            bow = self.bow2.get(vw)
            out.write(f"{log(self.p2[vw])}\t{' '.join(vw)}" + (f"\t{log(bow)}" if bow else "") + "\n")
        out.write("\n\\3-grams:\n")
        for uvw in sorted(self.p3):
            out.write(f"{log(self.p3[uvw])}\t{' '.join(uvw)}\n")
        out.write("\n\\end\\\n")
