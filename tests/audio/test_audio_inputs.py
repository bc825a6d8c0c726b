"""Every bad input of the audio front end gets a clear error naming it; the CLI never shows a traceback."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

sf = pytest.importorskip("soundfile")
pytest.importorskip("pocketsphinx")

from lang2sym.audio import AudioError, analyze_audio  # noqa: E402
from lang2sym.audio.reading import load_audio  # noqa: E402
from lang2sym.audio.words_json import read_words  # noqa: E402

RATE = 16_000


def _speechlike(seconds: float = 1.0, rate: int = RATE) -> np.ndarray:
    t = np.arange(int(seconds * rate)) / rate
    return (0.3 * np.sin(2 * np.pi * 220 * t) * (0.5 + 0.5 * np.sin(2 * np.pi * 3 * t))).astype(np.float32)


def _bad_files(folder: Path) -> dict[str, tuple[Path, str]]:
    """name -> (file, what the message must say)."""
    cases: dict[str, tuple[Path, str]] = {}
    (folder / "empty.wav").write_bytes(b"")
    cases["empty"] = (folder / "empty.wav", "empty")
    sf.write(folder / "noframes.wav", np.zeros(0, np.float32), RATE)
    cases["no samples"] = (folder / "noframes.wav", "no audio samples")
    sf.write(folder / "short.wav", _speechlike(0.05), RATE)
    cases["short"] = (folder / "short.wav", "0.050 s long; at least 0.1 s")
    sf.write(folder / "silent.wav", np.zeros(RATE, np.float32), RATE)
    cases["silent"] = (folder / "silent.wav", "is silent")
    nan = _speechlike()
    nan[100] = np.nan
    nan[200] = np.inf
    sf.write(folder / "nan.wav", nan, RATE, subtype="FLOAT")
    cases["nan"] = (folder / "nan.wav", "2 samples are NaN or infinite")
    (folder / "corrupt.wav").write_bytes(b"RIFF\x24\x00\x00\x00WAVEjunkjunkjunk" + bytes(range(256)) * 4)
    cases["corrupt"] = (folder / "corrupt.wav", "not a readable audio file")
    sf.write(folder / "whole.wav", _speechlike(), RATE)
    whole = (folder / "whole.wav").read_bytes()
    (folder / "truncated.wav").write_bytes(whole[: len(whole) // 2])
    cases["truncated"] = (folder / "truncated.wav", "is truncated")
    cases["missing"] = (folder / "missing.wav", "no such file")
    (folder / "adir.wav").mkdir()
    cases["directory"] = (folder / "adir.wav", "is a directory")
    (folder / "notes.wav").write_text("this is text, not audio\n")
    cases["text file"] = (folder / "notes.wav", "not a readable audio file")
    sf.write(folder / "rate.wav", _speechlike(1.0, 96_000), 96_000)
    cases["rate"] = (folder / "rate.wav", "96000 Hz is outside")
    return cases


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory):
    return _bad_files(tmp_path_factory.mktemp("bad"))


@pytest.mark.parametrize(
    "case",
    [
        "empty",
        "no samples",
        "short",
        "silent",
        "nan",
        "corrupt",
        "truncated",
        "missing",
        "directory",
        "text file",
        "rate",
    ],
)
def test_bad_file_gets_an_error_naming_it(bad_files, case):
    path, message = bad_files[case]
    with pytest.raises(AudioError) as info:
        analyze_audio(path, transcript="turn left")
    assert str(path) in str(info.value) and message in str(info.value)


def test_truncated_flac_is_an_error(tmp_path):
    sf.write(tmp_path / "x.flac", _speechlike(2.0), RATE)
    data = (tmp_path / "x.flac").read_bytes()
    (tmp_path / "cut.flac").write_bytes(data[: len(data) // 2])
    with pytest.raises(AudioError, match="cut.flac"):
        load_audio(tmp_path / "cut.flac")


@pytest.mark.parametrize(
    "source, message",
    [
        (42, "a file path or a (samples, sample_rate) pair, got int"),
        ((np.zeros(10), 16000.5), "sample rate must be an integer"),
        ((np.array(["a", "b"]), 16000), "array of numbers"),
        ((np.zeros((2, 2, 2)), 16000), "3 dimensions"),
    ],
)
def test_wrong_type_of_source(source, message):
    with pytest.raises(AudioError) as info:
        load_audio(source)
    assert message in str(info.value)


def test_samples_pair_stereo_int16_and_resampling():
    stereo = (np.stack([_speechlike(1.0, 8000)] * 2, axis=1) * 32767).astype(np.int16)
    audio = load_audio((stereo, 8000))
    assert audio.sample_rate == 8000 and audio.duration_s == pytest.approx(1.0, abs=0.01)
    assert audio.samples.dtype == np.float32 and abs(np.max(np.abs(audio.samples)) - 0.3) < 0.02


def test_every_soundfile_format_and_depth(tmp_path):
    x = _speechlike(0.5, 44_100)
    for name, subtype in [
        ("a.wav", "PCM_16"),
        ("b.wav", "PCM_24"),
        ("c.wav", "FLOAT"),
        ("d.flac", "PCM_16"),
        ("e.ogg", "VORBIS"),
    ]:
        sf.write(tmp_path / name, np.stack([x, x], axis=1), 44_100, subtype=subtype)
        audio = load_audio(tmp_path / name)
        assert audio.sample_rate == 44_100 and len(audio.samples) == pytest.approx(8000, abs=2), name


@pytest.mark.parametrize(
    "data, message",
    [
        ({"text": "hi"}, "expected a list of words"),
        ([{"word": "go", "start": 0.5}], "'end' must be a number"),
        ([{"word": "go", "start": 0.5, "end": 0.2}], "ends (0.2) before it starts"),
        ([{"word": "go", "start": float("nan"), "end": 1}], "finite"),
        ([{"start": 0, "end": 1}], "has no 'word'"),
        ([{"word": "b", "start": 1, "end": 2}, {"word": "a", "start": 0, "end": 1}], "before the word ahead"),
        ([], "has no words"),
        ({"segments": [{"text": "no words"}]}, "word timestamps"),
    ],
)
def test_bad_word_timings(data, message):
    with pytest.raises(AudioError, match=f"rec.wav: word timings.*{_escape(message)}"):
        read_words(data, "rec.wav")


def _escape(text: str) -> str:
    import re

    return re.escape(text)


def test_word_timing_formats_agree():
    ours = [{"word": "turn", "start": 0.1, "end": 0.4}, {"word": "left", "start": 0.4, "end": 0.8}]
    whisper = {
        "segments": [
            {"words": [{"word": " turn", "start": 0.1, "end": 0.4, "probability": 0.9}]},
            {"words": [{"word": " left", "start": 0.4, "end": 0.8}]},
        ]
    }
    vosk = {"result": [dict(w, conf=1.0) for w in ours], "text": "turn left"}
    parsed = [
        [(w.word, w.start, w.end) for w in read_words(d, "x")]
        for d in (ours, {"words": ours}, whisper, vosk, [vosk])
    ]
    assert all(p == parsed[0] for p in parsed) and parsed[0][1] == ("left", 0.4, 0.8)


def test_word_timings_of_another_recording(tmp_path):
    sf.write(tmp_path / "a.wav", _speechlike(1.0), RATE)
    words = [{"word": "turn", "start": 0.1, "end": 0.4}, {"word": "left", "start": 3.0, "end": 3.4}]
    with pytest.raises(AudioError, match="run to 3.40 s but the audio is 1.00 s long"):
        analyze_audio(tmp_path / "a.wav", words=words)


def test_transcript_and_words_together(tmp_path):
    sf.write(tmp_path / "a.wav", _speechlike(1.0), RATE)
    with pytest.raises(AudioError, match="not both"):
        analyze_audio(tmp_path / "a.wav", transcript="turn left", words=[{"word": "a", "start": 0, "end": 1}])


# -- the CLI ---------------------------------------------------------------------------------------------
@dataclass
class Run:
    returncode: int
    stdout: str
    stderr: str


def _cli(*args: str, cwd: Path | None = None) -> Run:
    """``lang2sym analyze ARGS`` in this process; an exception other than the exit is a test failure."""
    from lang2sym.cli.app import app
    from typer.testing import CliRunner

    here = os.getcwd()
    try:
        if cwd is not None:
            os.chdir(cwd)
        result = CliRunner().invoke(app, ["analyze", *args])
    finally:
        os.chdir(here)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return Run(result.exit_code, result.stdout, result.stderr)


def test_cli_bad_file_alone_is_exit_2_without_traceback(bad_files):
    for case in ("corrupt", "silent", "missing", "truncated"):
        path, message = bad_files[case]
        run = _cli(str(path), "--transcript", "turn left")
        assert run.returncode == 2, (case, run.stderr)
        assert message in run.stderr and str(path) in run.stderr
    # and as a whole process: the message, no traceback
    exe = Path(sys.executable).with_name("lang2sym")
    path, message = bad_files["nan"]
    run = subprocess.run([str(exe), "analyze", str(path), "-t", "go"], capture_output=True, text=True)
    assert run.returncode == 2 and message in run.stderr and "Traceback" not in run.stderr


def test_cli_batch_error_records_and_the_batch_goes_on(bad_files, tmp_path):
    good = tmp_path / "good.wav"
    sf.write(good, _speechlike(1.0), RATE)
    words = tmp_path / "good.json"
    words.write_text(
        json.dumps([{"word": "turn", "start": 0.1, "end": 0.4}, {"word": "left", "start": 0.5, "end": 0.9}])
    )
    rows = [
        {"audio": "good.wav", "words": "good.json", "speaker": "s1"},
        {"audio": str(bad_files["corrupt"][0])},
        {"transcript": "no audio field"},
        {"audio": str(bad_files["nan"][0]), "transcript": "turn left"},
        {"audio": "good.wav", "words": "good.json", "speaker": "s2"},
    ]
    manifest = tmp_path / "m.jsonl"
    manifest.write_text("\n".join(json.dumps(r) for r in rows) + "\nnot json\n")
    out = tmp_path / "out.jsonl"
    run = _cli("--manifest", str(manifest), "--output", str(out))
    assert run.returncode == 1 and "Traceback" not in run.stderr
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["line"] for r in records] == [1, 2, 3, 4, 5, 6]
    assert ["error" in r for r in records] == [False, True, True, True, False, True]
    assert records[0]["input"] == {"speaker": "s1"} and records[4]["input"] == {"speaker": "s2"}
    assert records[0]["symbols"] == ["L"] and records[0]["audio"]["source"] == "words"
    assert records[0]["audio"]["file"] == "good.wav"
    assert "not a readable audio file" in records[1]["error"] and "corrupt.wav" in records[1]["error"]
    assert records[2]["error"] == "record has no field 'audio'"
    assert "NaN" in records[3]["error"] and "not valid JSON" in records[5]["error"]
    assert "6 records, 4 bad" in run.stderr


def test_cli_csv_manifest_and_files_list(tmp_path, bad_files):
    good = tmp_path / "good.wav"
    sf.write(good, _speechlike(1.0), RATE)
    (tmp_path / "w.json").write_text(json.dumps([{"word": "go", "start": 0.1, "end": 0.9}]))
    (tmp_path / "m.csv").write_text("audio,words,id\ngood.wav,w.json,7\n,,8\n")
    run = _cli("--manifest", str(tmp_path / "m.csv"))
    assert run.returncode == 1
    first, second = (json.loads(line) for line in run.stdout.splitlines())
    assert first["input"] == {"id": "7"} and first["audio"]["words"][0]["word"] == "go"
    assert second == {"line": 3, "error": "row has no 'audio' path", "input": {"id": "8"}}
    run = _cli(str(good), str(bad_files["silent"][0]))
    lines = [json.loads(line) for line in run.stdout.splitlines()]
    assert run.returncode == 1 and lines[1]["line"] == 2 and "is silent" in lines[1]["error"]


@pytest.mark.parametrize(
    "args, message",
    [
        ((), "give FILE... or --manifest"),
        (("a.wav", "b.wav", "--transcript", "x"), "exactly one FILE"),
        (("a.wav", "--transcript", "x", "--words", "w.json"), "at most one of"),
        (("a.wav", "--format", "yaml"), "'table' or 'json'"),
        (("a.wav", "--min-pause", "-1"), "--min-pause must be a finite number >= 0"),
        (("--manifest", "nope.jsonl"), "no such file"),
        (("--manifest", "m.xml"), "cannot tell the format"),
        (("a.wav", "--transcript-file", "nope.txt"), "cannot read"),
    ],
)
def test_cli_bad_options_are_exit_2(args, message, tmp_path):
    run = _cli(*args, cwd=tmp_path)
    assert run.returncode == 2 and message in run.stderr and "Traceback" not in run.stderr


def test_cli_output_is_atomic_and_writes_through_symlinks(tmp_path, bad_files):
    good = tmp_path / "good.wav"
    sf.write(good, _speechlike(1.0), RATE)
    (tmp_path / "w.json").write_text(json.dumps([{"word": "left", "start": 0.1, "end": 0.9}]))
    target = tmp_path / "real.json"
    target.write_text("old\n")
    link = tmp_path / "link.json"
    link.symlink_to(target)
    run = _cli(str(good), "--words", str(tmp_path / "w.json"), "--output", str(link))
    assert run.returncode == 0 and link.is_symlink()
    assert json.loads(target.read_text())["symbols"] == ["L"]
    out = tmp_path / "o.json"
    out.write_text("keep me\n")
    run = _cli(str(bad_files["corrupt"][0]), "--transcript", "x", "--output", str(out))
    assert run.returncode == 2 and out.read_text() == "keep me\n"
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]


def test_analyze_help_does_not_import_heavy_modules():
    code = (
        "import sys; from lang2sym.cli.app import app; from typer.main import get_command; "
        "get_command(app).main(['analyze', '--help'], standalone_mode=False); "
        "heavy = [m for m in ('spacy', 'torch', 'librosa', 'numba', 'pocketsphinx', 'soundfile', 'soxr', "
        "'pandas', 'matplotlib', 'numpy') if m in sys.modules]; print(heavy, file=sys.stderr)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "--transcript" in run.stdout and run.stderr.strip().splitlines()[-1] == "[]"


def test_cli_plot_is_written_atomically_and_a_bad_format_is_exit_2(tmp_path):
    pytest.importorskip("matplotlib")
    good = tmp_path / "good.wav"
    sf.write(good, _speechlike(1.0), RATE)
    (tmp_path / "w.json").write_text(json.dumps([{"word": "left", "start": 0.1, "end": 0.9}]))
    picture = tmp_path / "plot.png"
    picture.write_bytes(b"old")
    run = _cli(str(good), "--words", str(tmp_path / "w.json"), "--plot", str(picture))
    assert run.returncode == 0, run.stderr
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    run = _cli(str(good), "--words", str(tmp_path / "w.json"), "--plot", str(tmp_path / "plot.xyz"))
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert f"--plot {tmp_path / 'plot.xyz'}: cannot write 'xyz' images" in run.stderr
    assert sorted(os.listdir(tmp_path)) == ["good.wav", "plot.png", "w.json"]  # no temporary file left
