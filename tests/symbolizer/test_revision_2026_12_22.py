"""The 2026-12-22 revision of the spec (Language to symbols, Repairs, Hesitation, Uncertainty), item by item:
the spec's own examples first in each group, then wordings of the same phenomenon written here.

Each case is (text, symbols, confidences); confidences None means only the symbols are asserted. The
`unresolved` spans of the revision (angles, compass, floors, "around") are tested with their own code.
"""

import pytest

STRAIGHT_AND_TURN_AROUND = [
    ("carry on and then turn left", "U L", None),
    ("Carry on straight and take the second left", "U U L", None),
    ("then carry on down the corridor", "U", None),
    ("keep going to the food court, then left", "U L", None),
    ("carrying on past office one, take the next right", "U R", None),
    ("double back and take the first right", "D R", None),
    ("you need to double back and go straight", "D U", None),
    ("retrace your steps, then turn left", "D L", None),
    ("go the other way and turn right", "D R", None),
    ("heading back toward the entrance, turn left", "D L", None),
    ("turning around, you take the first left", "D L", None),
    ("go back the way you came", "D", None),
    ("walk the way you came and turn right", "D R", None),
    ("the cinema's back the way you came", "", None),  # "the way you came" alone says where
    # robot commands that reverse (SCOUT's real speakers): going back the way you came
    ("okay can you move back about four feet", "D", None),
    ("move back a half a foot, then turn left", "D L", None),
    ("step back a bit and go straight", "D U", None),
]

ONE_D = [
    ("turn round and head back", "D", None),  # the spec's example
    ("turn around, go back", "D", None),
    ("turn around and go back down the corridor", "D", None),
    ("go back down the corridor and turn left", "D L", None),
    ("turn around and then turn around again", "D D", None),  # "again" makes two
    ("turn around. Turn around.", "D D", None),  # two sentences: two decisions
]

TURN_WORDINGS = [
    ("take a slight left", "L", None),
    ("make a sharp right", "R", None),
    ("take a half left then go straight", "L U", None),
    ("turn 90 degrees left", "L", None),
    ("turn ninety degrees to the right", "R", None),
    ("turn 180 degrees", "D", None),
    ("make a right there", "R", None),  # the spec's examples of "right" + there/after/away
    ("hang a right right past the lifts", "R", None),
    ("take a right away from the lifts", "R", None),
    ("turn right after the lift", "R", None),
    ("turn left straight away", "L", None),  # "straight away" = at once: no U
    ("straight away turn left", "L", None),
    ("go straight away from the desk", "U", None),
    ("go straight and hang a louie", "U L", None),
]

HOMOPHONES = [
    ("turn write", "R", None),
    ("take a write at the end", "U* R", None),
    ("take the second write", "U R", None),
    ("the bathroom is on your write", "", None),  # a side location, spelt wrong: still no symbol
    ("go left and then rite", "L R", None),
    ("turn rite i mean left", "L", [0.75]),
    ("turn left sorry write then left", "R L", [0.75, 1.0]),
    ("write it down and turn left", "L", None),  # not where a direction stands
    ("you have to write to the office", "", None),
    ("go straight past too junctions and turn left", "U U L", None),  # "too" for two before a count noun
]

SIDE_ENTRIES = [
    ("go through the doorway on your right", "R", None),  # the spec's examples
    ("go into the room on your left", "L", None),
    ("take the door on the left", "L", None),
    ("it's the door on your left", "", None),
    ("pass the lift on your left", "", None),
    ("walk into the big meeting room on your right", "R", None),
    ("enter the room on your right", "R", None),
    ("go in through the double doors on the left", "L", None),
    ("go past the door on your left", "", None),
    ("go into the corridor with the lifts on your left", "", None),  # the side says where the lifts are
    ("enter the hallway to the right of the oven", "", None),  # the oven's side, not yours
    ("you go left side after the stairs", "L", None),  # "left side" after a motion verb: toward it
    ("you go straight, then right side", "U R", None),
    ("you go in right side", "R", None),
    ("you will see on right side the gallery", "", None),
]

ORDINAL_WAYS = [
    ("it's the third hallway on the right", "U U R", None),  # the spec's example
    ("take the second turning on the left", "U L", None),
    ("the second corridor on the right", "U R", None),
    ("it's the first junction on your left", "L", None),
    ("take the last left", "U* L", None),
    ("it's the last right", "U* R", None),
    ("take the very last turning on the right", "U* R", None),
    ("at the last junction turn left", "U* L", None),
    ("it's the last door on the right", "", None),  # a door is a side location
]

NEXT_AFTER_NEGATION = [
    ("not this right but the next one", "U R", None),  # the spec's example
    ("don't take this left, take the next one", "U L", None),
    ("don't take the second left, take the next one", "U U L", None),
    ("don't take the first left, take the second one", "U L", None),  # "second" counts from here
]

SEQUENCE_MARKERS = [
    ("first go straight, second turn left", "U L", None),  # the spec's examples
    ("after, turn right", "R", None),
    ("walk ahead and after you turn left", "U L", None),
    ("First, turn right. Second, go straight.", "R U", None),
    ("firstly go straight and finally turn left", "U L", None),
    ("go straight. After, turn right", "U R", None),
    ("go straight and then after you turn left", "U L", None),
    ("turn right after you go straight", "U R", None),  # "after you X" after a main clause still reorders
    ("turn right, after you go straight", "U R", None),
    ("You'll be turning left, but only after you've walked straight along", "U L", None),
]

COUNTS = [
    ("skip two and take the third right", "U U R", None),  # the spec's example
    ("skip two turns and take the third right", "U U R", None),
    ("ignore two turnings, then take the third left", "U U L", None),
    ("skip two turns and take the next right", "U U R", None),  # the next after the skipped two
    ("go past like two corners and turn left", "U U L", None),  # a hedge or filler inside a count
    ("go past um two corners and turn left", "U U L", [0.5, 0.5, 1.0]),
    ("carry on past, um, three junctions", "U U U", [0.5, 0.5, 0.5]),
    ("walk for about three blocks, then turn left", "U U U L", None),
]

STRAIGHT_TO_END = [
    ("head straight, and at the end go right", "U* R", None),  # the spec's example
    ("go straight and at the end turn left", "U* L", None),
    ("go straight and turn left at the end", "U* L", None),
    ("straight on again, and they're at the end", "U*", None),
    ("go straight. At the end turn left", "U U* L", None),  # another sentence
    ("straight on at the far end of the shops, then turn right", "U R", None),  # goes straight *there*
    ("turn right after you go straight, and it's the door at the end", "U R", None),
]

TURN_INTO_WAY = [
    ("turn left down the main hallway", "L", None),
    ("take a left up the little corridor", "L", None),
    ("you turn right along the upper concourse, then left", "R L", None),
    ("turn left and go down the hall", "L U", None),  # a new phrase: two decisions
]

NOT_NEGATING = [
    ("it's not too far go straight and turn left", "U L", None),
    ("not hard just turn left", "L", None),  # the spec's "not hard"
    ("it's not far, turn right", "R", None),
    ("don't turn left", "", None),  # a "not" that negates a direction still removes it
    ("never go straight, turn right", "R", None),
]

LEAVE_VERB = [
    ("once you've left the lift, turn right", "R", None),
    ("once youve left the lounge turn right", "R", None),
    ("Dad left his bike there, so turn right", "R", None),
    ("after you have left the lift turn right", "R", None),
    ("make a left its the quiet room", "L", None),  # "its" for "it's": a turn after "make a"
    ("and then left it's the last door", "L", None),
]

GROUPS = {
    "straight and turn around": STRAIGHT_AND_TURN_AROUND,
    "one D": ONE_D,
    "turn wordings": TURN_WORDINGS,
    "homophones": HOMOPHONES,
    "side entries": SIDE_ENTRIES,
    "ordinal ways": ORDINAL_WAYS,
    "next after negation": NEXT_AFTER_NEGATION,
    "sequence markers": SEQUENCE_MARKERS,
    "counts": COUNTS,
    "straight to end": STRAIGHT_TO_END,
    "turn into a way": TURN_INTO_WAY,
    "not negating": NOT_NEGATING,
    "leave as a verb": LEAVE_VERB,
}
CASES = [(group, *case) for group, cases in GROUPS.items() for case in cases]


@pytest.mark.parametrize(("group", "text", "symbols", "confidences"), CASES, ids=[c[1] for c in CASES])
def test_revision_symbols(symbolizer, group, text, symbols, confidences):
    g = symbolizer(text)
    assert " ".join(g.directions) == symbols, f"{group}: {text!r}"
    if confidences is not None:
        assert g.confidences == pytest.approx(confidences)


def test_a_side_entry_says_which_rule_made_it(symbolizer):
    (symbol,) = symbolizer("go through the doorway on your right").symbols
    assert symbol.rule == "sym.side_entry" and symbol.text == "go through the doorway on your right"


def test_the_last_turn_is_one_phrase_with_its_u_star(symbolizer):
    g = symbolizer("take the last left")
    assert [s.text for s in g.symbols] == ["take the last left"] * 2
