"""lang2sym.datasets: loading, floor plans and stats on a fixture; the shipped data's size and validity."""

from __future__ import annotations

import pytest
from dataset_fixtures import good_entries, write_dataset

from lang2sym import datasets as ds
from lang2sym.floorplan import FloorPlan


@pytest.fixture()
def root(tmp_path):
    return write_dataset(tmp_path / "data")


def test_load_has_one_row_per_entry_and_the_format_columns(root):
    df = ds.load(path=root)
    assert list(df.columns) == list(ds.FIELDS)
    assert sorted(df["id"]) == sorted(e["id"] for e in good_entries())
    row = df.set_index("id").loc["grid-w002"]
    assert list(row["symbols"]) == ["L", "U"]
    assert row["tau_h"] == 0.6875


def test_load_keeps_nulls_as_none(root):
    df = ds.load(path=root).set_index("id")
    assert df.loc["grid-w004", "tau_h"] is None
    assert df.loc["grid-w001", "leads_to"] is None
    assert df.loc["grid-w003", "leads_to"] == "toilets"


def test_load_by_split(root):
    assert sorted(ds.load("test", path=root)["id"]) == ["ring-t0001", "ring-w001"]
    assert len(ds.load("train", path=root)) == 4
    assert len(ds.load("dev", path=root)) == 0


def test_bad_split_names_it_and_the_valid_ones(root):
    with pytest.raises(ValueError, match=r"'validation'.*train, dev, test"):
        ds.load("validation", path=root)


def test_missing_landmarks_read_as_empty(root):
    entries = good_entries()
    for entry in entries:
        entry.pop("landmarks")
    other = write_dataset(root.parent / "other", entries)
    assert all(list(marks) == [] for marks in ds.load(path=other)["landmarks"])


def test_iter_entries_in_file_order(root):
    ids = [e["id"] for e in ds.iter_entries(root)]
    # template.jsonl sorts before written_x.jsonl; lines keep their order inside a file.
    assert ids == ["ring-t0001", "grid-w001", "grid-w002", "grid-w003", "grid-w004", "ring-w001"]


def test_iter_entries_names_a_bad_line(root):
    (root / "guidance" / "broken.jsonl").write_text('{"id": "x"}\n\n{oops\n', encoding="utf-8")
    with pytest.raises(ds.DatasetError, match=r"broken\.jsonl:3"):
        list(ds.iter_entries(root))


def test_floorplans(root):
    assert ds.floorplan_names(root) == ["grid", "ring"]
    plan = ds.load_floorplan("ring", root)
    assert isinstance(plan, FloorPlan)
    assert plan.places["shop"] == "t"


def test_unknown_floorplan_names_it_and_the_known_ones(root):
    with pytest.raises(ValueError, match=r"'castle'.*grid, ring"):
        ds.load_floorplan("castle", root)


def test_stats_on_the_fixture(root):
    figures = ds.stats(ds.load(path=root))
    assert figures["entries"] == 6
    assert figures["floorplans"] == 2
    assert figures["misleading"] == 1
    assert figures["with_cue"] == 2
    assert figures["no_direction"] == 1
    assert figures["by_origin"] == {"written": 5, "template": 1}
    assert figures["by_split"] == {"train": 4, "dev": 0, "test": 2}
    assert figures["by_floorplan"] == {"grid": 4, "ring": 2}
    assert figures["by_cue_type"] == {"hesitation": 1, "repair": 1, "repetition": 0, "uncertainty": 1}
    assert figures["by_style"]["terse"] == 2
    assert figures["by_style"]["asr"] == 0
    assert figures["by_phenomenon"]["turn"] == 4
    assert figures["by_phenomenon"]["end"] == 1
    assert figures["by_symbol"] == {"U": 4, "L": 3, "R": 1, "D": 0, "U*": 1}
    assert figures["symbols"] == 9
    assert figures["mean_tau_h"] == round((1 + 0.6875 + 0.5 + 1 + 1) / 5, 4)
    assert figures["written"]["entries"] == 5
    assert figures["written"]["by_phenomenon"]["end"] == 0
    assert set(figures["by_phenomenon"]) == set(ds.PHENOMENA)


def test_stats_of_nothing(root):
    figures = ds.stats(ds.load("dev", path=root))
    assert figures["entries"] == 0
    assert figures["mean_tau_h"] is None


def test_shipped_data_is_found_as_package_data():
    root = ds.data_root()
    assert root.joinpath("splits.json").is_file()
    assert root.joinpath("floorplans").is_dir()


# -- the shipped data -----------------------------------------------------------------------------------
# This fails until the written and template entries have landed; that is intended.
def test_shipped_data_validates_and_is_big_enough():
    problems = ds.validate()
    assert problems == [], "\n".join(map(str, problems[:20]))
    df = ds.load()
    written = df[df["origin"] == "written"]
    assert len(ds.floorplan_names()) >= 12
    assert len(written) >= 400
    assert len(df) >= 2000
    assert sum(len(cues) > 0 for cues in written["cues"]) >= len(written) / 3
    assert sum(bool(m) for m in written["misleading"]) >= 0.1 * len(written)
    tag_counts = {tag: sum(tag in tags for tags in written["phenomena"]) for tag in ds.PHENOMENA}
    rare = {tag: n for tag, n in tag_counts.items() if n < 10}
    assert rare == {}, f"phenomena with fewer than 10 written entries: {rare}"
