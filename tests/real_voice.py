"""A real-voice set built at test time from the Debian packages: the asterisk prompts (Allison Smith, 8 kHz,
CC-BY-SA-3.0) with their own transcripts, spliced with gaps of exact length, under degraded conditions.

Used by tests/audio/test_audio_real_voice.py (a few files) and benchmarks/audio.py (the whole table).
"""

from __future__ import annotations

import gzip
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from audio_helpers import ASTERISK, need, trimmed

TRANSCRIPTS = Path("/usr/share/doc/asterisk-core-sounds-en/core-sounds-en.txt.gz")
RATE = 8000
#: Gaps spliced between prompts (s): under 0.5 s they are no pause (the spec's min_pause_s), over it they are.
GAPS = (0.3, 0.44, 0.53, 0.7, 1.0, 1.5)


@dataclass(frozen=True)
class Item:
    """A recording (8 kHz), its transcript and its true pauses (``gaps``: start, end in s, any length)."""

    name: str
    samples: np.ndarray
    transcript: str
    gaps: tuple[tuple[float, float], ...]


def transcripts() -> dict[str, str]:
    """Prompt name -> transcript, for prompts that are plain words (no [tones], no digits-only prompts)."""
    need("the asterisk transcripts", TRANSCRIPTS.is_file(), "asterisk-core-sounds-en")
    out = {}
    for line in gzip.open(TRANSCRIPTS, "rt", encoding="utf-8"):
        name, sep, text = line.partition(": ")
        text = text.strip()
        if not sep or line.startswith(";") or "[" in text or "/" in name or not text:
            continue
        if (ASTERISK / f"{name}.wav").is_file():
            out[name] = text
    return out


def prompt(name: str) -> np.ndarray:
    import soundfile as sf

    samples, rate = sf.read(ASTERISK / f"{name}.wav", dtype="float32")
    assert rate == RATE, name
    return samples


def unspliced(n: int) -> list[Item]:
    """``n`` prompts as recorded, with their own transcripts (every ``k``-th of the sorted list)."""
    names = sorted(transcripts())
    step = max(1, len(names) // max(n, 1))
    said = transcripts()
    return [Item(name, prompt(name), said[name], ()) for name in names[::step][:n]]


def spliced(n: int) -> list[Item]:
    """``n`` recordings of three short prompts each (2-8 words), trimmed at -30 dB under their peak and
    joined by two gaps from :data:`GAPS` (cycled), with a little room noise (50 dB under the speech)."""
    said = transcripts()
    names = sorted(k for k, v in said.items() if 2 <= len(v.split()) <= 8)
    step = max(1, len(names) // (3 * n))
    names = names[::step]
    items = []
    for k in range(n):
        parts = [names[(3 * k + j) % len(names)] for j in range(3)]
        gaps = (GAPS[(2 * k) % len(GAPS)], GAPS[(2 * k + 1) % len(GAPS)])
        pieces, truth, t = [], [], 0.0
        for j, name in enumerate(parts):
            samples = trimmed(prompt(name), -30.0)
            pieces.append(samples)
            t += len(samples) / RATE
            if j < 2:
                pieces.append(np.zeros(int(round(gaps[j] * RATE)), np.float32))
                truth.append((t, t + gaps[j]))
                t += gaps[j]
        signal = np.concatenate(pieces)
        signal = signal + noise(len(signal), "white", k) * _rms(signal) * 10 ** (-50 / 20)
        text = " ".join(said[p].rstrip(".") + "." for p in parts)
        items.append(Item("+".join(parts), signal.astype(np.float32), text, tuple(truth)))
    return items


def _rms(x: np.ndarray) -> float:
    loud = x[np.abs(x) > 0.02 * np.max(np.abs(x))]
    return float(np.sqrt(np.mean(loud**2)))


def noise(n: int, color: str, seed: int) -> np.ndarray:
    """Unit-power white or pink (1/f, by spectral shaping) noise."""
    white = np.random.default_rng(seed).normal(0.0, 1.0, n)
    if color == "pink":
        spectrum = np.fft.rfft(white)
        spectrum[1:] /= np.sqrt(np.arange(1, len(spectrum)))
        white = np.fft.irfft(spectrum, n)
    return white / np.sqrt(np.mean(white**2))


def _mix(x: np.ndarray, snr_db: float, color: str, seed: int) -> np.ndarray:
    return x + noise(len(x), color, seed) * _rms(x) * 10 ** (-snr_db / 20)


def _telephone(x: np.ndarray) -> np.ndarray:
    spectrum = np.fft.rfft(x)
    freq = np.fft.rfftfreq(len(x), 1 / RATE)
    spectrum[(freq < 300) | (freq > 3400)] = 0
    return np.fft.irfft(spectrum, len(x))


def _reverb(x: np.ndarray, seed: int, rt60: float = 0.4) -> np.ndarray:
    t = np.arange(int(rt60 * RATE)) / RATE
    impulse = np.random.default_rng(seed).normal(0, 1, len(t)) * 10 ** (-3 * t / rt60)
    impulse[0] = 1.0 / 0.3
    wet = np.convolve(x, impulse * 0.3)[: len(x)]
    return wet * (np.max(np.abs(x)) / np.max(np.abs(wet)))


def _babble(x: np.ndarray, snr_db: float, seed: int) -> np.ndarray:
    """Four other prompts talking at once, looped under the whole recording."""
    said = sorted(transcripts())
    rng = np.random.default_rng(seed)
    talk = np.zeros(len(x))
    for name in rng.choice(said, 4, replace=False):
        voice = prompt(str(name))
        talk += np.resize(voice, len(x))
    return x + talk / _rms(talk) * _rms(x) * 10 ** (-snr_db / 20)


def _peak(x: np.ndarray, level: float = 0.5) -> np.ndarray:
    return x * (level / np.max(np.abs(x)))


#: Condition name -> how the recording is degraded (samples, seed) -> samples (8 kHz).
CONDITIONS: dict[str, Callable[[np.ndarray, int], np.ndarray]] = {
    "clean": lambda x, s: x,
    "white 20 dB": lambda x, s: _mix(x, 20, "white", s),
    "white 10 dB": lambda x, s: _mix(x, 10, "white", s),
    "white 5 dB": lambda x, s: _mix(x, 5, "white", s),
    "pink 20 dB": lambda x, s: _mix(x, 20, "pink", s),
    "pink 10 dB": lambda x, s: _mix(x, 10, "pink", s),
    "telephone + 20 dB": lambda x, s: _mix(_telephone(x), 20, "white", s),
    "clipped (x4)": lambda x, s: np.clip(_peak(x) * 4, -1, 1),
    "hum 50 Hz": lambda x, s: x + 0.3 * np.max(np.abs(x)) * np.sin(2 * np.pi * 50 * np.arange(len(x)) / RATE),
    "gain -30 dB": lambda x, s: x * 10 ** (-30 / 20),
    "DC offset": lambda x, s: x + 0.3,
    "8-bit": lambda x, s: np.round(_peak(x, 0.9) * 127) / 127,
    "reverb 0.4 s": lambda x, s: _reverb(x, s),
    "babble 10 dB": lambda x, s: _babble(x, 10, s),
}


def degraded(item: Item, condition: str, seed: int = 0) -> np.ndarray:
    """``item``'s samples under ``condition``, as float32 within [-1, 1]."""
    out = np.asarray(CONDITIONS[condition](item.samples.astype(np.float64), seed))
    return np.clip(out, -1.0, 1.0).astype(np.float32)
