"""Long recordings are recognised in chunks cut in the silences the voice-activity model finds."""

from __future__ import annotations

import numpy as np
import pytest
from audio_helpers import espeak

from lang2sym.audio import chunks
from lang2sym.audio.vad import WINDOW_S, Activity


def _activity(speech: list[tuple[float, float]], duration_s: float) -> Activity:
    prob = np.zeros(int(np.ceil(duration_s / WINDOW_S)), dtype=np.float32)
    for a, b in speech:
        prob[int(a / WINDOW_S) : int(b / WINDOW_S)] = 1.0
    return Activity(prob, duration_s)


def test_chunks_cover_the_recording_are_bounded_and_cut_in_the_longest_late_silence():
    # speech 0-3, 3.5-7, 9-12, 12.2-20 s: within the first 10 s window the long gap 7-9 s is cut (at 8 s)
    vad = _activity([(0, 3), (3.5, 7), (9, 12), (12.2, 20)], 20.0)
    bounds = chunks.chunk_bounds(vad, 20.0, max_s=10.0)
    assert bounds[0][0] == 0.0 and bounds[-1][1] == 20.0
    assert all(a == pytest.approx(p[1]) for p, (a, _) in zip(bounds, bounds[1:], strict=False))
    assert all(b - a <= 10.0 for a, b in bounds)
    assert bounds[0][1] == pytest.approx(8.0, abs=WINDOW_S)
    # the next window (8-18 s) has only the 0.2 s gap: cut there, then the rest
    assert bounds[1][1] == pytest.approx(12.1, abs=WINDOW_S)


def test_speech_without_any_silence_is_cut_at_the_chunk_limit():
    vad = _activity([(0, 30)], 30.0)
    assert chunks.chunk_bounds(vad, 30.0, max_s=10.0) == [(0.0, 10.0), (10.0, 20.0), (20.0, 30.0)]
    assert chunks.chunk_bounds(vad, 9.0, max_s=10.0) == [(0.0, 9.0)]


def _espeak(said: str, folder) -> object:
    pytest.importorskip("pocketsphinx")
    return espeak(said, folder / "route.wav", voice="en-us")


def test_a_recording_longer_than_a_chunk_is_recognised_chunk_by_chunk_on_its_clock(tmp_path, monkeypatch):
    """Each chunk is decoded as a recording of its own would be, words shifted to the recording's clock."""
    from lang2sym.audio.reading import RATE, load_audio
    from lang2sym.audio.recognize import recognize
    from lang2sym.audio.vad import activity

    said = (
        'go straight <break time="1200ms"/> then turn left at the corner <break time="1200ms"/> '
        'then take the second right <break time="1200ms"/> and then turn left'
    )
    audio = load_audio(_espeak(said, tmp_path), "route.wav")
    monkeypatch.setattr(chunks, "CHUNK_MAX_S", 4.0)
    assert audio.duration_s > 2 * chunks.CHUNK_MAX_S
    vad = activity(audio.samples)
    bounds = chunks.chunk_bounds(vad, audio.duration_s)
    assert len(bounds) >= 3
    reports: list[tuple[float, float]] = []
    heard = recognize(audio.samples, vad, lambda done, total: reports.append((done, total))).heard
    assert [d for d, _ in reports] == pytest.approx([b for _, b in bounds], abs=1 / RATE)
    assert len(heard) >= 10 and [h.token for h in heard] == list(range(len(heard)))
    assert all(0.0 <= h.start <= h.end <= audio.duration_s for h in heard)
    assert all(a.end <= b.start + 1e-9 for a, b in zip(heard, heard[1:], strict=False))
    expected = []
    for a, b in bounds:
        first = int(round(a * RATE))
        alone = recognize(audio.samples[first : int(round(b * RATE))]).heard
        expected += [(h.word, h.start + first / RATE, h.end + first / RATE, h.confidence) for h in alone]
    got = [(h.word, h.start, h.end, h.confidence) for h in heard]
    assert [g[0] for g in got] == [e[0] for e in expected]
    assert np.allclose([g[1:] for g in got], [e[1:] for e in expected], atol=1e-6)


@pytest.mark.parametrize(
    "said",
    [
        'go straight <break time="1500ms"/> then take the second left',
        'take the second left <break time="1500ms"/> then go straight',
    ],
)
def test_short_speech_recognised_in_chunks_gives_the_symbols_of_the_whole(said, tmp_path, monkeypatch):
    from lang2sym.audio import analyze_audio

    path = _espeak(said, tmp_path)
    whole = analyze_audio(path)
    monkeypatch.setattr(chunks, "CHUNK_MAX_S", 2.5)
    reports: list[float] = []
    parts = analyze_audio(path, progress=lambda done, total: reports.append(done))
    assert len(reports) >= 2  # it was cut
    assert whole.directions and parts.directions == whole.directions
    assert parts.confidences == whole.confidences
    assert [p.kind for p in parts.audio.pauses] == [p.kind for p in whole.audio.pauses]
