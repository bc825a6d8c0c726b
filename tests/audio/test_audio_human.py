"""Real human speech: asterisk-core-sounds-en-wav prompts (one speaker, 8 kHz telephone audio, CC-BY-SA-3.0),
spliced with gaps of known length, and one recording aligned as it is."""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest
from audio_helpers import ALSA, asterisk, need, trimmed, with_noise

sf = pytest.importorskip("soundfile")
pytest.importorskip("pocketsphinx")

from lang2sym.audio import analyze_audio  # noqa: E402
from lang2sym.audio.pauses import energy  # noqa: E402

TRANSCRIPTS = Path("/usr/share/doc/asterisk-core-sounds-en/core-sounds-en.txt.gz")


def _prompt(name: str) -> tuple[np.ndarray, int]:
    samples, rate = sf.read(asterisk(name), dtype="float32")
    return trimmed(samples, -30.0), rate


def test_spliced_prompts_with_known_gaps(tmp_path):
    """'left brace' <0.9 s> 'right brace' <0.3 s> 'left brace': one pause, on the second symbol only.

    At 30 dB SNR. The prompts are 8 kHz telephone audio: the /s/ of "brace" lies mostly above the band
    and ends 30 dB under the vowels, so at 20 dB SNR its end is under the noise and cannot be measured to
    50 ms (docs/audio.md, limits). The true gaps run between the prompts trimmed at -30 dB below their peak.
    """
    parts = [_prompt(n) for n in ("letters/ascii123", "letters/ascii125", "letters/ascii123")]
    rate = parts[0][1]
    gaps = [0.9, 0.3]
    pieces, truth, t = [], [], 0.0
    for k, (samples, _) in enumerate(parts):
        pieces.append(samples)
        t += len(samples) / rate
        if k < len(gaps):
            pieces.append(np.zeros(int(gaps[k] * rate), np.float32))
            truth.append((t, t + gaps[k]))
            t += gaps[k]
    sf.write(tmp_path / "spliced.wav", with_noise(np.concatenate(pieces), 30, seed=5), rate)
    g = analyze_audio(tmp_path / "spliced.wav", transcript="left brace, right brace, left brace")
    (pause,) = g.audio.pauses  # the 0.3 s gap is below min_pause_s
    assert pause.kind == "silent"
    assert abs(pause.start - truth[0][0]) <= 0.05 and abs(pause.end - truth[0][1]) <= 0.05
    assert g.directions == ["L", "R", "L"] and g.confidences == [1.0, 0.5, 1.0]
    assert g.cues[pause.cue].symbols == (1,)


def test_unspliced_recording_aligns_to_its_transcript():
    """A whole prompt as recorded: every transcript word aligned, inside the speech, in order, no pause."""
    need("the asterisk transcripts", TRANSCRIPTS.is_file(), "asterisk-core-sounds-en")
    lines = gzip.open(TRANSCRIPTS, "rt", encoding="utf-8").read().splitlines()
    text = next(line.split(": ", 1)[1] for line in lines if line.startswith("vm-rec-name:"))
    path = asterisk("vm-rec-name")
    g = analyze_audio(path, transcript=text)
    words = g.audio.words
    assert [w.word.lower() for w in words] == [
        w.lower() for w in "After the tone say your name and then press the pound key".split()
    ]
    assert all(a.end <= b.start + 1e-6 for a, b in zip(words, words[1:], strict=False))
    samples, rate = sf.read(path, dtype="float32")
    level = energy(samples if rate == 16000 else np.repeat(samples, 2))  # 8 kHz -> 16 kHz frame grid
    loud = np.flatnonzero(level.db > level.threshold)
    onset, offset = level.time(loud[0]), level.time(loud[-1])
    assert abs(words[0].start - onset) <= 0.05 and abs(words[-1].end - offset) <= 0.08
    assert g.audio.pauses == ()


def test_alsa_48khz_recording_says_front_left():
    """alsa-utils' channel-test WAV (48 kHz, another human speaker): aligned and read as a left turn."""
    path = ALSA / "Front_Left.wav"
    need(str(path), path.is_file(), "alsa-utils")
    g = analyze_audio(path, transcript="Front left")
    assert [w.word for w in g.audio.words] == ["Front", "left"] and g.audio.sample_rate == 48_000
    assert g.directions == ["L"] and g.audio.pauses == ()
    assert 0 <= g.audio.words[0].start < g.audio.words[1].end <= g.audio.duration_s
