"""Motions the alphabet cannot say give no symbol and an ``unresolved`` span (spec section 1, "Unresolved"):
angles, compass and page directions, floor changes, going round something. Each kind with the spec's own
examples, wordings of ours, and the cases that must stay as they were."""

import pytest

from lang2sym import Unresolved


def _unresolved(g):
    return [(u.kind, u.text) for u in g.unresolved]


@pytest.mark.parametrize(
    "text, symbols, spans",
    [
        # spec examples
        ("turn 45 degrees", [], [("angle", "turn 45 degrees")]),
        ("veer 30 degrees left", [], [("angle", "veer 30 degrees left")]),
        # the side inside the angle is no turn of its own: no L
        ("turn 45 degrees left", [], [("angle", "turn 45 degrees left")]),
        ("turn forty five degrees to your left", [], [("angle", "turn forty five degrees to your left")]),
        ("turn left about sixty degrees", [], [("angle", "turn left about sixty degrees")]),
        ("forty five degrees to the right", [], [("angle", "forty five degrees to the right")]),
        ("rotate 270 degrees to the right", [], [("angle", "rotate 270 degrees to the right")]),
        ("go straight, then turn 135 degrees right", ["U"], [("angle", "turn 135 degrees right")]),
    ],
)
def test_angles_other_than_90_and_180_are_unresolved(symbolizer, text, symbols, spans):
    g = symbolizer(text)
    assert g.directions == symbols
    assert _unresolved(g) == spans
    assert g.complete is False


@pytest.mark.parametrize(
    "text, symbols",
    [
        ("turn 90 degrees left", ["L"]),
        ("turn ninety degrees to the right", ["R"]),
        ("make a 90 degree turn to the left", ["L"]),
        ("turn 180 degrees", ["D"]),
        ("turn a hundred and eighty degrees", ["D"]),
        ("it is twenty degrees outside, go straight", ["U"]),  # degrees that measure no turn
    ],
)
def test_gateway_angles_and_other_degrees_are_not_unresolved(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.unresolved == ()
    assert g.complete is True


@pytest.mark.parametrize(
    "text, symbols, spans",
    [
        ("head north", [], [("map", "head north")]),  # spec
        ("up the page", [], [("map", "up the page")]),  # spec
        ("clockwise", [], [("map", "clockwise")]),  # spec
        ("go west then turn left", ["L"], [("map", "go west")]),
        ("walk north-east for fifty metres", [], [("map", "walk north-east")]),
        ("then due south, and take the second right", ["U", "R"], [("map", "due south")]),
        ("you come up towards the top of the page", [], [("map", "come up towards the top of the page")]),
        ("go anti-clockwise", [], [("map", "go anti-clockwise")]),
        ("head left towards the west", [], [("map", "head left towards the west")]),
        # an angle to a compass heading or bearing, "clockwise": the map kind wins (labeller's case 18)
        ("turn forty five degrees south west", [], [("map", "turn forty five degrees south west")]),
        ("turn to bearing three hundred degrees", [], [("map", "bearing three hundred degrees")]),
        ("rotate 270 degrees clockwise", [], [("map", "rotate 270 degrees clockwise")]),
        # a line on the page or the ground, with its side
        ("head diagonally across the hall", [], [("map", "head diagonally")]),
        ("now go horizontally towards your right", [], [("map", "go horizontally towards your right")]),
        # a side of a landmark is not the listener's side
        ("go to the left of the well", [], [("map", "to the left of the well")]),
        ("come out at the right-hand side of the fort", [], [("map", "the right-hand side of the fort")]),
        ("go down the hall to the right of the pictures", ["U"], [("map", "to the right of the pictures")]),
        # up/down in guidance about a map or open country is a direction there, not a floor change
        ("go down about two inches and then left", ["L"], [("map", "go down")]),
        ("come down from the mountain", [], [("map", "come down")]),
        ("go straight up towards the river", [], [("map", "go straight up")]),
    ],
)
def test_compass_and_page_directions_are_unresolved(symbolizer, text, symbols, spans):
    g = symbolizer(text)
    assert g.directions == symbols
    assert _unresolved(g) == spans


@pytest.mark.parametrize(
    "text, symbols",
    [
        # a compass word naming a place is a landmark's adjective, not a motion (the closest rule: landmarks)
        ("go to the north entrance and turn left", ["L"]),
        ("the north entrance is on your left", []),
        ("West entrance? Go straight, then turn right twice.", ["U", "R", "R"]),
        ("it's north of the lobby", []),  # a place, no motion
        ("about an inch from the bottom of the page there is a lake", []),  # a place on the page
        ("the lab is on the left side of the corridor", []),
    ],
)
def test_compass_words_that_name_a_place_are_not_unresolved(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.unresolved == ()


@pytest.mark.parametrize(
    "text, symbols, spans",
    [
        ("go down to the lobby", [], [("floor", "go down to the lobby")]),  # spec: no U
        ("up the stairs", [], [("floor", "up the stairs")]),  # spec
        ("take the lift to the third floor", [], [("floor", "take the lift to the third floor")]),  # spec
        ("go down to the basement", [], [("floor", "go down to the basement")]),
        ("go upstairs and turn right", ["R"], [("floor", "go upstairs")]),
        ("take the escalator down, then go straight", ["U"], [("floor", "take the escalator down")]),
        ("walk up one floor", [], [("floor", "walk up one floor")]),
        ("head to level 3", [], [("floor", "head to level 3")]),
        ("turn left and climb the stairs", ["L"], [("floor", "climb the stairs")]),
        # "straight" keeps its U: the floor change after it is reported
        ("go straight up the stairs", ["U"], [("floor", "up the stairs")]),
        ("come down and then left", ["L"], [("floor", "come down")]),
    ],
)
def test_floor_changes_are_unresolved(symbolizer, text, symbols, spans):
    g = symbolizer(text)
    assert g.directions == symbols
    assert _unresolved(g) == spans


@pytest.mark.parametrize(
    "text, symbols",
    [
        ("go down the hall", ["U"]),  # spec: "down" means along
        ("walk up the corridor and turn left", ["U", "L"]),
        ("go up to the end", ["U*"]),
        ("walk all the way down to the stairs", ["U*"]),  # to the stairs, not up them
        ("turn left past the lifts", ["L"]),
        ("it's upstairs", []),  # a place
        ("the lab is on this floor, go straight", ["U"]),
        ("we just come up with something", []),  # a phrasal verb, no motion
        ("go straight down to the end", ["U*"]),
        # a pointing word between up/down and an end phrase: still the end, no floor change
        ("keep going down there to the very end", ["U*"]),
        ("just head up here to the end and turn right", ["U*", "R"]),
        ("walk down there until the end of the hall", ["U*"]),
    ],
)
def test_hall_words_places_and_phrasal_verbs_are_no_floor_change(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.unresolved == ()


@pytest.mark.parametrize(
    "text, symbols, spans",
    [
        ("go round the lake", [], [("around", "go round the lake")]),  # spec
        ("go around the corner", [], [("around", "go around the corner")]),  # spec: no side
        ("curve round and then go straight", ["U"], [("around", "curve round")]),
        (
            "walk all the way round the fountain, then turn right",
            ["R"],
            [("around", "walk all the way round the fountain")],
        ),
        ("circle the pond", [], [("around", "circle the pond")]),
        # going round something with a side says which way round: still around (a corner with a side turns)
        ("go round the lake to the right", [], [("around", "go round the lake to the right")]),
        ("bend up round the side of the hill", [], [("around", "bend up round the side of the hill")]),
        ("curve it round the tree", [], [("around", "curve it round the tree")]),
    ],
)
def test_going_round_something_is_unresolved(symbolizer, text, symbols, spans):
    g = symbolizer(text)
    assert g.directions == symbols
    assert _unresolved(g) == spans


@pytest.mark.parametrize(
    "text, symbols",
    [
        ("turn around", ["D"]),
        ("turn round and take the first left", ["D", "L"]),
        ("go straight for around fifty metres", ["U"]),
        ("turn left around the corner", ["L"]),  # a side is given
        ("go around the corner to the left", ["L"]),
        ("turn all the way around", ["D"]),  # one D (labeller's case 20), not U*
        ("turn back around", ["D"]),
        ("it's just around the corner", []),  # a place
    ],
)
def test_turn_around_distances_and_sided_corners_are_not_unresolved(symbolizer, text, symbols):
    g = symbolizer(text)
    assert g.directions == symbols
    assert g.unresolved == ()


def test_an_unresolved_span_carries_its_offsets_kind_rule_and_why(symbolizer):
    text = "Go straight, then head north."
    g = symbolizer(text)
    (u,) = g.unresolved
    assert isinstance(u, Unresolved)
    assert text[u.start : u.end] == u.text == "head north"
    assert u.kind == "map" and u.rule == "unres.map.compass"
    assert "compass" in u.why
    assert g.directions == ["U"] and g.tau_h == 1.0  # tau_h is still the mean over the symbols given


def test_a_hesitation_before_an_unresolved_motion_changes_nothing_after_it(symbolizer):
    """The motion is an action phrase without symbols: the filler before it applies to it, not to "left"."""
    g = symbolizer("uh head north and then turn left")
    assert g.directions == ["L"]
    assert g.confidences == [1.0]
    assert [c.type for c in g.cues] == ["hesitation"]
    assert g.cues[0].symbols == ()


def test_a_repaired_angle_is_read_from_the_repair(symbolizer):
    g = symbolizer("turn ninety degrees to the uh turn forty five degrees to the left")
    assert g.directions == []
    assert _unresolved(g) == [("angle", "turn forty five degrees to the left")]


def test_the_record_and_the_span_group_hold_the_unresolved_spans(symbolizer):
    text = "turn left and take the stairs up"
    record = symbolizer(text).to_dict()
    assert record["complete"] is False
    assert record["symbols"] == ["L"]
    assert [(u["kind"], u["text"], u["rule"]) for u in record["unresolved"]] == [
        ("floor", "take the stairs up", "unres.floor.way")
    ]
    assert set(record["unresolved"][0]) == {"text", "start", "end", "kind", "why", "rule"}
    doc = symbolizer.nlp(text)
    group = doc.spans["lang2sym_unresolved"]
    assert [(s.text, s.label_, s.id_) for s in group] == [("take the stairs up", "floor", "unres.floor.way")]
    assert [s.label_ for s in doc.spans["lang2sym_phrases"]] == ["L"]


def test_complete_guidance_says_so(symbolizer):
    record = symbolizer("go straight and take the second left").to_dict()
    assert record["unresolved"] == [] and record["complete"] is True


def test_every_trigger_word_is_a_cue_word_of_the_gate(symbolizer):
    """The finder looks only at words of the category unresolved_cue: a trigger missing there is never
    read."""
    lexicon = symbolizer.nlp.get_pipe("lang2sym_symbolizer")._current_worker().lexicon
    gate = {w for rule in lexicon.rules.category("unresolved_cue") for w in rule.words}
    triggers = (
        "angle_unit angle_word compass page_word clockwise floor_adverb floor_way floor_level up_down "
        "map_line landmark_side around_word around_verb"
    ).split()
    missing = {c: sorted(lexicon.words(c) - gate) for c in triggers if lexicon.words(c) - gate}
    assert missing == {}
