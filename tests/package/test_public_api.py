"""The public surface a refactor must keep: every public name at its import path (where it is defined, or
the package's face that exports it), the parameters of the main functions, and the CLI's commands, arguments
and options. The CLI may gain commands and options, never lose one.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect

import pytest
import typer
from lang2sym.cli.app import app
from typer.testing import CliRunner

#: module -> the public names importable from it
PUBLIC = {
    "lang2sym.realizer": "CuePlan Realization VOICES realize",
    "lang2sym.datasets": (
        "DatasetError FIELDS OPTIONAL_FIELDS ORIGINS PHENOMENA Problem SPLITS STYLES data_root entry_count "
        "floorplan_names iter_entries load load_floorplan stats validate"
    ),
    "lang2sym.datasets.datasheet": "BEGIN END RARE_TAGS composition generated_block rewrite",
    "lang2sym.evaluation": "CorpusError ENV_VAR corpus_files eval_dir read_jsonl",
    "lang2sym.evaluation.lang2sym_dataset": "evaluate",
    "lang2sym.evaluation.ami": (
        "AMIReport CORRECTION_TYPES DEFAULT Error Item KINDS PATTERN adjacent_repeats dm_spans evaluate "
        "gold_spans load predicted_spans"
    ),
    "lang2sym.evaluation.disflqa": "ARTEFACTS DEFAULT DisflQAReport Failure Item evaluate load",
    "lang2sym.evaluation.metrics": (
        "PRF Span normalize overlaps removed_word_prf removed_words span_prf total words"
    ),
    "lang2sym.evaluation.routes": "CUTOFF DEFAULT Item MARKUP PAUSE RoutesReport SourceCounts evaluate load",
    "lang2sym.evaluation.routes_gold": (
        "GOLD_FILES GoldCounts GoldLine GoldReport KINDS check_join load_gold score"
    ),
    "lang2sym.evaluation.runner": "BATCH Run symbolize_all",
    "lang2sym.floorplan": (
        "ExecutionError FloorPlan FloorPlanError HEADINGS Route SYMBOLS map_to_symbols relative_symbol turn"
    ),
    "lang2sym.trust": (
        "CONFIDENCE_TOLERANCE CUE_CATEGORY CUE_TYPES TrustConfig expected_confidence symbol_confidence tau_h "
        "tau_h_of"
    ),
    "lang2sym.io.atomic": "Terminated atomic_write replaced_atomically save_figure",
    "lang2sym.io.jsonl": "file_lines json_error json_objects split_lines",
    "lang2sym.io.textfile": "CHUNK TextFile TextFileError open_text",
    "lang2sym.frame": "OUTPUT_COLUMNS cached_symbolizer symbolize_frame symbolize_meta",
    "lang2sym.html_view": "AFFECT_NAMES CSS LEGEND confidence_class number render_page write_page",
    "lang2sym.guidance": "AudioInfo Cue Guidance Landmark Pause Symbol Unresolved WordTiming",
    "lang2sym.pipeline.api": "MAX_CHARS Symbolizer WorkerPool build_pipeline check_text symbolize",
    "lang2sym.rules.ruleset": "Rule RuleError RuleSet parse_lines read_rules",
    "lang2sym.audio": "AudioError AudioRequest analyze_audio analyze_many",
    # the lazy exports of the package root
    "lang2sym": (
        "Cue FloorPlan Guidance Landmark MAX_CHARS Rule RuleError RuleSet Symbol Symbolizer TrustConfig "
        "Unresolved analyze_audio build_pipeline symbolize"
    ),
}

#: function path -> its parameters, in order
SIGNATURES = {
    "lang2sym.realizer.realize": "symbols plan rng config places voice",
    "lang2sym.datasets.load": "split path",
    "lang2sym.datasets.iter_entries": "path",
    "lang2sym.datasets.entry_count": "path",
    "lang2sym.datasets.floorplan_names": "path",
    "lang2sym.datasets.load_floorplan": "name path",
    "lang2sym.datasets.validate": "path config",
    "lang2sym.datasets.stats": "df",
    "lang2sym.trust.expected_confidence": "n_symbols cues config",
    "lang2sym.trust.tau_h_of": "confidence",
    "lang2sym.evaluation.lang2sym_dataset.evaluate": "df symbolizer path",
    "lang2sym.trust.symbol_confidence": "cue_types config",
    "lang2sym.trust.tau_h": "confidences",
    "lang2sym.io.atomic.atomic_write": "path mode encoding newline",
    "lang2sym.audio.analyze_many": "symbolizer requests errors progress",
    "lang2sym.symbolize": "text config",
}

#: command -> its arguments and options (as typed on the command line)
COMMANDS = {
    "lang2sym": "--version",
    "lang2sym symbolize": (
        "text --input -i --output -o --format -f --input-format --a-hes --a-rep --a-unc --rules --add-rules "
        "--remove-rule --html"
    ),
    "lang2sym analyze": (
        "files --transcript -t --transcript-file --words --manifest -m --format -f --output -o --min-pause "
        "--plot"
    ),
    "lang2sym dataset": "",
    "lang2sym dataset validate": "path",
    "lang2sym dataset stats": "--json --path",
    "lang2sym dataset eval": "--split --origin --json --failures --path",
    "lang2sym dataset show": "entry_id --out --floorplan --path",
    "lang2sym dataset generate": "--n --seed --out --path",  # new in the layout refactor
    "lang2sym eval": "",
    "lang2sym eval disflqa": "--data --json --failures --limit",
    "lang2sym eval ami": "--data --json --failures --limit",
    "lang2sym eval routes": "--data --json --failures --limit",
    "lang2sym sim": "",
    "lang2sym sim train": (
        "--out --profile --timesteps --seed --n-envs --mode --hearing --no-trust-reward --trust-reward "
        "--start-target --threads --no-progress --progress"
    ),
    "lang2sym sim evaluate": "--policy --profile --episodes --mode --hearing --seed --json",
    "lang2sym sim plot": "run --out --window",
}


def _resolve(path: str):
    module, _, name = path.rpartition(".")
    return getattr(importlib.import_module(module), name)


@pytest.mark.parametrize(
    "module, name", [(module, name) for module, names in PUBLIC.items() for name in names.split()]
)
def test_public_name_is_importable_by_its_path(module, name):
    assert getattr(importlib.import_module(module), name) is not None


def test_lazy_exports_are_listed():
    import lang2sym

    assert set(PUBLIC["lang2sym"].split()) == set(lang2sym.__all__)


@pytest.mark.parametrize(
    "old",
    [
        "lang2sym.config",
        "lang2sym.dataset_eval",
        "lang2sym.pipeline.components.SymbolizerPipe",
        "lang2sym.symbolizer.segments.Unit",
        "lang2sym.datasets.tau_h_of",
        "lang2sym.realizer.PHENOMENA",
    ],
)
def test_the_old_paths_are_gone(old):
    """0.1.0 has had no release, so no name keeps a second, old path."""
    module, _, name = old.rpartition(".")
    if module == "lang2sym":  # a whole module
        assert importlib.util.find_spec(old) is None
    else:
        assert not hasattr(importlib.import_module(module), name)


@pytest.mark.parametrize("path", list(SIGNATURES))
def test_function_keeps_its_parameters(path):
    assert list(inspect.signature(_resolve(path)).parameters) == SIGNATURES[path].split()


def test_cue_types_are_the_cue_categories():
    from lang2sym.trust import CUE_CATEGORY, CUE_TYPES

    assert CUE_TYPES == tuple(CUE_CATEGORY) == ("hesitation", "repair", "repetition", "uncertainty")


def _commands() -> dict:
    """Every command of the CLI by its full name, as click objects."""
    found = {}

    def walk(command, name: str) -> None:
        found[name] = command
        for sub_name, sub in getattr(command, "commands", {}).items():
            walk(sub, f"{name} {sub_name}")

    walk(typer.main.get_command(app), "lang2sym")
    return found


@pytest.mark.parametrize("name", list(COMMANDS))
def test_command_keeps_its_arguments_and_options(name):
    command = _commands().get(name)
    assert command is not None, f"{name} is gone"
    typed = set()
    for param in command.params:
        typed |= set(param.opts + param.secondary_opts)
    missing = set(COMMANDS[name].split()) - typed
    assert not missing, f"{name} lost {sorted(missing)}"


@pytest.mark.parametrize("name", list(COMMANDS))
def test_command_help_works(name):
    result = CliRunner().invoke(app, [*name.split()[1:], "--help"])
    assert result.exit_code == 0, result.output
    assert "Usage:" in result.output
