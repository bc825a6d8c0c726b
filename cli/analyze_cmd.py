"""``lang2sym analyze``: recordings -> symbols, confidences and tau_h, with silent and filled pauses as cues.

Only typer loads for ``--help``; soundfile, pocketsphinx, spaCy and matplotlib are imported when used.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Annotated, Any

import typer

from lang2sym.trust import TrustConfig

from .batch import dumps, output_record
from .errors import fail
from .output import audio_progress, check_outputs, output_stream, progress, summary
from .records import InputError, Record, input_format, open_input, read_records

#: A recording's own fields in a manifest row; every other field is carried into its record.
MANIFEST_FIELDS = ("audio", "transcript", "words")


def analyze_command(
    files: Annotated[
        list[str] | None, typer.Argument(help="Recordings (WAV, FLAC, OGG; 8-48 kHz; mono or stereo).")
    ] = None,
    transcript: Annotated[
        str | None, typer.Option("--transcript", "-t", help="What is said in FILE: aligned to the audio.")
    ] = None,
    transcript_file: Annotated[
        Path | None, typer.Option("--transcript-file", help="A UTF-8 file holding FILE's transcript.")
    ] = None,
    words: Annotated[
        Path | None,
        typer.Option("--words", help="Word timings of FILE: JSON, ours or Whisper- or Vosk-style."),
    ] = None,
    manifest: Annotated[
        str | None,
        typer.Option(
            "--manifest",
            "-m",
            help="A batch: .jsonl/.csv rows with 'audio' and optional 'transcript'/'words' (paths relative "
            "to the manifest); other fields are carried through. A .txt manifest lists one file a line.",
        ),
    ] = None,
    fmt: Annotated[
        str | None,
        typer.Option("--format", "-f", help="For one FILE: 'table' (default on a terminal) or 'json'."),
    ] = None,
    output: Annotated[
        str | None, typer.Option("--output", "-o", help="Where the JSON records go ('-' or omitted: stdout).")
    ] = None,
    min_pause: Annotated[
        float,
        typer.Option("--min-pause", help="Shortest silence (s) between words that counts as hesitation."),
    ] = TrustConfig.min_pause_s,
    plot: Annotated[
        Path | None,
        typer.Option("--plot", help="For one FILE: draw waveform, words, pauses and symbols (PNG)."),
    ] = None,
) -> None:
    """Find hesitation in recorded route guidance: word timings, silent and filled pauses, symbols, tau_h.

    Timings come from --words if given, else from aligning --transcript, else from speech recognition with
    a route-guidance language model. Exit codes: 0 success; 1 some recordings were bad (each got an error
    record); 2 the input could not be read or the options are wrong.
    """
    files = files or []
    if not files and manifest is None:
        fail("give FILE... or --manifest M: the recordings to analyze (see lang2sym analyze --help)")
    if files and manifest is not None:
        fail("give FILE... or --manifest M, not both")
    given = [
        name
        for name, v in (
            ("--transcript", transcript),
            ("--transcript-file", transcript_file),
            ("--words", words),
        )
        if v is not None
    ]
    if len(given) > 1:
        fail(f"give at most one of --transcript, --transcript-file and --words (got {', '.join(given)})")
    if given and len(files) != 1:
        fail(f"{given[0]} describes one recording: give exactly one FILE (use --manifest for a batch)")
    if fmt is not None and fmt not in ("table", "json"):
        fail(f"--format {fmt!r} is not 'table' or 'json'")
    if plot is not None and len(files) != 1:
        fail("--plot draws one recording: give exactly one FILE")
    check_outputs({"--output": output, "--plot": plot}, [*files, transcript_file, words, manifest])
    if transcript_file is not None:
        transcript = _read_transcript(transcript_file)
    symbolizer = _symbolizer(min_pause)
    if len(files) == 1:
        _one(symbolizer, files[0], transcript, words, fmt, output, plot)
        return
    rows = list(_file_rows(files) if files else _manifest_rows(manifest))  # small: paths, not audio
    recordings = [p for _, _, r in rows if not isinstance(r, str) for p in (r.source, r.words)]
    check_outputs({"--output": output}, [p for p in recordings if isinstance(p, str | Path)])
    with output_stream(output) as out, progress(len(rows), "analyzing", minimum=2) as advance:
        n, bad = _batch(symbolizer, rows, out, advance)
    summary(n, bad)


def _read_transcript(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8").strip()
    except (OSError, UnicodeDecodeError) as exc:
        fail(f"--transcript-file {path}: cannot read: {getattr(exc, 'strerror', None) or exc}")
    raise AssertionError  # unreachable: fail raises


def _symbolizer(min_pause: float):
    from lang2sym.pipeline.api import Symbolizer

    try:
        return Symbolizer(TrustConfig(min_pause_s=min_pause))
    except ValueError as exc:
        fail(str(exc).replace("TrustConfig.min_pause_s", "--min-pause"))


def _one(symbolizer, file: str, transcript, words, fmt, output, plot) -> None:
    from lang2sym.audio import AudioError, AudioRequest, analyze_many

    try:
        with audio_progress("recognizing") as report:
            guidance = next(
                analyze_many(symbolizer, [AudioRequest(file, transcript, words)], progress=report)
            )
    except AudioError as exc:
        fail(str(exc))
    record = guidance.to_dict()
    record["audio"] = {"file": guidance.audio.name, **record["audio"]}
    if plot is not None:
        _plot(guidance, file, plot)
    fmt = fmt or ("table" if output in (None, "-") and sys.stdout.isatty() else "json")
    with output_stream(output) as out:
        out.write((render_audio_table(record) if fmt == "table" else dumps(record)) + "\n")


def _plot(guidance, file: str, path: Path) -> None:
    from lang2sym.audio.plot import plot_guidance
    from lang2sym.audio.reading import load_audio

    try:
        plot_guidance(guidance, load_audio(file).samples, path)
    except ValueError as exc:  # an image format matplotlib cannot write
        fail(f"--plot {path}: {exc}")
    except OSError as exc:
        fail(f"--plot {path}: cannot write: {exc.strerror or exc}")


def _record(line: int, fields: dict[str, Any], result) -> dict[str, Any]:
    """The ``symbolize`` record plus ``audio`` (with the ``file`` as given), or an error record; the row's
    other fields go under ``input``."""
    record = output_record(Record(line, fields, None), result, own=MANIFEST_FIELDS)
    if "audio" in record:
        record["audio"] = {"file": result.audio.name, **record["audio"]}
    return record


# -- batches -------------------------------------------------------------------------------------------------
Row = tuple[int, dict[str, Any], Any]  # (line, fields to carry, AudioRequest or an error message)


def _file_rows(files: list[str]) -> Iterator[Row]:
    from lang2sym.audio import AudioRequest

    for k, file in enumerate(files, 1):
        yield k, {}, AudioRequest(file)


def _manifest_rows(manifest: str) -> Iterator[Row]:
    """The manifest's rows as requests (a bad row gets its message instead). Exit 2 if it cannot be read:
    it is checked whole before any row is used, as ``symbolize`` checks its input."""
    try:
        fmt = input_format(manifest, None)
        source = open_input(manifest, sys.stdin.buffer)
    except InputError as exc:
        fail(f"--manifest {exc}")
    if manifest == "-":
        fmt = _stdin_format(source.stream)
    base = Path(manifest).parent if manifest != "-" else Path(".")

    def rows() -> Iterator[Row]:
        with source:
            for record in read_records(source.stream, fmt, manifest, key="audio"):
                if record.error is not None:
                    yield record.line, record.fields, record.error
                elif fmt != "txt":
                    yield record.line, record.fields, _request(record.fields, base)
                elif record.text.strip():
                    yield record.line, {}, _request({"audio": record.text.strip()}, base)

    return rows()


def _stdin_format(stream: IO[str]) -> str:
    """A manifest on stdin is JSON Lines when its first line is an object, else a file name a line."""
    head = stream.read(4096)
    stream.seek(0)
    return "jsonl" if head.lstrip().startswith("{") else "txt"


def _request(fields: dict[str, Any], base: Path):
    """An AudioRequest for one manifest row, or the message saying what is wrong with the row. An empty
    CSV cell is no value."""
    from lang2sym.audio import AudioRequest

    audio = fields.get("audio")
    if audio is None or audio == "":
        return "row has no 'audio' path"
    if not isinstance(audio, str):
        return f"field 'audio' is {type(audio).__name__}, not a path"
    transcript, words = fields.get("transcript") or None, fields.get("words") or None
    if transcript is not None and not isinstance(transcript, str):
        return f"field 'transcript' is {type(transcript).__name__}, not a string"
    if isinstance(words, str):
        words = base / words
    return AudioRequest(base / audio, transcript, words, name=audio)


def _batch(symbolizer, rows: Iterator[Row], out: IO[str], advance) -> tuple[int, int]:
    """One JSONL record per row, in order; a bad recording gets ``{"line": N, "error": ...}``."""
    from lang2sym.audio import AudioError, analyze_many

    n = bad = 0
    for line, fields, request in rows:
        result = request
        if not isinstance(request, str):
            result = next(analyze_many(symbolizer, [request], errors="return"))
            result = str(result) if isinstance(result, AudioError) else result
        record = _record(line, fields, result)
        bad += "error" in record
        out.write(dumps(record) + "\n")
        out.flush()
        n += 1
        advance(1)
    return n, bad


# -- the table -----------------------------------------------------------------------------------------------
def render_audio_table(record: dict[str, Any]) -> str:
    """The words on a time line with the pauses between them, then the usual symbol table."""
    from .symbolize_cmd import render_table

    audio = record["audio"]
    head = (
        f"file      {audio['file']}  ({audio['duration_s']:.2f} s, {audio['sample_rate']} Hz, "
        f"timings: {audio['source']})"
    )
    lines = [head, "", "time line"]
    pauses = {p["after"]: [] for p in audio["pauses"]}
    for p in audio["pauses"]:
        pauses[p["after"]].append(p)
    filled = {p["start"] for p in audio["pauses"] if p["kind"] == "filled"}
    run: list[str] = []
    run_start = None

    def close_run() -> None:
        if run:
            lines.append(f"  {run_start:6.2f}s  {' '.join(run)}")
            run.clear()

    for p in pauses.get(None, []):
        lines.append(f"  {p['start']:6.2f}s  ~~ filled pause {p['end'] - p['start']:.2f} s ~~")
    for k, word in enumerate(audio["words"]):
        if word["start"] in filled:
            close_run()
            lines.append(
                f"  {word['start']:6.2f}s  ~~ '{word['word']}' filled pause "
                f"{word['end'] - word['start']:.2f} s ~~"
            )
        else:
            if not run:
                run_start = word["start"]
            run.append(word["word"])
        for p in pauses.get(k, []):
            if p["kind"] == "silent":
                close_run()
                lines.append(f"  {p['start']:6.2f}s  -- silent pause {p['end'] - p['start']:.2f} s --")
    close_run()
    for note in audio.get("notes", []):
        lines.append(f"note      {note}")
    return "\n".join(lines) + "\n\n" + render_table(record)
