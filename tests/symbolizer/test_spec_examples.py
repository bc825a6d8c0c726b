"""The worked examples of the spec (section 5), verbatim."""

import pytest

EXAMPLES = [
    ("Go straight and take the second left", ["U", "U", "L"], [1, 1, 1], 1.0),
    ("Turn left and go straight", ["L", "U"], [1, 1], 1.0),
    ("Go forward till the end of the corridor and turn left", ["U*", "L"], [1, 1], 1.0),
    ("Go straight and take a right towards the kitchen on your right", ["U", "R"], [1, 1], 1.0),
    ("Take a right uhh I mean take a left and go straight", ["L", "U"], [0.375, 1], 0.6875),
    ("Go straight and err take the second left", ["U", "U", "L"], [1, 0.5, 0.5], 0.667),
    ("It's probably the first right", ["R"], [0.5], 0.5),
    ("Head left, I think, then straight on", ["L", "U"], [0.5, 1], 0.75),
    ("The lab is on your right", [], [], None),
]


@pytest.mark.parametrize(("text", "symbols", "confidence", "tau"), EXAMPLES)
def test_worked_example(symbolizer, text, symbols, confidence, tau):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.confidences == pytest.approx(confidence)
    if tau is None:
        assert g.tau_h is None
    else:
        assert g.tau_h == pytest.approx(tau, abs=5e-4)


def test_every_changed_symbol_names_its_cue(symbolizer):
    g = symbolizer("Take a right uhh I mean take a left and go straight")
    left = g.symbols[0]
    assert {g.cues[k].type for k in left.cues} == {"repair", "hesitation"}
    repair = next(c for c in g.cues if c.type == "repair")
    assert g.text[repair.start : repair.end] == "Take a right"
    assert g.text[repair.repair[0] : repair.repair[1]] == "take a left"
    assert g.text[repair.interregnum[0] : repair.interregnum[1]] == "uhh I mean"
    assert g.fluent_text == "take a left and go straight"
