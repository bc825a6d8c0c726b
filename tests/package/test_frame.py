"""lang2sym.frame: symbolize_frame on a pandas DataFrame, and the same function on a 2-worker dask cluster."""

from __future__ import annotations

import math
import os

import pandas as pd
import pytest

from lang2sym import MAX_CHARS, RuleSet, Symbolizer, TrustConfig, datasets
from lang2sym.frame import OUTPUT_COLUMNS, cached_symbolizer, symbolize_frame, symbolize_meta

TEXTS = [
    "go straight and, uh, I think it's the second left",
    "The lab is on your right",
    None,
    "Take a right uhh I mean take a left and go straight",
    5,
    float("nan"),
    "x" * (MAX_CHARS + 1),
    "",
]


@pytest.fixture()
def frame() -> pd.DataFrame:
    return pd.DataFrame(
        {"text": TEXTS, "speaker": list("abcdefgh")}, index=[f"r{k}" for k in range(len(TEXTS))]
    )


def test_adds_the_record_columns_and_keeps_the_rest(frame, symbolizer):
    before = frame.copy(deep=True)
    out = symbolize_frame(frame)
    pd.testing.assert_frame_equal(frame, before)  # the input is not changed
    assert list(out.columns) == ["text", "speaker", *OUTPUT_COLUMNS]
    assert list(out.index) == list(frame.index) and list(out["speaker"]) == list("abcdefgh")
    assert out["tau_h"].dtype == "float64" and out["n_symbols"].dtype == "int64"
    for k in (0, 1, 3, 7):
        record = symbolizer(TEXTS[k]).to_dict()
        row = out.iloc[k]
        assert row["symbols"] == record["symbols"] and row["confidence"] == record["confidence"]
        assert row["cues"] == record["cues"] and row["n_symbols"] == len(record["symbols"])
        assert row["error"] is None
        assert math.isnan(row["tau_h"]) if record["tau_h"] is None else row["tau_h"] == record["tau_h"]
    assert out.iloc[0]["symbols"] == ["U", "U", "L"] and out.iloc[0]["tau_h"] == 0.5
    assert out.iloc[1]["n_symbols"] == 0 and math.isnan(out.iloc[1]["tau_h"])  # no symbols: no tau_h


def test_bad_rows_get_an_error_and_the_rest_go_on(frame):
    out = symbolize_frame(frame)
    errors = dict(zip(out.index, out["error"], strict=True))
    assert errors["r2"] == "text is missing" and errors["r5"] == "text is missing"
    assert errors["r4"] == "text must be a string, got int"
    assert errors["r6"] is None  # a text over MAX_CHARS is read in parts, not refused
    assert [k for k, e in errors.items() if e is None] == ["r0", "r1", "r3", "r6", "r7"]
    bad = out.loc[["r2", "r4", "r5"]]
    assert all(s == [] for s in bad["symbols"]) and all(c == [] for c in bad["cues"])
    assert bad["tau_h"].isna().all() and (bad["n_symbols"] == 0).all()
    assert out.loc["r3", "symbols"] == ["L", "U"]


def test_a_repeated_index_keeps_rows_apart():
    df = pd.DataFrame({"text": ["turn left", "go right", None]}, index=[1, 1, 2])
    out = symbolize_frame(df)
    assert list(out.index) == [1, 1, 2] and list(out["symbols"]) == [["L"], ["R"], []]


def test_column_name_clashes_are_an_error_unless_prefixed():
    gold = datasets.load().iloc[:20]
    with pytest.raises(
        ValueError, match=r"already has column\(s\) symbols, confidence, tau_h, cues.*prefix="
    ):
        symbolize_frame(gold)
    out = symbolize_frame(gold, prefix="pred_")
    assert list(out.columns) == [*gold.columns, *("pred_" + c for c in OUTPUT_COLUMNS)]
    pd.testing.assert_series_equal(out["symbols"], gold["symbols"])  # the gold column is untouched
    agree = sum(p == g for p, g in zip(out["pred_symbols"], gold["symbols"], strict=True))
    assert agree >= 18


def test_text_column_and_argument_errors(frame):
    with pytest.raises(ValueError, match=r"no column 'words' \(columns: text, speaker\); pass text="):
        symbolize_frame(frame, text="words")
    renamed = symbolize_frame(frame.rename(columns={"text": "utterance"}), text="utterance")
    assert renamed.iloc[0]["symbols"] == ["U", "U", "L"]
    with pytest.raises(ValueError, match="either symbolizer or config/rules"):
        symbolize_frame(frame, symbolizer=Symbolizer(), config=TrustConfig())
    with pytest.raises(TypeError, match="rules must be a path, got RuleSet"):
        symbolize_frame(frame, rules=RuleSet.default())


def test_config_and_symbolizer(frame):
    lowered = symbolize_frame(frame, config=TrustConfig(a_hes=0.2))
    assert lowered.iloc[0]["confidence"] == [1.0, 0.1, 0.1]
    given = symbolize_frame(frame, symbolizer=Symbolizer(TrustConfig(a_unc=0.4)))
    assert given.iloc[0]["confidence"] == [1.0, 0.2, 0.2]
    assert cached_symbolizer(TrustConfig(a_hes=0.2)) is cached_symbolizer(TrustConfig(a_hes=0.2))
    assert cached_symbolizer() is not cached_symbolizer(TrustConfig(a_hes=0.2))


def test_rules_path(tmp_path, frame):
    rules = RuleSet.default()
    rules.remove("unc.i_think")
    rules.to_disk(tmp_path / "rules.jsonl")
    out = symbolize_frame(frame, rules=tmp_path / "rules.jsonl")
    assert out.iloc[0]["confidence"] == [1.0, 0.5, 0.5]  # the hedge is gone, the hesitation stays


def test_a_text_the_engine_refuses_fails_alone(frame):
    class Picky(Symbolizer):
        """Stands in for a stricter engine: refuses texts that mention xyzzy."""

        def __call__(self, text):
            if "xyzzy" in text:
                raise ValueError("no magic words")
            return super().__call__(text)

        def pipe(self, texts, batch_size=256, n_process=1):
            for t in texts:
                yield self(t)

    df = pd.DataFrame({"text": ["turn left", "say xyzzy", "turn right"]})
    out = symbolize_frame(df, symbolizer=Picky())
    assert list(out["error"]) == [None, "no magic words", None]
    assert list(out["symbols"]) == [["L"], [], ["R"]]


def test_empty_frame_and_meta(frame):
    empty = symbolize_frame(frame.iloc[:0])
    assert len(empty) == 0 and list(empty.columns) == ["text", "speaker", *OUTPUT_COLUMNS]
    pd.testing.assert_frame_equal(symbolize_meta(frame), empty)
    assert symbolize_meta(frame, prefix="p_").columns[-1] == "p_error"


# -- dask ---------------------------------------------------------------------------------------------------
def test_dask_cluster_gives_the_single_process_result():
    pytest.importorskip("distributed")  # the dask extra; CI installs every extra
    import dask
    import dask.dataframe as dd
    from distributed import Client, LocalCluster

    def where(part: pd.DataFrame) -> tuple[int, int]:
        """(process id, id of its cached symbolizer) as seen from inside one partition's task."""
        return os.getpid(), id(cached_symbolizer(config))

    df = datasets.load()[["id", "text"]].iloc[::8].copy()  # 330 texts from every floor plan
    df.loc[df.index[3], "text"] = None  # one bad row goes through too
    config = TrustConfig(a_rep=0.6)
    expected = symbolize_frame(df, config=config)

    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster,
        Client(cluster),
    ):
        ddf = dd.from_pandas(df, npartitions=6)
        got = ddf.map_partitions(symbolize_frame, config=config, meta=symbolize_meta(ddf)).compute()
        seen = dask.compute(*(dask.delayed(where)(part) for part in ddf.to_delayed()))

    assert len(got) == len(df) >= 300
    # dask stores the input's strings as its string dtype; the added columns come back exactly
    pd.testing.assert_frame_equal(got[list(OUTPUT_COLUMNS)], expected[list(OUTPUT_COLUMNS)])
    assert list(got.index) == list(df.index) and list(got["id"]) == list(df["id"])
    assert got["error"].notna().sum() == 1 and got.iloc[3]["error"] == "text is missing"
    # the symbolizer is built once per worker process, not per task
    pids = {pid for pid, _ in seen}
    assert len(seen) == 6 and len(set(seen)) == len(pids) <= 2
