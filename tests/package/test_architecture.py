"""docs/architecture.md and its picture name the modules that exist, and every package has its box and its
paragraph (the picture is drawn by docs/architecture_figure.py)."""

import ast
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
    return any(path.with_suffix(s).is_file() for s in (".py", ".pyx")) or (path / "__init__.py").is_file()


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


# -- the root and the layers -----------------------------------------------------------------------------
def _root_modules() -> list[str]:
    return sorted(p.stem for p in (ROOT / "lang2sym").glob("*.py") if p.stem != "__init__")


def test_every_root_module_is_in_the_picture_or_internal(figure):
    named = set(figure.modules()) | set(figure.INTERNAL)
    assert [m for m in _root_modules() if m not in named] == []
    assert len(_root_modules()) <= 8  # the root shows the parts; the rest lives in packages


def _layer_of(module: str, layers: list[tuple[str, ...]]) -> int:
    """The layer (0 = lowest) of a dotted module path below lang2sym, by its longest named prefix."""
    best, found = -1, None
    for level, names in enumerate(layers):
        for name in names:
            if (module == name or module.startswith(name + ".")) and len(name) > best:
                best, found = len(name), level
    if found is None:
        raise AssertionError(f"lang2sym.{module} is in no layer of docs/architecture_figure.py")
    return found


def _imports(path: Path, module: str) -> list[tuple[int, str]]:
    """(line, module below lang2sym) of every import in a file, lazy and TYPE_CHECKING ones included;
    ``from package import name`` counts as an import of ``package.name`` when that is a module."""
    package = module.split(".")[:-1] if path.name != "__init__.py" else module.split(".")
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = ".".join([*base, *(node.module.split(".") if node.module else [])])
            elif node.module and node.module.startswith("lang2sym."):
                target = node.module[len("lang2sym.") :]
            else:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}" if target else alias.name
                out.append((node.lineno, sub if _exists(sub) else target))
        elif isinstance(node, ast.Import):
            names = [a.name[len("lang2sym.") :] for a in node.names if a.name.startswith("lang2sym.")]
            out += [(node.lineno, name) for name in names]
    return out


def _sources():
    """(path, dotted module below lang2sym) of every module of the package and of the CLI."""
    for path in sorted((ROOT / "lang2sym").rglob("*.py")):
        parts = path.relative_to(ROOT / "lang2sym").with_suffix("").parts
        yield path, ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
    for path in sorted((ROOT / "cli").rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        yield path, ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def test_no_module_imports_from_a_higher_layer(figure):
    layers = [figure.INTERNAL, *[names for _, names in reversed(figure.LAYERS)]]
    upward = []
    for path, module in _sources():
        if module == "":
            continue  # lang2sym/__init__.py: the public face exports from every layer
        imports = _imports(path, module)
        if not imports:
            continue  # e.g. a package's docstring-only __init__
        own = _layer_of(module, layers)
        for line, target in imports:
            if target and target.split(".")[0] != "data" and _layer_of(target, layers) > own:
                upward.append(f"{path.relative_to(ROOT)}:{line} lang2sym.{module} -> lang2sym.{target}")
    assert upward == []


def test_the_layer_check_sees_an_upward_import(figure, tmp_path):
    layers = [figure.INTERNAL, *[names for _, names in reversed(figure.LAYERS)]]
    source = tmp_path / "features.py"
    source.write_text("def f():\n    from ..pipeline.api import Symbolizer\n", encoding="utf-8")
    (target,) = [t for _, t in _imports(source, "pipeline.features")]
    assert target == "pipeline.api"
    assert _layer_of(target, layers) > _layer_of("pipeline.features", layers)
