"""The wheel carries the rules, the Lang2Sym data and the compiled engine: a plain (non-editable) install
works anywhere."""

import importlib.machinery
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(out), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (whl,) = out.glob("lang2sym-*.whl")
    return whl


def test_wheel_contents(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "lang2sym/disfluency/data/cues.jsonl" in names
    assert "lang2sym/symbolizer/data/lexicon.jsonl" in names
    assert "lang2sym/data/splits.json" in names
    assert "lang2sym/cli/app.py" in names
    assert "lang2sym/realizer/data/lexicon.json" in names
    assert sum(n.startswith("lang2sym/data/floorplans/") and n.endswith(".json") for n in names) >= 12
    assert any(n.startswith("lang2sym/data/guidance/") and n.endswith(".jsonl") for n in names)
    assert not any(n.startswith(("cli/", "datasets/", "tests/")) for n in names)


def test_wheel_holds_the_compiled_engine_and_nothing_older(wheel):
    """One extension per module of lang2sym/_engine.py and per Cython helper, one shared library, none from
    earlier builds."""
    from lang2sym import _engine

    suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
    names = [n for n in zipfile.ZipFile(wheel).namelist() if n.endswith(suffix)]
    expected = {f"lang2sym/{m.replace('.', '/')}{suffix}" for m in (*_engine.COMPILED, *_engine.HELPERS)}
    assert {n for n in names if n.startswith("lang2sym/")} == expected
    assert len([n for n in names if "__mypyc" in n]) == 1


def test_wheel_holds_every_subpackage(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    packages = [p.parent.relative_to(ROOT).as_posix() for p in (ROOT / "lang2sym").rglob("__init__.py")]
    assert len(packages) >= 8
    assert [p for p in packages if f"{p}/__init__.py" not in names] == []


def test_plain_install_loads_data_and_symbolizes(wheel, tmp_path):
    target = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--quiet", "--target", str(target), str(wheel)],
        check=True,
        capture_output=True,
    )
    code = (
        "import lang2sym, sys; from lang2sym import _engine, datasets, symbolize; "
        "assert lang2sym.__file__.startswith(sys.argv[1]), lang2sym.__file__; "
        "assert _engine.ENGINE == 'compiled', _engine.unusable(); "
        "from lang2sym.pipeline.features import DOC_READER; assert DOC_READER is not None; "
        "df = datasets.load(); plan = datasets.load_floorplan('school'); "
        "from lang2sym.realizer import realize; realize(['U', 'L'], rng=1); "
        "print(len(df), len(datasets.floorplan_names()), symbolize('take the second left').directions)"
    )
    # run from an empty directory with only the installed copy on the path (dependencies from this venv)
    env_path = f"{target}"
    out = subprocess.run(
        [sys.executable, "-c", code, str(target)],
        cwd=tmp_path,
        env={"PYTHONPATH": env_path, "PATH": "/usr/bin:/bin"},
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split(maxsplit=2)
    assert int(out[0]) >= 2000 and int(out[1]) >= 12
    assert out[2].strip() == "['U', 'L']"
