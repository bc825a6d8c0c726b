"""``lang2sym eval ...``: score the detectors on public corpora nobody here wrote (Disfl-QA, AMI, routes).

The corpora are read from ``../shared/eval/`` next to the repository, or from ``$LANG2SYM_EVAL_DIR``
(the folder holding ``disfluency/`` and ``routes/``); ``--data`` points at another file or folder. Only typer
is imported at module level: the symbolizer and the evaluation code load inside the commands.
See docs/evaluation.md for what each figure means.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from importlib import import_module
from pathlib import Path
from typing import Annotated, Any

import typer

from .errors import fail

eval_app = typer.Typer(
    help="Evaluate on public data: Disfl-QA (fluent text), AMI (disfluency spans), routes (robustness).",
    no_args_is_help=True,
)

DataOption = Annotated[
    Path | None,
    typer.Option(
        "--data",
        help="Corpus file or folder (default: the shared sample under $LANG2SYM_EVAL_DIR or ../shared/eval).",
    ),
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print the report as JSON.")]
FailuresOption = Annotated[int, typer.Option("--failures", min=0, help="Print up to N examples of errors.")]
LimitOption = Annotated[
    int | None, typer.Option("--limit", min=1, help="Only the first N lines of each corpus file.")
]


def _load(module: Any, data: Path | None, limit: int | None) -> list:
    from lang2sym.evaluation import CorpusError

    try:
        items = module.load(data, limit)
    except CorpusError as exc:
        fail(str(exc))
    except (KeyError, TypeError) as exc:
        fail(f"{data or module.DEFAULT}: a line lacks the field {exc} (see its PROVENANCE.md for the schema)")
    if not items:
        fail(f"{data or module.DEFAULT}: no items to evaluate (an empty corpus)")
    return items


def _report(module: Any, data: Path | None, limit: int | None, failures: int) -> Any:
    """Load the corpus and score the default Symbolizer on it."""
    from lang2sym import Symbolizer

    items = _load(module, data, limit)
    return module.evaluate(Symbolizer(), items, failures)


def _emit(report: Any, as_json: bool, lines: list[str]) -> None:
    if as_json:
        typer.echo(json.dumps(report.to_dict(), indent=2, ensure_ascii=False))
    else:
        typer.echo("\n".join(lines))
    if report.crashes:
        raise typer.Exit(1)


def _prf(name: str, prf: Any, width: int) -> str:
    scores = f"{prf.precision:>9.3f}  {prf.recall:>6.3f}  {prf.f1:>6.3f}"
    return f"{name:<{width}}  {scores}  {prf.gold:>6}  {prf.pred:>6}"


def _crash_lines(crashes: list[tuple[str, str]]) -> list[str]:
    return [f"crash: {item}: {error}" for item, error in crashes]


def _corpus_command(name: str, help_text: str, lines_of: Callable[[Any, Any], list[str]]) -> None:
    """Register ``lang2sym eval NAME``: load the corpus of ``lang2sym.evaluation.NAME``, score the default
    Symbolizer, print ``lines_of(module, report)`` (or the JSON report); exit 1 if a text crashed it."""

    def command(
        data: DataOption = None,
        as_json: JsonOption = False,
        failures: FailuresOption = 0,
        limit: LimitOption = None,
    ) -> None:
        module = import_module(f"lang2sym.evaluation.{name}")
        report = _report(module, data, limit, failures)
        _emit(report, as_json, [] if as_json else lines_of(module, report))

    command.__doc__ = help_text
    eval_app.command(name)(command)


def _disflqa_lines(module: Any, report: Any) -> list[str]:
    r, b = report.removed, report.baseline_removed
    lines = [
        f"Disfl-QA: {report.n} questions scored, {report.skipped} source artefact(s) skipped, "
        f"{len(report.crashes)} crashes, {report.texts_per_second:.0f} texts/s",
        f"{'':<20}  {'exact match':>11}  {'removed-word P':>14}  {'R':>6}  {'F1':>6}",
        f"{'lang2sym':<20}  {report.exact_match:>11.3f}  {r.precision:>14.3f}  {r.recall:>6.3f}  "
        f"{r.f1:>6.3f}",
        f"{'do-nothing baseline':<20}  {report.baseline_exact_match:>11.3f}  {b.precision:>14.3f}  "
        f"{b.recall:>6.3f}  {b.f1:>6.3f}",
        *_crash_lines(report.crashes),
    ]
    for f in report.failures:
        lines += ["", f"[{f.id}] {f.disfluent}", f"  gold: {f.gold}", f"  ours: {f.predicted}"]
    return lines


def _ami_lines(module: Any, report: Any) -> list[str]:
    lines = [
        f"AMI: {report.n} dialogue acts, {len(report.crashes)} crashes (spans match when they overlap)",
        f"{'':<12}  {'precision':>9}  {'recall':>6}  {'F1':>6}  {'gold':>6}  {'ours':>6}",
        *(_prf(kind, report.scores[kind], 12) for kind in module.KINDS),
        _prf("baseline rep", report.naive_repetition, 12) + "  (every word said twice in a row)",
        f"discourse markers (so, well, you know): {report.markers}, read as hesitations: "
        f"{report.markers_as_hesitation}",
        *_crash_lines(report.crashes),
    ]
    for e in report.errors:
        lines += ["", f"[{e.id}] {e.kind} {e.error}: {e.span!r}", f"  {e.text}"]
    return lines


def _routes_lines(module: Any, report: Any) -> list[str]:
    rows = {**report.sources, "all": report.total}
    lines = [
        f"Routes: {report.total.n} instructions, {len(report.crashes)} crashes, "
        f"{report.texts_per_second:.0f} texts/s (Symbolizer.pipe)",
        f"{'':<8}  {'n':>4}  {'with symbol':>11}  {'unresolved':>10}  {'either':>6}  {'with cue':>8}  cues",
    ]
    for name, c in rows.items():
        cues = ", ".join(f"{k} {v}" for k, v in sorted(c.cues.items()))
        d = c.to_dict()
        lines.append(
            f"{name:<8}  {c.n:>4}  {d['with_symbol']:>11.3f}  {d['with_unresolved']:>10.3f}  "
            f"{d['symbol_or_unresolved']:>6.3f}  {d['with_cue']:>8.3f}  {cues}"
        )
    lines += [
        f"pause marks: {report.pause_marks}, read as pauses {report.pauses_read:.3f} "
        f"({report.pauses_as_hesitation} hesitations, {report.pauses_short_dropped} too short, dropped)",
        f"cut-off words followed by a restart: {report.cutoffs}, read as repairs "
        f"{report.cutoffs_read_share:.3f}"
        f" ({report.cutoffs_abandoned} more end the text)",
        f"markup left in fluent_text: {report.markup_left}",
        *_crash_lines(report.crashes),
    ]
    for f in report.failures:
        lines += ["", f"[{f['id']}] {f['problem']}", f"  {f['text']}"]
    if report.gold is not None:
        lines += ["", *_gold_lines(report.gold)]
    return lines


def _gold_lines(gold: Any) -> list[str]:
    """The scores on the blind gold labels (lang2sym.evaluation.routes_gold)."""
    rows = {**gold.sources, "all": gold.total}
    lines = [
        "Blind gold (lines 1-100 of maptask.jsonl and scout.jsonl): symbols and confidence exact on the "
        "decidable lines with gold symbols; unresolved spans match when of the same kind and overlapping",
        f"{'':<8}  {'lines':>5}  {'decid.':>6}  {'w/ sym':>6}  {'sym exact':>9}  {'conf exact':>10}  "
        f"{'complete':>8}  {'unres P':>7}  {'R':>5}  {'F1':>5}",
    ]
    for name, c in rows.items():
        d, u = c.to_dict(), c.span_total
        lines.append(
            f"{name:<8}  {c.lines:>5}  {c.decidable:>6}  {c.with_symbols:>6}  {d['symbols_exact']:>9.3f}  "
            f"{d['confidence_exact']:>10.3f}  {d['complete_agreement']:>8.3f}  {u.precision:>7.3f}  "
            f"{u.recall:>5.3f}  {u.f1:>5.3f}"
        )
    for m in gold.misses:
        lines += ["", f"[{m['id']}] gold {m['gold']}", f"  ours {m['ours']}"]
        if "text" in m:
            lines.append(f"  {m['text']}")
    return lines


_corpus_command(
    "disflqa",
    "Disfl-QA: fluent_text against the fluent question, and the do-nothing baseline.",
    _disflqa_lines,
)
_corpus_command(
    "ami", "AMI: P/R/F1 of hesitation spans and of repetition and correction reparanda.", _ami_lines
)
_corpus_command(
    "routes",
    "Route instructions (R2R, Map Task, SCOUT): symbols, cues, crashes, throughput, pause marks.",
    _routes_lines,
)
