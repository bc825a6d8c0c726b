"""Paraphrase invariance (issue 18, item 5): for the same symbols and cue plan, every voice and wording the
realizer knows gives the same symbols and confidences from the symbolizer, and they are the realizer's gold.

The realizer draws its wording from a seed (phrase chunking, verbs, connectives, fillers, hedges, editing
terms, landmarks) and its register from a voice (plain, terse, chatty, confident, lost, non-native, ASR
transcript); each route below is said in every voice with many seeds.
"""

import pytest

from lang2sym.realizer import VOICES, CuePlan, realize

ROUTES = [
    ["U", "U", "L"],
    ["L", "U"],
    ["U*", "R"],
    ["D", "U", "R"],
    ["R", "R", "U", "L"],
    ["U", "L", "U", "U", "R", "U*"],
]
SEEDS = range(12)


def _said(route, plan, voice):
    """(realization, symbolizer output) for every seed."""
    return [realize(route, plan, seed, voice=voice) for seed in SEEDS]


@pytest.mark.parametrize("voice", VOICES)
@pytest.mark.parametrize("route", ROUTES, ids=" ".join)
def test_without_cues_every_wording_gives_the_same_symbols_and_full_confidence(symbolizer, route, voice):
    texts = [r.text for r in _said(route, CuePlan(landmarks=0.5), voice)]
    assert len(set(texts)) > 3  # several wordings, not one text said twelve times
    outputs = {(tuple(g.directions), tuple(g.confidences)) for g in symbolizer.pipe(texts)}
    assert outputs == {(tuple(route), (1.0,) * len(route))}, texts


@pytest.mark.parametrize("voice", VOICES)
def test_a_filler_before_every_phrase_gives_the_same_confidences_in_every_wording(symbolizer, voice):
    route = ["U", "U", "L", "D", "R"]
    said = [r for r in _said(route, CuePlan(hesitation=1.0), voice) if "reorder" not in r.phenomena]
    assert len(said) > 6
    outputs = {(tuple(g.directions), tuple(g.confidences)) for g in symbolizer.pipe([r.text for r in said])}
    assert outputs == {(tuple(route), (0.5,) * len(route))}, [r.text for r in said]


PLANS = {
    "hesitation": CuePlan(hesitation=0.5),
    "hedge": CuePlan(hedge=0.5),
    "repair": CuePlan(repair=0.5),
    "repetition": CuePlan(repetition=0.5),
    "all cues": CuePlan(hesitation=0.3, hedge=0.3, repair=0.3, repetition=0.3),
}


@pytest.mark.parametrize("voice", VOICES)
@pytest.mark.parametrize("plan", list(PLANS.values()), ids=list(PLANS))
def test_with_cues_every_wording_gives_the_gold_symbols_and_confidences(symbolizer, plan, voice):
    wrong = []
    for route in ROUTES:
        said = _said(route, plan, voice)
        for r, g in zip(said, symbolizer.pipe([r.text for r in said]), strict=True):
            if g.directions != r.symbols or g.confidences != pytest.approx(r.confidence):
                wrong.append(
                    f"{r.text!r}: gold {r.symbols} {r.confidence}, got {g.directions} {g.confidences}"
                )
    assert wrong == []
