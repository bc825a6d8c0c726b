"""lang2sym.realizer: gold labels by construction, exact spans, determinism, and the template generator
(``lang2sym dataset generate``)."""

from __future__ import annotations

import json
import random
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner, Result

from lang2sym.datasets import STYLES, validate
from lang2sym.floorplan import SYMBOLS, FloorPlan
from lang2sym.realizer import VOICES, CuePlan, realize
from lang2sym.realizer.templates import TEMPLATE_STYLES
from lang2sym.trust import TrustConfig

FILLERS = {"uh", "uhh", "um", "umm", "er", "err", "erm", "hmm", "mm", "ah", "eh"}
AFFECT = {"hesitation": 0.5, "repair": 0.75, "repetition": 0.75, "uncertainty": 0.5}
CATEGORY = {"hesitation": "hes", "repair": "rep", "repetition": "rep", "uncertainty": "unc"}

# A small office: a corridor a1..a4 going east, side corridors north at a2 and a3 joined by a loop.
PLAN = FloorPlan.from_dict(
    {
        "name": "tiny_office",
        "nodes": {
            "a1": [0, 0],
            "a2": [2, 0],
            "a3": [4, 0],
            "a4": [6, 0],
            "b2": [2, 3],
            "b3": [4, 3],
            "c3": [4, -2],
        },
        "edges": [
            ["a1", "a2"],
            ["a2", "a3"],
            ["a3", "a4"],
            ["a2", "b2"],
            ["b2", "b3"],
            ["b3", "a3"],
            ["a3", "c3"],
        ],
        "places": {"kitchen": "b2", "lab": "b3", "lift": "a4", "stairs": "c3", "entrance": "a1"},
    }
)

symbol_lists = st.lists(st.sampled_from(SYMBOLS), max_size=8)
probabilities = st.sampled_from((0.0, 0.3, 1.0))
plans = st.builds(CuePlan, probabilities, probabilities, probabilities, probabilities, probabilities)


def expected_confidence(cues: list[dict], n: int, affect: dict[str, float] = AFFECT) -> list[float]:
    """Per symbol: the product over the cue categories that list it, each category once."""
    categories: list[dict[str, float]] = [{} for _ in range(n)]
    for cue in cues:
        for i in cue["symbols"]:
            categories[i][CATEGORY[cue["type"]]] = affect[cue["type"]]
    out = []
    for cats in categories:
        value = 1.0
        for a in cats.values():
            value *= a
        out.append(value)
    return out


def words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9'\-]+", text.lower())


@settings(max_examples=300, deadline=None)
@given(symbol_lists, plans, st.integers(0, 2**32 - 1), st.sampled_from(VOICES))
def test_spans_labels_and_fluent_text_are_consistent(symbols, plan, seed, voice):
    r = realize(symbols, plan, seed, voice=voice, places={len(symbols) - 1: ["kitchen"], 0: ["lift_a"]})
    assert r.symbols == symbols
    text = r.text
    removed = []  # spans the fluent text leaves out: fillers, reparanda, interregna
    for cue in r.cues:
        assert text[cue["start"] : cue["end"]] == cue["text"] != ""
        assert all(0 <= i < len(symbols) for i in cue["symbols"])
        if cue["type"] == "hesitation":
            assert cue["text"].lower() in FILLERS
            removed.append((cue["start"], cue["end"]))
        if cue["type"] in ("repair", "repetition"):
            start, end = cue["repair"]
            assert cue["end"] <= start < end <= len(text)
            removed.append((cue["start"], cue["end"]))
        if "interregnum" in cue:
            start, end = cue["interregnum"]
            assert cue["end"] <= start < end <= cue["repair"][0]
            removed.append((start, end))
    for mark in r.landmarks:
        assert text[mark["start"] : mark["end"]] == mark["text"]
    assert r.confidence == expected_confidence(r.cues, len(symbols))
    if symbols:
        assert r.tau_h == round(sum(r.confidence) / len(symbols), 4)
    else:
        assert r.tau_h is None and r.confidence == [] and "no_direction" in r.phenomena
    kept = "".join(" " if any(a <= i < b for a, b in removed) else ch for i, ch in enumerate(text))
    assert words(r.fluent_text) == words(kept)
    assert "  " not in r.fluent_text and r.fluent_text == r.fluent_text.strip()
    assert "  " not in text and " ," not in text and text == text.strip()


@settings(max_examples=100, deadline=None)
@given(symbol_lists, plans, st.integers(0, 2**32 - 1), st.sampled_from(VOICES))
def test_same_seed_same_realization(symbols, plan, seed, voice):
    assert realize(symbols, plan, seed, voice=voice) == realize(
        symbols, plan, random.Random(seed), voice=voice
    )


def test_different_seeds_give_different_wordings():
    texts = {realize(["U", "U", "L", "R"], CuePlan(hesitation=0.3), seed).text for seed in range(40)}
    assert len(texts) > 25


@pytest.mark.parametrize("voice", VOICES)
def test_without_cue_probabilities_every_symbol_is_fully_confident(voice):
    for seed in range(60):
        symbols = random.Random(seed).choices(SYMBOLS, k=1 + seed % 7)
        r = realize(symbols, CuePlan(landmarks=0.5), seed, voice=voice)
        assert r.confidence == [1.0] * len(symbols)
        assert r.tau_h == 1.0
        assert r.cues == []
        assert r.fluent_text == r.text


def test_hesitation_before_every_phrase_halves_every_symbol():
    checked = 0
    for seed in range(40):
        r = realize(["U", "U", "L", "D", "R"], CuePlan(hesitation=1.0), seed)
        if "reorder" in r.phenomena:
            continue  # "before you turn left, go straight" takes no filler: which phrase would it hedge?
        checked += 1
        assert r.confidence == [0.5] * 5
        assert "hesitation" in r.phenomena
        assert not set(words(r.fluent_text)) & FILLERS
    assert checked > 25


def test_repairs_drop_the_wrong_words_and_cost_a_rep():
    for seed in range(30):
        r = realize(["L", "U", "U", "R"], CuePlan(repair=1.0), seed)
        if "reorder" in r.phenomena:
            continue  # before/after pairs are spoken without repairs
        repairs = [c for c in r.cues if c["type"] == "repair"]
        assert repairs and {i for c in repairs for i in c["symbols"]} == {0, 1, 2, 3}
        assert all(c <= 0.75 for c in r.confidence)
        for cue in repairs:  # the reparandum is gone from the fluent text, the repair stays
            repair_text = r.text[cue["repair"][0] : cue["repair"][1]]
            assert words(repair_text) and " ".join(words(repair_text)) in " ".join(words(r.fluent_text))


def test_post_positioned_hedge_covers_one_phrase_and_is_followed_by_a_boundary():
    seen = 0
    for seed in range(200):
        r = realize(["L", "U", "R"], CuePlan(hedge=1.0), seed)
        for cue in r.cues:
            after = r.text[cue["end"] :]
            if (
                cue["symbols"]
                and re.match(r"(\.|$|, then |, and )", after)
                and "uncertainty_post" in r.phenomena
            ):
                seen += 1
                assert len(cue["symbols"]) <= 2  # one phrase of a three-phrase route
    assert seen > 20


def test_pre_positioned_hedge_stops_at_the_sentence_end():
    # Hedges cover the rest of their sentence: a phrase in a later, unhedged sentence keeps 1.0.
    found = False
    for seed in range(300):
        r = realize(["L", "U", "R", "L"], CuePlan(hedge=0.5), seed)
        pre = [c for c in r.cues if c["type"] == "uncertainty"]
        if "uncertainty_pre" in r.phenomena and "." in r.text.rstrip(".") and 1.0 in r.confidence and pre:
            found = True
            for cue in pre:
                sentence_end = r.text.find(".", cue["end"])
                assert sentence_end != -1
    assert found


def test_config_changes_the_affects():
    r = realize(["U", "L"], CuePlan(hesitation=1.0), 3, config=TrustConfig(a_hes=0.2))
    assert r.confidence == [0.2, 0.2]
    affect = {"hesitation": 0.5, "repair": 0.9, "repetition": 0.9, "uncertainty": 0.5}
    values = set()
    for seed in range(10):
        r = realize(["U", "L"], CuePlan(repetition=1.0), seed, config={"a_rep": 0.9})
        assert r.confidence == expected_confidence(r.cues, 2, affect)
        values.update(r.confidence)
    assert 0.9 in values


def test_voices_shape_the_text():
    asr = realize(["U", "U", "L", "R"], CuePlan(hesitation=0.5, hedge=0.5), 11, voice="asr")
    assert asr.text == asr.text.lower() and not re.search(r"[,.!?]", asr.text)
    terse = [realize(["U", "L", "R"], CuePlan(), s, voice="terse").text for s in range(20)]
    plain = [realize(["U", "L", "R"], CuePlan(), s, voice="chatty").text for s in range(20)]
    assert sum(map(len, terse)) < sum(map(len, plain))


def test_no_symbols_gives_no_direction_talk():
    r = realize([], CuePlan(), 1, places={-1: ["kitchen"]})
    assert r.symbols == [] and r.tau_h is None and "no_direction" in r.phenomena


def test_bad_input_is_named():
    with pytest.raises(ValueError, match=r"symbols\[1\] is 'X'"):
        realize(["U", "X"])
    with pytest.raises(ValueError, match="CuePlan.hedge"):
        CuePlan(hedge=1.5)
    with pytest.raises(ValueError, match="voice 'shouty'"):
        realize(["U"], voice="shouty")


def test_realized_routes_execute_to_their_target_and_name_route_places():
    rng = random.Random(4)
    for _ in range(80):
        start = rng.choice(sorted(PLAN.nodes))
        heading = rng.choice(sorted(PLAN.neighbours(start)))
        target = rng.choice(sorted(p for p, n in PLAN.places.items() if n != start))
        symbols = PLAN.shortest_symbols(start, heading, target, compress=rng.random() < 0.5)
        places = {len(symbols) - 1: [target]}
        r = realize(
            symbols,
            CuePlan(hesitation=0.3, hedge=0.3, repair=0.3, landmarks=1.0),
            rng.random(),
            places=places,
        )
        assert PLAN.execute(r.symbols, start, heading).end == PLAN.places[target]
        for mark in r.landmarks:
            assert mark["text"].lower().endswith(target.replace("_", " "))


def _generate(*args) -> Result:
    from lang2sym.cli.app import app

    return CliRunner().invoke(app, ["dataset", "generate", *map(str, args)])


def _dataset_root(tmp_path: Path, splits: dict) -> Path:
    """A dataset root with two copies of PLAN (tiny_office, tiny_lab) and the given splits.json."""
    plans = tmp_path / "floorplans"
    plans.mkdir()
    (plans / "tiny_office.json").write_text(json.dumps(PLAN.to_dict()))
    (plans / "tiny_lab.json").write_text(json.dumps(PLAN.to_dict() | {"name": "tiny_lab"}))
    (tmp_path / "splits.json").write_text(json.dumps(splits))
    return tmp_path


def test_template_generator_writes_entries_that_execute(tmp_path):
    root = _dataset_root(tmp_path, {"train": ["tiny_office"], "dev": ["tiny_lab"], "test": []})
    result = _generate("--n", 60, "--seed", 3, "--path", root)
    assert result.exit_code == 0, result.output
    out = root / "guidance" / "template.jsonl"  # the default: the template file of the dataset read
    assert f"wrote 60 entries over 2 floor plans to {out}" in result.output
    entries = [json.loads(line) for line in out.read_text().splitlines()]
    assert len(entries) == 60 and len({e["id"] for e in entries}) == 60
    assert {e["split"] for e in entries} == {"train", "dev"}
    assert any(e["cues"] for e in entries) and any(not e["cues"] for e in entries)
    for e in entries:
        assert re.fullmatch(rf"{e['floorplan']}-t\d{{4}}", e["id"]) and e["origin"] == "template"
        end = PLAN.execute(e["symbols"], e["start"], e["heading"]).end
        goal = e["leads_to"] if e["misleading"] else e["target"]
        assert end == PLAN.places[goal]
        if e["misleading"]:
            assert end != PLAN.places[e["target"]]
        assert e["confidence"] == expected_confidence(e["cues"], len(e["symbols"]))
    assert validate(root) == []  # the dataset validator finds nothing wrong in what it wrote
    first = out.read_text()
    assert _generate("--n", 60, "--seed", 3, "--path", root).exit_code == 0
    assert out.read_text() == first  # deterministic for a seed
    assert not list(out.parent.glob("*.tmp"))


def test_template_generator_refuses_plans_the_validator_rejects(tmp_path):
    root = _dataset_root(tmp_path, {"train": ["tiny_office"], "dev": [], "test": []})
    result = _generate("--n", 5, "--path", root, "--out", tmp_path / "out.jsonl")
    assert result.exit_code == 1
    assert "floorplans/tiny_lab.json: floor plan 'tiny_lab' is in no split of splits.json" in result.output
    assert not (tmp_path / "out.jsonl").exists()
    assert _generate("--n", 0, "--out", tmp_path / "out.jsonl").exit_code == 2
    (tmp_path / "plain").mkdir()  # never falls back to the shipped data (and never writes into it)
    result = _generate("--path", tmp_path / "plain")
    assert result.exit_code == 2 and "is not a dataset directory: it has no floorplans/" in result.output


def test_template_styles_are_the_dataset_styles():
    assert {style.name for style in TEMPLATE_STYLES} == set(STYLES)
    assert {style.voice for style in TEMPLATE_STYLES} <= set(VOICES)


def test_the_shipped_template_file_regenerates_byte_for_byte(tmp_path):
    """datasets/guidance/template.jsonl is what `lang2sym dataset generate --n 1700 --seed 7` writes."""
    shipped = Path(__file__).resolve().parents[2] / "datasets" / "guidance" / "template.jsonl"
    out = tmp_path / "template.jsonl"
    result = _generate("--n", 1700, "--seed", 7, "--out", out)
    assert result.exit_code == 0, result.output
    assert out.read_bytes() == shipped.read_bytes()
