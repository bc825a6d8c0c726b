"""Rules declare their scope (direction, max_scope, terminated_by) and the code reads it; the word lists of
the grammar are lexicon categories that a rule file can change."""

import pytest

from lang2sym import RuleError, RuleSet, Symbolizer
from lang2sym.rules.categories import SCOPED, WORD_SETS, Scope
from lang2sym.rules.ruleset import Rule


def changed(rule_id: str, **keys) -> Symbolizer:
    """A Symbolizer whose rule ``rule_id`` has these keys changed (None drops a key)."""
    rules = RuleSet.default()
    data = rules.remove(rule_id).to_dict()
    data.update(keys)
    rules.add({k: v for k, v in data.items() if v is not None})
    return Symbolizer(rules=rules)


def adding(rule: dict) -> Symbolizer:
    rules = RuleSet.default()
    rules.add(rule)
    return Symbolizer(rules=rules)


@pytest.mark.parametrize(
    ("line", "message"),
    [
        (
            '{"id": "x.a", "category": "direction", "words": ["x"], "direction": "forward"}',
            "key 'direction' is for",
        ),
        ('{"id": "x.a", "category": "ordinal", "words": ["x"], "max_scope": 2}', "key 'max_scope' is for"),
        ('{"id": "x.a", "category": "filler", "words": ["x"], "direction": "backward"}', "not one a filler"),
        ('{"id": "x.a", "category": "uncertainty", "words": ["x"], "direction": "sideways"}', "directions:"),
        ('{"id": "x.a", "category": "uncertainty", "words": ["x"], "max_scope": 0}', "at least 1"),
        (
            '{"id": "x.a", "category": "uncertainty", "words": ["x"], "max_scope": "2"}',
            "key 'max_scope' has type",
        ),
        ('{"id": "x.a", "category": "booster", "words": ["x"], "max_scope": 2}', "means nothing"),
        ('{"id": "x.a", "category": "uncertainty", "words": ["x"], "terminated_by": ["vibes"]}', "'vibes'"),
        (
            '{"id": "x.a", "category": "uncertainty", "words": ["x"], "terminated_by": "but"}',
            "has type string",
        ),
    ],
)
def test_bad_scope_keys_name_file_line_and_key(tmp_path, line, message):
    path = tmp_path / "rules.jsonl"
    path.write_text('{"id": "unc.ok", "category": "uncertainty", "words": ["ok"]}\n' + line + "\n")
    with pytest.raises(RuleError) as err:
        RuleSet.from_disk(path)
    assert f"{path}:2" in str(err.value) and message in str(err.value)


def test_every_shipped_cue_rule_states_its_scope_and_round_trips():
    rules = RuleSet.default()
    scoped = [r for r in rules if r.category in SCOPED]
    assert scoped and all(r.direction is not None for r in scoped)
    for rule in scoped:
        assert Rule.from_dict(rule.to_dict()).scope == rule.scope
    assert rules["unc.probably"].scope == Scope("bidirectional", None, ("booster", "scope_end"))
    assert rules["et.no"].scope == Scope("backward", 8, ("clause_connective",))
    assert rules["lex.dir.left"].scope is None  # the direction lexicon has no scope


def test_a_rule_without_scope_keys_has_its_category_default():
    rule = Rule.from_dict({"id": "unc.x", "category": "uncertainty", "words": ["x"], "max_scope": 2})
    assert rule.scope == Scope("bidirectional", 2, ("booster", "scope_end"))


# -- the code reads the scope ------------------------------------------------------------------------
def conf(symbolizer, text):
    g = symbolizer(text)
    return g.directions, g.confidences


@pytest.mark.parametrize(
    ("rule_id", "keys", "text", "shipped", "declared"),
    [
        # a hedge that always looks back hedges the phrase before it, not the one after
        ("unc.probably", {"direction": "backward"}, "Go left, maybe turn right", [1.0, 0.5], [0.5, 1.0]),
        # one that never does hedges what follows, even when post-positioned
        (
            "unc.probably",
            {"direction": "forward"},
            "Head left, maybe, then straight on",
            [0.5, 1.0],
            [1.0, 0.5],
        ),
        ("unc.i_think", {"max_scope": 1}, "I think you go left and then right", [0.5, 0.5], [0.5, 1.0]),
        ("unc.probably", {"terminated_by": []}, "maybe go left but then right", [0.5, 1.0], [0.5, 0.5]),
        ("hes.um", {"max_scope": 2}, "um go left then right", [0.5, 1.0], [0.5, 0.5]),
    ],
)
def test_declared_scope_of_hedges_and_hesitations(symbolizer, rule_id, keys, text, shipped, declared):
    assert conf(symbolizer, text)[1] == shipped
    assert conf(changed(rule_id, **keys), text)[1] == declared


def test_editing_term_reach_and_its_stops_come_from_the_rule(symbolizer):
    # "right" replaces the nearest direction word: within 8 words "left"; within 2 only the words just before
    text = "take the second left at the lift sorry right"
    assert conf(symbolizer, text) == (["U", "R"], [0.75, 0.75])
    assert conf(changed("et.sorry", max_scope=2), text) == (["U", "L"], [0.75, 0.75])
    # "then" (a clause connective) stops the look back: the repair restarts "go straight", not "turn left"
    text = "turn left then go straight sorry turn right"
    assert conf(symbolizer, text) == (["L", "R"], [1.0, 0.75])
    assert conf(changed("et.sorry", terminated_by=[]), text) == (["R"], [0.75])


def test_cutoff_reach_comes_from_the_rule(symbolizer):
    text = "turn to the j-- turn left"
    assert [c.text for c in symbolizer(text).cues] == ["turn to the j--"]  # the restart repeats "turn"
    assert [c.text for c in changed("rep.cutoff", max_scope=2)(text).cues] == ["j--"]


# -- word lists are categories ------------------------------------------------------------------------
def test_one_word_categories_are_sets_of_normalised_words(nlp):
    lexicon = nlp.get_pipe("lang2sym_symbolizer").lexicon
    assert lexicon.words("clause_word") == {"and", "then", "than", "but", "so", "or", "because"}
    assert lexicon.words("article") == {"a", "an", "the"}
    assert "side_tail" not in WORD_SETS  # a phrase category: "-hand side" is three tokens


@pytest.mark.parametrize(
    ("rule", "text", "shipped", "added"),
    [
        # only "before"/"after" reorder; "once" as a clause preposition does too
        (
            {"id": "t.once", "category": "clause_preposition", "words": ["once"]},
            "turn left once you go straight",
            ["L", "U"],
            ["U", "L"],
        ),
        # "the second left corner" becomes a side location once "corner" may follow a direction there
        (
            {"id": "t.corner", "category": "side_tail", "words": ["corner"]},
            "take the second left corner",
            ["U", "L"],
            [],
        ),
    ],
)
def test_a_word_added_to_a_grammar_category_changes_the_grammar(symbolizer, rule, text, shipped, added):
    assert symbolizer(text).directions == shipped
    assert adding(rule)(text).directions == added


def test_clause_words_are_read_by_the_rough_copy_search(symbolizer):
    text = "we should while we must go left"
    assert [c.type for c in symbolizer(text).cues] == ["repair"]  # "we should" is begun again
    # a clause word inside the first attempt means it was no attempt at the same clause
    assert adding({"id": "t.while", "category": "clause_word", "words": ["while"]})(text).cues == ()
