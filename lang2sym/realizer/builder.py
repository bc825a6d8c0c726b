"""The text builder: writes the guidance and its fluent version side by side, recording every span."""

from __future__ import annotations

from collections.abc import Sequence


class TextBuilder:
    """Writes the text and its fluent version side by side and returns the span of every word written."""

    def __init__(self, lowercase: bool, punctuate: bool):
        self.lowercase = lowercase
        self.punctuate = punctuate
        self.text = ""
        self.fluent = ""
        self.sentence = 0  # index of the current sentence (only real sentence marks advance it)
        self._cap = self._fcap = not lowercase

    def word(self, words: str, fluent: bool = True) -> tuple[int, int]:
        """Append ``words`` (one or more words) after a space; return their span in the text."""
        if self.lowercase:
            words = words.lower()
        if not self.punctuate:
            words = "".join(ch for ch in words if ch not in ",.!?;:")
        shown = words[0].upper() + words[1:] if self._cap else words
        self._cap = False
        if self.text and not self.text.endswith(" "):
            self.text += " "
        start = len(self.text)
        self.text += shown
        if fluent:
            fluent_words = words[0].upper() + words[1:] if self._fcap else words
            self._fcap = False
            self.fluent += (" " if self.fluent else "") + fluent_words
        return start, len(self.text)

    def punct(self, mark: str, fluent: bool = True) -> None:
        """Attach a punctuation mark to the previous word (dropped in unpunctuated voices)."""
        if not self.punctuate or not self.text:
            return
        self.text += mark
        if fluent and self.fluent and self.fluent[-1] not in ",.!?;:":
            self.fluent += mark

    def end_sentence(self, mark: str = ".") -> None:
        """End the sentence: a mark in punctuated voices; unpunctuated text stays one sentence."""
        if not self.punctuate or not self.text:
            return
        if self.text[-1] in ",;:":
            self.text = self.text[:-1]
        if self.text[-1] not in ".!?":
            self.text += mark
        if self.fluent:
            if self.fluent[-1] in ",;:":
                self.fluent = self.fluent[:-1]
            if self.fluent[-1] not in ".!?":
                self.fluent += mark
        self.sentence += 1
        self._cap = self._fcap = not self.lowercase

    def tokens(self, tokens: Sequence[str], fluent: bool = True) -> tuple[int, int]:
        """Write tokens (words and commas); return the span from the first to the last word."""
        start = end = -1
        for token in tokens:
            if token == ",":
                self.punct(",", fluent=fluent)
                continue
            if token == "next" and self.text.lower().rstrip(", ").endswith("next"):
                token = "first"  # "Next, next right" would read as a repetition
            s, e = self.word(token, fluent=fluent)
            start = s if start < 0 else start
            end = e
        return start, end
