"""Properties that hold for any input (hypothesis)."""

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ALPHABET = {"U", "L", "R", "D", "U*"}
WORDS = [
    "go",
    "straight",
    "left",
    "right",
    "turn",
    "take",
    "the",
    "second",
    "first",
    "a",
    "uh",
    "um",
    "no",
    "sorry",
    "I",
    "mean",
    "think",
    "maybe",
    "but",
    "definitely",
    "don't",
    "twice",
    "end",
    "of",
    "hall",
    "to",
    "around",
    "back",
    ",",
    ".",
    "and",
    "then",
    "before",
    "after",
    "you",
    "past",
    "two",
    "blocks",
    "on",
    "your",
    "is",
    "lab",
    "<pause",
    ".6>",
    "again",
    "another",
    "j--",
    "all",
    "way",
]
settings.register_profile(
    "lang2sym", deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
settings.load_profile("lang2sym")
guidance_like = st.lists(st.sampled_from(WORDS), max_size=25).map(" ".join)
any_text = st.text(max_size=200)


def check(g, text):
    assert g.text == text
    assert all(s.direction in ALPHABET for s in g.symbols)
    assert all(0 < s.confidence <= 1 for s in g.symbols)
    if g.symbols:
        assert math.isclose(g.tau_h, sum(g.confidences) / len(g.symbols))
    else:
        assert g.tau_h is None
    for c in g.cues:
        assert 0 <= c.start <= c.end <= len(text)
        assert text[c.start : c.end] == c.text
        assert all(0 <= s < len(g.symbols) for s in c.symbols)
    for s in g.symbols:
        assert all(0 <= k < len(g.cues) for k in s.cues)


@settings(max_examples=300)
@given(any_text)
def test_any_unicode_text(symbolizer, text):
    check(symbolizer(text), text)


@settings(max_examples=400)
@given(guidance_like)
def test_guidance_like_text(symbolizer, text):
    check(symbolizer(text), text)


@settings(max_examples=100)
@given(guidance_like)
def test_same_input_same_output(symbolizer, text):
    assert symbolizer(text) == symbolizer(text)
    assert symbolizer(text).to_dict() == symbolizer(text).to_dict()


@settings(max_examples=100)
@given(guidance_like)
def test_confidence_is_the_product_of_its_cue_categories(symbolizer, text):
    g = symbolizer(text)
    for s in g.symbols:
        kinds = {"rep" if g.cues[k].type in ("repair", "repetition") else g.cues[k].type for k in s.cues}
        expected = math.prod({"hesitation": 0.5, "rep": 0.75, "uncertainty": 0.5}[k] for k in kinds)
        assert math.isclose(s.confidence, expected)
