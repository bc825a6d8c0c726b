"""TrustNav for an RL researcher: held-out scenarios, per-profile ids, scenarios by reset options, guards on
step and encode_action, the oracles, memory features, tau_h ablations, rgb_array frames, the statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from lang2sym.sim import MAX_EPISODE_STEPS, PROFILE_IDS, PROFILES, TrustNavEnv  # noqa: E402
from lang2sym.sim.evaluate import evaluate, run_episode  # noqa: E402
from lang2sym.sim.policies import make_policy  # noqa: E402
from lang2sym.sim.scenarios import split_of  # noqa: E402
from lang2sym.sim.spaces import MEMORY_SIZE, TAU_FILL, ObsLayout, encode_action  # noqa: E402
from lang2sym.sim.stats import bootstrap_difference, bootstrap_mean, roc_auc, trust_metrics, wilson  # noqa: E402


def scenario_names(env: TrustNavEnv) -> set[tuple[str, str, str]]:
    return {
        (w.plan.name, w.names[s], w.names[t])
        for w, choices in zip(env.worlds, env.scenarios, strict=True)
        for s, _, t in choices
    }


@pytest.mark.parametrize("profile", sorted(PROFILES))
def test_train_and_heldout_scenarios_are_disjoint_and_cover_all(profile):
    train, heldout, every = (
        scenario_names(TrustNavEnv(profile, split=s, hearing="true")) for s in ("train", "heldout", "all")
    )
    assert train and heldout and not train & heldout and train | heldout == every
    assert 0.1 < len(heldout) / len(every) < 0.35  # one pair in 5, give or take the hash
    for plan, start, target in heldout:  # both ways of a pair fall together
        assert (plan, target, start) in heldout or (plan, target, start) not in every
        assert split_of(plan, target, start) == "heldout"


def test_an_episode_of_the_heldout_split_starts_in_a_heldout_scenario():
    env = TrustNavEnv("misleading", split="heldout", hearing="true")
    for seed in range(20):
        _, info = env.reset(seed=seed)
        w = env.world
        assert split_of(w.plan.name, w.names[env.start], w.names[env.target]) == "heldout"


def test_per_profile_ids_set_the_profile_and_the_time_limit():
    for profile, env_id in PROFILE_IDS.items():
        env = gym.make(env_id, hearing="true")
        assert env.spec.max_episode_steps == MAX_EPISODE_STEPS == 15
        assert env.unwrapped.profile.name == profile
    assert gym.make("lang2sym/TrustNav-v0").unwrapped.profile.name == "office"


def test_make_vec_env_with_the_id_works():
    from stable_baselines3.common.env_util import make_vec_env

    venv = make_vec_env("lang2sym/TrustNav-misleading-v0", n_envs=2, env_kwargs={"hearing": "true"})
    obs = venv.reset()
    assert obs.shape == (2, ObsLayout().size)
    venv.step(np.array([45, 20]))


def test_reset_options_run_a_scenario_of_your_own():
    env = TrustNavEnv("office", hearing="true")
    _, info = env.reset(
        seed=1, options={"scenario": {"start": "stairs_west", "target": "ceo_office", "heading": "E"}}
    )
    plan = env.world.plan
    assert (env.start, env.target) == (
        env.world.index[plan.node_of("stairs_west")],
        env.world.index[plan.node_of("ceo_office")],
    )
    assert info["heading"] == "E"
    with pytest.raises(ValueError, match="no node or place 'attic'"):
        env.reset(options={"scenario": {"start": "attic", "target": "ceo_office"}})
    with pytest.raises(ValueError, match='"start" and "target"'):
        env.reset(options={"scenario": "ceo_office"})
    two = TrustNavEnv("misleading", hearing="true")
    with pytest.raises(ValueError, match='"floorplan" must be one of'):
        two.reset(options={"scenario": {"start": "a", "target": "b"}})


def test_step_before_reset_and_after_the_end_is_a_clear_error():
    env = TrustNavEnv("office", hearing="true")
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(0)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = env.step(encode_action("U"))
        done = terminated or truncated
    with pytest.raises(RuntimeError, match="the episode is over"):
        env.step(0)
    env.reset(seed=1)
    env.step(0)  # a new episode steps again


@pytest.mark.parametrize(
    "move, tau_r, message",
    [
        ("Q", 0.5, "move must be one of L, R, U, D, I, got 'Q'"),
        (7, 0.5, "move must be in 0..4"),
        ("I", 2.0, r"tau_r must lie in \[0, 0.9\]"),
        ("I", -0.1, "tau_r must lie"),
        ("I", math.nan, "tau_r must lie"),
    ],
)
def test_encode_action_refuses_what_it_cannot_encode(move, tau_r, message):
    with pytest.raises(ValueError, match=message):
        encode_action(move, tau_r)
    assert encode_action("I", 0.94) == 49 and encode_action("L", 0.04) == 0


def test_the_oracle_fails_only_at_the_event_cap_and_the_asking_oracle_earns_more():
    env = TrustNavEnv("misleading", split="all")
    oracle = [run_episode(env, make_policy("oracle"), seed) for seed in range(150)]
    asking = evaluate(env, make_policy("asking-oracle"), 150, 0)
    assert sum(s["success"] for s in oracle) >= 148
    assert all(s["events"] == env.max_events for s in oracle if not s["success"])
    assert asking["reward"] > sum(s["reward"] for s in oracle) / 150
    assert asking["trust"]["follow_rate_right"] > 0.95 and asking["trust"]["follow_rate_wrong"] < 0.2


def test_memory_features_say_how_the_followed_guidance_turned_out():
    env = TrustNavEnv("misleading", hearing="true", memory=True)
    assert env.observation_space.shape == (ObsLayout().size + MEMORY_SIZE,)
    gullible = make_policy("gullible")
    outcomes = set()
    for seed in range(30):
        obs, _ = env.reset(seed=seed)
        assert list(obs[-MEMORY_SIZE:]) == [0.0, 0.0, 0.0]
        done = False
        while not done:
            obs, _, terminated, truncated, _ = env.step(gullible.act(obs, env))
            done = terminated or truncated
            assert env.observation_space.contains(obs)
            outcomes.add(float(obs[-1]))
    assert outcomes == {-1.0, 0.0, 1.0}


def test_tau_h_ablations_change_what_the_robot_hears_not_what_was_said():
    env = TrustNavEnv("misleading", hearing="true", tau_h_ablation="constant:0.4")
    layout = env.layout
    heard_real = []
    for seed in range(10):
        obs, _ = env.reset(seed=seed)
        for _ in range(4):
            if env.at_hand >= 0:
                obs, _, terminated, truncated, info = env.step(encode_action("I"))
                if "heard" in info:
                    tau = obs[layout.tau_start : layout.scalar_start]
                    assert set(tau[tau != TAU_FILL]) == {np.float32(0.4)}
                    heard_real.extend(info["heard"]["tau_h"])
                if terminated or truncated:
                    break
            else:
                _, _, terminated, truncated, info = env.step(encode_action("U"))
                if "decision" in info:  # the gate saw 0.4; the decision record keeps the heard value
                    assert info["decision"]["tau_h"] in heard_real
                if terminated or truncated:
                    break
    assert heard_real and set(heard_real) != {0.4}  # info keeps what was really said
    shuffled = TrustNavEnv("misleading", hearing="true", tau_h_ablation="shuffled")
    shuffled.reset(seed=0)
    assert shuffled.ablation.apply((0.2, 0.9), shuffled.np_random) != () and len(shuffled.ablation.pool) == 2
    with pytest.raises(ValueError, match="tau_h_ablation must be"):
        TrustNavEnv("office", tau_h_ablation="constant:2")


def test_rgb_array_frames_and_record_video(tmp_path):
    env = gym.make("lang2sym/TrustNav-office-v0", render_mode="rgb_array", hearing="true")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3  # corridors, places, robot, text
    pytest.importorskip("moviepy")
    from gymnasium.wrappers import RecordVideo

    video = RecordVideo(env, str(tmp_path), episode_trigger=lambda k: True, disable_logger=True)
    video.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = video.step(encode_action("U"))
        done = terminated or truncated
    video.close()
    assert any(p.suffix == ".mp4" and p.stat().st_size > 0 for p in tmp_path.iterdir())


def test_wilson_and_bootstrap_intervals():
    low, high = wilson(62, 100)
    assert low == pytest.approx(0.5221, abs=1e-3) and high == pytest.approx(0.7086, abs=1e-3)
    assert wilson(0, 10)[0] == 0.0 and wilson(10, 10)[1] == pytest.approx(1.0)
    rng = np.random.default_rng(0)
    table = (rng.random((5, 300)) < 0.6).astype(float)
    low, high = bootstrap_mean(table)
    assert low < table.mean() < high and 0.03 < high - low < 0.1
    mean, low, high = bootstrap_difference(table, table)
    assert (mean, low, high) == (0.0, 0.0, 0.0)
    better = np.minimum(1.0, table + (rng.random((5, 300)) < 0.2))
    mean, low, high = bootstrap_difference(better, table[:1])
    assert low > 0 or mean < 0.05  # a real gain on the same episodes is seen as one


def test_roc_auc_and_trust_metrics():
    assert roc_auc([0.1, 0.2, 0.8, 0.9], [False, False, True, True]) == 1.0
    assert roc_auc([1, 1, 1, 1], [False, True, False, True]) == 0.5
    assert roc_auc([0.5], [True]) is None
    decisions = [
        {"tau_h": 0.9, "tau_r": 0.1, "followed": True, "right": True},
        {"tau_h": 0.2, "tau_r": 0.5, "followed": False, "right": False},
        {"tau_h": 0.25, "tau_r": 0.1, "followed": True, "right": True},
        {"tau_h": 0.8, "tau_r": 0.5, "followed": True, "right": False},
    ]
    m = trust_metrics(decisions)
    assert m["follow_rate_right"] == 1.0 and m["follow_rate_wrong"] == 0.5
    assert m["follow_rate_low_tau_h"] == 0.5 and m["auc_follow_right"] == 0.75 and m["decisions"] == 4
    assert m["corr_tau_r_tau_h"] == pytest.approx(
        np.corrcoef([0.1, 0.5, 0.1, 0.5], [0.9, 0.2, 0.25, 0.8])[0, 1]
    )
