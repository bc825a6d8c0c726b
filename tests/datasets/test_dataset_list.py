"""`lang2sym dataset list`: the entry ids `dataset show` takes, with split, origin and floor plan."""

from __future__ import annotations

from lang2sym.cli.app import app
from typer.testing import CliRunner

from lang2sym import datasets as ds

runner = CliRunner()


def test_list_gives_every_entry_id_and_show_takes_them(tmp_path):
    result = runner.invoke(app, ["dataset", "list"])
    assert result.exit_code == 0, result.output
    rows = [line.split("\t") for line in result.stdout.splitlines()]
    df = ds.load()
    assert [r[0] for r in rows] == list(df["id"]) and all(len(r) == 5 for r in rows)
    test_written = runner.invoke(app, ["dataset", "list", "--split", "test", "--origin", "written"])
    picked = [line.split("\t") for line in test_written.stdout.splitlines()]
    assert picked and all(r[1:3] == ["test", "written"] for r in picked)
    assert len(picked) == int(((df["split"] == "test") & (df["origin"] == "written")).sum())
    out = tmp_path / "route.png"
    shown = runner.invoke(app, ["dataset", "show", picked[0][0], "--out", str(out)])
    assert shown.exit_code == 0 and out.read_bytes()[:4] == b"\x89PNG"


def test_list_refuses_an_unknown_split():
    result = runner.invoke(app, ["dataset", "list", "--split", "holdout"])
    assert result.exit_code == 2 and "--split 'holdout' is not one of" in result.stderr
