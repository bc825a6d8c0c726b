"""Pauses and hesitation found in synthetic speech (espeak-ng) with breaks of known length and added noise."""

from __future__ import annotations

import json

import numpy as np
import pytest
import soundfile as sf
from audio_helpers import espeak, silences, with_noise

pytest.importorskip("pocketsphinx")

from lang2sym import Symbolizer, TrustConfig  # noqa: E402
from lang2sym.audio import AudioRequest, analyze_audio, analyze_many  # noqa: E402

TOLERANCE_S = 0.05


@pytest.fixture(scope="module")
def guidance_wav(tmp_path_factory):
    """'go straight, <0.8 s> then take the second left' at 20 dB SNR, and the true pause."""
    folder = tmp_path_factory.mktemp("speech")
    clean_path = espeak('go straight <break time="800ms"/> then take the second left', folder / "clean.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    (truth,) = silences(clean, rate, min_s=0.5)
    noisy = folder / "noisy.wav"
    sf.write(noisy, with_noise(clean, 20), rate)
    return noisy, truth


def test_silent_pause_time_and_the_symbols_it_makes_hesitant(guidance_wav):
    path, (true_start, true_end) = guidance_wav
    g = analyze_audio(path, transcript="go straight then take the second left")
    assert g.directions == ["U", "U", "L"]
    assert g.confidences == [1.0, 0.5, 0.5]  # the pause hedges the next action phrase
    (pause,) = g.audio.pauses
    assert pause.kind == "silent"
    assert abs(pause.start - true_start) <= TOLERANCE_S and abs(pause.end - true_end) <= TOLERANCE_S
    cue = g.cues[pause.cue]
    assert (cue.type, cue.rule, cue.symbols) == ("hesitation", "audio.silent", (1, 2))
    assert cue.pause_s == pytest.approx(pause.end - pause.start, abs=1e-3)
    assert g.text[cue.start : cue.end] == cue.text and cue.text.startswith("<pause 0.")
    assert g.audio.source == "alignment"
    assert [w.word for w in g.audio.words] == "go straight then take the second left".split()


def test_leading_and_trailing_silence_and_short_gaps_are_not_pauses(tmp_path):
    clean_path = espeak('turn left <break time="250ms"/> and go straight', tmp_path / "clean.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    padded = np.concatenate([np.zeros(rate), clean, np.zeros(rate)])  # 1 s of silence either side
    sf.write(tmp_path / "padded.wav", with_noise(padded, 20), rate)
    g = analyze_audio(tmp_path / "padded.wav", transcript="turn left and go straight")
    assert g.audio.pauses == ()
    assert g.confidences == [1.0, 1.0]
    assert g.audio.words[0].start >= 0.9 and g.audio.words[-1].end <= g.audio.duration_s - 0.9


def test_pause_found_at_10_db_snr(tmp_path):
    """At 10 dB a word-final released stop ("right") drowns in the noise, so this phrase ends in a vowel."""
    clean_path = espeak('go down the hall <break time="900ms"/> then turn right', tmp_path / "clean.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    (truth,) = silences(clean, rate, min_s=0.5)
    sf.write(tmp_path / "noisy.wav", with_noise(clean, 10, seed=3), rate)
    g = analyze_audio(tmp_path / "noisy.wav", transcript="go down the hall then turn right")
    (pause,) = g.audio.pauses
    assert abs(pause.start - truth[0]) <= TOLERANCE_S and abs(pause.end - truth[1]) <= TOLERANCE_S
    assert g.directions == ["U", "R"] and g.confidences == [1.0, 0.5]


def test_min_pause_is_the_config_threshold(guidance_wav):
    path, (start, end) = guidance_wav
    longer = TrustConfig(min_pause_s=round(end - start + 0.2, 2))
    g = analyze_audio(path, transcript="go straight then take the second left", config=longer)
    assert g.audio.pauses == () and g.confidences == [1.0, 1.0, 1.0]


def test_filler_the_transcript_left_out_is_heard(tmp_path):
    """espeak says 'um' as a short vowel; the aligner's filler slot finds it between the written words."""
    clean_path = espeak("go straight and um take the second left", tmp_path / "clean.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    sf.write(tmp_path / "noisy.wav", with_noise(clean, 30), rate)
    g = analyze_audio(tmp_path / "noisy.wav", transcript="go straight and take the second left")
    filled = [p for p in g.audio.pauses if p.kind == "filled"]
    assert len(filled) == 1
    word = g.audio.words[g.audio.words.index(next(w for w in g.audio.words if w.start == filled[0].start))]
    assert word.word in ("uh", "um", "er")
    cue = g.cues[filled[0].cue]
    assert cue.rule == "audio.filled" and cue.symbols == (1, 2)
    assert g.confidences == [1.0, 0.5, 0.5]
    assert g.fluent_text == "go straight and take the second left"


def test_inline_pause_marks_in_the_transcript_still_count(guidance_wav):
    path, _ = guidance_wav
    g = analyze_audio(path, transcript="go straight <pause> then take the second left")
    rules = sorted(c.rule for c in g.cues)
    assert rules == ["audio.silent", "pause.mark"]
    assert g.confidences == [1.0, 0.5, 0.5]  # two hesitations before one phrase apply once


def test_given_word_timings_whisper_style(guidance_wav, tmp_path):
    path, (true_start, true_end) = guidance_wav
    exact = analyze_audio(path, transcript="go straight then take the second left").audio.words
    # a recogniser's timings are rough: words start early and run on into the silence after them
    words = [
        {"word": f" {w.word}", "start": round(max(0.0, w.start - 0.05), 2), "end": round(w.end + 0.12, 2)}
        for w in exact
    ]
    (tmp_path / "w.json").write_text(json.dumps({"segments": [{"words": words}]}))
    g = analyze_audio(path, words=tmp_path / "w.json")
    assert g.audio.source == "words"
    (pause,) = g.audio.pauses
    assert abs(pause.start - true_start) <= TOLERANCE_S and abs(pause.end - true_end) <= TOLERANCE_S
    assert g.directions == ["U", "U", "L"] and g.confidences == [1.0, 0.5, 0.5]


def test_recognition_without_transcript(guidance_wav, tmp_path, monkeypatch):
    path, (true_start, true_end) = guidance_wav
    g = analyze_audio(path)
    assert g.audio.source == "recognition"
    assert "second left" in g.text
    assert [p.kind for p in g.audio.pauses] == ["silent"]
    assert abs(g.audio.pauses[0].start - true_start) <= TOLERANCE_S
    assert g.directions[-2:] == ["U", "L"] and g.confidences[-1] == 0.5


def test_symbolizer_batch_goes_on_past_a_bad_file(guidance_wav, tmp_path):
    path, _ = guidance_wav
    (tmp_path / "bad.wav").write_bytes(b"RIFF not really")
    symbolizer = Symbolizer(TrustConfig(a_hes=0.25))
    results = list(
        analyze_many(symbolizer, [
                AudioRequest(path, "go straight then take the second left"),
                tmp_path / "bad.wav",
                AudioRequest(path, "go straight then take the second left"),
            ],
            errors="return",
        )
    )
    assert [type(r).__name__ for r in results] == ["Guidance", "AudioError", "Guidance"]
    assert results[0].confidences == [1.0, 0.25, 0.25]  # the symbolizer's own affects
    assert "bad.wav" in str(results[1])
    with pytest.raises(ValueError, match="bad.wav"):
        list(analyze_many(symbolizer, [tmp_path / "bad.wav"]))


def test_text_guidance_record_has_no_audio_key():
    from lang2sym import symbolize

    record = symbolize("go straight <pause 0.8> then take the second left").to_dict()
    assert "audio" not in record
    assert all("start_s" not in c for c in record["cues"])
