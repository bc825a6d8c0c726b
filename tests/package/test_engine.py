"""The compiled engine (setup.py, lang2sym/_engine.py): built by the test command, used all together or not at
all, never older than its sources, and giving the pure-Python engine's answers."""

from __future__ import annotations

import ast
import importlib.machinery
import json
import os
import pickle
import re
import runpy
import subprocess
import sys
from pathlib import Path

from lang2sym import _engine, datasets

ROOT = Path(__file__).resolve().parents[2]
SUFFIX = importlib.machinery.EXTENSION_SUFFIXES[0]  # the extension file ending this Python builds
#: a few hundred dataset texts and some with every kind of cue
TEXTS = [e["text"] for e in list(datasets.iter_entries())[::9]] + [
    "go straight and, uh, I think it's the second left",
    "take the the second left no the third, then maybe right",
    "turn left I mean right twice, don't take the stairs",
]


def test_setup_compiles_the_modules_the_engine_lists():
    listed = runpy.run_path(str(ROOT / "setup.py"), run_name="setup")["compiled_modules"]()
    assert listed == [f"lang2sym/{m.replace('.', '/')}.py" for m in _engine.COMPILED]
    assert all((ROOT / p).is_file() for p in listed)


def test_the_test_command_runs_the_compiled_engine(symbolizer):
    """``make test`` installs the compiled engine; a run with LANG2SYM_PURE=1 must get the pure one."""
    symbolizer("go left")
    from lang2sym.pipeline.features import DOC_READER

    if os.environ.get("LANG2SYM_PURE", "0") not in ("", "0"):
        assert (_engine.ENGINE, _engine.loaded_compiled(), DOC_READER) == ("pure", [], None)
        return
    why = _engine.unusable() or "the package was installed as pure Python (LANG2SYM_PURE_BUILD)"
    assert _engine.ENGINE == "compiled", why
    assert _engine.loaded_compiled() == list(_engine.COMPILED)
    assert _engine.unusable() is None
    assert DOC_READER is not None, "lang2sym.pipeline._doc_arrays is missing or was built for another spaCy"


def test_the_pure_engine_gives_the_same_answers(symbolizer):
    script = (
        "import json, sys\n"
        "from lang2sym import Symbolizer, _engine\n"
        "s = Symbolizer()\n"
        "out = [g.to_dict() for g in s.pipe(json.loads(sys.stdin.read()))]\n"
        "assert _engine.ENGINE == 'pure' and not _engine.loaded_compiled(), _engine.loaded_compiled()\n"
        "print(json.dumps(out))\n"
    )
    child = subprocess.run(
        [sys.executable, "-c", script],
        input=json.dumps(TEXTS),
        env={**os.environ, "LANG2SYM_PURE": "1"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert child.returncode == 0, child.stderr
    here = json.loads(json.dumps([g.to_dict() for g in symbolizer.pipe(TEXTS)]))
    assert json.loads(child.stdout) == here


def _fake_package(tmp_path: Path, missing: str | None = None) -> Path:
    """A checkout (pyproject.toml beside the package) with every engine module and a compiled file of each."""
    (tmp_path / "pyproject.toml").write_text("")
    package = tmp_path / "lang2sym"
    for m in _engine.COMPILED:
        py = _engine.source(m, package)
        py.parent.mkdir(parents=True, exist_ok=True)
        py.write_text("")
        os.utime(py, (1_000_000, 1_000_000))
        if m != missing:
            py.with_name(py.stem + SUFFIX).write_bytes(b"")
    return package


def test_fresh_compiled_files_are_used(tmp_path):
    assert _engine.unusable(_fake_package(tmp_path)) is None


def test_a_source_edited_after_the_build_turns_the_whole_engine_pure(tmp_path):
    package = _fake_package(tmp_path)
    os.utime(_engine.source("symbolizer.scan", package))  # now: after the compiled files
    assert _engine.unusable(package) == "lang2sym/symbolizer/scan.py changed after it was compiled"


def test_a_module_without_its_compiled_file_turns_the_whole_engine_pure(tmp_path):
    package = _fake_package(tmp_path, missing="disfluency.repair")
    assert _engine.unusable(package) == "lang2sym/disfluency/repair.py has no compiled file beside it"


def test_a_compiled_file_left_from_an_earlier_build_turns_the_whole_engine_pure(tmp_path):
    package = _fake_package(tmp_path)
    (package / ("trust" + SUFFIX)).write_bytes(b"")  # trust.py is not compiled (any more)
    assert _engine.unusable(package) == f"lang2sym/trust{SUFFIX} is left from an earlier build"


def test_a_cython_helper_is_not_a_leftover(tmp_path):
    package = _fake_package(tmp_path)
    for helper in _engine.HELPERS:
        path = package.joinpath(*helper.split("."))
        path.with_name(path.name + SUFFIX).write_bytes(b"")
    assert _engine.unusable(package) is None


def test_setup_removes_the_files_of_earlier_builds(tmp_path):
    remove = runpy.run_path(str(ROOT / "setup.py"), run_name="setup")["remove_old_builds"]
    package = _fake_package(tmp_path)
    (tmp_path / "0db4adb031372b215554__mypyc.cpython-311-x86_64-linux-gnu.so").write_bytes(b"")
    remove(tmp_path)
    assert not [p for p in tmp_path.rglob("*") if ".so" in p.name or p.suffix == ".pyd"]
    assert _engine.source("rules.lexicon", package).is_file()


def test_an_installed_package_is_not_judged_by_file_times(tmp_path):
    package = _fake_package(tmp_path)
    (tmp_path / "pyproject.toml").unlink()
    os.utime(_engine.source("rules.lexicon", package))
    assert _engine.unusable(package) is None


def test_no_compiled_files_is_the_pure_engine_without_a_warning(tmp_path):
    package = _fake_package(tmp_path)
    for so in package.rglob("*" + SUFFIX):
        so.unlink()
    assert _engine.unusable(package) is None


def _run_without_pure(script: str) -> subprocess.CompletedProcess:
    """Run ``script`` in a child as it would run without LANG2SYM_PURE; it must succeed."""
    env = {k: v for k, v in os.environ.items() if k != "LANG2SYM_PURE"}
    child = subprocess.run(
        [sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120
    )
    assert child.returncode == 0, child.stderr
    return child


def test_a_stale_engine_warns_and_runs_pure(tmp_path):
    """In a child whose engine finds a stale file: the warning names it and nothing compiled is loaded."""
    script = (
        "import warnings, os, sys\n"
        "from pathlib import Path\n"
        "import lang2sym._engine as e\n"
        "e.unusable = lambda package=None: 'lang2sym/rules/lexicon.py changed after it was compiled'\n"
        "with warnings.catch_warnings(record=True) as seen:\n"
        "    warnings.simplefilter('always')\n"
        "    assert e._choose() == 'pure'\n"
        "print(seen[0].message)\n"
        "from lang2sym import symbolize\n"
        "symbolize('go left')\n"
        "assert not e.loaded_compiled(), e.loaded_compiled()\n"
    )
    child = _run_without_pure(script)
    expected = "lang2sym/rules/lexicon.py changed after it was compiled; running the pure-Python engine"
    assert expected in child.stdout


def test_the_doc_reader_is_used_only_under_the_spacy_it_was_built_for():
    """In a child on the compiled engine: the struct reader is the helper built for this spaCy, or none
    (the spaCy 3.7.5 venv runs the tree's helper, built for .venv's spaCy, and must fall back to
    doc.to_array), and the answers are right either way."""
    script = (
        "import spacy\n"
        "from lang2sym import _engine, symbolize\n"
        "from lang2sym.pipeline import features\n"
        "reader = features.DOC_READER\n"
        "assert reader is None or reader.SPACY_VERSION == spacy.__version__, (reader, spacy.__version__)\n"
        "assert symbolize('take the second left, um, then right').directions == ['U', 'L', 'R']\n"
        "print(_engine.ENGINE, reader is not None)\n"
    )
    engine, used = _run_without_pure(script).stdout.split()
    if _engine.ENGINE == "compiled":  # this process runs as the child does: the same reader
        from lang2sym.pipeline.features import DOC_READER

        assert (engine, used) == ("compiled", str(DOC_READER is not None))


def test_frozen_records_survive_pickling(symbolizer):
    """spaCy's n_process pickles Docs with their Guidance; a compiled frozen dataclass needs __reduce__."""
    from lang2sym.pipeline.extensions import FIELDS, GUIDANCE
    from lang2sym.rules.categories import CATEGORIES
    from lang2sym.rules.ruleset import RuleSet

    g = symbolizer("go straight and, uh, I think it's the second left")
    rule = next(iter(RuleSet.default()))
    for record in (g, g.symbols[0], g.cues[0], rule, CATEGORIES["uncertainty"], FIELDS[GUIDANCE]):
        assert pickle.loads(pickle.dumps(record)) == record


def test_compiled_modules_do_not_use_cached_property():
    """mypyc compiles a class to one without ``__dict__``, where ``functools.cached_property`` computes on
    every access: assembly's O(n) prefix arrays, built once per Doc in Python, were built once per cue
    when compiled (quadratic; benchmarks/adversarial.py found it). The line-counting linearity test runs pure
    Python and cannot see such a difference, so this one names the construct."""
    decorated = re.compile(r"^\s*@(functools\.)?cached_property\b", re.M)
    offenders = [
        m for m in _engine.COMPILED if decorated.search(_engine.source(m).read_text(encoding="utf-8"))
    ]
    assert offenders == []


def _module_trees():
    for module in _engine.COMPILED:
        yield module, ast.parse(_engine.source(module).read_text(encoding="utf-8"))


#: Module globals that are set later, so cannot be Final: spaCy's sentence characters, read on first use.
_SET_LATER = {"rules.lexicon._SENTENCE_CHARS"}


def test_compiled_module_constants_are_final():
    """A module-level name that is not ``Final`` is a dictionary lookup in the module's globals at every use
    in compiled code (with a type check and unboxing); ``Final`` makes it a C static. Annotating the
    constants of the hot modules gave 10% (docs/performance.md), and this keeps new ones from slipping."""
    plain = []
    for module, tree in _module_trees():
        for node in tree.body:
            if isinstance(node, ast.Assign):
                names = [t.id for t in node.targets if isinstance(t, ast.Name)]
                names += [e.id for t in node.targets if isinstance(t, ast.Tuple) for e in t.elts]
                plain += [f"{module}.{n}" for n in names if n.strip("_").replace("_", "").isupper()]
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                name, annotation = node.target.id, ast.unparse(node.annotation)
                if name.strip("_").replace("_", "").isupper() and not annotation.startswith("Final"):
                    plain.append(f"{module}.{name}")
    assert [name for name in plain if name not in _SET_LATER] == []


#: Dataclasses of compiled modules made only when rules load, where a generated __init__ costs nothing.
_LOAD_TIME_RECORDS = {"rules.ruleset.Rule", "pipeline.extensions.DocField"}


def test_compiled_dataclasses_write_out_their_init():
    """Compiled, a dataclass's generated ``__init__`` runs as interpreted Python, 15x slower than a
    written-out one: the records made per text (segments, phrases, cues, symbols...) write theirs."""
    generated = []
    for module, tree in _module_trees():
        for node in tree.body:
            if isinstance(node, ast.ClassDef) and any(
                "dataclass" in ast.unparse(d) for d in node.decorator_list
            ):
                has_init = any(isinstance(b, ast.FunctionDef) and b.name == "__init__" for b in node.body)
                if not has_init and f"{module}.{node.name}" not in _LOAD_TIME_RECORDS:
                    generated.append(f"{module}.{node.name}")
    assert generated == []
