"""TrustNav: trust-driven navigation on the Lang2Sym floor plans, with the symbolizer in the loop."""

from __future__ import annotations

import math
import random
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from lang2sym.floorplan import HEADINGS, FloorPlan
from lang2sym.sim.ablation import TauHAblation
from lang2sym.sim.bystanders import Bystander, Hearing, HearingMode, spawn_bystanders
from lang2sym.sim.motion import MotionMixin
from lang2sym.sim.profiles import Profile, get_profile
from lang2sym.sim.rewards import RewardConfig, arrival_rewards, interaction_reward, symbol_reward
from lang2sym.sim.scenarios import SPLITS, in_split, n_gmin, own_scenario, span, start_choices, worlds_for
from lang2sym.sim.spaces import CORRIDOR_BRANCHES, N_ACTIONS, SYMBOL_MOVE, TAU_LEVELS, Move, ObsLayout
from lang2sym.sim.world import QUARTER_TURNS, WorldConfig
from lang2sym.trust import TrustConfig

MODES = ("paper", "gated")
#: The memory features measure progress towards the target in units of this many metres (clipped to 1).
MEMORY_SCALE_M = 20.0
#: D_h is observed in units of D_H_SCALE * ask_radius (clipped to 1), so "at hand" is D_h <= 1 / D_H_SCALE.
D_H_SCALE = 4.0
#: Clockwise quarter turns of the moves L, R, U, D.
MOVE_TURNS = tuple(QUARTER_TURNS[m.name] for m in Move if m != Move.I)
_MOVE_NAMES = tuple(m.name for m in Move)


class TrustNavEnv(MotionMixin, gym.Env):
    """
    ## Description
    A robot must reach a target place on a Lang2Sym floor plan it cannot see. Bystanders walk the corridors;
    the robot may ask one at hand for directions. The bystander *speaks* (``lang2sym.realizer.realize``, more
    hesitant and hedged the less sure they are) and the robot *hears* the ``Symbolizer``'s symbols S and
    per-symbol trust tau_h. At each gateway it decides where to go and how much it trusts the guidance
    (tau_r). Bystanders' mental maps can be wrong (target displaced to a neighbouring node, another place,
    left/right swapped, by profile), and less familiar bystanders sound less sure, so tau_h says something
    about being right. The episode is event-triggered: a step ends when the robot reaches a gateway, meets a
    bystander in a corridor (within ``meet_radius``), asks, or bumps into a wall. Built from Dorbala,
    Srinivasan, Bera, "Can a Robot Trust You?"; every modelling choice is in docs/sim.md.

    ## Action Space
    ``Discrete(50)``: action = move * 10 + level, tau_r = level / 10 (``spaces.decode_action``).

    | move | value | meaning |
    |------|-------|---------|
    | L | 0 | turn left at this gateway (mid-corridor: carry on) |
    | R | 1 | turn right at this gateway (mid-corridor: carry on) |
    | U | 2 | straight on (mid-corridor: carry on) |
    | D | 3 | turn back |
    | I | 4 | interact: ask the nearest bystander within ``ask_radius`` not asked yet (none: r_wronginter) |

    In mode ``paper`` the chosen move is executed and tau_r enters only the reward (r_trust). In mode
    ``gated`` a move at a gateway is replaced by the guidance's S[t] when tau_h[t] >= tau_r (spec section 4).
    A move with no branch is *blocked*: the robot stays, the event is spent, the guidance is dropped.

    ## Observation Space
    ``Box(-1, 1, (n,), float32)``, flat, in this order (``spaces.ObsLayout``; with defaults n = 38):

    | part | size | content |
    |------|------|---------|
    | S | l_max x 5 | remaining guidance, slot 0 = S[t], one-hot over L R U D U*; all 0 = empty |
    | branches | 4 | 1 where L, R, U, D has a corridor here (mid-corridor: U and D) |
    | tau_h | l_max | per-symbol trust of the S slots; ``TAU_FILL`` = -1 where a slot is empty |
    | N_I | 1 | interactions so far / max_events |
    | N_G | 1 | gateways crossed / max_events |
    | D_h | 1 | distance to the nearest bystander not yet asked / (4 ask_radius), clipped to 1 |
    | D_t | 1 | straight-line distance to the target / plan span (clipped to 1) |
    | memory (``memory=True``) | 3 | how earlier guidance turned out (below) |

    The memory values: progress towards the target over the last event, progress since the current
    guidance was heard (0 without guidance), and the outcome of the last guidance that was followed and
    ended (+1 closer, -1 not closer, 0 none yet); progress in units of 20 m, clipped to [-1, 1].

    With ``encoding="scalar"`` S is l_max codes (L R U D U* = 0.2 ... 1.0, 0 = empty: the paper's scalar
    codes); ``branches=False`` drops the branch bits.

    ## Rewards
    r_i + r_t + r_g + r_s (``rewards.RewardConfig``): r_i penalises asking nobody, asking beyond I_min and
    passing up a bystander without guidance; r_t = r_reached at the target; r_g = r_gmin for the fewest
    gateways, else -w_n (N_G - N_Gmin). r_s, at a gateway with guidance, by ``RewardConfig.scheme``:

    | scheme | followed S[t], right | followed S[t], wrong | not followed |
    |--------|----------------------|----------------------|--------------|
    | calibrated (default) | r_follow + w_c | -w_c | +w_c if S[t] wrong, else -w_c; + r_optimal (*) |
    | paper (reproduction) | r_follow - w_o abs(tau_h[t] - tau_r) | the same | r_optimal (*) |

    (*) if the executed move is on a shortest path.

    S[t] is *right* when its move leads one corridor closer to the target. ``info["reward_terms"]`` has
    each term, ``info["why"]`` the reason for each non-zero one, and ``info["decision"]`` (at a gateway with
    guidance) the heard tau_h[t], tau_r, whether the robot followed S[t] and whether S[t] was right.

    ## Starting State
    A floor plan of the profile's kinds (drawn per episode), a start and a target place ``hops`` corridors
    apart (default 3..7) and a start heading facing a corridor, all sampled (``start_target="sampled"``, the
    default) or the profile's fixed scenario (``"fixed"``, the paper's setting). h_min..h_max bystanders at
    uniform points of the corridors. No guidance. ``split`` ("train", "heldout" or "all", the default)
    keeps the sampled scenarios of one share: one (plan, {start, target}) pair in 5 is held out
    (``scenarios.split_of``). ``reset(options={"scenario": {"start": ..., "target": ..., "heading": ...,
    "floorplan": ...}})`` runs one scenario of your own (places by name; heading and plan optional).

    ## Episode End
    Terminated when the robot reaches the target. Truncated after ``max_events`` events (default 15, the
    paper's; the registered ids add a ``TimeLimit`` of the same 15 steps). The last ``info["summary"]``
    gives success, return, N_G, N_Gmin, interactions, mean tau_r/h. ``step`` before ``reset`` or after the
    end is a RuntimeError.

    ## Registered ids
    | id | profile |
    |----|---------|
    | ``lang2sym/TrustNav-v0`` | office (any ``profile=``) |
    | ``lang2sym/TrustNav-office-v0`` | office |
    | ``lang2sym/TrustNav-mall-v0`` | mall |
    | ``lang2sym/TrustNav-misleading-v0`` | misleading |

    ## Arguments
    ``profile`` ("office", "mall", "misleading" or a Profile), ``mode`` ("paper"/"gated"), ``hearing``
    ("symbolizer"/"true"), ``floorplan`` (a shipped plan name or a FloorPlan, overriding the profile's
    kinds), ``start_target`` ("sampled"/"fixed"), ``start``/``target``/``heading`` (a fixed scenario of your
    own), ``hops`` ((min, max) corridors between sampled places), ``max_events``, ``l_max``, ``encoding``,
    ``branches``, ``reward`` (RewardConfig), ``world`` (WorldConfig), ``trust`` (TrustConfig for the
    symbolizer), ``split``, ``memory`` (the memory features), ``tau_h_ablation`` (None; "constant:V": every
    heard tau_h is V; "shuffled": each is replaced by a random earlier-heard one; the gate and the
    observation then see that value, ``info["decision"]`` the real one), ``render_mode`` (None, "ansi": a
    line of text, "rgb_array": the floor plan, robot, bystanders and what was said, ``render.draw``).
    """

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 2}

    def __init__(
        self,
        profile: str | Profile = "office",
        mode: Literal["paper", "gated"] = "gated",
        hearing: HearingMode = "symbolizer",
        floorplan: str | FloorPlan | None = None,
        start_target: Literal["sampled", "fixed"] = "sampled",
        start: str | None = None,
        target: str | None = None,
        heading: str | None = None,
        hops: tuple[int, int] = (3, 7),
        max_events: int = 15,
        l_max: int = 5,
        encoding: Literal["onehot", "scalar"] = "onehot",
        branches: bool = True,
        reward: RewardConfig | None = None,
        world: WorldConfig | None = None,
        trust: TrustConfig | None = None,
        split: str = "all",
        memory: bool = False,
        tau_h_ablation: str | None = None,
        render_mode: str | None = None,
    ):
        self.profile = get_profile(profile)
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        if start_target not in ("sampled", "fixed"):
            raise ValueError(f"start_target must be 'sampled' or 'fixed', got {start_target!r}")
        if max_events < 1:
            raise ValueError(f"max_events must be >= 1, got {max_events}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None, 'ansi' or 'rgb_array', got {render_mode!r}")
        if split not in SPLITS:
            raise ValueError(f"split must be one of {', '.join(SPLITS)}, got {split!r}")
        self.mode, self.max_events, self.render_mode = mode, max_events, render_mode
        self.reward_config = reward or RewardConfig()
        self.world_config = world or WorldConfig()
        self.layout = ObsLayout(l_max, encoding, branches, memory)
        self.hearing = Hearing(self.profile, hearing, trust)
        self.ablation = TauHAblation(tau_h_ablation)
        self.worlds = worlds_for(self.profile, floorplan, self.world_config.metres_per_unit)
        own = start is not None or target is not None or start_target == "fixed"
        self.scenarios = []
        for world in self.worlds:
            choices = start_choices(world, self.profile, start_target, start, target, heading, hops)
            self.scenarios.append(choices if own else in_split(world, choices, split))
        self.phase = "new"  # "new" (never reset), "running", "over" (terminated or truncated)
        self.action_space = gym.spaces.Discrete(N_ACTIONS)
        low, high = self.layout.bounds()
        self.observation_space = gym.spaces.Box(low, high, dtype=np.float32)

    # -- episode -----------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        rng = random.Random(int(self.np_random.integers(2**63)))
        k = rng.randrange(len(self.worlds))
        choices = self.scenarios[k]
        pick = choices[rng.randrange(len(choices))]
        if options and options.get("scenario") is not None:
            k, pick = own_scenario(self.worlds, self.profile, options["scenario"], rng)
        self.world = world = self.worlds[k]
        self.start, self.heading, self.target = pick
        self.n_gmin = n_gmin(world, self.start, self.heading, self.target)
        self.span = span(world)
        self.behind = -1  # the node last left: in a corridor, the end behind the robot
        self.node, self.ahead = self.start, -1  # at a node: node >= 0; in a corridor: node = -1, ahead >= 0
        self.x, self.y = world.pos[self.start]
        self.t = 0.0
        self.events = self.n_g = self.n_i = 0
        self.symbols: tuple[str, ...] = ()
        self.tau: tuple[float, ...] = ()
        self.ptr = 0
        self.following_star = False
        self.total = 0.0
        self.tau_r_sum = self.tau_h_sum = 0.0
        self.guided_decisions = 0
        self.tau_heard: tuple[float, ...] = ()  # tau_h as heard, before any ablation
        self.heard_at: float | None = None  # distance to the target when the current guidance was heard
        self.followed_any = False  # the current guidance was followed at least once
        self.last_outcome = 0.0  # +1 / -1: the last followed guidance ended closer / not closer; 0: none yet
        self.d_target = self.d_before = self._target_distance()
        self.last_text, self.last_event = "", "start"
        self.last_action: tuple[str, float, dict | None] = ("", 0.0, None)  # move, tau_r, decision (frames)
        self.phase = "running"
        self.place_bystanders(
            spawn_bystanders(
                world, self.profile, self.target, random.Random(rng.getrandbits(64)), self.world_config
            )
        )
        info = {"event": "start", "plan": world.plan.name, "node": world.names[self.start]}
        info.update(target=world.names[self.target], heading=HEADINGS[self.heading], n_gmin=self.n_gmin)
        return self._obs(), info

    def _target_distance(self) -> float:
        tx, ty = self.world.pos[self.target]
        return math.hypot(tx - self.x, ty - self.y)

    def place_bystanders(self, bystanders: list[Bystander]) -> None:
        """Replace this episode's bystanders (scripted scenarios and tests); call right after ``reset``."""
        self.bystanders = list(bystanders)
        self.walkers = [b.walker for b in self.bystanders]
        self.met = [False] * len(self.bystanders)  # met bystanders trigger no further meeting event
        self.dist = [math.inf] * len(self.bystanders)  # distance to each bystander at the last event
        self.asked: set[int] = set()  # who was asked: nobody is asked twice
        self._look_around()

    @property
    def guided(self) -> bool:
        return self.ptr < len(self.symbols)

    def step(self, action):
        if self.phase != "running":
            raise RuntimeError(
                "call reset() before step()"
                if self.phase == "new"
                else "the episode is over (terminated or truncated): call reset() before step()"
            )
        move, level = divmod(int(action), TAU_LEVELS)
        if not 0 <= move < len(Move):
            raise ValueError(f"action must be in 0..{N_ACTIONS - 1}, got {action!r}")
        self.d_before = self._target_distance()
        tau_r = level / TAU_LEVELS
        cfg, world = self.reward_config, self.world
        self.events += 1
        guided, at_hand = self.guided, self.at_hand
        r_t = r_g = r_s = 0.0
        why: dict[str, str] = {}
        info: dict[str, Any] = {"tau_r": tau_r}
        reached = False
        if move == Move.I:
            if at_hand >= 0:
                self.n_i += 1
                self.asked.add(at_hand)
                self._ask(at_hand, info)
                event = "asked"
            else:
                event = "asked nobody"
            self.t += self.world_config.pause_s  # the robot stood to ask or call out; bystanders walked on
            r_i, why["r_i"] = interaction_reward(cfg, True, at_hand >= 0, guided, self.n_i)
            info["move"] = "I"
        else:
            r_i, why["r_i"] = interaction_reward(cfg, False, at_hand >= 0, guided, self.n_i)
            if self.node >= 0:
                event, reached, r_s, why["r_s"] = self._decide(move, tau_r, info)
            else:
                if move == Move.D:  # turn back in the corridor: the guidance was for the gateway ahead
                    self.ahead, self.behind = self.behind, self.ahead
                    self.heading = (self.heading + 2) % 4
                    self.drop_guidance()
                info["move"] = "D" if move == Move.D else "carry on"
                event, reached = self._travel(self.ahead)
        if reached:
            r_t, r_g, why["r_g"] = arrival_rewards(cfg, self.n_g, self.n_gmin)
            why["r_t"] = "reached"
        reward = r_i + r_t + r_g + r_s
        self.total += reward
        truncated = not reached and self.events >= self.max_events
        if not reached:
            self._look_around()
        info.update(
            event=event,
            reward_terms={"r_i": r_i, "r_t": r_t, "r_g": r_g, "r_s": r_s},
            why={k: v for k, v in why.items() if v},
            success=reached,
            n_g=self.n_g,
            n_i=self.n_i,
            node=world.names[self.node] if self.node >= 0 else None,
            heading=HEADINGS[self.heading],
        )
        self.last_event = event
        self.last_action = (info.get("move", ""), tau_r, info.get("decision"))
        if reached or truncated:
            info["summary"] = self.summary(reached)
            self.phase = "over"
        return self._obs(), reward, reached, truncated, info

    def _decide(self, move: int, tau_r: float, info: dict) -> tuple[str, bool, float, str]:
        """A move at a gateway: gating, r_s, the guidance pointer, then travel."""
        world, node = self.world, self.node
        guided = self.guided
        current = SYMBOL_MOVE[self.symbols[self.ptr]] if guided else -1
        move = self.executed_move(move, tau_r)
        direction = (self.heading + MOVE_TURNS[move]) % 4
        nxt = world.next_node[node][direction]
        followed = guided and move == current
        info["move"] = _MOVE_NAMES[move]
        info["followed"] = followed
        r_s, why = 0.0, ""
        if guided:
            hops = world.hops
            optimal = nxt >= 0 and hops[nxt][self.target] < hops[node][self.target]
            meant = world.next_node[node][(self.heading + MOVE_TURNS[current]) % 4]
            right = meant >= 0 and hops[meant][self.target] < hops[node][self.target]
            r_s, why = symbol_reward(self.reward_config, followed, right, optimal, self.tau[self.ptr], tau_r)
            info["decision"] = {
                "tau_h": self.tau_heard[self.ptr],
                "tau_r": tau_r,
                "followed": followed,
                "right": right,
            }
            self.followed_any = self.followed_any or followed
            self.tau_r_sum += tau_r
            self.tau_h_sum += self.tau[self.ptr]
            self.guided_decisions += 1
        if nxt < 0:
            self.drop_guidance()
            self.t += self.world_config.pause_s  # it turns to the wall and back
            return "blocked", False, r_s, why
        if followed:
            if self.symbols[self.ptr] == "U*":
                self.following_star = True
            else:
                self.ptr += 1
        elif guided:
            self.drop_guidance()
        self.heading = direction
        self.behind = node
        event, reached = self._travel(nxt)
        return event, reached, r_s, why

    def drop_guidance(self) -> None:
        self.symbols, self.tau, self.tau_heard, self.ptr, self.following_star = (), (), (), 0, False

    def executed_move(self, move: int, tau_r: float) -> int:
        """The move ``step`` would execute for (move, tau_r) here: in mode gated, S[t] at a gateway where
        tau_h[t] >= tau_r; in a corridor L, R and U all carry on (U); otherwise ``move``."""
        if move == Move.I:
            return move
        if self.node < 0:
            return Move.D if move == Move.D else Move.U
        if self.mode == "gated" and self.guided and self.tau[self.ptr] >= tau_r:
            return SYMBOL_MOVE[self.symbols[self.ptr]]
        return move

    def _ask(self, who: int, info: dict) -> None:
        person = self.bystanders[who]
        decision = self.node if self.node >= 0 else self.ahead
        said = person.say(
            self.world, decision, self.heading, self.target, self.t, self.profile, self.layout.l_max
        )
        heard = self.hearing.hear(said, self.layout.l_max)
        self._end_guidance()
        self.symbols, self.ptr, self.following_star = heard.symbols, 0, False
        self.tau_heard, self.tau = heard.tau_h, self.ablation.apply(heard.tau_h, self.np_random)
        self.heard_at, self.followed_any = self._target_distance(), False
        self.last_text = heard.text or " ".join(heard.symbols)
        if not heard.complete:  # a motion no symbol says: never a partial route for a whole one; ask again
            self.drop_guidance()
        info["said"] = {
            "symbols": list(said.symbols),
            "confidence": [round(c, 3) for c in said.confidence],
            "bystander": person.kind + (" swapping L/R" if person.swap else ""),
        }
        info["heard"] = {
            "symbols": list(heard.symbols),
            "tau_h": list(heard.tau_h),
            "text": heard.text,
            "complete": heard.complete,
        }

    def _end_guidance(self) -> None:
        """Remember how the guidance that just ended turned out (memory features), if it was followed."""
        if self.heard_at is not None and self.followed_any:
            self.last_outcome = 1.0 if self._target_distance() < self.heard_at else -1.0
        self.heard_at, self.followed_any = None, False

    # -- observation and summary --------------------------------------------------------------------------
    def _obs(self) -> np.ndarray:
        world = self.world
        branches = world.branch_bits[self.node][self.heading] if self.node >= 0 else CORRIDOR_BRANCHES
        d_target = self._target_distance()
        memory = ()
        if self.layout.memory:
            if not self.guided:
                self._end_guidance()
            since = 0.0 if self.heard_at is None else (self.heard_at - d_target) / MEMORY_SCALE_M
            memory = ((self.d_before - d_target) / MEMORY_SCALE_M, since, self.last_outcome)
        return self.layout.encode(
            self.symbols[self.ptr :],
            self.tau[self.ptr :],
            branches,
            self.n_i / self.max_events,
            self.n_g / self.max_events,
            self.d_h / (D_H_SCALE * self.world_config.ask_radius),
            d_target / self.span,
            memory,
        )

    def summary(self, success: bool) -> dict[str, Any]:
        """The episode so far: success, return, gateways, interactions, mean tau_r and tau_h when guided."""
        n = self.guided_decisions
        return {
            "success": success,
            "reward": self.total,
            "n_g": self.n_g,
            "n_gmin": self.n_gmin,
            "extra_gateways": self.n_g - self.n_gmin if success else None,
            "interactions": self.n_i,
            "events": self.events,
            "guided_decisions": n,
            "mean_tau_r": self.tau_r_sum / n if n else None,
            "mean_tau_h": self.tau_h_sum / n if n else None,
        }

    def render(self):
        """ "ansi": one line of text; "rgb_array": an image (``render.draw``); None without a render_mode."""
        if self.render_mode is None:
            return None
        from lang2sym.sim import render

        return render.describe(self) if self.render_mode == "ansi" else render.draw(self)
