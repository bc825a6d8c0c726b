"""The recogniser's non-rhotic pronunciation variants: the rule on specific words, the dictionary built from
it, and a British voice recognised with it."""

from __future__ import annotations

import re

import pytest
import soundfile as sf
from audio_helpers import espeak, with_noise

pytest.importorskip("pocketsphinx")

from lang2sym.audio.accent import non_rhotic, with_non_rhotic  # noqa: E402
from lang2sym.audio.domain_lm import (  # noqa: E402
    corpus,
    dictionary_for,
    model_path,
)
from lang2sym.audio.lexicon import pronunciations  # noqa: E402

CASES = {  # CMUdict's phones -> a non-rhotic speaker's
    "F L AO R": "F L AO",  # floor: final /r/ dropped
    "D AO R": "D AO",  # door
    "K AA R": "K AA",  # car
    "K AO R N ER": "K AO N AH",  # corner: /r/ before a consonant dropped, final ER a schwa
    "T ER N": "T AH N",  # turn: the r-coloured vowel loses its colour
    "F ER S T": "F AH S T",  # first
    "DH EH R": "DH EH AH",  # there: a centring diphthong
    "S T EH R Z": "S T EH AH Z",  # stairs
    "T UH R": "T UH AH",  # tour
    "F AY ER": "F AY AH",  # fire
    "K AO R IH D ER": "K AO R IH D AH",  # corridor: the /r/ before a vowel stays
    "EH V ER IY": "EH V ER IY",  # every: ER before a vowel stays
    "S AA R IY": "S AA R IY",  # sorry
    "R AY T": "R AY T",  # right: a word-initial /r/ stays
    "S T R EY T": "S T R EY T",  # straight: /r/ after a consonant stays
    "L EH F T": "L EH F T",  # left: nothing to change
}


@pytest.mark.parametrize("rhotic", sorted(CASES))
def test_non_rhotic_drops_r_where_no_vowel_follows(rhotic):
    assert non_rhotic(rhotic) == CASES[rhotic]
    assert non_rhotic(CASES[rhotic]) == CASES[rhotic]  # nothing left to drop


def test_variants_follow_the_originals_without_repeats():
    assert with_non_rhotic(("AA R", "ER")) == ("AA R", "ER", "AA", "AH")  # "are"
    assert with_non_rhotic(("R AY T",)) == ("R AY T",)
    assert with_non_rhotic(("F AY ER", "F AY AH")) == ("F AY ER", "F AY AH")
    assert with_non_rhotic(()) == ()


def test_recognizer_dictionary_has_the_variants_of_the_model_words_only():
    entries: dict[str, list[str]] = {}
    for line in dictionary_for(model_path()).read_text(encoding="utf-8").splitlines():
        word, phones = line.split(" ", 1)
        entries.setdefault(re.sub(r"\(\d+\)$", "", word), []).append(phones)
    assert entries["corner"] == ["K AO R N ER", "K AO N AH"]
    assert entries["stairs"] == ["S T EH R Z", "S T EH AH Z"]
    assert entries["left"] == ["L EH F T"]
    vocabulary = {word for line in corpus().splitlines() for word in line.split()}
    assert set(entries) <= vocabulary
    for word, said in entries.items():
        assert said == list(with_non_rhotic(pronunciations(word))), word


def test_british_voice_recognised_with_the_non_rhotic_forms(tmp_path):
    """espeak-ng's default voice is British: its "turn" and "first" match the variants T AH N, F AH S T."""
    from pocketsphinx import Decoder

    from lang2sym.audio import analyze_audio, sphinx
    from lang2sym.audio.reading import load_audio

    clean, rate = sf.read(espeak("turn right, then take the first left", tmp_path / "c.wav"), dtype="float32")
    sf.write(tmp_path / "noisy.wav", with_noise(clean, 20), rate)
    g = analyze_audio(tmp_path / "noisy.wav")
    assert g.audio.source == "recognition"
    assert [w.word for w in g.audio.words] == "turn right then take the first left".split()
    assert g.directions == ["R", "L"]
    model = model_path()  # a fresh decoder: the cached one adapts to what it heard before
    decoder = Decoder(lm=str(model), dict=str(dictionary_for(model)), dither=True, seed=1, loglevel="FATAL")
    sphinx.decode(decoder, load_audio(tmp_path / "noisy.wav").samples)
    said = [seg.word for seg in decoder.seg()]
    assert {"turn(2)", "first(2)"} <= set(said)
