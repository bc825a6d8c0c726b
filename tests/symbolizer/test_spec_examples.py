"""The worked examples of the spec (section 5), verbatim."""

import pytest
from spec_examples import EXAMPLES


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
