"""Real audio for the audio tests, made at test time: espeak-ng speech, spliced human prompts, noise.

A system tool the Makefile installs (espeak-ng, the asterisk prompts) that is missing fails the test,
unless apt itself is unavailable: then the test is skipped with the reason.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ASTERISK = Path("/usr/share/asterisk/sounds/en")
ALSA = Path("/usr/share/sounds/alsa")


def need(what: str, present: bool, package: str) -> None:
    """Fail (or skip, without apt) when a system package the Makefile installs is missing."""
    if present:
        return
    if shutil.which("apt-get") is None:
        pytest.skip(f"{what} is missing and apt-get is not available to install {package}")
    pytest.fail(f"{what} is missing: `make system-deps` installs the Debian package {package}")


def espeak(ssml: str, path: Path, voice: str = "en") -> Path:
    """Speak SSML (``<break time="700ms"/>`` for pauses) into a WAV file with espeak-ng (22.05 kHz).

    ``voice``: espeak's default ``en`` is British English; ``en-us`` matches the acoustic model's accent.
    """
    need("espeak-ng", shutil.which("espeak-ng") is not None, "espeak-ng")
    subprocess.run(["espeak-ng", "-v", voice, "-m", "-w", str(path), f"<speak>{ssml}</speak>"], check=True)
    return path


def asterisk(prompt: str) -> Path:
    """One of the asterisk-core-sounds-en-wav prompts (one speaker, 8 kHz, CC-BY-SA-3.0)."""
    path = ASTERISK / f"{prompt}.wav"
    need(f"the asterisk prompt {path}", path.is_file(), "asterisk-core-sounds-en-wav")
    return path


def with_noise(samples: np.ndarray, snr_db: float, seed: int = 0) -> np.ndarray:
    """``samples`` plus white noise at ``snr_db`` below the speech's mean power (speech frames only)."""
    loud = samples[np.abs(samples) > 0.02 * np.max(np.abs(samples))]
    power = float(np.mean(loud**2)) / 10 ** (snr_db / 10)
    noise = np.random.default_rng(seed).normal(0.0, np.sqrt(power), len(samples))
    return (samples + noise).astype(np.float32)


def silences(
    clean: np.ndarray, rate: int, min_s: float = 0.2, level: float = 1e-3
) -> list[tuple[float, float]]:
    """Interior stretches of the clean signal below ``level`` lasting ``min_s`` or more: the true pauses."""
    quiet = np.abs(clean) < level
    edges = np.flatnonzero(np.diff(np.r_[0, quiet.astype(np.int8), 0]))
    runs = [(a / rate, b / rate) for a, b in zip(edges[::2], edges[1::2], strict=True)]
    length = len(clean) / rate
    return [(a, b) for a, b in runs if b - a >= min_s and a > 0 and b < length]


def trimmed(samples: np.ndarray, rel_db: float = -40.0) -> np.ndarray:
    """``samples`` without the leading and trailing stretch quieter than ``rel_db`` below the peak."""
    loud = np.flatnonzero(np.abs(samples) > np.max(np.abs(samples)) * 10 ** (rel_db / 20))
    return samples[loud[0] : loud[-1] + 1]
