"""Cues and per-symbol confidence (spec section 2): repairs, repetitions, hesitations, uncertainty scope."""

import pytest


def cue_types(g):
    return [(c.type, c.text) for c in g.cues]


# -- repairs: every editing term of the spec ------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "symbols", "confidence"),
    [
        ("take a left, I mean, a right", ["R"], [0.75]),
        ("turn left I meant right", ["R"], [0.75]),
        ("take a left, no, a right", ["R"], [0.75]),
        ("go left no no right", ["R"], [0.75]),
        ("go left, no-no, right", ["R"], [0.75]),
        ("turn right, sorry, left", ["L"], [0.75]),
        ("take the first right, wait, the first left", ["L"], [0.75]),
        ("go left, actually right", ["R"], [0.75]),
        ("take the second left or rather the third left", ["U", "U", "L"], [0.75, 0.75, 0.75]),
        ("turn left, rather, right", ["R"], [0.75]),
        ("go right, scratch that, go left", ["L"], [0.75]),
        ("turn left, oops, right", ["R"], [0.75]),
        ("take a right, my bad, a left", ["L"], [0.75]),
        ("the second, sorry, the third right", ["U", "U", "R"], [0.75, 0.75, 0.75]),
        ("second left, no wait, third", ["U", "U", "L"], [0.75, 0.75, 0.75]),
        ("go straight, sorry, turn left", ["L"], [0.75]),
        ("Turn left. Sorry, turn right.", ["R"], [0.75]),
        ("go left rather take a right", ["R"], [0.75]),
        ("Take a right, wait, a left", ["L"], [0.75]),
        ("take a right, wait a second, a left", ["L"], [0.75]),
        ("make a left turn, scratch that, walk forward", ["U"], [0.75]),
        # the nearest direction is replaced, and no earlier action past "then"
        (
            "take the second left then make the second right, my bad, left",
            ["U", "L", "U", "L"],
            [1, 1, 0.75, 0.75],
        ),
        ("go left and then left sorry right", ["L", "R"], [1, 0.75]),
        ("take a left and then the first right i meant left again", ["L", "L"], [1, 0.75]),
        ("take a left after that go left rather take a right", ["L", "R"], [1, 0.75]),
        ("make the first turn on the left, sorry, go right", ["R"], [0.75]),
    ],
)
def test_editing_terms(conf, text, symbols, confidence):
    assert conf(text) == (symbols, confidence)


def test_reparandum_is_dropped_and_spans_point_into_the_text(symbolizer):
    text = "take a left, no, a right and go straight"
    g = symbolizer(text)
    (repair,) = [c for c in g.cues if c.type == "repair"]
    assert text[repair.start : repair.end] == "a left"
    assert text[slice(*repair.repair)] == "a right"
    assert text[slice(*repair.interregnum)] == "no"
    assert repair.rule == "et.no"
    assert repair.symbols == (0,)
    assert g.fluent_text == "take a right and go straight"


@pytest.mark.parametrize(
    "text",
    [
        "Sorry, it's the second left",
        "No, it's the second left",
        "Actually, take the second left",
        "Wait, take the second left",
        "I mean, take the second left",
    ],
)
def test_editing_term_without_a_phrase_before_it_is_not_a_repair(conf, text):
    assert conf(text) == (["U", "L"], [1.0, 1.0])


@pytest.mark.parametrize(
    "text",
    [
        "there is no lift, take the second left",
        "wait for the lift and take the second left",
        "it's actually the second left",
        "take the second left rather than the first",
    ],
)
def test_words_that_only_look_like_editing_terms(symbolizer, text):
    g = symbolizer(text)
    assert "repair" not in {c.type for c in g.cues}
    assert g.directions == ["U", "L"]


def test_filler_in_the_interregnum_is_a_hesitation_on_the_repair(conf):
    assert conf("take a right, um, I mean, a left") == (["L"], [0.375])


# -- repetitions ------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "symbols", "confidence"),
    [
        ("take the the first left", ["L"], [0.75]),
        ("go go straight", ["U"], [0.75]),
        ("turn left left", ["L"], [0.75]),
        ("take the, uh, the second right", ["U", "R"], [0.375, 0.375]),
        ("go straight and take the the second left", ["U", "U", "L"], [1.0, 0.75, 0.75]),
    ],
)
def test_repetitions(conf, text, symbols, confidence):
    assert conf(text) == (symbols, confidence)


def test_a_repetition_into_a_reparandum_goes_with_it(symbolizer):
    g = symbolizer("take the the second left, no, the third")
    assert g.directions == ["U", "U", "L"] and g.confidences == [0.75] * 3
    assert [c.type for c in g.cues] == ["repetition", "repair"]
    assert g.fluent_text == "take the third"


def test_repetition_cue_spans(symbolizer):
    text = "take the the first left"
    g = symbolizer(text)
    (rep,) = g.cues
    assert (rep.type, text[rep.start : rep.end], text[slice(*rep.repair)]) == ("repetition", "the", "the")
    assert g.fluent_text == "take the first left"


@pytest.mark.parametrize(
    ("text", "symbols"),
    [
        ("turn left, left again", ["L", "L"]),
        ("left, left", ["L", "L"]),
        ("turn left, then another left", ["L", "L"]),
    ],
)
def test_comma_again_another_make_two_actions(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.confidences == [1.0] * len(symbols)


@pytest.mark.parametrize(
    ("text", "repetition"),
    [
        ("turn left after that, that's the lab", False),
        ("it's it's the second left", True),
        ("that that's the lab", False),
        ("don't don't turn left", True),
    ],
)
def test_a_word_and_its_contraction_are_not_a_repetition(symbolizer, text, repetition):
    assert any(c.type == "repetition" for c in symbolizer(text).cues) == repetition


def test_two_fillers_are_not_a_repetition(symbolizer):
    g = symbolizer("um um go left")
    assert [c.type for c in g.cues] == ["hesitation", "hesitation"]
    assert g.confidences == [0.5]


# -- hesitation placement ------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "symbols", "confidence"),
    [
        ("uh go straight and take the second left", ["U", "U", "L"], [0.5, 1, 1]),
        ("go straight and take the second left um", ["U", "U", "L"], [1, 1, 1]),
        ("go straight, um, uh, then left", ["U", "L"], [1, 0.5]),
        ("take the, um, second left", ["U", "L"], [0.5, 0.5]),
        ("go straight erm and then right", ["U", "R"], [1, 0.5]),
        ("Hmm. Go left.", ["L"], [0.5]),
        # a place and its turn are one phrase, comma or not
        ("um, after the second intersection, turn right", ["U", "U", "R"], [0.5, 0.5, 0.5]),
        ("er at the end of the hall, turn left", ["U*", "L"], [0.5, 0.5]),
    ],
)
def test_hesitation_applies_to_the_next_phrase(conf, text, symbols, confidence):
    assert conf(text) == (symbols, confidence)


@pytest.mark.parametrize(
    "filler", ["uh", "uhh", "um", "umm", "er", "err", "erm", "hmm", "mm", "ah", "eh", "Uhm", "UMMM"]
)
def test_filler_spellings(symbolizer, filler):
    g = symbolizer(f"go left, {filler}, then right")
    assert g.confidences == [1.0, 0.5]
    assert g.cues[0].type == "hesitation" and g.cues[0].text == filler


@pytest.mark.parametrize(
    ("text", "confidence"),
    [
        ("move forward <pause 1.93> turn left", [1.0, 0.5]),
        ("move forward <pause .28> turn left", [1.0, 1.0]),
        ("move forward <pause> turn left", [1.0, 0.5]),
    ],
)
def test_transcribed_pauses(symbolizer, text, confidence):
    g = symbolizer(text)
    assert g.directions == ["U", "L"]
    assert g.confidences == confidence
    assert "<" not in g.fluent_text


@pytest.mark.parametrize(
    ("mark", "min_pause_s", "counts"),
    [
        ("<pause .5>", 0.5, True),  # the threshold itself counts
        ("<pause 0.50 s>", 0.5, True),
        ("<pause .49>", 0.5, False),
        ("<pause .3>", 0.3, True),
        ("<pause .29>", 0.3, False),
        ("<pause .5>", 0.51, False),
        ("<pause>", 5.0, True),  # no duration: noticeable enough to be marked
    ],
)
def test_pause_threshold_boundary(mark, min_pause_s, counts):
    from lang2sym import Symbolizer, TrustConfig

    g = Symbolizer(TrustConfig(min_pause_s=min_pause_s))(f"go straight {mark} turn left")
    assert g.confidences == ([1.0, 0.5] if counts else [1.0, 1.0])
    assert [c.type for c in g.cues] == (["hesitation"] if counts else [])
    assert g.fluent_text == "go straight turn left"  # a short pause is dropped, never a word


def test_pause_threshold_of_the_component_factory():
    import spacy

    import lang2sym.pipeline.components  # noqa: F401

    nlp = spacy.blank("en")
    nlp.add_pipe("lang2sym_hesitation", config={"trust": {"min_pause_s": 0.3}})
    kinds = [h.category for h in nlp("go <pause .3> left <pause .29> now")._.l2s_hesitations]
    assert kinds == ["pause"]


def test_pause_threshold_is_configurable():
    from lang2sym import Symbolizer, TrustConfig

    g = Symbolizer(TrustConfig(min_pause_s=0.2))("move forward <pause .28> turn left")
    assert g.confidences == [1.0, 0.5]
    assert g.cues[0].pause_s == pytest.approx(0.28)


# -- uncertainty scope ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "symbols", "confidence"),
    [
        # pre-positioned: to the end of the sentence
        ("I think you go straight and take the second left", ["U", "U", "L"], [0.5, 0.5, 0.5]),
        ("go straight. Maybe the next left", ["U", "L"], [1, 0.5]),
        ("go left and then I guess the second right. Then straight.", ["L", "U", "R", "U"], [1, 0.5, 0.5, 1]),
        # post-positioned: the one phrase before it
        ("take the second left, I think, and go straight", ["U", "L", "U"], [0.5, 0.5, 1]),
        ("turn right probably.", ["R"], [0.5]),
        ("go straight, I believe, then left", ["U", "L"], [0.5, 1]),
        ("Take the first left I'm not sure", ["L"], [0.5]),
        ("go left, then right again, probably.", ["L", "R"], [1, 0.5]),
        ("Straight down to the corner, I think, then turn right", ["U", "R"], [0.5, 1]),
        ("go straight past the lift, I believe, and turn left", ["U", "L"], [0.5, 1]),
        ("at the second intersection, go right, I suppose. Then head right.", ["U", "R", "R"], [0.5, 0.5, 1]),
        # "but" and boosters end the scope
        ("I'm not sure, but take the second left", ["U", "L"], [1, 1]),
        ("maybe left, but definitely straight after", ["L", "U"], [0.5, 1]),
        ("perhaps turn left and definitely go straight", ["L", "U"], [0.5, 1]),
        ("it might be the first right, for sure the lift after", ["R"], [0.5]),
        # not cues
        ("you should turn left", ["L"], [1]),
        ("you could turn left", ["L"], [1]),
        ("you must turn left", ["L"], [1]),
    ],
)
def test_uncertainty_scope(conf, text, symbols, confidence):
    assert conf(text) == (symbols, confidence)


@pytest.mark.parametrize(
    "cue",
    [
        "probably",
        "maybe",
        "perhaps",
        "possibly",
        "presumably",
        "likely",
        "I think",
        "I believe",
        "I guess",
        "I suppose",
        "I'm not sure",
        "if I remember correctly",
        "if I recall",
        "if I'm not mistaken",
    ],
)
def test_hedge_cues(symbolizer, cue):
    g = symbolizer(f"{cue} you take the second left")
    assert g.confidences == [0.5, 0.5]
    assert g.cues[0].type == "uncertainty"


def test_each_category_applies_once(conf):
    # hesitation + repair + uncertainty: A_rep * A_hes * A_unc
    assert conf("I think take a right, uh, I mean a left") == (["L"], [0.1875])
    # two hedges on one symbol: A_unc once
    assert conf("maybe, I think, the first left") == (["L"], [0.5])


def test_affect_values_are_configurable():
    from lang2sym import Symbolizer, TrustConfig

    s = Symbolizer(TrustConfig(a_hes=0.9, a_rep=0.6, a_unc=0.3))
    assert [round(c, 4) for c in s("take a right, uh, I mean a left, probably").confidences] == [
        round(0.9 * 0.6 * 0.3, 4)
    ]


# -- cut-off words ----------------------------------------------------------------------------------
def test_cut_off_word_is_a_repair(symbolizer):
    g = symbolizer("go str-- go straight")
    assert g.directions == ["U"]
    assert any(c.type == "repair" and c.text == "go str--" for c in g.cues)
    assert g.fluent_text == "go straight"


def test_cut_off_word_alone(symbolizer):
    g = symbolizer("turn le-- right")
    assert g.directions == ["R"] and g.confidences == [0.75]
    assert g.fluent_text == "turn right"


@pytest.mark.parametrize(
    ("text", "cue"),
    [
        ("I'm not sure, turn left", "I'm not sure"),  # holds "not sure"
        ("I am not sure, turn left", "I am not sure"),
        ("most likely you turn left", "most likely"),  # holds "likely"
        ("it seems you turn left", "it seems"),  # holds "seems"
    ],
)
def test_a_hedge_inside_a_matched_hedge_is_not_another_cue(nlp, text, cue):
    doc = nlp(text)
    assert [doc[h.start : h.end].text for h in doc._.l2s_scope_cues] == [cue]


# -- "I mean": an editing term, unless "mean" is the verb with its own object -------------------------
@pytest.mark.parametrize(
    "text",
    [
        "go left, I mean it",
        "go right, I mean that",
        "Turn left. I mean it.",
        "turn left, I meant to tell you, the lift is broken",  # "to" + a verb: an intention
        "go left, I mean to go there first",
    ],
)
def test_i_mean_with_its_own_object_is_not_an_editing_term(symbolizer, text):
    g = symbolizer(text)
    assert g.cues == () and set(g.confidences) == {1.0}


@pytest.mark.parametrize(
    ("text", "symbols"),
    [
        # "to" opening a direction or a place: "mean" takes no such phrase, so the repair starts there
        ("go left I mean to the right", ["R"]),
        ("turn left, I meant to your right", ["R"]),
        ("go left I mean to left", ["L"]),
        ("take the second right I mean to the left", ["U", "L"]),
        ("go straight I mean to the end", ["U*"]),
        ("go right, I mean left", ["L"]),
        ("turn left, I mean to say, right", ["R"]),  # "I mean to say" is the term itself
    ],
)
def test_i_mean_to_a_direction_is_a_repair(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert set(g.confidences) == {0.75}
    (repair,) = g.cues
    assert repair.type == "repair" and repair.rule == "et.i_mean"
    assert g.text[slice(*repair.interregnum)].startswith("I mean")
