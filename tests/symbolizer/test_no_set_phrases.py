"""'no' in a set phrase ("no problem", "no worries", "no idea") answers or comments; it corrects nothing.

Found on template entry train_station-t0002 ("... the coffee kiosk no problem after you go along the corridor
turn right"), where it dropped a landmark as a reparandum and lowered the next symbol.
"""

import pytest


@pytest.mark.parametrize(
    "text, symbols",
    [
        ("take a left no problem then turn right", ["L", "R"]),
        ("sure, no problem, turn left then right", ["L", "R"]),
        ("go to the lobby no worries turn left", ["L"]),
        ("turn right, no worry, then go straight", ["R", "U"]),
        ("take the first left no idea after that", ["L"]),
        ("go straight no doubt about it", ["U"]),
        ("turn left no need to hurry", ["L"]),
        ("turn left no rush", ["L"]),
        ("take a right no thanks needed", ["R"]),
    ],
)
def test_no_in_a_set_phrase_is_not_an_editing_term(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.confidences == [1.0] * len(symbols)
    assert [c.type for c in g.cues] == []


@pytest.mark.parametrize(
    "text, symbols",
    [
        ("turn left no right", ["R"]),
        ("turn left no no right", ["R"]),
        ("take the second left, no, the third", ["U", "U", "L"]),
        ("go left no problem wait no go right", ["R"]),
    ],
)
def test_no_before_a_new_direction_still_repairs(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert all(c == 0.75 for c in g.confidences)
    assert "repair" in [c.type for c in g.cues]
