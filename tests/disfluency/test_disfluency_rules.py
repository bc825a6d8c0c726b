"""The disfluency rules added for speech nobody here wrote (AMI, Disfl-QA, Map Task, SCOUT), by phenomenon.

Each group checks that the rule fires where the phenomenon is, and that it stays quiet on look-alikes that
are ordinary route guidance. Sentences in the style of the corpora are our own; see docs/evaluation.md.
"""

import pytest


def fluent(symbolizer, text):
    return symbolizer(text).fluent_text


def cues(symbolizer, text):
    return [(c.type, c.text) for c in symbolizer(text).cues]


def rules(symbolizer, text):
    return [c.rule for c in symbolizer(text).cues]


# -- repetitions: a broken-off fragment between the copies -----------------------------------------
@pytest.mark.parametrize(
    ("text", "reparandum", "clean"),
    [
        (
            "you kn you know the way",
            "you kn",
            "you know the way",
        ),  # prefix of the word the restart goes on with
        ("who wou who would go left", "who wou", "who would go left"),
        ("it's a h a required one", "a h", "it's a required one"),  # a lone letter that is not a word
    ],
)
def test_repetition_with_a_fragment_between_the_copies(symbolizer, text, reparandum, clean):
    g = symbolizer(text)
    assert [(c.type, c.text) for c in g.cues] == [("repetition", reparandum)]
    assert g.fluent_text == clean


def test_a_real_word_between_copies_is_not_a_fragment(symbolizer):
    # "big" neither starts "lift" nor is a lone letter: no "the ... the" repetition
    assert cues(symbolizer, "the big the lift is there") == []


# -- repetitions: across a comma, and longer ones ----------------------------------------------------
def test_repetition_across_a_comma(conf, symbolizer):
    assert cues(symbolizer, "for the, for the marketing") == [("repetition", "for the")]
    assert conf("take the second, the second left") == (["U", "L"], [0.75, 0.75])


@pytest.mark.parametrize("text", ["turn left, left", "go straight, straight on", "left, turn left"])
def test_a_comma_between_direction_words_still_makes_two_actions(symbolizer, text):
    assert "repetition" not in {c.type for c in symbolizer(text).cues}


def test_a_sentence_end_between_copies_is_not_a_repetition(symbolizer):
    assert cues(symbolizer, "Go left. Go left.") == []


def test_repetition_of_six_words(symbolizer):
    g = symbolizer("well I like the feel of it, I like the feel of it")
    assert [(c.type, c.text) for c in g.cues] == [("repetition", "I like the feel of it")]
    assert g.fluent_text == "well I like the feel of it"


def test_copies_do_not_pair_across_another_repair(conf):
    # The "and"s on both sides of "turn left, scratch that, turn right" are not a repetition.
    text = "Go straight and turn left, scratch that, turn right, and then straight on."
    assert conf(text) == (["U", "R", "U"], [1.0, 0.75, 1.0])


# -- "that that": grammar after a verb taking a clause, a repetition elsewhere --------------------------
@pytest.mark.parametrize("text", ["I think that that is the way", "he said that that door is locked"])
def test_that_that_after_a_clause_verb_is_grammar(symbolizer, text):
    assert "repetition" not in {c.type for c in symbolizer(text).cues}


def test_that_that_elsewhere_is_a_repetition(symbolizer):
    assert cues(symbolizer, "so that that solves it") == [("repetition", "that")]


# -- rough copies: the repair repeats the reparandum's first words, then goes another way --------------
@pytest.mark.parametrize(
    ("text", "reparandum", "clean"),
    [
        ("we should we must go left", "we should", "we must go left"),  # same class: should / must
        ("It's it is the second left", "It's", "it is the second left"),  # one word, contracted
        ("I have uh I've no idea", "I have", "I've no idea"),  # a filler at the interruption
        (
            "you're going round that you're going round the lake",
            "you're going round that",
            "you're going round the lake",
        ),
    ],
)
def test_rough_copy_without_an_editing_term(symbolizer, text, reparandum, clean):
    g = symbolizer(text)
    assert [(c.type, c.text, c.rule) for c in g.cues if c.type == "repair"] == [
        ("repair", reparandum, "rep.rough_copy")
    ]
    assert g.fluent_text == clean


def test_rough_copy_drops_the_reparandums_symbols(conf):
    assert conf("take the first the second left") == (["U", "L"], [0.75, 0.75])


@pytest.mark.parametrize(
    "text",
    [
        "I think I know the way",  # no interruption and "think"/"know" are no class
        "you go left you go right",  # a direction in the reparandum: two actions
        "Exit out the door to the left of the painting of a man.",  # prepositions chain, they do not restart
        "go past the kitchen, the lab and turn left",  # a list
    ],
)
def test_look_alikes_of_a_rough_copy(symbolizer, text):
    assert "rep.rough_copy" not in rules(symbolizer, text)


def test_go_left_you_go_right_keeps_both_turns(sym):
    assert sym("you go left you go right") == ["L", "R"]


# -- questions begun again -----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "clean"),
    [
        ("Which is What is the name of the festival?", "What is the name of the festival?"),
        ("What is er when are the committees set up?", "when are the committees set up?"),
        ("When or what did the empires rely on?", "what did the empires rely on?"),
        ("Sophocles demonstrated or uh why does Sophocles defy Creon?", "why does Sophocles defy Creon?"),
        ("When was no what date was the report published?", "what date was the report published?"),
        (
            "In what country is the Rhine longest or rather what country does it reach?",
            "what country does it reach?",
        ),
    ],
)
def test_a_question_begun_again_replaces_the_old_one(symbolizer, text, clean):
    assert fluent(symbolizer, text) == clean


def test_a_restarted_question_keeps_a_preposition_inside_the_sentence(symbolizer):
    text = "A member of what government no what parliament can introduce a bill?"
    assert fluent(symbolizer, text) == "A member of what parliament can introduce a bill?"


def test_a_wh_word_repeated_after_a_filler_is_a_repetition(symbolizer):
    assert [c.type for c in symbolizer("how uh how are we doing").cues] == ["repetition", "hesitation"]


# -- a filler between two names or two numbers -------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "clean"),
    [
        ("Where is the border of Germany er uh Bavaria?", "Where is the border of Bavaria?"),
        ("How much did they give in 2011 erm 2009?", "How much did they give in 2009?"),
    ],
)
def test_a_filler_alone_between_two_names_or_numbers_is_a_repair(symbolizer, text, clean):
    assert "rep.filler_substitution" in rules(symbolizer, text)
    assert fluent(symbolizer, text) == clean


def test_a_number_replaced_after_a_filler(conf):
    assert conf("go two uh three blocks") == (["U", "U", "U"], [0.375, 0.375, 0.375])


def test_a_filler_between_directions_is_the_next_action(conf):
    assert conf("go straight, um, left") == (["U", "L"], [1.0, 0.5])


# -- "or" as the start of an interregnum ---------------------------------------------------------------
def test_or_before_a_filler_or_a_term_is_an_interregnum(symbolizer):
    assert fluent(symbolizer, "Where did the plague or uh the famine start?") == "Where did the famine start?"
    assert fluent(symbolizer, "What type or actually which direction is it?") == "which direction is it?"


@pytest.mark.parametrize(
    "text",
    ["turn left or right at the lift", "go fifty metres or so and turn left", "the lift or the stairs"],
)
def test_or_between_alternatives_is_not_a_repair(symbolizer, text):
    assert "repair" not in {c.type for c in symbolizer(text).cues}


def test_or_or_is_a_repetition(symbolizer):
    assert cues(symbolizer, "the lift or or the stairs") == [("repetition", "or")]


def test_or_like_is_an_editing_term(symbolizer):
    assert fluent(symbolizer, "How many died in 1709 or like 1649?") == "How many died in 1649?"


# -- editing terms that only continue another ("no, tell me"), and new terms ---------------------------
def test_tell_me_continues_an_editing_term(symbolizer):
    text = "Who was her adopted mother no no tell me who owned the station?"
    assert fluent(symbolizer, text) == "who owned the station?"


@pytest.mark.parametrize("text", ["go left and tell me when you see the door", "make that left turn"])
def test_continuation_terms_alone_are_not_editing_terms(symbolizer, text):
    assert "repair" not in {c.type for c in symbolizer(text).cues}


@pytest.mark.parametrize(
    ("text", "clean"),
    [
        ("Where did the 1343 or let me say the black death start?", "Where did the black death start?"),
        (
            "What were later Chinese er more specifically Yuan emperors like?",
            "What were later Yuan emperors like?",
        ),
        ("How are they made no disregard that tell me how eggs are released?", "how eggs are released?"),
        ("When is excuse me What is the force of an atom?", "What is the force of an atom?"),
        ("Who founded, no better yet, who owns the Cubs?", "who owns the Cubs?"),
        (
            "Which direction did the English Channel or no the Rhine flow?",
            "Which direction did the Rhine flow?",
        ),
    ],
)
def test_more_editing_terms(symbolizer, text, clean):
    assert fluent(symbolizer, text) == clean


def test_instead_of_is_not_an_editing_term(symbolizer):
    assert "repair" not in {c.type for c in symbolizer("take the stairs instead of the lift").cues}


def test_instead_between_two_names_is(symbolizer):
    assert (
        fluent(symbolizer, "When Iqbal instead what did his address inspire?")
        == "what did his address inspire?"
    )


# -- where the reparandum starts ----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "clean"),
    [
        (
            "When was Ronald Robinson, no actually John Gallagher born?",
            "When was John Gallagher born?",
        ),  # name run
        (
            "What is the goal of groups like al-Qaeda, uh no, Hezbollah?",
            "What is the goal of groups like Hezbollah?",
        ),
        (
            "Which regions have non-temperate no rather temperate climates?",
            "Which regions have temperate climates?",
        ),
        (
            "What can lead to examples of no sorry lower wages?",
            "What can lead to lower wages?",
        ),  # "of" goes too
        ("How many households uh rather housing units were there?", "How many housing units were there?"),
        (
            "What was the first battle in 1760 on no I mean 1745?",
            "What was the first battle in 1745?",
        ),  # digits
    ],
)
def test_reparandum_boundaries(symbolizer, text, clean):
    assert fluent(symbolizer, text) == clean


def test_discourse_markers_before_a_term_join_the_interregnum(symbolizer):
    g = symbolizer("take the lift, oh no, the stairs")
    (repair,) = [c for c in g.cues if c.type == "repair"]
    assert repair.text == "the lift"
    assert g.text[slice(*repair.interregnum)] == "oh no"
    assert g.fluent_text == "take the stairs"


# -- editing terms that are not repairs ---------------------------------------------------------------------
def test_a_sentence_opening_apology_without_a_direction_is_not_a_repair(conf):
    text = "Maybe you go all the way to the end and then right? Sorry, I've only just got here myself."
    assert conf(text) == (["U*", "R"], [0.5, 0.5])


def test_a_sentence_opening_term_with_a_direction_still_repairs_the_last_sentence(conf):
    assert conf("Turn left. Sorry, turn right.") == (["R"], [0.75])


@pytest.mark.parametrize(
    "text", ["Walk up the stairs, turn left, wait near the bed.", "Turn left and wait next to the desk."]
)
def test_wait_before_a_place_is_an_instruction(symbolizer, text):
    assert "repair" not in {c.type for c in symbolizer(text).cues}


def test_wait_as_a_term_still_works(conf):
    assert conf("turn left, wait, right") == (["R"], [0.75])


@pytest.mark.parametrize(
    "text", ["I've no idea, go left", "you'd need no key, go left", "we found no lift, go left"]
)
def test_no_as_a_determiner_after_a_verb(symbolizer, text):
    assert "repair" not in {c.type for c in symbolizer(text).cues}


# -- fillers and what is not a filler -----------------------------------------------------------------------
@pytest.mark.parametrize("filler", ["ehm", "ugh", "ummm", "uhh", "errr", "hmmm"])
def test_more_filler_spellings(symbolizer, filler):
    g = symbolizer(f"go left, {filler}, then right")
    assert g.confidences == [1.0, 0.5]
    assert (g.cues[0].type, g.cues[0].text) == ("hesitation", filler)


@pytest.mark.parametrize("text", ["Mm-hmm, go left.", "uh-huh, go left", "uh-oh, go left"])
def test_hyphenated_backchannels_are_not_hesitations(conf, text):
    assert conf(text) == (["L"], [1.0])


@pytest.mark.parametrize(
    "text", ["so go left", "well, take the left", "you know, turn left", "okay turn left"]
)
def test_discourse_markers_are_not_hesitations(conf, text):
    assert conf(text) == (["L"], [1.0])


# -- cut-offs with a rough copy after them (Map Task style) ----------------------------------------------
def test_cut_off_then_rough_copy(symbolizer):
    g = symbolizer("and you j-- you're going round that you're going round the graveyard")
    assert [c.rule for c in g.cues] == ["rep.cutoff", "rep.rough_copy"]
    assert g.fluent_text == "and you're going round the graveyard"
