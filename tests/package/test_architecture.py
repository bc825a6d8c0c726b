"""docs/architecture.md and its picture name the modules that exist, and every package has its box and its
paragraph (the picture is drawn by docs/architecture_figure.py)."""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]
PAGE = ROOT / "docs" / "architecture.md"


@pytest.fixture(scope="module")
def figure():
    spec = importlib.util.spec_from_file_location(
        "architecture_figure", ROOT / "docs" / "architecture_figure.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _exists(module: str) -> bool:
    base = ROOT / "cli" if module.split(".")[0] == "cli" else ROOT / "lang2sym" / module.split(".")[0]
    path = base.joinpath(*module.split(".")[1:])
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _packages() -> list[str]:
    """lang2sym's subpackages as dotted paths below lang2sym (``sim``, ``audio``...)."""
    found = (p.parent.relative_to(ROOT / "lang2sym") for p in (ROOT / "lang2sym").rglob("__init__.py"))
    return sorted(p.as_posix().replace("/", ".") for p in found if p.parts)


def test_every_module_the_picture_names_exists(figure):
    named = figure.modules()
    assert len(named) > 30
    assert [m for m in named if not _exists(m)] == []


def test_every_package_has_a_box(figure):
    named = figure.modules()
    assert _packages(), "no subpackages found"
    missing = [p for p in _packages() if not any(m == p or m.startswith(p + ".") for m in named)]
    assert missing == []


def test_the_page_shows_the_picture_and_a_paragraph_per_package():
    page = PAGE.read_text(encoding="utf-8")
    assert "](architecture.png)" in page
    headings = [line for line in page.splitlines() if line.startswith("### ")]
    missing = [p for p in _packages() if not any(f"`lang2sym.{p}`" in h for h in headings)]
    assert missing == []


def test_the_figure_is_drawn(figure, tmp_path):
    out = tmp_path / "architecture.png"
    figure.draw(out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
