"""How a bystander's confidence becomes cues: the calibrated cue plan (heard = meant, in expectation)."""

from __future__ import annotations

import dataclasses
import itertools
import statistics

import pytest

from lang2sym.realizer import realize
from lang2sym.sim.bystanders import cue_plan_for
from lang2sym.sim.profiles import PROFILES, Profile
from lang2sym.trust import TrustConfig

CALIBRATED = PROFILES["misleading"]
LINEAR = dataclasses.replace(CALIBRATED, cues="linear")


def expected_heard(plan, trust: TrustConfig) -> float:
    """A phrase's expected confidence under ``plan`` (spec section 2: each cue type multiplies once)."""
    slip = plan.repair + (1 - plan.repair) * plan.repetition
    return (
        (1 - (1 - trust.a_rep) * slip)
        * (1 - (1 - trust.a_hes) * plan.hesitation)
        * (1 - (1 - trust.a_unc) * plan.hedge)
    )


def test_calibrated_is_the_default_and_linear_stays_available():
    assert Profile.cues == "calibrated" and all(p.cues == "calibrated" for p in PROFILES.values())
    plan = cue_plan_for(0.6, LINEAR)
    assert (plan.hesitation, plan.hedge) == pytest.approx((1.2 * 0.4, 1.2 * 0.4))  # gain x unsureness
    with pytest.raises(ValueError, match="cues must be calibrated or linear"):
        dataclasses.replace(CALIBRATED, cues="loud")


@pytest.mark.parametrize("trust", [TrustConfig(), TrustConfig(a_hes=0.6, a_rep=0.8, a_unc=0.4)])
@pytest.mark.parametrize("confidence", [0.3, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0])
def test_calibrated_plan_expects_the_speakers_confidence(confidence, trust):
    plan = cue_plan_for(confidence, CALIBRATED, trust)
    assert expected_heard(plan, trust) == pytest.approx(confidence)
    # hesitations come first: hedges only once every phrase is hesitated
    assert plan.hedge == 0.0 or plan.hesitation == 1.0


def test_an_unsure_bystander_hesitates_and_hedges_more():
    plans = [cue_plan_for(c / 10, CALIBRATED) for c in range(1, 11)]
    assert all(a.hesitation >= b.hesitation and a.hedge >= b.hedge for a, b in itertools.pairwise(plans))
    assert plans[-1].hesitation == plans[-1].hedge == 0.0  # a sure bystander speaks fluently
    assert plans[0].hesitation == plans[0].hedge == 1.0  # below what the cues can express: all of them


def _mean_heard(symbolizer, profile: Profile, confidence: float, n: int = 100) -> float:
    plan = cue_plan_for(confidence, profile)
    heard = []
    for seed in range(n):
        guidance = symbolizer(realize(["U", "L", "R"], plan, seed).text)
        if guidance.directions == ["U", "L", "R"]:
            heard.append(statistics.fmean(guidance.confidences))
    assert len(heard) > 0.9 * n
    return statistics.fmean(heard)


@pytest.mark.parametrize("confidence", [0.3, 0.5, 0.7, 0.9])
def test_what_the_symbolizer_hears_matches_the_meant_confidence(symbolizer, confidence):
    """Through the realizer and the Symbolizer (the real loop); the linear plan is 0.08 off at 0.5."""
    assert _mean_heard(symbolizer, CALIBRATED, confidence) == pytest.approx(confidence, abs=0.05)


def test_the_linear_plan_under_reads_a_half_sure_bystander(symbolizer):
    assert _mean_heard(symbolizer, LINEAR, 0.5) < 0.45
