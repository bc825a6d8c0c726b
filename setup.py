"""Builds the symbolizer's hot modules with mypyc; their sources stay plain, type-hinted Python.

``pip install .`` compiles the modules that ``lang2sym/_engine.py`` lists (mypyc comes from pyproject.toml's
pinned build requirements). With ``LANG2SYM_PURE_BUILD=1`` the package installs as pure Python: the same
results (the golden test runs on both), about half the speed (``benchmarks/symbolize.py``). At run time
``LANG2SYM_PURE=1`` ignores the compiled modules.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path

from setuptools import setup
from setuptools.command.build_ext import build_ext


def compiled_modules() -> list[str]:
    """The paths of the modules in ``lang2sym/_engine.py``'s ``COMPILED`` (read, not imported)."""
    tree = ast.parse((Path(__file__).parent / "lang2sym" / "_engine.py").read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "COMPILED" for t in node.targets):
            return [f"lang2sym/{m.replace('.', '/')}.py" for m in ast.literal_eval(node.value)]
    raise SystemExit("setup.py: no COMPILED list in lang2sym/_engine.py")


def remove_old_builds(root: Path) -> None:
    """Delete the compiled files an earlier build left under ``root``: a module no longer compiled would
    otherwise still load its old extension, linked to a shared library that is gone."""
    for old in [
        *root.glob("*__mypyc.*"),
        *(root / "lang2sym").rglob("*.so"),
        *(root / "lang2sym").rglob("*.pyd"),
    ]:
        old.unlink()


class BuildAfresh(build_ext):
    """Removes what the previous build left where this one writes: the tree for an in-place build (``pip
    install -e .``), setuptools' ``build/lib...`` folder for a wheel (which would pack the old files too)."""

    def run(self) -> None:
        remove_old_builds(Path(__file__).parent if self.inplace else Path(self.build_lib))
        super().run()


def doc_arrays() -> list:
    """``lang2sym.pipeline._doc_arrays``, Cython reading spaCy's token structs, compiled against the spaCy of
    the build (a build requirement); it records that version, and lang2sym uses it only under the same
    spaCy."""
    import numpy
    import spacy
    from Cython.Build import cythonize
    from setuptools import Extension

    extension = Extension(
        "lang2sym.pipeline._doc_arrays",
        ["lang2sym/pipeline/_doc_arrays.pyx"],
        language="c++",  # as spaCy itself: its headers use C++ types
        include_dirs=[numpy.get_include()],  # spaCy's Doc header cimports numpy
        define_macros=[("LANG2SYM_SPACY_VERSION", f'"{spacy.__version__}"')],
    )
    return cythonize([extension], quiet=True)


def ext_modules() -> list:
    if os.environ.get("LANG2SYM_PURE_BUILD", "0") not in ("", "0"):
        return []  # and the tree's compiled files stay: they may be another environment's
    from mypyc.build import mypycify  # a build requirement: a build without it should fail, not go slow

    return mypycify(
        # skip: analyse only the listed files. Following imports took minutes in a venv with torch installed.
        ["--ignore-missing-imports", "--follow-imports=skip", *compiled_modules()],
        opt_level="2",
        multi_file=True,
    ) + doc_arrays()


if __name__ == "__main__":  # setuptools runs this file as __main__; tests import compiled_modules()
    setup(ext_modules=ext_modules(), cmdclass={"build_ext": BuildAfresh})
