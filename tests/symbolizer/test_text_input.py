"""What the symbolizer reads of a text: str subclasses, Unicode normalised with spans in the text as given,
and long texts read in parts (lang2sym.pipeline.text_input)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lang2sym import MAX_CHARS, Symbolizer, symbolize
from lang2sym.pipeline.text_input import PART_CHARS

PLAIN = [
    "turn left",
    "go straight and, uh, I think it's the second left",
    "Take a right uhh I mean take a left and go straight",
    "take the second right, no sorry, the third right past the kitchen",
]
INVISIBLE = ["\u200b", "\u200c", "\u200d", "\u2060", "\u00ad", "\ufeff", "\u202e", "\u202c", "\u2066"]


def fullwidth(text: str) -> str:
    return "".join(chr(ord(c) + 0xFEE0) if "!" <= c <= "~" else ("\u3000" if c == " " else c) for c in text)


def reading(g):
    return g.directions, g.confidences, [(c.type, c.rule, c.symbols) for c in g.cues]


def spans_are_the_given_texts(g) -> None:
    for item in (*g.symbols, *g.cues, *g.landmarks):
        assert g.text[item.start : item.end] == item.text
    for cue in g.cues:
        for span in (cue.repair, cue.interregnum):
            assert span is None or 0 <= span[0] <= span[1] <= len(g.text)


class Words(str):
    """A str subclass, as some libraries hand out."""


@pytest.mark.parametrize("text", [np.str_("turn left"), Words("turn left")])
def test_str_subclasses_are_guidance_text(symbolizer, text):
    g = symbolize(text)
    assert g.directions == ["L"] and type(g.text) is str
    assert [x.directions for x in symbolizer.pipe(np.array(["turn left", "go straight"]))] == [["L"], ["U"]]


@pytest.mark.parametrize("plain", PLAIN)
@pytest.mark.parametrize(
    "variant",
    [
        fullwidth,
        lambda t: t.replace(" ", "\u200b"),  # zero-width spaces between the words
        lambda t: t.replace("t", "t\u200d").replace("e", "\u00ade"),  # joiners, soft hyphens in words
        lambda t: "\u202e" + t.replace("left", "le\u2066ft") + "\u202c",  # bidi controls
        lambda t: t.replace("fi", "\ufb01"),  # the ligature fi
    ],
    ids=["fullwidth", "zero-width-spaces", "joiners", "bidi", "ligature"],
)
def test_unicode_variants_read_as_the_plain_text_with_spans_in_the_given_text(plain, variant):
    text = variant(plain)
    g, expected = symbolize(text), symbolize(plain)
    assert reading(g) == reading(expected)
    assert g.text == text
    spans_are_the_given_texts(g)
    if text != plain:
        assert g.notes and "normalised" in g.notes[0] and g.to_dict()["notes"] == list(g.notes)


@settings(max_examples=60, deadline=None)
@given(
    plain=st.sampled_from(PLAIN),
    inserts=st.lists(st.tuples(st.integers(0, 80), st.sampled_from(INVISIBLE[1:])), max_size=6),
)
def test_invisible_characters_anywhere_change_nothing_but_the_spans(plain, inserts):
    text = plain
    for at, char in sorted(inserts, reverse=True):
        text = text[:at] + char + text[at:]
    g = symbolize(text)
    assert reading(g) == reading(symbolize(plain))
    spans_are_the_given_texts(g)


def test_plain_text_gets_no_note():
    assert symbolize("go straight, then um the second left").notes == ()
    assert "notes" not in symbolize("turn left").to_dict()


def test_a_text_over_the_part_limit_is_read_in_parts_not_refused(symbolizer):
    sentence = "Take a right uhh I mean take a left and go straight. "
    text = sentence * (2 * PART_CHARS // len(sentence) + 3)
    assert len(text) > 2 * MAX_CHARS
    g = symbolizer(text)
    one = symbolizer(sentence.strip())
    n = text.count(sentence)
    assert g.directions == one.directions * n and g.confidences == one.confidences * n
    assert len(g.cues) == len(one.cues) * n
    spans_are_the_given_texts(g)
    for k, cue in enumerate(g.cues):  # the indices across parts point at each other
        assert all(k in g.symbols[s].cues for s in cue.symbols)
    assert g.tau_h == pytest.approx(one.tau_h) and "read in 3 parts" in g.notes[-1]
    assert list(symbolizer.pipe([text, "turn left"])) == [g, symbolizer("turn left")]


def test_a_long_text_without_sentence_ends_is_cut_at_whitespace(symbolizer):
    text = "turn left, then go straight, " * (PART_CHARS // 29 + 5)
    g = symbolizer(text)
    assert g.directions == ["L", "U"] * text.count("left") and "read in 2 parts" in g.notes[0]
    spans_are_the_given_texts(g)


def test_a_text_normalised_and_long(symbolizer):
    text = fullwidth("turn left. ") * (PART_CHARS // 11 + 10)
    g = symbolizer(text)
    assert len(g.notes) == 2 and g.directions == ["L"] * text.count(fullwidth("left"))
    spans_are_the_given_texts(g)


def test_the_batch_record_of_a_normalised_text_keeps_the_given_text():
    record = Symbolizer()("ｔｕｒｎ ｌｅｆｔ").to_dict()
    assert record["text"] == "ｔｕｒｎ ｌｅｆｔ" and record["phrases"][0]["text"] == "ｔｕｒｎ ｌｅｆｔ"
    assert record["fluent_text"] == "turn left"
