"""Language-to-symbol rules of the spec (section 1), phenomenon by phenomenon, with our own sentences."""

import pytest

CASES = {
    # straight, and "down" meaning along
    "straight": [
        ("Walk straight ahead", ["U"]),
        ("keep going forward", ["U"]),
        ("Go down the hall", ["U"]),
        ("head up the corridor and turn right", ["U", "R"]),
        ("continue along the hallway", ["U"]),
        ("Go down to the main gallery and take a left", ["U", "L"]),
        ("walk up to the end and turn right", ["U*", "R"]),
        ("then down to the cafe", []),
        ("Straight on.", ["U"]),
    ],
    "turns": [
        ("hang a left", ["L"]),
        ("bear right", ["R"]),
        ("make a left turn", ["L"]),
        ("take a sharp right", ["R"]),
        ("go left", ["L"]),
        ("Turn to the right", ["R"]),
    ],
    "ordinals": [
        ("take the third right", ["U", "U", "R"]),
        ("the 2nd left", ["U", "L"]),
        ("Take the second turn on the left", ["U", "L"]),
        ("take the first right", ["R"]),
        ("the next left", ["L"]),
        ("take the immediate right", ["R"]),
        ("the fourth turning to the right", ["U", "U", "U", "R"]),
    ],
    "counts": [
        ("go straight past two intersections", ["U", "U"]),
        ("go past three junctions and turn left", ["U", "U", "U", "L"]),
        ("walk through 2 crossings", ["U", "U"]),
        ("go straight for a couple of blocks", ["U", "U"]),
        ("skip two turns, then go right", ["U", "U", "R"]),
        ("go straight about fifty metres", ["U"]),
    ],
    "twice": [
        ("turn left twice", ["L", "L"]),
        ("go right three times", ["R", "R", "R"]),
    ],
    "nth intersection": [
        ("at the second intersection turn left", ["U", "L"]),
        ("turn right at the third junction", ["U", "U", "R"]),
        ("after the first intersection turn left", ["U", "L"]),
        ("turn left at the corner", ["L"]),
        ("go straight, and in second corridor you make right", ["U", "U", "R"]),
    ],
    "ends": [
        ("go to the end of the hall", ["U*"]),
        ("walk all the way down", ["U*"]),
        ("go as far as you can, then turn left", ["U*", "L"]),
        ("at the end turn right", ["U*", "R"]),
        ("turn left at the end of the corridor", ["U*", "L"]),
        ("keep going until the end and then right", ["U*", "R"]),
        ("The office is at the end of the hall", []),
        ("so you go up to the end there past the lift and then turn left", ["U*", "L"]),
    ],
    "turn around": [
        ("turn around", ["D"]),
        ("go back and take the first left", ["D", "L"]),
        ("make a U-turn", ["D"]),
        ("head the other way", ["D"]),
    ],
    "reordering": [
        ("Before you go left, go straight", ["U", "L"]),
        ("turn right after you go straight", ["U", "R"]),
        ("after you pass the lift, turn left", ["L"]),
        ("go straight before you turn left", ["U", "L"]),
    ],
    "elliptical and again": [
        ("go straight, then a left", ["U", "L"]),
        ("turn left, then left again", ["L", "L"]),
        ("take a right and another right", ["R", "R"]),
        ("Straight, left, right.", ["U", "L", "R"]),
    ],
    "negation": [
        ("don't turn left", []),
        ("Don't take the first left, take the second one", ["U", "L"]),
        ("do not go straight, turn right", ["R"]),
        ("never take the first right", []),
        ("don't take the first left or the second, take the third one", ["U", "U", "L"]),
    ],
    "side locations": [
        ("It's on your left", []),
        ("the third door on the left", []),
        ("the kitchen is to the right", []),
        ("on the left-hand side", []),
        ("go straight, it's on the right side", ["U"]),
    ],
    "right as adverb": [
        ("it's right there", []),
        ("turn left right after the lift", ["L"]),
        ("the stairs are right next to the lab", []),
        ("do it right away", []),
        ("the food court's right their in front of you", []),
        ("Right, so you go straight through three crossings", ["U", "U", "U"]),
        ("Right, left, straight.", ["R", "L", "U"]),
        ("turn right at the lift", ["R"]),
        ("turn right now go straight", ["R", "U"]),
        ("go right ahead", ["U"]),
    ],
    "elaborated straight phrases": [
        ("go straight for about forty metres, past two junctions, then turn right", ["U", "U", "R"]),
        ("head straight along the hall, past the shops, all the way to the end", ["U*"]),
        ("straight down all the way", ["U*"]),
        (
            "walk all the way down this corridor, past the toilets, right to the end, and then turn left",
            ["U*", "L"],
        ),
        ("go straight, and past two junctions", ["U", "U", "U"]),
    ],
    "turn nouns": [
        ("then is right turn", ["R"]),
        ("it's a left turn after the lift", ["L"]),
    ],
    "no direction": [
        ("Sure!", []),
        ("It's that way", []),
        ("", []),
    ],
}


@pytest.mark.parametrize(
    ("text", "symbols"), [case for cases in CASES.values() for case in cases], ids=lambda v: str(v)[:40]
)
def test_symbols(sym, text, symbols):
    assert sym(text) == symbols


def test_landmarks_are_reported_not_symbolized(symbolizer):
    g = symbolizer("walk past the cafeteria towards the lab and turn left")
    assert g.directions == ["L"]
    assert [lm.text for lm in g.landmarks] == ["the cafeteria", "the lab"]
    for lm in g.landmarks:
        assert g.text[lm.start : lm.end] == lm.text


def test_until_you_see_is_a_landmark(symbolizer):
    g = symbolizer("turn left until you see the stairs")
    assert g.directions == ["L"]
    assert [lm.text for lm in g.landmarks] == ["the stairs"]


def test_symbols_keep_their_phrase_span(symbolizer):
    text = "Go straight and take the second left"
    g = symbolizer(text)
    assert [text[s.start : s.end] for s in g.symbols] == [
        "Go straight",
        "take the second left",
        "take the second left",
    ]
    assert [s.rule for s in g.symbols] == ["sym.straight", "sym.ordinal", "sym.ordinal"]


@pytest.mark.parametrize(
    ("text", "symbols"),
    [
        ("take a leftward turn", ["L"]),
        ("go leftwards", ["L"]),
        ("turn rightward", ["R"]),
        ("bear rightwards then left", ["R", "L"]),
    ],
)
def test_leftward_and_rightward_are_directions(sym, text, symbols):
    assert sym(text) == symbols


@pytest.mark.parametrize(
    ("text", "symbols"),
    [
        ("turn left twice", ["L", "L"]),
        # "twice" counts only an action of its own clause: here it counts something else
        ("Turn right at the lift, and ring the bell twice", ["R"]),
        ("Go straight, I have been there twice", ["U"]),
        ("turn left and then twice", ["L"]),
        ("Go straight. Twice.", ["U"]),
    ],
)
def test_a_count_does_not_reach_back_past_a_clause_boundary(sym, text, symbols):
    assert sym(text) == symbols
