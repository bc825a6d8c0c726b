"""``lang2sym dataset ...``: validate, count, evaluate, draw and generate the Lang2Sym dataset.

Only typer is imported at module level: pandas, the symbolizer, the realizer and matplotlib load inside the
commands that need them, so that ``lang2sym --help`` stays fast.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from .errors import fail
from .output import check_outputs

if TYPE_CHECKING:
    from matplotlib.figure import Figure

dataset_app = typer.Typer(
    help="Validate, count, evaluate, draw and generate the Lang2Sym dataset (route guidance, gold labels).",
    no_args_is_help=True,
)

DataOption = Annotated[
    Path | None,
    typer.Option("--path", help="Dataset directory or .jsonl file to read instead of the shipped data."),
]


def _where(path: Path | None) -> str:
    return str(path) if path is not None else "the shipped dataset"


def _dataset_files(path: Path | None) -> list[Path]:
    """What a command reading the dataset at ``path`` reads (a folder stands for its files), so that no
    output replaces it: the shipped data too, which is a folder of the checkout in an editable install."""
    from lang2sym.datasets.reading import data_root

    if path is not None:
        return [path]
    root = Path(str(data_root()))
    return [root] if root.is_dir() else []


# -- validate ----------------------------------------------------------------------------------------------
@dataset_app.command()
def validate(
    path: Annotated[
        Path | None, typer.Argument(help="Dataset directory or .jsonl file (default: the shipped data).")
    ] = None,
) -> None:
    """List every problem in the dataset with its entry id; exit 1 when there is any."""
    from lang2sym import datasets as ds

    try:
        problems = ds.validate(path)
        entries = ds.entry_count(path)
    except ds.DatasetError as exc:
        fail(str(exc))
    if entries == 0:
        fail(f"{_where(path)}: no entries (an empty dataset)")
    for problem in problems:
        typer.echo(str(problem))
    if problems:
        in_entries = [p for p in problems if ".jsonl:" in p.location]
        summary = f"{len(problems)} problem(s): {len({p.location for p in in_entries})} of {entries} entries"
        if len(in_entries) < len(problems):
            summary += f", {len(problems) - len(in_entries)} in floor plan or split files"
        typer.echo(summary)
        raise typer.Exit(1)
    typer.echo(f"OK: {entries} entries, no problems")


# -- stats -------------------------------------------------------------------------------------------------
def _table(title: str, counts: dict[str, int], total: int) -> list[str]:
    width = max([len(title), *map(len, counts)])
    lines = [f"{title:<{width}}  {'n':>6}  {'%':>6}"]
    for key, n in counts.items():
        lines.append(f"{key:<{width}}  {n:>6}  {100 * n / total if total else 0:>5.1f}%")
    return lines


@dataset_app.command()
def stats(
    as_json: Annotated[bool, typer.Option("--json", help="Print the statistics as JSON.")] = False,
    path: DataOption = None,
) -> None:
    """Count the entries by split, origin, phenomenon, cue type, floor plan and style."""
    from lang2sym import datasets as ds

    try:
        df = ds.load(path=path)
    except ds.DatasetError as exc:
        fail(str(exc))
    if df.empty:
        fail(f"{_where(path)}: no entries (an empty dataset)")
    figures = ds.stats(df)
    if as_json:
        typer.echo(json.dumps(figures, indent=2))
        return
    n, written = figures["entries"], figures["written"]
    lines = [
        f"entries {n}  floor plans {figures['floorplans']}  with cue {figures['with_cue']}  "
        f"misleading {figures['misleading']}  no direction {figures['no_direction']}  "
        f"symbols {figures['symbols']}  mean tau_h {figures['mean_tau_h']}",
        f"written {written['entries']}: with cue {written['with_cue']}, misleading {written['misleading']}",
    ]
    tables = [
        ("split", figures["by_split"], n),
        ("origin", figures["by_origin"], n),
        ("style", figures["by_style"], n),
        ("floor plan", figures["by_floorplan"], n),
        ("phenomenon", figures["by_phenomenon"], n),
        ("phenomenon (written)", written["by_phenomenon"], written["entries"]),
        ("cue type (cues)", figures["by_cue_type"], sum(figures["by_cue_type"].values())),
        ("symbol", figures["by_symbol"], figures["symbols"]),
    ]
    for title, counts, total in tables:
        lines += ["", *_table(title, counts, total)]
    typer.echo("\n".join(lines))


# -- eval --------------------------------------------------------------------------------------------------
def _score_line(name: str, figures: dict[str, Any], width: int) -> str:
    def show(value: float | None) -> str:
        return "-" if value is None else f"{value:.3f}"

    keys = ("symbols_exact", "confidence_exact", "tau_h_mae", "task_success")
    return f"{name:<{width}}  {figures['n']:>5}  " + "  ".join(f"{show(figures[key]):>7}" for key in keys)


def _score_table(title: str, rows: dict[str, dict[str, Any]]) -> list[str]:
    width = max([len(title), *map(len, rows)])
    header = f"{title:<{width}}  {'n':>5}  {'symbols':>7}  {'conf':>7}  {'tau MAE':>7}  {'task':>7}"
    return [header, *(_score_line(name, figures, width) for name, figures in rows.items())]


@dataset_app.command(name="eval")
def evaluate(
    split: Annotated[str, typer.Option(help="train, dev, test or all.")] = "test",
    origin: Annotated[str | None, typer.Option(help="Only written or only template entries.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the figures as JSON.")] = False,
    failures: Annotated[int, typer.Option(min=0, help="How many failures to list.")] = 10,
    path: DataOption = None,
) -> None:
    """Score lang2sym.Symbolizer: exact symbols, exact confidences, tau_h error and task success."""
    df = _selected(split, origin, path)
    if df.empty:
        fail(
            f"{_where(path)}: no entries with split {split!r}" + (f" and origin {origin!r}" if origin else "")
        )
    from lang2sym import Symbolizer  # the public name (tests put a fake there)
    from lang2sym.evaluation.lang2sym_dataset import evaluate as run_evaluation

    result = run_evaluation(df, Symbolizer(), path)
    result["failures_total"] = len(result["failures"])
    result["failures"] = result["failures"][:failures]
    if as_json:
        typer.echo(json.dumps(result, indent=2))
        return
    name = f"split={split}" + (f" origin={origin}" if origin else "")
    lines = [*_score_table("entries", {name: result}), ""]
    lines += [*_score_table("origin", result["by_origin"]), ""]
    lines += _score_table("phenomenon", result["by_phenomenon"])
    lines += ["", f"failures: {result['failures_total']} (showing {len(result['failures'])})"]
    for failure in result["failures"]:
        gold, predicted = failure["gold"], failure["predicted"]
        lines += [
            f"- {failure['id']}: {failure['text']}",
            f"    gold      {' '.join(gold['symbols']) or '(none)'}  {_numbers(gold['confidence'])}",
            f"    predicted {' '.join(predicted['symbols']) or '(none)'}  {_numbers(predicted['confidence'])}"
            f"  task {'ok' if failure['task_success'] else 'failed'}",
        ]
    typer.echo("\n".join(lines))


def _selected(split: str, origin: str | None, path: Path | None) -> Any:
    """The entries of ``split`` ("all" for every split) and ``origin`` (None: both), checked options."""
    from lang2sym import datasets as ds

    if split != "all" and split not in ds.SPLITS:
        fail(f"--split {split!r} is not one of {', '.join(ds.SPLITS)}, all")
    if origin is not None and origin not in ds.ORIGINS:
        fail(f"--origin {origin!r} is not one of {', '.join(ds.ORIGINS)}")
    try:
        df = ds.load(None if split == "all" else split, path)
    except ds.DatasetError as exc:
        fail(str(exc))
    return df if origin is None else df[df["origin"] == origin]


def _numbers(values: list[float]) -> str:
    return "[" + " ".join(f"{v:g}" for v in values) + "]"


# -- list --------------------------------------------------------------------------------------------------
@dataset_app.command(name="list")
def list_entries(
    split: Annotated[str, typer.Option(help="train, dev, test or all.")] = "all",
    origin: Annotated[str | None, typer.Option(help="Only written or only template entries.")] = None,
    path: DataOption = None,
) -> None:
    """List the entries: id, split, origin, floor plan and the start of the text (ids for `dataset show`)."""
    df = _selected(split, origin, path)
    lines = [
        "\t".join((str(row.id), str(row.split), str(row.origin), str(row.floorplan), _shortened(row.text)))
        for row in df.itertuples()
    ]
    typer.echo("\n".join(lines) if lines else "(no entries)")


def _shortened(text: str, width: int = 60) -> str:
    flat = " ".join(str(text).split())
    return flat if len(flat) <= width else flat[: width - 3] + "..."


# -- show --------------------------------------------------------------------------------------------------
@dataset_app.command()
def show(
    entry_id: Annotated[
        str | None, typer.Argument(help="Id of the entry to draw.", show_default=False)
    ] = None,
    out: Annotated[Path, typer.Option("--out", help="Image file to write (.png, .svg, .pdf).")] = Path(
        "route.png"
    ),
    floorplan: Annotated[
        str | None, typer.Option(help="Draw this floor plan alone instead of an entry.")
    ] = None,
    path: DataOption = None,
) -> None:
    """Draw an entry's floor plan, start, target and gold route (or a floor plan alone) to an image."""
    from lang2sym import datasets as ds

    if (entry_id is None) == (floorplan is None):
        fail("give either an entry ID or --floorplan NAME (one of them)")
    check_outputs({"--out": out}, _dataset_files(path))
    entry = None
    try:
        if entry_id is not None:
            entry = next((e for e in ds.iter_entries(path) if e.get("id") == entry_id), None)
            if entry is None:
                fail(f"no entry with id {entry_id!r} in the dataset (lang2sym dataset list shows the ids)")
            floorplan = str(entry.get("floorplan"))
        plan = ds.load_floorplan(floorplan, path)
    except ValueError as exc:  # DatasetError, unknown floor plan, broken plan file
        fail(str(exc))
    import matplotlib

    matplotlib.use("Agg")
    from lang2sym.datasets.plot import draw

    _save(draw(plan, entry), out)
    typer.echo(f"wrote {out}")


def _save(figure: Figure, out: Path) -> None:
    from lang2sym.io.atomic import save_figure

    try:
        save_figure(figure, out, dpi=150, bbox_inches="tight")
    except ValueError as exc:
        fail(f"--out {out}: {exc}")
    except OSError as exc:
        fail(f"--out {out}: cannot write there: {exc.strerror or exc}")


# -- generate ----------------------------------------------------------------------------------------------
@dataset_app.command()
def generate(
    n: Annotated[
        int, typer.Option("--n", min=1, help="Number of entries, spread over the floor plans.")
    ] = 1700,
    seed: Annotated[int, typer.Option(help="Random seed: a seed always writes the same entries.")] = 7,
    out: Annotated[
        Path | None,
        typer.Option("--out", help="File to write (default: guidance/template.jsonl of the dataset)."),
    ] = None,
    path: Annotated[
        Path | None,
        typer.Option(
            "--path", help="Dataset directory (floorplans/, splits.json) to use instead of the shipped data."
        ),
    ] = None,
) -> None:
    """Write the template entries: routes on the floor plans, said by the realizer, checked by the validator.

    The defaults reproduce the shipped datasets/guidance/template.jsonl byte for byte.
    """
    from lang2sym.datasets import DatasetError
    from lang2sym.datasets.reading import dataset_root
    from lang2sym.realizer.templates import GenerationError, generate, read_inputs, write_entries

    try:
        root = dataset_root(path)
        if out is None:
            default = root.joinpath("guidance", "template.jsonl")
            if not isinstance(default, Path):
                fail(f"{_where(path)} is not a directory that can be written to; give --out FILE")
            out = default
        # what generate reads: the floor plans and the splits (it writes guidance/template.jsonl itself)
        read = [Path(str(root.joinpath(name))) for name in ("floorplans", "splits.json")]
        check_outputs({"--out": out}, read, parents=False)  # write_entries makes the folder
        plans, splits = read_inputs(path)
        entries = generate(plans, splits, n, seed)
    except DatasetError as exc:
        fail(str(exc))
    except GenerationError as exc:
        fail(str(exc), code=1)
    try:
        write_entries(entries, out)
    except OSError as exc:
        fail(f"--out {out}: cannot write there: {exc.strerror or exc}")
    with_cue = sum(1 for e in entries if e["cues"])
    misleading = sum(1 for e in entries if e["misleading"])
    typer.echo(
        f"wrote {len(entries)} entries over {len(plans)} floor plans to {out} "
        f"({with_cue} with cues, {misleading} misleading)"
    )
