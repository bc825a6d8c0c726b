"""The aligner's parts: dictionary look-ups, the first pass on clean synthetic speech, fillers written in the
transcript, the wrong-transcript note, and the route language model's text and smoothing."""

from __future__ import annotations

import io
import random
import re

import numpy as np
import pytest
import soundfile as sf
from audio_helpers import espeak, with_noise

pytest.importorskip("pocketsphinx")

from lang2sym.audio import analyze_audio, sphinx  # noqa: E402
from lang2sym.audio.align import _grammar_pass, _matches  # noqa: E402
from lang2sym.audio.domain_lm import (  # noqa: E402
    FILLER_SPELLINGS,
    corpus,
    lexicon_phrases,
    lm_words,
    pronounceable_phrases,
)
from lang2sym.audio.kneser_ney import END, START, KneserNey  # noqa: E402
from lang2sym.audio.lexicon import dictionary_path, pronunciations  # noqa: E402
from lang2sym.audio.reading import load_audio  # noqa: E402
from lang2sym.audio.transcript import tokenize  # noqa: E402


def test_lexicon_finds_what_the_dictionary_file_says():
    entries: dict[str, list[str]] = {}
    for line in dictionary_path().read_text(encoding="utf-8").splitlines():
        word, phones = line.split(" ", 1)
        entries.setdefault(re.sub(r"\(\d+\)$", "", word), []).append(phones.strip())
    words = sorted(entries)
    sample = [words[0], words[-1], "the", "a", "left-hand", "uh", *random.Random(0).sample(words, 1500)]
    for word in sample:
        assert list(pronunciations(word)) == entries[word], word
    assert pronunciations("the") == ("DH AH", "DH IY")
    for missing in ("", "leftt", "zzzzzz", "aaaa0", "two words"):
        assert pronunciations(missing) == ()


def test_homophone_filler_spellings_sound_alike():
    for spelling, canonical in FILLER_SPELLINGS.items():
        assert pronunciations(canonical)[0] in pronunciations(spelling)


def test_language_model_text_is_written_as_the_decoder_writes():
    assert lm_words("Umm, take the 2nd left-hand door. No-no, uhh, it's Room 12!") == [
        *("um", "take", "the", "second", "left-hand", "door", "no", "no", "uh", "it's", "room", "twelve"),
    ]


def test_language_model_leaves_out_lexicon_phrases_it_cannot_pronounce():
    kept = set(pronounceable_phrases())
    for phrase in ("straigt", "n't", "2x", "secnd", "uturn"):  # a typo, a clitic, a digit code
        assert phrase in lexicon_phrases() and phrase not in kept
    assert {"straight", "second", "left"} <= kept
    assert all(pronunciations(w) for p in kept for w in lm_words(p))
    words = {word for line in corpus().splitlines() for word in line.split()}
    assert not {"straigt", "n't", "2x", "secnd", "uturn", "prolly"} & words
    assert {"straight", "second", "left", "corridor"} <= words


def test_kneser_ney_distributions_sum_to_one():
    text = ["go left", "go right", "turn left then go right", "go go left", "turn around", "then left"]
    model = KneserNey(s.split() for s in text)
    words = [w for w in model.vocabulary if w != START]

    def p(u: str, v: str, w: str) -> float:  # the ARPA back-off reading of the model
        if (u, v, w) in model.p3:
            return model.p3[u, v, w]
        seen = model.p2.get((v, w))
        lower = seen if seen is not None else model.bow1.get((v,), 1.0) * model.p1[w]
        return model.bow2.get((u, v), 1.0) * lower

    for context in [(START, "go"), ("go", "left"), ("turn", "left"), ("left", "then"), ("around", "go")]:
        assert sum(p(*context, w) for w in words) == pytest.approx(1.0)
    assert p(START, "go", "left") > p(START, "go", "around")  # seen beats unseen
    arpa = io.StringIO()
    model.write_arpa(arpa)
    assert f"\t{START}\t" in arpa.getvalue() and f" {END}\n" in arpa.getvalue()


def test_clean_synthetic_speech_aligns_in_the_first_pass(tmp_path):
    """Digital silence (no noise at all) used to leave the strict aligner without a path."""
    text = "go straight down the hall then take the second left and turn right at the end"
    path = espeak(text.replace("hall", 'hall <break time="800ms"/>'), tmp_path / "clean.wav")
    samples = load_audio(path).samples
    assert np.count_nonzero(samples == 0) > 1000  # the break is exact zeros
    spoken = [t.words for t in tokenize(text)]
    decoder = sphinx.aligner(True)
    for words in spoken:
        sphinx.dictionary_words(decoder, words, [])
    words = _grammar_pass(decoder, samples, [[w] for w in spoken])
    assert _matches(words, [w for ws in spoken for w in ws])


def test_filler_written_in_the_transcript_is_one_filled_pause(tmp_path):
    """No filler slot next to a written filler: the decoder must not split one 'um' into two pauses."""
    clean_path = espeak("go straight and um take the second left", tmp_path / "clean.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    sf.write(tmp_path / "noisy.wav", with_noise(clean, 20, seed=2), rate)
    g = analyze_audio(tmp_path / "noisy.wav", transcript="go straight and um take the second left")
    (filled,) = g.audio.pauses
    assert filled.kind == "filled" and g.audio.words[filled.after + 1].word == "um"
    assert g.cues[filled.cue].rule == "audio.filled" and g.confidences == [1.0, 0.5, 0.5]


def test_a_wrong_transcript_is_refused_or_noted(tmp_path):
    clean_path = espeak('go straight <break time="800ms"/> then take the second left', tmp_path / "c.wav")
    clean, rate = sf.read(clean_path, dtype="float32")
    sf.write(tmp_path / "noisy.wav", with_noise(clean, 20), rate)
    right = analyze_audio(tmp_path / "noisy.wav", transcript="go straight then take the second left")
    assert right.audio.notes == ()
    g = analyze_audio(tmp_path / "noisy.wav", transcript="keep going")  # aligns, but covers little
    (note,) = g.audio.notes
    assert "outside the transcript's words" in note and "this recording's?" in note


def test_grammar_has_filler_slots_except_next_to_a_written_filler():
    from lang2sym.audio.align import grammar

    arcs = grammar([[("go",)], [("left",)], [("um",)], [("then",)], [("right",)]])
    choices = {a[0]: sorted(b[3] for b in arcs if b[0] == a[0] and len(b) == 4) for a in arcs}
    # states: 0 slot, 1 go, 2 slot, 3 left, 4 (no slot), 5 um, 6 (no slot), 7 then, 8 slot, 9 right, 10 slot
    slot = sorted(sphinx.GRAMMAR_FILLERS)
    assert choices == {
        **{s: slot for s in (0, 2, 8, 10)},
        **{1: ["go"], 3: ["left"], 4: [], 5: ["um"], 6: [], 7: ["then"], 9: ["right"]},
    }
    assert arcs[-1][1] == 11
    assert all(sum(a[2] for a in arcs if a[0] == s) == pytest.approx(1.0) for s in range(11))


def test_grammar_offers_each_reading_of_a_number():
    """ "500" is one of "five hundred" / "five zero zero" / "five oh oh": branches that meet again."""
    from lang2sym.audio.align import grammar
    from lang2sym.audio.transcript import tokenize

    (room, number) = tokenize("room 500")
    assert number.readings[0] == ("five", "hundred") and ("five", "zero", "zero") in number.readings
    arcs = grammar([list(room.readings), list(number.readings)])
    branch = [a for a in arcs if len(a) == 4 and a[3] == "five"]
    assert len(branch) == 3 and len({a[0] for a in branch}) == 1
    ends = {a[1] for a in arcs if len(a) == 4 and a[3] in ("hundred", "zero", "oh") and a[1] == 4}
    assert ends == {4}  # every reading ends in the same state, before the last filler slot
    assert arcs[-1][1] == max(max(a[0], a[1]) for a in arcs)


def test_recognizer_dictionary_is_the_model_vocabulary():
    """Built with the model (and cached): a decoder on the whole 135k-word dictionary starts 1 s slower."""
    from lang2sym.audio.domain_lm import dictionary_for, model_path

    lines = dictionary_for(model_path()).read_text(encoding="utf-8").splitlines()
    said = {re.sub(r"\(\d+\)$", "", line.split(" ", 1)[0]): line.split(" ", 1)[1] for line in lines}
    assert {"left", "right", "corridor", "um", "uh", "er", "second", "left-hand"} <= set(said)
    assert not set(FILLER_SPELLINGS) & set(said)  # written one way in the model
    assert said["left"] == pronunciations("left")[0] and 300 < len(lines) < 3000
