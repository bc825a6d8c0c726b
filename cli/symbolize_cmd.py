"""``lang2sym symbolize``: one text to a table or JSON, or a file of texts to JSONL records."""

from __future__ import annotations

import re
import sys
from contextlib import nullcontext
from pathlib import Path
from typing import Annotated, Any

import typer

from lang2sym.trust import TrustConfig

from .batch import dumps, symbolize_chunks, write_chunks
from .errors import fail
from .output import check_outputs, output_stream, progress, summary
from .records import FORMATS, InputError, input_format, open_input, read_records
from .rule_options import rule_set


def symbolize_command(
    text: Annotated[
        str | None, typer.Argument(help="Guidance to symbolize (omit when using --input).")
    ] = None,
    input: Annotated[
        str | None,
        typer.Option(
            "--input",
            "-i",
            help="File of guidance: .txt (a text a line), .jsonl (field "
            "'text'), .csv (column 'text'); '-' reads stdin.",
        ),
    ] = None,
    output: Annotated[
        str | None,
        typer.Option("--output", "-o", help="Where the output goes ('-' or omitted: stdout)."),
    ] = None,
    fmt: Annotated[
        str | None,
        typer.Option(
            "--format",
            "-f",
            help="'table' (one TEXT only; the default on a terminal) or 'json' (one JSON record a line).",
        ),
    ] = None,
    input_fmt: Annotated[
        str | None, typer.Option("--input-format", help=f"Override the input format: {', '.join(FORMATS)}.")
    ] = None,
    a_hes: Annotated[float, typer.Option(help="Affect of a hesitation.")] = TrustConfig.a_hes,
    a_rep: Annotated[float, typer.Option(help="Affect of a repair or repetition.")] = TrustConfig.a_rep,
    a_unc: Annotated[float, typer.Option(help="Affect of an uncertainty cue.")] = TrustConfig.a_unc,
    rules: Annotated[
        Path | None,
        typer.Option(help="A JSONL rule file or directory to use INSTEAD of all the shipped rules."),
    ] = None,
    add_rules: Annotated[
        list[Path] | None,
        typer.Option("--add-rules", help="A JSONL rule file or directory to add to the rules (repeatable)."),
    ] = None,
    remove_rule: Annotated[
        list[str] | None,
        typer.Option("--remove-rule", metavar="ID", help="Drop the rule with this id (repeatable)."),
    ] = None,
    n_process: Annotated[
        int,
        typer.Option(
            "--n-process",
            min=1,
            help="Worker processes for --input (each starts its own pipeline, about a second; the output "
            "is the same and in the same order).",
        ),
    ] = 1,
    html: Annotated[
        str | None,
        typer.Option("--html", help="Also write a self-contained HTML view of TEXT's result to this file."),
    ] = None,
) -> None:
    """Turn guidance into direction symbols, per-symbol confidence, tau_h and the cues behind them.

    Exit codes: 0 success; 1 some input lines were bad (each got an error record); 2 the input could not
    be read or the options are wrong; 130/143 interrupted (an --output file is left as it was).
    """
    if text is None and input is None:
        fail("give TEXT or --input FILE")
    if text is not None and input is not None:
        fail("give TEXT or --input FILE, not both")
    if fmt is not None and fmt not in ("table", "json"):
        fail(f"--format {fmt!r} is not 'table' or 'json'")
    if input is not None and fmt == "table":
        fail("--format table is for one TEXT; with --input the output is JSON Lines (--format json)")
    if text is not None and input_fmt is not None:
        fail("--input-format is for --input FILE, not for one TEXT")
    if text is not None and n_process > 1:
        fail("--n-process is for --input FILE, not for one TEXT")
    if html is not None and input is not None:
        fail("--html shows one TEXT; for many texts use lang2sym.html_view.write_page from Python")
    check_outputs({"--output": output, "--html": html}, [input, rules, *(add_rules or [])])
    symbolizer = _symbolizer(a_hes, a_rep, a_unc, rule_set(rules, add_rules or [], remove_rule or []))
    if text is not None:
        to_terminal = output in (None, "-") and sys.stdout.isatty()
        guidance = _one(symbolizer, text, fmt or ("table" if to_terminal else "json"), output)
        if html is not None:
            _write_html(html, guidance, a_hes, a_rep, a_unc)
        return
    try:
        fmt_in = input_format(input, input_fmt)
        source = open_input(input, sys.stdin.buffer)
    except InputError as exc:
        fail(str(exc))
    try:
        with source, output_stream(output) as out, progress(source.lines, "symbolizing") as advance:
            with symbolizer.workers(n_process) if n_process > 1 else nullcontext(symbolizer) as runner:
                chunks = symbolize_chunks(runner, read_records(source.stream, fmt_in, input))
                n, bad = write_chunks(chunks, out, advance)
    except InputError as exc:  # the input changed after it was checked
        fail(f"{exc} ({'the output above is incomplete' if output in (None, '-') else 'no output written'})")
    summary(n, bad)


def _symbolizer(a_hes: float, a_rep: float, a_unc: float, rules):
    from lang2sym.pipeline.api import Symbolizer

    try:
        config = TrustConfig(a_hes=a_hes, a_rep=a_rep, a_unc=a_unc)
    except ValueError as exc:  # "TrustConfig.a_hes must be..." -> "--a-hes must be..."
        fail(re.sub(r"TrustConfig\.a_(\w+)", r"--a-\1", str(exc)))
    try:
        return Symbolizer(config, rules)
    except ValueError as exc:  # RuleError and any other refusal of the rules
        fail(str(exc))


def _one(symbolizer, text: str, fmt: str, output: str | None):
    try:
        guidance = symbolizer(text)
    except (TypeError, ValueError) as exc:
        fail(str(exc))
    record = guidance.to_dict()
    with output_stream(output) as out:
        out.write((dumps(record) if fmt == "json" else render_table(record)) + "\n")
    return guidance


def _write_html(path: str, guidance, a_hes: float, a_rep: float, a_unc: float) -> None:
    from lang2sym.html_view import write_page

    try:
        write_page(path, [guidance], config=TrustConfig(a_hes=a_hes, a_rep=a_rep, a_unc=a_unc))
    except OSError as exc:
        fail(f"--html {path}: cannot write there: {exc.strerror or exc}")


def render_table(record: dict[str, Any]) -> str:
    """A plain-text table of one record: a row per symbol, then the cues, landmarks and fluent text."""
    lines = [f"text      {record['text']}"]
    tau = record["tau_h"]
    lines.append(f"tau_h     {'none (no symbols)' if tau is None else f'{tau:.4f}'}")
    if record["phrases"]:
        lines.append("")
        lines.append(f"{'#':>3}  {'symbol':<6}  {'conf':>6}  {'phrase':<40}  cues")
        for k, phrase in enumerate(record["phrases"]):
            cues = ", ".join(
                f"{record['cues'][c]['type']} '{record['cues'][c]['text']}'" for c in phrase["cues"]
            )
            lines.append(
                f"{k:>3}  {phrase['direction']:<6}  {phrase['confidence']:>6.4f}  "
                f"{phrase['text'][:40]:<40}  {cues}"
            )
    if record["cues"]:
        lines.append("")
        lines.append("cues")
        for cue in record["cues"]:
            targets = ", ".join(str(s) for s in cue["symbols"]) or "no symbol"
            lines.append(
                f"  {cue['type']:<11} '{cue['text']}' [{cue['start']}:{cue['end']}] rule {cue['rule']} "
                f"-> symbols {targets}"
            )
    if record["landmarks"]:
        lines.append("landmarks " + ", ".join(f"'{lm['text']}'" for lm in record["landmarks"]))
    lines.append(f"fluent    {record['fluent_text']}")
    return "\n".join(lines)
