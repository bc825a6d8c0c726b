"""TrustNav: registration, env_checker, determinism, observation layout, reward terms, gating, meetings."""

from __future__ import annotations

import dataclasses
import math
import random

import pytest

gym = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from lang2sym.floorplan import FloorPlan  # noqa: E402
from lang2sym.sim import PROFILES, RewardConfig, TrustNavEnv  # noqa: E402
from lang2sym.sim import bystanders as hearing_module  # noqa: E402
from lang2sym.sim.bystanders import Bystander, Hearing, Said  # noqa: E402
from lang2sym.sim.spaces import (  # noqa: E402
    N_ACTIONS,
    TAU_FILL,
    Move,
    ObsLayout,
    decode_action,
    encode_action,
)
from lang2sym.sim.world import Walker, World  # noqa: E402

MODES = ("paper", "gated")
HEARINGS = ("true", "symbolizer")

# A plus-shaped floor plan: a centre gateway b with corridors west (a), east (c), north (d) and south (e),
# 2 grid units (10 m) each.
PLUS = FloorPlan(
    name="plus",
    nodes={"a": (0, 0), "b": (2, 0), "c": (4, 0), "d": (2, 2), "e": (2, -2)},
    edges=[("a", "b"), ("b", "c"), ("b", "d"), ("b", "e")],
    places={"west": "a", "east": "c", "north": "d", "south": "e"},
    kind="test",
)
NOBODY = dataclasses.replace(PROFILES["office"], bystanders=(0, 0), sigma_m=1e6)


def plus_env(mode: str = "paper", reward: RewardConfig | None = None, **kw) -> TrustNavEnv:
    """West -> north on PLUS, facing east, nobody about: the shortest route is U L (N_Gmin = 2)."""
    env = TrustNavEnv(
        NOBODY, mode, "true", PLUS, start="west", target="north", heading="E", reward=reward, **kw
    )
    env.reset(seed=0)
    return env


def person(
    env: TrustNavEnv,
    goal: str = "north",
    familiarity: float = 1.0,
    at: tuple = ("a", "b", 1.0),
    speed: float = 0.8,
    kind: str = "right",
) -> Bystander:
    """A bystander walking from node at[0] towards at[1], at[2] metres along, who believes the goal is at
    ``goal``."""
    w = env.world
    walker = Walker(w, 1, speed, w.index[at[0]], w.index[at[1]], at[2])
    return Bystander(walker, kind, False, familiarity, w.index[PLUS.node_of(goal)], 0, "plain")


def act(env: TrustNavEnv, move: str, tau_r: float = 0.0):
    return env.step(encode_action(move, tau_r))


# -- registration, checker, determinism -------------------------------------------------------------------
@pytest.mark.parametrize("profile", sorted(PROFILES))
@pytest.mark.parametrize("mode", MODES)
def test_registered_env_passes_the_env_checker(profile, mode):
    env = gym.make("lang2sym/TrustNav-v0", profile=profile, mode=mode, hearing="true")
    check_env(env.unwrapped, skip_render_check=False)
    assert env.action_space.n == N_ACTIONS == 50
    assert env.observation_space.shape == (ObsLayout().size,) == (38,)


def test_env_checker_with_the_symbolizer_in_the_loop():
    check_env(gym.make("lang2sym/TrustNav-v0", profile="misleading", mode="gated").unwrapped)


def _trace(env: TrustNavEnv, seed: int, episodes: int = 3) -> list:
    rng, out = random.Random(seed), []
    for k in range(episodes):
        obs, info = env.reset(seed=seed + k)
        out.append((obs.tolist(), info))
        done = False
        while not done:
            obs, reward, terminated, truncated, info = env.step(rng.randrange(N_ACTIONS))
            out.append((obs.tolist(), reward, terminated, truncated, info))
            done = terminated or truncated
    return out


@pytest.mark.parametrize("profile", sorted(PROFILES))
@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("hearing", HEARINGS)
def test_same_seed_same_episode(profile, mode, hearing):
    first = _trace(TrustNavEnv(profile, mode, hearing), seed=11)
    second = _trace(TrustNavEnv(profile, mode, hearing), seed=11)
    assert first == second
    assert _trace(TrustNavEnv(profile, mode, hearing), seed=12) != first


# -- actions and observations -----------------------------------------------------------------------------
def test_action_encoding_round_trips():
    for action in range(N_ACTIONS):
        move, tau_r = decode_action(action)
        assert encode_action(move, tau_r) == action
    assert decode_action(encode_action("I", 0.7)) == (Move.I, 0.7)
    assert decode_action(23) == (Move.U, 0.3)
    with pytest.raises(ValueError, match="0..49"):
        decode_action(50)


def test_observation_is_empty_until_an_instruction_then_holds_it():
    env = plus_env()
    env.place_bystanders([person(env)])
    obs = env._obs()
    layout = env.layout
    view = layout.decode(obs)
    assert view["symbols"] == [] and list(obs[layout.tau_start : layout.scalar_start]) == [TAU_FILL] * 5
    assert view["branches"] == ["U", "D"] or view["branches"] == ["U"]  # at the west end: only east
    obs, reward, *_, info = act(env, "I")
    view = layout.decode(obs)
    assert view["symbols"] == ["U", "L"] == info["heard"]["symbols"]
    assert view["tau_h"] == pytest.approx(info["heard"]["tau_h"], abs=1e-6)
    assert list(obs[layout.tau_start + 2 : layout.scalar_start]) == [TAU_FILL] * 3
    assert view["n_i"] == pytest.approx(1 / 15)


def test_scalar_codes_and_no_branches_option():
    env = plus_env(encoding="scalar", branches=False)
    env.place_bystanders([person(env)])
    obs, *_ = act(env, "I")
    layout = env.layout
    assert env.observation_space.shape == (5 + 5 + 4,)
    assert layout.decode(obs)["symbols"] == ["U", "L"]
    assert obs[0] == pytest.approx(0.6) and obs[1] == pytest.approx(0.2)  # U = 3/5, L = 1/5


# -- rewards ----------------------------------------------------------------------------------------------
def test_shortest_route_earns_r_reached_and_r_gmin():
    cfg = RewardConfig()
    env = plus_env()
    assert env.n_gmin == 2 == len(PLUS.shortest_symbols("west", "E", "north"))
    _, r1, term1, _, info1 = act(env, "U")
    assert not term1 and info1["event"] == "gateway" and info1["node"] == "b" and r1 == 0.0
    _, r2, term2, _, info2 = act(env, "L")
    assert term2 and info2["success"]
    assert info2["reward_terms"] == {"r_i": 0.0, "r_t": cfg.r_reached, "r_g": cfg.r_gmin, "r_s": 0.0}
    assert set(info2["why"]) == {"r_t", "r_g"}
    assert info2["summary"]["extra_gateways"] == 0 and info2["summary"]["success"]


def test_extra_gateways_cost_w_n_each():
    env = plus_env()
    for move in ("U", "U", "D"):  # west -> b -> east, back to b (now facing west: north is on the right)
        act(env, move)
    *_, info = act(env, "R")
    assert info["success"] and env.n_g == 4
    assert info["reward_terms"]["r_g"] == pytest.approx(-RewardConfig().w_n * 2)


def test_interaction_terms():
    cfg = RewardConfig(i_min=1)
    env = plus_env(reward=cfg)
    *_, info = act(env, "I")  # nobody about
    assert info["event"] == "asked nobody" and info["reward_terms"]["r_i"] == cfg.r_wronginter
    env = plus_env(reward=cfg)
    env.place_bystanders([person(env, at=("a", "b", 0.5)), person(env, at=("a", "b", 1.5))])
    *_, first = act(env, "I")
    *_, second = act(env, "I")
    assert first["reward_terms"]["r_i"] == 0.0 and second["reward_terms"]["r_i"] == cfg.r_wronginter
    assert "I_min" in second["why"]["r_i"] and env.n_i == 2
    env = plus_env(reward=cfg)
    env.place_bystanders([person(env)])
    *_, passed = act(env, "U")  # a bystander at hand, no guidance, did not ask
    assert passed["reward_terms"]["r_i"] == cfg.r_nointer


def test_paper_scheme_pays_r_follow_plus_r_trust_and_right_distrust_r_optimal():
    cfg = RewardConfig.paper()
    env = plus_env(reward=cfg)
    env.place_bystanders([person(env, goal="east", familiarity=0.8)])  # wrong: U* to the east end
    act(env, "I")
    tau0 = env.tau[0]
    assert env.symbols == ("U*",) and tau0 == pytest.approx(0.8, abs=1e-3)
    *_, follow = act(env, "U", 0.3)
    assert follow["followed"]
    assert follow["reward_terms"]["r_s"] == pytest.approx(cfg.r_follow - cfg.w_o * abs(tau0 - 0.3))
    *_, distrust = act(env, "L", 0.9)  # S[t] says U; L is the shortest way north
    assert not distrust["followed"] and distrust["success"]
    assert distrust["reward_terms"]["r_s"] == cfg.r_optimal
    assert distrust["summary"]["mean_tau_r"] == pytest.approx(0.6)


def test_calibrated_scheme_pays_for_trust_that_was_right_and_never_for_following_wrong_guidance():
    cfg = RewardConfig()
    assert cfg.scheme == "calibrated"
    env = plus_env("gated")
    env.place_bystanders([person(env, goal="east", familiarity=0.8)])  # U* to the east end: wrong at b
    act(env, "I")
    *_, first = act(env, "U", 0.0)  # at a, U leads to b, one corridor closer to north: right
    assert first["decision"] == {
        "tau_h": pytest.approx(0.8, abs=1e-3),
        "tau_r": 0.0,
        "followed": True,
        "right": True,
    }
    assert first["reward_terms"]["r_s"] == pytest.approx(cfg.r_follow + cfg.w_c)
    assert env.guided and env.symbols[env.ptr] == "U*"  # still current at b, where U leads away from north
    follow_wrong = plus_env("gated")
    follow_wrong.place_bystanders([person(follow_wrong, goal="east", familiarity=0.8)])
    act(follow_wrong, "I")
    act(follow_wrong, "U", 0.0)
    *_, wrong = act(follow_wrong, "U", 0.0)  # follows U* on to c: wrong guidance, no r_follow
    assert wrong["decision"]["followed"] and not wrong["decision"]["right"]
    assert wrong["reward_terms"]["r_s"] == pytest.approx(-cfg.w_c)
    *_, refuse = act(env, "L", 0.9)  # tau_h 0.8 < 0.9: L executed, the shortest way north, S[t] wrong
    assert not refuse["decision"]["followed"] and not refuse["decision"]["right"] and refuse["success"]
    assert refuse["reward_terms"]["r_s"] == pytest.approx(cfg.r_optimal + cfg.w_c)


def test_gated_mode_executes_trusted_symbols_only():
    env = plus_env("gated")
    env.place_bystanders([person(env, goal="east", familiarity=0.6)])
    act(env, "I")
    *_, info = act(env, "D", 0.5)  # tau_h 0.6 >= 0.5: S[t] = U is executed instead of D
    assert info["move"] == "U" and info["followed"] and info["node"] == "b"
    *_, info = act(env, "L", 0.7)  # tau_h 0.6 < 0.7: the chosen L is executed
    assert info["move"] == "L" and not info["followed"] and info["success"]
    paper = plus_env("paper")
    paper.place_bystanders([person(paper, goal="east", familiarity=0.6)])
    act(paper, "I")
    *_, info = act(paper, "D", 0.0)  # paper mode: the chosen move, whatever tau_r
    assert info["move"] == "D" and info["event"] == "blocked" and not paper.guided


def test_u_star_is_followed_to_the_end_of_the_corridor():
    line = FloorPlan(
        "line",
        {"a": (0, 0), "b": (2, 0), "c": (4, 0), "d": (4, 2)},
        [("a", "b"), ("b", "c"), ("c", "d")],
        {"start": "a", "goal": "d"},
    )
    env = TrustNavEnv(NOBODY, "paper", "true", line, start="start", target="goal", heading="E")
    env.reset(seed=0)
    w = env.world
    env.place_bystanders(
        [Bystander(Walker(w, 1, 0.8, 0, 1, 1.0), "right", False, 1.0, w.index["d"], 0, "plain")]
    )
    act(env, "I")
    assert env.symbols == ("U*", "L")
    act(env, "U")
    assert env.layout.decode(env._obs())["symbols"] == ["U*", "L"]  # b has a straight branch: U* goes on
    act(env, "U")
    assert env.layout.decode(env._obs())["symbols"] == ["L"]  # the corridor ends at c
    *_, info = act(env, "L")
    assert info["success"] and info["followed"]


# -- meetings and walkers ---------------------------------------------------------------------------------
def test_meeting_a_bystander_in_the_corridor_is_an_event():
    env = plus_env()
    w = env.world
    # 10 m ahead, walking towards the robot at 1 m/s: the gap closes at 2 m/s and reaches 2 m after 4 s
    env.place_bystanders(
        [
            Bystander(
                Walker(w, 1, 1.0, w.index["b"], w.index["a"], 0.0),
                "right",
                False,
                1.0,
                w.index["d"],
                0,
                "plain",
            )
        ]
    )
    obs, _, _, _, info = act(env, "U")
    assert info["event"] == "meeting" and info["node"] is None
    assert env.t == pytest.approx(4.0) and env.x == pytest.approx(4.0)
    assert env.layout.decode(obs)["branches"] == ["U", "D"]
    *_, info = act(env, "I")  # asked in the corridor: the route starts at the gateway ahead
    assert info["heard"]["symbols"] == ["L"]
    *_, info = act(env, "R")  # mid-corridor any turn means carry on
    assert info["event"] == "gateway" and info["node"] == "b"


def _brute_meeting(walker, x, y, vx, vy, t0, t1, r, steps=3000) -> float:
    for k in range(steps + 1):
        t = t0 + (t1 - t0) * k / steps
        px, py = walker.position(t)
        if math.hypot(px - x - vx * (t - t0), py - y - vy * (t - t0)) <= r:
            return t
    return math.inf


def test_first_meeting_matches_brute_force():
    world = World(PLUS, 5.0)
    rng = random.Random(4)
    met = 0
    for _ in range(200):
        a, b = rng.choice([(0, 1), (1, 0), (1, 2), (2, 1), (1, 3), (3, 1)])
        args = (rng.getrandbits(64), rng.uniform(0.8, 1.2), a, b, rng.uniform(0, 10))
        x, y = rng.uniform(0, 20), rng.choice([0.0, rng.uniform(-10, 10)])
        angle = rng.choice([0, math.pi / 2, math.pi, -math.pi / 2])
        vx, vy = math.cos(angle), math.sin(angle)
        t0 = rng.uniform(0, 5)
        t1 = t0 + rng.uniform(1, 15)
        fast = Walker(world, *args).first_meeting(x, y, vx, vy, t0, t1, 2.0)
        slow = _brute_meeting(Walker(world, *args), x, y, vx, vy, t0, t1, 2.0)
        tick = (t1 - t0) / 3000
        if math.isinf(slow):
            assert math.isinf(fast) or fast > t1 - tick
        else:
            met += 1
            assert fast == pytest.approx(slow, abs=tick + 1e-9)
    assert met > 20  # the comparison covered real meetings


def test_walkers_do_not_depend_on_the_robot():
    """Two robots acting differently see the same bystander positions at the same times."""
    envs = [TrustNavEnv("mall", "paper", "true") for _ in range(2)]
    for env in envs:
        env.reset(seed=5)
    act(envs[0], "U")
    act(envs[1], "I")
    act(envs[1], "D")
    t = max(e.t for e in envs) + 1.0
    assert [w.position(t) for w in envs[0].walkers] == [w.position(t) for w in envs[1].walkers]


# -- scenarios and profiles -------------------------------------------------------------------------------
@pytest.mark.parametrize("profile", sorted(PROFILES))
def test_profiles_run_on_floor_plans_of_their_kind_with_valid_fixed_scenarios(profile):
    env = TrustNavEnv(profile, hearing="true", start_target="fixed")
    assert {w.plan.kind for w in env.worlds} == set(PROFILES[profile].kinds)
    for world, choices in zip(env.worlds, env.scenarios, strict=True):
        ((start, heading, target),) = choices
        assert world.next_node[start][heading] >= 0 and 3 <= world.hops[start][target] <= 7
    sampled = TrustNavEnv(profile, hearing="true", hops=(4, 4))
    for seed in range(10):
        _, info = sampled.reset(seed=seed)
        assert info["n_gmin"] == 4 == sampled.world.hops[sampled.start][sampled.target]


def test_bad_arguments_are_clear_errors():
    with pytest.raises(ValueError, match="unknown profile 'zoo'"):
        TrustNavEnv("zoo")
    with pytest.raises(ValueError, match="mode must be one of paper, gated"):
        TrustNavEnv("office", "lazy")
    with pytest.raises(ValueError, match="hearing must be one of"):
        TrustNavEnv("office", hearing="psychic")
    with pytest.raises(ValueError, match="no fixed scenario on 'plus'"):
        TrustNavEnv("office", floorplan=PLUS, start_target="fixed")
    with pytest.raises(ValueError, match="give both start and target"):
        TrustNavEnv("office", floorplan=PLUS, start="west")
    with pytest.raises(ValueError, match="no two places 9..9 corridors apart"):
        TrustNavEnv("office", floorplan=PLUS, hops=(9, 9))
    with pytest.raises(ValueError, match="0..49"):
        plus_env().step(50)


# -- hearing: an answer that is not complete (a motion no symbol says) is never taken for the whole route --
SAID = Said(("U", "L"), (1.0, 1.0), ((), ()), 0, "plain")


def _speaking(monkeypatch, text: str) -> None:
    """The bystander says ``text`` (the realizer never says a motion no symbol says; a person may)."""
    monkeypatch.setattr(hearing_module, "_realize", lambda key: text)


def test_hearing_reports_whether_the_route_is_complete(monkeypatch):
    hearing = Hearing(NOBODY, "symbolizer", cache=False)
    _speaking(monkeypatch, "go straight and then head north")
    heard = hearing.hear(SAID, 5)
    assert heard.symbols == ("U",) and heard.complete is False
    _speaking(monkeypatch, "go straight and take the first left")
    heard = hearing.hear(SAID, 5)
    assert heard.symbols == ("U", "L") and heard.complete is True
    assert Hearing(NOBODY, "true").hear(SAID, 5).complete is True


@pytest.mark.parametrize("text, guided", [("go straight and then head north", False), ("go straight", True)])
def test_an_incomplete_answer_leaves_the_robot_unguided(monkeypatch, text, guided):
    env = TrustNavEnv(NOBODY, "paper", "symbolizer", PLUS, start="west", target="north", heading="E")
    env.reset(seed=0)
    env.place_bystanders([person(env)])
    env.hearing.cache = False
    _speaking(monkeypatch, text)
    *_, info = env.step(encode_action("I", 0.0))
    assert info["event"] == "asked"
    assert info["heard"]["complete"] is guided
    assert info["heard"]["symbols"] == ["U"]  # what was heard is reported either way
    assert env.guided is guided  # but only a whole route is followed
    assert env.layout.decode(env._obs())["symbols"] == (["U"] if guided else [])
