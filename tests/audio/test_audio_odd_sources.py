"""Sources that used to get a wrong or confusing answer: unreadable, non-regular files, channels-first
arrays, integer samples of a type wider than their values, and non-finite options."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("soundfile")
pytest.importorskip("pocketsphinx")

from lang2sym.audio import AudioError, analyze_audio  # noqa: E402
from lang2sym.audio.reading import load_audio  # noqa: E402

WAV = Path(__file__).parents[2] / "datasets" / "examples" / "guidance.wav"
RATE = 16_000


def _tone(seconds: float = 1.0) -> np.ndarray:
    t = np.arange(int(seconds * RATE)) / RATE
    return (0.3 * np.sin(2 * np.pi * 220 * t)).astype(np.float32)


def test_a_fifo_and_a_device_are_named_as_such(tmp_path):
    fifo = tmp_path / "pipe.wav"
    os.mkfifo(fifo)
    with pytest.raises(AudioError, match=r"pipe.wav: is a FIFO \(named pipe\), not a regular file"):
        load_audio(fifo)
    with pytest.raises(AudioError, match="/dev/zero: is a device or socket, not a regular file"):
        load_audio("/dev/zero")


def test_an_unreadable_file_says_permission_denied(tmp_path, monkeypatch):
    """libsndfile said "System error.". Root may read a mode-000 file (so there is nothing to refuse): as
    root the test makes os.access answer as it does for any other user."""
    locked = tmp_path / "locked.wav"
    shutil.copy(WAV, locked)
    os.chmod(locked, 0)
    if os.geteuid() == 0:
        real = os.access
        monkeypatch.setattr(os, "access", lambda p, mode: False if Path(p) == locked else real(p, mode))
    with pytest.raises(AudioError) as info:
        load_audio(locked)
    assert str(info.value) == f"{locked}: cannot read: permission denied"


def test_channels_first_arrays_are_read_as_frames_by_channels():
    stereo = np.stack([_tone(), 0.5 * _tone()], axis=1)  # (N, 2)
    first = load_audio((stereo.T.copy(), RATE))  # (2, N), as librosa and torchaudio give it
    assert first.duration_s == pytest.approx(1.0)
    assert np.array_equal(first.samples, load_audio((stereo, RATE)).samples)


def test_integer_samples_of_any_width_are_scaled_by_their_pcm_range():
    pcm16 = (_tone() * 32768).astype(np.int16)
    expected = load_audio((pcm16, RATE)).samples
    assert float(np.max(np.abs(expected))) == pytest.approx(0.3, abs=1e-3)
    as_int64 = load_audio((pcm16.astype(np.int64), RATE)).samples  # np.array([...]) of ints
    assert np.allclose(as_int64, expected)
    pcm32 = (_tone().astype(np.float64) * 2**31).astype(np.int32)
    assert np.allclose(load_audio((pcm32, RATE)).samples, expected, atol=1e-4)
    assert np.allclose(load_audio((pcm32.astype(np.int64), RATE)).samples, expected, atol=1e-4)
    pcm8 = np.round(_tone() * 128 + 128).astype(np.uint8)
    assert np.allclose(load_audio((pcm8, RATE)).samples, expected, atol=1 / 64)
    with pytest.raises(AudioError, match="uint16 samples are no PCM format"):
        load_audio((pcm16.astype(np.uint16), RATE))


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
@pytest.mark.parametrize(
    "command, option",
    [("analyze", "--min-pause"), ("symbolize", "--a-hes"), ("symbolize", "--a-unc")],
)
def test_non_finite_options_are_one_line_errors(command, option, value):
    args = [str(WAV)] if command == "analyze" else ["turn left"]
    proc = subprocess.run(
        [sys.executable, "-m", "lang2sym.cli.app", command, *args, option, value],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and proc.stdout == ""
    assert len(proc.stderr.splitlines()) == 1 and f"{option} must be a" in proc.stderr, proc.stderr


def test_a_transcript_far_longer_than_the_audio_is_refused_at_once_without_echoing_it():
    """A 1.2 MB transcript for 4.6 s of audio took 181 s and 6.9 GB, then echoed itself in a 120 kB error."""
    from lang2sym.audio.analyze import MAX_CHARS_PER_S

    transcript = "go straight then take the second left " * 32_000  # 1.2 MB
    with pytest.raises(AudioError) as info:
        analyze_audio(str(WAV), transcript=transcript)
    message = str(info.value)
    assert "the transcript has 1,216,000 characters for 4.6 s of audio" in message and len(message) < 250
    assert MAX_CHARS_PER_S * 4.6 > 3 * len("Go straight down the hall, then take the second left.")
    said = "Go straight down the hall, then take the second left."
    assert analyze_audio(str(WAV), transcript=said).audio.source == "alignment"
    proc = subprocess.run(
        [sys.executable, "-m", "lang2sym.cli.app", "analyze", str(WAV), "-t", transcript[:100_000]],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and len(proc.stderr.splitlines()) == 1 and len(proc.stderr) < 300
