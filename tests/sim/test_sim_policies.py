"""TrustNav baselines, evaluation reports, and what the robot hears (the Symbolizer, cached)."""

from __future__ import annotations

import pytest

pytest.importorskip("gymnasium")

from lang2sym.sim import TrustNavEnv  # noqa: E402
from lang2sym.sim.bystanders import Hearing, cache_size  # noqa: E402
from lang2sym.sim.evaluate import METRICS, evaluate  # noqa: E402
from lang2sym.sim.policies import make_policy  # noqa: E402
from lang2sym.sim.spaces import encode_action  # noqa: E402


@pytest.mark.parametrize("profile", ["office", "mall", "misleading"])
def test_oracle_always_arrives_on_a_shortest_route(profile):
    report = evaluate(TrustNavEnv(profile, hearing="true"), make_policy("oracle"), 60, seed=7)
    assert report["success_rate"] == 1.0 and report["extra_gateways"] == 0.0
    assert report["interactions"] == 0 and report["mean_tau_r"] is None


def test_personalities_do_what_their_names_say():
    env = TrustNavEnv("mall", hearing="true")
    gullible = evaluate(env, make_policy("gullible", 1), 80, seed=3)
    skeptical = evaluate(env, make_policy("skeptical", 1), 80, seed=3)
    random_ = evaluate(env, make_policy("random", 1), 80, seed=3)
    assert gullible["mean_tau_r"] == 0.0 and gullible["interactions"] > 0.5
    assert skeptical["interactions"] == 0 and skeptical["mean_tau_r"] is None
    assert gullible["success_rate"] > skeptical["success_rate"] > random_["success_rate"]
    assert list(gullible)[: len(METRICS)] == list(METRICS) and gullible["episodes"] == 80
    assert set(gullible) == {*METRICS, "success_interval", "trust"}
    assert evaluate(env, make_policy("threshold:0.5", 1), 20, seed=3)["mean_tau_r"] == pytest.approx(0.5)


@pytest.mark.parametrize("name", ["threshold:1.5", "threshold:x", "trusting", ""])
def test_unknown_policies_are_refused(name):
    with pytest.raises(ValueError, match="threshold|unknown policy"):
        make_policy(name)


def test_extra_gateways_is_none_without_a_success():
    env = TrustNavEnv("office", hearing="true", max_events=1)
    assert evaluate(env, make_policy("skeptical"), 5)["extra_gateways"] is None


def _bystander_lines(profile: str, episodes: int):
    """(right?, meant confidence of S[0], heard tau_h of S[0]) for every bystander asked at the start."""
    env = TrustNavEnv(profile, hearing="true")
    hearing = Hearing(env.profile, "symbolizer")
    out = []
    for episode in range(episodes):
        env.reset(seed=episode)
        route, _ = env.world.route(env.start, env.heading, env.target)
        for person in env.bystanders:
            said = person.say(env.world, env.start, env.heading, env.target, 0.0, env.profile, 5)
            heard = hearing.hear(said, 5)
            if said.symbols and heard.tau_h:
                out.append((said.symbols == route[:5], said.confidence[0], heard.tau_h[0]))
    return out


def _auc(pos: list[float], neg: list[float]) -> float:
    return sum((p > n) + 0.5 * (p == n) for p in pos for n in neg) / (len(pos) * len(neg))


@pytest.mark.parametrize("profile", ["mall", "misleading"])
def test_tau_h_says_something_about_being_right(profile):
    """Less familiar bystanders are less sure, in what they mean and in what the robot hears."""
    lines = _bystander_lines(profile, 40)
    right = [line for line in lines if line[0]]
    wrong = [line for line in lines if not line[0]]
    assert len(right) > 20 and len(wrong) > 20
    assert _auc([r[1] for r in right], [w[1] for w in wrong]) > 0.7  # meant confidence
    assert _auc([r[2] for r in right], [w[2] for w in wrong]) > 0.6  # heard through the symbolizer


def test_the_robot_hears_the_symbolizer_output(symbolizer):
    env = TrustNavEnv("misleading", hearing="symbolizer")
    heard = 0
    for episode in range(30):
        env.reset(seed=episode)
        for _ in range(15):
            _, _, terminated, truncated, info = env.step(encode_action("I") if env.at_hand >= 0 else 20)
            if "heard" in info:
                guidance = symbolizer(info["heard"]["text"])
                assert info["heard"]["symbols"] == guidance.directions[:5]
                assert info["heard"]["tau_h"] == pytest.approx(guidance.confidences[:5])
                heard += 1
            if terminated or truncated:
                break
    assert heard >= 10


def test_each_distinct_utterance_is_symbolized_once_and_pipe_agrees():
    env = TrustNavEnv("office", hearing="true")
    env.reset(seed=123)
    hearing = Hearing(env.profile, "symbolizer")
    said = [p.say(env.world, env.start, env.heading, env.target, 0.0, env.profile, 5) for p in env.bystanders]
    said = [s for s in said if s.symbols]
    before = cache_size()
    new = hearing.prefetch(said + said)  # Symbolizer.pipe over the distinct ones
    assert new == len({hearing._key(s) for s in said}) and cache_size() == before + new
    one_by_one = [hearing.hear(s, 5) for s in said]
    assert cache_size() == before + new  # all hits
    assert hearing.prefetch(said) == 0
    assert all(h.text for h in one_by_one)
