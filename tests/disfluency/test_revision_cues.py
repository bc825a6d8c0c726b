"""The 2026-12-22 revision of the spec's Repairs, Hesitation and Uncertainty sections, and issue 21 item 9
(unpunctuated repeats): the spec's own examples first in each group, then wordings written here.

Each case is (text, symbols, confidences).
"""

import pytest

ACTUALLY = [
    ("turn left, actually it is easy", "L", [1.0]),  # no replacement after it: no repair
    ("go straight, actually turn right", "R", [0.75]),
    ("Head left, actually, walk down the corridor.", "U", [0.75]),
    ("turn left. Actually, turn right.", "R", [0.75]),
    ("actually it's the second left", "U L", [1.0, 1.0]),  # nothing before it
]

NEXT_SENTENCE = [
    ("Take the left. Sorry. Take the right.", "R", [0.75]),  # the spec's example
    ("Go left. No wait. Go straight.", "U", [0.75]),
    ("Sorry, it's the second left", "U L", [1.0, 1.0]),  # nothing before the term: no repair
]

NO_EDITING_TERM = [
    ("take the second, the third left", "U U L", [0.75] * 3),  # the spec's example
    ("it's the first, the second right", "U R", [0.75] * 2),
]

OR_IS_IT = [
    ("take the second left, or is it the third?", "U U L", [0.375] * 3),
    ("Take the third right, or is it the fourth?", "U U U R", [0.375] * 4),
    ("turn left, or is it right?", "R", [0.375]),
    ("take a right and then a right or is it a left and go to the end", "R L U*", [1.0, 0.375, 1.0]),
    ("turn left, or right, I'm not sure", "R", [0.375]),  # "A, or B, I'm not sure"
    ("go left or right I don't know", "R", [0.375]),
    ("take the second left or the third I think", "U U L", [0.375] * 3),
    ("turn left or right, I think left", "L R L", [1.0, 1.0, 0.5]),  # the hedge opens a new claim
    ("is it left or right?", "L R", [1.0, 1.0]),  # no hedge: two alternatives said, nothing replaced
]

PHRASE_TWICE = [
    ("turn right, turn right", "R", [0.75]),  # the spec's example
    ("go straight, go straight", "U", [0.75]),
    ("turn right, turn right again", "R R", [1.0, 1.0]),  # "again": a new action
    ("left, left", "L L", [1.0, 1.0]),  # bare direction words with a comma: two actions
    ("take the the first left", "L", [0.75]),
]

UNPUNCTUATED_REPEATS = [  # issue 21 item 9: recognised speech has no punctuation
    ("turn left then turn left then turn left", "L L L", [1.0] * 3),
    ("turn left and turn left and turn left", "L L L", [1.0] * 3),
    ("turn left turn left", "L", [0.75]),
    ("turn left turn left turn left", "L", [0.75]),
    ("turn left turn left turn left turn left turn left", "L", [0.75]),
    ("go straight go straight go straight go straight", "U", [0.75]),
    ("take the second left take the second left", "U L", [0.75, 0.75]),
    ("turn left turn left then go straight", "L U", [0.75, 1.0]),
]

HESITATION = [
    ("make the uh next right", "R", [0.5]),  # the spec's examples
    ("take the uh left, no, right", "R", [0.375]),
    ("take the, um, second left", "U L", [0.5, 0.5]),
    ("go to the ER and turn left", "L", [1.0]),  # "ER" in capitals is a place
    ("ER, turn left", "L", [1.0]),
    ("Er, turn left", "L", [0.5]),  # capitalised at a sentence start: a filler
    ("UMMM turn left", "L", [0.5]),  # no acronym: still a filler
    ("before you, um, turn left, go straight", "U L", [1.0, 0.5]),  # reordering across a filler
]

HEDGES = [
    ("take the first left I think and then go straight", "L U", [0.5, 1.0]),  # no comma, post-positioned
    ("head right, but I'm not certain", "R", [0.5]),  # trailing hedge clauses
    ("bear left, I'm not sure though", "L", [0.5]),
    ("Turn left and go straight, but I'm not certain", "L U", [1.0, 0.5]),
    ("turn left. I'm not sure though.", "L", [1.0]),  # another sentence
    ("then straight, maybe the lab is there", "U", [1.0]),  # the hedge is about the lab
    ("go straight for maybe fifty metres and turn left", "U L", [0.5, 1.0]),  # a hedge on a distance
    ("go past maybe two corners and turn left", "U U L", [0.5, 0.5, 1.0]),
    ("You go straight maybe thirty meter, then turn right", "U R", [0.5, 1.0]),
    ("walk three blocks or so, then turn left", "U U U L", [0.5, 0.5, 0.5, 1.0]),
    ("I think you go straight. Then turn left.", "U L", [0.5, 1.0]),  # the scope ends with its sentence
]

GROUPS = {
    "actually": ACTUALLY,
    "next sentence": NEXT_SENTENCE,
    "no editing term": NO_EDITING_TERM,
    "or is it": OR_IS_IT,
    "phrase twice": PHRASE_TWICE,
    "unpunctuated repeats": UNPUNCTUATED_REPEATS,
    "hesitation": HESITATION,
    "hedges": HEDGES,
}
CASES = [(group, *case) for group, cases in GROUPS.items() for case in cases]


@pytest.mark.parametrize(("group", "text", "symbols", "confidences"), CASES, ids=[c[1] for c in CASES])
def test_revision_cues(symbolizer, group, text, symbols, confidences):
    g = symbolizer(text)
    assert " ".join(g.directions) == symbols, f"{group}: {text!r}"
    assert g.confidences == pytest.approx(confidences), f"{group}: {text!r}"


def test_or_is_it_is_a_repair_and_a_hedge_on_the_repair(symbolizer):
    g = symbolizer("take the second left, or is it the third?")
    kinds = sorted((c.type, c.text) for c in g.cues)
    assert kinds == [("repair", "the second left"), ("uncertainty", "or is it")]
    assert all(c.symbols == (0, 1, 2) for c in g.cues)


def test_five_repeats_are_one_repetition_cue(symbolizer):
    g = symbolizer("turn left turn left turn left turn left turn left")
    (cue,) = g.cues
    assert cue.type == "repetition" and cue.text == "turn left turn left turn left turn left"
