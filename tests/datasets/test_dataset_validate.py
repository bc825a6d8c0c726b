"""lang2sym.datasets.validate: a valid fixture has no problem; each way of breaking one entry is found."""

from __future__ import annotations

import json
from collections.abc import Callable

import pytest
from dataset_fixtures import GRID, SPLITS, by_id, good_entries, write_dataset

from lang2sym import datasets as ds
from lang2sym.trust import TrustConfig, expected_confidence, tau_h_of


def test_good_fixture_has_no_problem(tmp_path):
    assert ds.validate(write_dataset(tmp_path / "data")) == []


def _set(entry_id: str, **fields) -> Callable[[list[dict]], None]:
    def mutate(entries: list[dict]) -> None:
        by_id(entries, entry_id).update(fields)

    return mutate


def _drop(entry_id: str, field: str) -> Callable[[list[dict]], None]:
    return lambda entries: by_id(entries, entry_id).pop(field)


def _cue(entry_id: str, index: int, **fields) -> Callable[[list[dict]], None]:
    return lambda entries: by_id(entries, entry_id)["cues"][index].update(fields)


def _cue_drop(entry_id: str, index: int, key: str) -> Callable[[list[dict]], None]:
    return lambda entries: by_id(entries, entry_id)["cues"][index].pop(key)


W1, W2, W3, W4 = "grid-w001", "grid-w002", "grid-w003", "grid-w004"


def _duplicate_id(entries: list[dict]) -> None:
    by_id(entries, W3)["id"] = W1


# (what is broken, mutation, id of the entry the problem must name, words the message must contain)
BREAKAGES = [
    ("missing field", _drop(W1, "style"), W1, "missing field 'style'"),
    ("unknown field", _set(W1, speaker="bob"), W1, "unknown field 'speaker'"),
    ("text type", _set(W1, text=42), W1, "field 'text'"),
    ("misleading type", _set(W1, misleading="no"), W1, "field 'misleading'"),
    ("tau_h type", _set(W1, tau_h="high"), W1, "field 'tau_h'"),
    ("confidence type", _set(W1, confidence=[1, "1", 1]), W1, "field 'confidence'"),
    ("heading enum", _set(W1, heading="X"), W1, "field 'heading'"),
    ("origin enum", _set(W1, origin="crowd"), W1, "field 'origin'"),
    ("split enum", _set(W1, split="val"), W1, "field 'split'"),
    ("style enum", _set(W1, style="pirate"), W1, "field 'style'"),
    ("phenomenon tag", _set(W1, phenomena=["straight", "zigzag"]), W1, "zigzag"),
    ("repeated tag", _set(W1, phenomena=["turn", "turn", "straight", "ordinal"]), W1, "repeats"),
    ("symbol alphabet", _set(W1, symbols=["U", "F", "L"]), W1, "field 'symbols'"),
    ("cue type enum", _cue(W3, 0, type="doubt"), W3, "type 'doubt'"),
    ("cue unknown key", _cue(W3, 0, weight=2), W3, "unknown key 'weight'"),
    ("repair without repair span", _cue_drop(W2, 0, "repair"), W2, "missing repair"),
    ("id format", _set(W1, id="grid-w1"), "grid-w1", "<floorplan>-wNNN"),
    ("template id format", _set("ring-t0001", id="ring-w777"), "ring-w777", "<floorplan>-tNNNN"),
    ("duplicate id", _duplicate_id, W1, "duplicate id"),
    ("split differs from splits.json", _set(W1, split="test"), W1, "splits.json puts 'grid'"),
    ("unknown floor plan", _set(W1, floorplan="moon"), W1, "unknown floor plan 'moon'"),
    ("cue text", _cue(W3, 0, start=1, end=9), W3, "differs from text[1:9]"),
    ("cue inside a word", _cue(W3, 0, start=6, end=8, text="ro"), W3, "starts inside the word"),
    ("cue span outside", _cue(W3, 0, start=20, end=90), W3, "not inside the text"),
    ("repair span outside", _cue(W2, 0, repair=[40, 400]), W2, "repair span"),
    ("interregnum span outside", _cue(W2, 0, interregnum=[-3, 5]), W2, "interregnum span"),
    ("repair before reparandum", _cue(W2, 0, repair=[0, 4]), W2, "does not come after"),
    ("cue symbol index", _cue(W3, 0, symbols=[0, 3]), W3, "symbol indices [3]"),
    ("landmark span", lambda es: by_id(es, W4)["landmarks"][0].update(end=9), W4, "landmark 0"),
    ("route misses target", _set(W1, symbols=["U", "U", "R"]), W1, "not at target 'kitchen'"),
    ("route cannot execute", _set(W1, symbols=["D", "U", "L"]), W1, "do not execute"),
    ("start not a node", _set(W1, start="zz"), W1, "start 'zz' is not a node"),
    ("target not a place", _set(W1, target="moonbase"), W1, "target 'moonbase'"),
    ("misleading to elsewhere", _set(W3, leads_to="cafe"), W3, "not at leads_to 'cafe'"),
    ("misleading reaches target", _set(W3, symbols=["R", "L"], confidence=[0.5, 0.5], tau_h=0.5),
     W3, "not at leads_to 'toilets'"),
    ("leads_to is the target", _set(W3, leads_to="lab"), W3, "at the target's node"),
    ("misleading without leads_to", _set(W3, leads_to=None), W3, "no leads_to"),
    ("leads_to on a correct entry", _set(W1, leads_to="cafe"), W1, "not misleading"),
    ("confidence against cues", _set(W2, confidence=[0.75, 1.0], tau_h=0.875), W2,
     "does not follow the cues"),
    ("confidence count", _set(W1, confidence=[1.0, 1.0]), W1, "2 confidences for 3 symbols"),
    ("tau_h not the mean", _set(W2, tau_h=0.7), W2, "not the mean"),
    ("tau_h with 5 decimals", _set(W2, tau_h=0.68751), W2, "rounded to 4 decimals"),
    ("tau_h without symbols", _set(W4, tau_h=0.0), W4, "must be null"),
    ("tau_h null with symbols", _set(W1, tau_h=None), W1, "tau_h is null"),
    ("no_direction with symbols", _set(W4, symbols=["U"], confidence=[1.0], tau_h=1.0), W4,
     "tagged no_direction but has symbols"),
    ("no symbols, no tag", _set(W4, phenomena=["side_location"]), W4, "not tagged no_direction"),
    ("cue without its tag", _set(W2, phenomena=["turn", "straight", "repair"]), W2,
     "hesitation cue but no 'hesitation' tag"),
    ("tag without its cue", _set(W1, phenomena=["straight", "ordinal", "turn", "uncertainty_post"]),
     W1, "no uncertainty cue"),
]  # fmt: skip


@pytest.mark.parametrize(
    ("mutate", "entry_id", "words"), [b[1:] for b in BREAKAGES], ids=[b[0] for b in BREAKAGES]
)
def test_each_breakage_is_found_naming_the_entry(tmp_path, mutate, entry_id, words):
    entries = good_entries()
    mutate(entries)
    problems = ds.validate(write_dataset(tmp_path / "data", entries))
    named = [p for p in problems if p.entry_id == entry_id]
    assert any(words in p.message for p in named), [str(p) for p in problems]
    assert all(entry_id in str(p) for p in named)


def test_breakage_is_reported_only_for_the_broken_entry(tmp_path):
    entries = good_entries()
    by_id(entries, W1)["symbols"] = ["U", "U", "R"]
    problems = ds.validate(write_dataset(tmp_path / "data", entries))
    assert {p.entry_id for p in problems} == {W1}
    assert len(problems) == 1


def test_bad_json_line_is_named_by_file_and_line(tmp_path):
    root = write_dataset(tmp_path / "data")
    with (root / "guidance" / "written_x.jsonl").open("a", encoding="utf-8") as handle:
        handle.write("{not json\n")
    problems = ds.validate(root)
    assert len(problems) == 1
    assert problems[0].location == "written_x.jsonl:6"
    assert "not valid JSON" in problems[0].message


def test_entry_that_is_not_an_object(tmp_path):
    root = write_dataset(tmp_path / "data")
    (root / "guidance" / "extra.jsonl").write_text("[1, 2]\n", encoding="utf-8")
    problems = ds.validate(root)
    assert [p.location for p in problems] == ["extra.jsonl:1"]


def test_floor_plan_in_two_splits(tmp_path):
    splits = {**SPLITS, "dev": ["grid"]}
    problems = ds.validate(write_dataset(tmp_path / "data", splits=splits))
    assert any(p.location == "splits.json" and "'grid' is in both" in p.message for p in problems)


def test_floor_plan_in_no_split(tmp_path):
    splits = {**SPLITS, "test": []}
    problems = ds.validate(write_dataset(tmp_path / "data", splits=splits))
    assert any(p.location == "floorplans/ring.json" and "in no split" in p.message for p in problems)
    assert any(p.entry_id == "ring-w001" and "in no split" in p.message for p in problems)


def test_splits_name_a_plan_without_file(tmp_path):
    splits = {**SPLITS, "dev": ["castle"]}
    problems = ds.validate(write_dataset(tmp_path / "data", splits=splits))
    assert [str(p) for p in problems] == [
        "splits.json: floor plan 'castle' has no file floorplans/castle.json"
    ]


def test_unknown_split_in_splits_json(tmp_path):
    splits = {**SPLITS, "val": []}
    problems = ds.validate(write_dataset(tmp_path / "data", splits=splits))
    assert any("unknown split 'val'" in p.message for p in problems)


def test_floor_plan_name_differs_from_file(tmp_path):
    root = write_dataset(tmp_path / "data")
    (root / "floorplans" / "grid.json").write_text(json.dumps({**GRID, "name": "grid2"}), encoding="utf-8")
    problems = ds.validate(root)
    assert any(p.location == "floorplans/grid.json" and "'grid2'" in p.message for p in problems)


def test_broken_floor_plan_file(tmp_path):
    root = write_dataset(tmp_path / "data")
    plan = {**GRID, "edges": [*GRID["edges"], ["a", "i"]]}  # diagonal corridor
    (root / "floorplans" / "grid.json").write_text(json.dumps(plan), encoding="utf-8")
    problems = ds.validate(root)
    assert any(p.location == "floorplans/grid.json" and "grid axis" in p.message for p in problems)


def test_one_jsonl_file_uses_the_plans_beside_it(tmp_path):
    root = write_dataset(tmp_path / "data")
    assert ds.validate(root / "guidance" / "written_x.jsonl") == []
    assert ds.entry_count(root / "guidance" / "written_x.jsonl") == 5


def test_other_affect_values(tmp_path):
    problems = ds.validate(write_dataset(tmp_path / "data"), config=TrustConfig(a_unc=0.25))
    assert [p.entry_id for p in problems] == [W3]
    assert "expected [0.25]" in problems[0].message


def test_missing_path_is_an_error(tmp_path):
    with pytest.raises(ds.DatasetError, match="nowhere"):
        ds.validate(tmp_path / "nowhere")


# The spec's worked examples (section 5): the confidences and tau_h follow from the cue categories.
@pytest.mark.parametrize(
    ("n", "cues", "confidence", "tau_h"),
    [
        (
            2,
            [{"type": "repair", "symbols": [0]}, {"type": "hesitation", "symbols": [0]}],
            [0.375, 1.0],
            0.6875,
        ),
        (3, [{"type": "hesitation", "symbols": [1, 2]}], [1.0, 0.5, 0.5], 0.6667),
        (1, [{"type": "uncertainty", "symbols": [0]}], [0.5], 0.5),
        (2, [{"type": "uncertainty", "symbols": [0]}], [0.5, 1.0], 0.75),
        (3, [], [1.0, 1.0, 1.0], 1.0),
        (0, [], [], None),
        # Two fillers before one phrase, or a repaired and repeated symbol: each category counts once.
        (1, [{"type": "hesitation", "symbols": [0]}, {"type": "hesitation", "symbols": [0]}], [0.5], 0.5),
        (1, [{"type": "repair", "symbols": [0]}, {"type": "repetition", "symbols": [0]}], [0.75], 0.75),
    ],
)
def test_worked_examples(n, cues, confidence, tau_h):
    assert expected_confidence(n, cues) == confidence
    assert tau_h_of(confidence) == tau_h
