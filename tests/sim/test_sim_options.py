"""The move an action executes (TrustNavEnv.executed_move) and the outcome decoding of a learned policy."""

from __future__ import annotations

import copy
import random

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")


from lang2sym.sim import TrustNavEnv  # noqa: E402
from lang2sym.sim.spaces import N_ACTIONS, TAU_LEVELS, Move  # noqa: E402


def guided_states(env: TrustNavEnv, episodes: int = 20, seed: int = 5):
    """Copies of ``env`` at gateways where it holds guidance (asking whenever someone is at hand)."""
    rng, out = random.Random(seed), []
    for episode in range(episodes):
        env.reset(seed=seed + episode)
        for _ in range(env.max_events):
            if env.guided and env.node >= 0:
                out.append(copy.deepcopy(env))
            action = 40 if env.at_hand >= 0 else rng.randrange(40)
            *_, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
    return out


@pytest.mark.parametrize("mode", ["paper", "gated"])
def test_executed_move_is_what_step_executes(mode):
    names = {Move.L: "L", Move.R: "R", Move.U: "U", Move.D: "D", Move.I: "I"}
    states = guided_states(TrustNavEnv("mall", mode, "true"))
    assert len(states) > 20
    gated_differs = 0
    for state in states[:25]:
        for action in range(N_ACTIONS):
            move, level = divmod(action, TAU_LEVELS)
            expected = state.executed_move(move, level / TAU_LEVELS)
            gated_differs += expected != move
            env = copy.deepcopy(state)
            info = env.step(action)[-1]
            assert info["move"] == names[Move(expected)], (action, info["move"])
    assert (gated_differs > 0) == (mode == "gated")


# -- the outcome decoding of a learned policy --------------------------------------------------------------
@pytest.mark.parametrize("mode", ["paper", "gated"])
def test_outcome_decoding_takes_the_most_probable_executed_move(mode):
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    from lang2sym.sim.policies import LearnedPolicy, action_probabilities

    env = TrustNavEnv("mall", mode, "true")
    model = PPO("MlpPolicy", env, seed=0, device="cpu", n_steps=64, batch_size=64)
    model.learn(128)  # a little training so that the distribution is not uniform
    outcome, argmax = LearnedPolicy(model), LearnedPolicy(model, decode="argmax")
    differs = 0
    for state in guided_states(env, episodes=10)[:40]:
        obs = state._obs()
        probs = action_probabilities(model, obs)
        assert probs.shape == (5, TAU_LEVELS) and probs.sum() == pytest.approx(1.0, abs=1e-5)
        mass = {}
        for (move, level), p in np.ndenumerate(probs):
            out = state.executed_move(move, level / TAU_LEVELS)
            mass[out] = mass.get(out, 0.0) + p
        move, level = divmod(outcome.act(obs, state), TAU_LEVELS)
        chosen = state.executed_move(move, level / TAU_LEVELS)
        assert mass[chosen] == pytest.approx(max(mass.values()))
        assert argmax.act(obs, state) == int(model.predict(obs, deterministic=True)[0])
        differs += argmax.act(obs, state) != outcome.act(obs, state)
    assert differs > 0  # the two decodings are not the same thing
    with pytest.raises(ValueError, match="decode must be"):
        LearnedPolicy(model, decode="sample")
