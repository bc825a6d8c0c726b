"""Rules as data: strict schema, errors naming file/line/key, custom rule sets, ids in the output."""

import json

import pytest

from lang2sym import RuleError, RuleSet, Symbolizer
from lang2sym.rules.ruleset import Rule


def write(tmp_path, *lines, name="rules.jsonl"):
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("line", "message"),
    [
        (
            '{"id": "unc.x", "category": "uncertainty", "words": ["x"], "colour": "red"}',
            "unknown key 'colour'",
        ),
        ('{"category": "uncertainty", "words": ["x"]}', "missing key 'id'"),
        ('{"id": "unc.x", "category": "vibes", "words": ["x"]}', "key 'category' 'vibes' is unknown"),
        ('{"id": "unc.x", "category": "uncertainty", "words": "x"}', "key 'words' has type string"),
        ('{"id": "unc.x", "category": "uncertainty"}', "exactly one of the keys 'words' or 'regex'"),
        ('{"id": "unc.x", "category": "filler", "regex": "(("}', "key 'regex' is not a valid"),
        ('{"id": "Bad Id", "category": "filler", "words": ["x"]}', "key 'id'"),
        ('{"id": "unc.x", "category": "uncertainty", "words": ["x"], "requires": "moon"}', "key 'requires'"),
        ('{"id": "unc.x", "category": "uncertainty", "words": []}', "key 'words' must not be empty"),
        ("not json", "not valid JSON"),
    ],
)
def test_bad_rule_names_file_line_and_key(tmp_path, line, message):
    path = write(tmp_path, '{"id": "unc.ok", "category": "uncertainty", "words": ["ok"]}', line)
    with pytest.raises(RuleError) as err:
        RuleSet.from_disk(path)
    assert f"{path}:2" in str(err.value)
    assert message in str(err.value)


def test_duplicate_ids_are_an_error():
    rules = RuleSet.default()
    with pytest.raises(RuleError, match="defined twice"):
        rules.add({"id": "unc.probably", "category": "uncertainty", "words": ["x"]})


def test_default_rules_load_and_every_id_is_unique():
    rules = RuleSet.default()
    ids = [r.id for r in rules]
    assert len(ids) == len(set(ids)) > 100


def test_remove_and_add_rules_change_the_output():
    rules = RuleSet.default()
    rules.remove("unc.probably")
    rules.add({"id": "unc.wager", "category": "uncertainty", "words": ["I wager"]})
    s = Symbolizer(rules=rules)
    assert s("It's probably the first right").confidences == [1.0]
    g = s("I wager it's the first right")
    assert g.confidences == [0.5]
    assert g.cues[0].rule == "unc.wager"


def test_a_user_rule_file(tmp_path):
    rules = RuleSet.default()
    rules.add({"id": "hes.uhmmm", "category": "filler", "words": ["ehm"]})
    path = tmp_path / "mine.jsonl"
    rules.to_disk(path)
    assert RuleSet.from_disk(path)["hes.uhmmm"].words == ("ehm",)
    g = Symbolizer(rules=path)("go left ehm then right")
    assert g.confidences == [1.0, 0.5]
    assert g.cues[0].rule == "hes.uhmmm"


def test_to_disk_round_trip_is_exact(tmp_path):
    rules = RuleSet.default()
    path = tmp_path / "all.jsonl"
    rules.to_disk(path)
    again = RuleSet.from_disk(path)
    assert [r.to_dict() for r in again] == [r.to_dict() for r in rules]
    assert all(json.loads(line) for line in path.read_text().splitlines())


def test_rule_from_dict_is_strict_about_types():
    with pytest.raises(RuleError, match="key 'value'"):
        Rule.from_dict({"id": "lex.x", "category": "ordinal", "words": ["x"], "value": True})


def test_every_cue_in_the_output_carries_a_known_rule_id(symbolizer):
    ids = {r.id for r in RuleSet.default()}
    g = symbolizer("uh take a left, no, the the right, I think")
    assert g.cues
    assert all(c.rule in ids or c.rule == "rep.repetition" for c in g.cues)
