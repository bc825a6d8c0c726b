"""Reading and checking audio: any file soundfile reads (or a (samples, rate) pair) -> 16 kHz mono float32.

Every problem becomes an :class:`AudioError` naming the input, never a library traceback.
soundfile and soxr take milliseconds to import and read; librosa (a numba JIT in every new process) is not
used here on purpose.
"""

from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .types import AudioError

RATE = 16_000  #: the rate everything downstream works at (the acoustic model's)
MIN_RATE, MAX_RATE = 8_000, 48_000
MIN_SECONDS = 0.1
#: Peak level below which a recording counts as silent (-60 dBFS: far under any speech, above dither).
SILENT_PEAK = 10 ** (-60 / 20)
# libsndfile notes a WAV whose header promises more data than the file holds as "data : N (should be M)".
_SHOULD_BE = re.compile(r"data\s*:\s*(\d+)\s*\(should be (\d+)\)")
_STREAMED = 0x7FFF0000  # header sizes this large (or 0) mean "unknown length" (written to a pipe), not a cut


@dataclass(frozen=True)
class Audio:
    """Mono samples at :data:`RATE`, the input's own sample rate and its name for messages."""

    samples: np.ndarray
    sample_rate: int
    name: str

    @property
    def duration_s(self) -> float:
        return len(self.samples) / RATE


def load_audio(source: Any, name: str | None = None) -> Audio:
    """Read ``source`` (a path, or a ``(samples, sample_rate)`` pair) and check it is usable speech audio."""
    if isinstance(source, str | os.PathLike):
        label = name or str(source)
        samples, rate = _read_file(Path(source), label)
    elif isinstance(source, tuple) and len(source) == 2:
        label = name or "<samples>"
        samples, rate = _from_pair(source, label)
    else:
        raise AudioError(
            f"{name or '<input>'}: audio must be a file path or a (samples, sample_rate) pair, "
            f"got {type(source).__name__}"
        )
    return Audio(_to_16k(_check(samples, rate, label), rate), rate, label)


def _read_file(path: Path, label: str) -> tuple[np.ndarray, int]:
    import soundfile as sf

    try:
        st = path.stat()
    except FileNotFoundError:
        raise AudioError(f"{label}: no such file") from None
    except OSError as exc:
        raise AudioError(f"{label}: cannot read: {exc.strerror or exc}") from None
    if stat.S_ISDIR(st.st_mode):
        raise AudioError(f"{label}: is a directory, not an audio file")
    if not stat.S_ISREG(st.st_mode):  # /dev/zero would be read for ever, a FIFO cannot be read twice
        kind = "a FIFO (named pipe)" if stat.S_ISFIFO(st.st_mode) else "a device or socket"
        raise AudioError(f"{label}: is {kind}, not a regular file; save the audio to a file first")
    if st.st_size == 0:
        raise AudioError(f"{label}: is empty (0 bytes)")
    if not os.access(path, os.R_OK):  # libsndfile says only "System error."
        raise AudioError(f"{label}: cannot read: permission denied")
    try:
        info = sf.info(str(path))
        samples, rate = sf.read(str(path), dtype="float32", always_2d=True)
    except PermissionError as exc:
        raise AudioError(f"{label}: cannot read: {exc.strerror or exc}") from None
    except (sf.SoundFileError, RuntimeError, OSError, ValueError) as exc:
        raise AudioError(f"{label}: not a readable audio file ({_reason(exc)})") from None
    match = _SHOULD_BE.search(info.extra_info or "")
    if match and 0 < int(match.group(1)) < _STREAMED:
        raise AudioError(
            f"{label}: is truncated: its header announces {int(match.group(1))} bytes of audio "
            f"but the file holds {int(match.group(2))}"
        )
    if len(samples) < info.frames:
        raise AudioError(f"{label}: is truncated: {len(samples)} of {info.frames} frames could be read")
    return samples, int(rate)


def _reason(exc: Exception) -> str:
    text = str(exc).strip()
    return text.split(": ", 1)[1] if text.startswith("Error opening") and ": " in text else text


def _from_pair(pair: tuple, label: str) -> tuple[np.ndarray, int]:
    samples, rate = pair
    if isinstance(rate, bool) or not isinstance(rate, int | np.integer):
        raise AudioError(f"{label}: sample rate must be an integer, got {type(rate).__name__}")
    try:
        array = np.asarray(samples)
    except (TypeError, ValueError) as exc:
        raise AudioError(f"{label}: samples are not an array of numbers ({exc})") from None
    if array.dtype.kind not in "fiu" or array.ndim not in (1, 2):
        raise AudioError(
            f"{label}: samples must be a 1-D (mono) or 2-D (frames x channels) array of numbers, "
            f"got dtype {array.dtype} with {array.ndim} dimensions"
        )
    array = _pcm_scaled(array, label)
    if array.ndim == 2 and array.shape[0] < array.shape[1]:
        array = array.T  # channels first, (2, N) as librosa and torchaudio give it: no recording has more
        # channels than frames
    return (array[:, None] if array.ndim == 1 else array), int(rate)


def _pcm_scaled(array: np.ndarray, label: str) -> np.ndarray:
    """Samples as float32 in [-1, 1]. Integer PCM is scaled by its format's range: int8/16/32 by the type's,
    uint8 about its midpoint 128. int64 is no PCM format (it is what ``np.array([...])`` of ints makes): it
    is scaled as the narrowest of 16-, 24- and 32-bit PCM that holds its values."""
    kind = array.dtype.kind
    if kind == "f":
        return array.astype(np.float32, copy=False)
    if kind == "u":
        if array.dtype != np.uint8:
            raise AudioError(f"{label}: {array.dtype} samples are no PCM format; give int16, int32 or float")
        return (array.astype(np.float32) - 128.0) / 128.0
    if array.dtype == np.int64:
        peak = int(np.abs(array).max()) if array.size else 0
        bits = next((b for b in (16, 24, 32) if peak <= 2 ** (b - 1)), None)
        if bits is None:
            raise AudioError(f"{label}: int64 samples up to {peak} are outside 32-bit PCM")
        return (array / float(2 ** (bits - 1))).astype(np.float32)
    return (array / float(-np.iinfo(array.dtype).min)).astype(np.float32)


def _check(samples: np.ndarray, rate: int, label: str) -> np.ndarray:
    """Mono samples after the checks of item 2 of the audio issue; raises AudioError otherwise."""
    if not MIN_RATE <= rate <= MAX_RATE:
        raise AudioError(f"{label}: sample rate {rate} Hz is outside the supported {MIN_RATE}-{MAX_RATE} Hz")
    if samples.size == 0:
        raise AudioError(f"{label}: contains no audio samples")
    if not np.isfinite(samples).all():
        bad = int((~np.isfinite(samples)).any(axis=1).sum())
        raise AudioError(f"{label}: {bad} samples are NaN or infinite; the file is corrupt")
    mono = samples.mean(axis=1) if samples.shape[1] > 1 else samples[:, 0]
    seconds = len(mono) / rate
    if seconds < MIN_SECONDS:
        raise AudioError(f"{label}: is {seconds:.3f} s long; at least {MIN_SECONDS} s is needed")
    peak = float(np.max(np.abs(mono)))
    if peak < SILENT_PEAK:
        level = "-inf" if peak == 0 else f"{20 * np.log10(peak):.0f}"
        raise AudioError(f"{label}: is silent (peak level {level} dBFS): there is no speech to analyse")
    return mono


def _to_16k(mono: np.ndarray, rate: int) -> np.ndarray:
    if rate == RATE:
        return np.ascontiguousarray(mono, dtype=np.float32)
    import soxr

    return soxr.resample(mono, rate, RATE).astype(np.float32, copy=False)
