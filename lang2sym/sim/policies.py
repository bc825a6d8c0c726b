"""Baseline policies: random, gullible, skeptical, a fixed tau_r threshold, and the map-knowing oracle.

A policy maps (observation, env) to an action. The baselines other than the oracle read only what the
observation encodes (the guidance S and tau_h, the branches here, whether a bystander is at hand); the
oracle reads the map.

- ``random``: a uniformly random action (the paper's random exploration).
- ``threshold:T``: asks a bystander at hand when it has no guidance it trusts, follows S[t] when
  tau_h[t] >= T (tau_r = T), and otherwise explores: a random branch, never back unless at a dead end.
- ``gullible`` = ``threshold:0`` (follows everything, spec section 4's tau_r = 0).
- ``skeptical``: never asks, never follows; it explores (tau_r = 0.9, the top level, never used).
- ``oracle``: takes a shortest-path move, never asks. Its success is capped below 100% only by the
  15-event limit, where bystander meetings on its way use up events (docs/sim.md).
- ``asking-oracle``: the oracle that also asks a bystander at hand while it has no guidance and fewer than
  I_min interactions, and follows S[t] exactly when S[t] is right: it passes up no reward the map allows,
  the ceiling on return we measure (not a proven maximum).
"""

from __future__ import annotations

import math
import random
from typing import Protocol

import numpy as np

from lang2sym.sim.env import MOVE_TURNS, TrustNavEnv
from lang2sym.sim.spaces import N_ACTIONS, SYMBOL_MOVE, TAU_LEVELS, Move, encode_action

BASELINES = ("random", "gullible", "skeptical", "oracle", "asking-oracle")
#: How a LearnedPolicy turns its action probabilities into one action (see LearnedPolicy).
DECODINGS = ("outcome", "argmax")


class Policy(Protocol):
    name: str

    def act(self, obs, env: TrustNavEnv) -> int: ...


class RandomPolicy:
    """A uniformly random action."""

    def __init__(self, seed: int = 0):
        self.name = "random"
        self.rng = random.Random(seed)

    def act(self, obs, env: TrustNavEnv) -> int:
        return self.rng.randrange(N_ACTIONS)


class ThresholdPolicy:
    """Follow guidance when tau_h[t] >= ``tau_r``; ask when there is none it trusts; else explore."""

    def __init__(self, tau_r: float, seed: int = 0, ask: bool = True, name: str | None = None):
        self.tau_r, self.ask = tau_r, ask
        self.name = name or f"threshold:{tau_r:.1f}"
        self.rng = random.Random(seed)

    def act(self, obs, env: TrustNavEnv) -> int:
        trusted = env.guided and env.tau[env.ptr] >= self.tau_r - 1e-9
        if not trusted and self.ask and env.at_hand >= 0:
            return encode_action(Move.I, self.tau_r)
        if env.node < 0:
            return encode_action(Move.U, self.tau_r)  # carry on along the corridor
        if trusted:
            return encode_action(SYMBOL_MOVE[env.symbols[env.ptr]], self.tau_r)
        return encode_action(self._explore(env), self.tau_r)

    def _explore(self, env: TrustNavEnv) -> Move:
        open_moves = [m for m in (Move.L, Move.R, Move.U) if branch_open(env, m)]
        return open_moves[self.rng.randrange(len(open_moves))] if open_moves else Move.D


class OraclePolicy:
    """Knows the map: a shortest-path move every time."""

    name = "oracle"

    def act(self, obs, env: TrustNavEnv) -> int:
        return encode_action(shortest_move(env), 0.9)


class AskingOracle:
    """Knows the map, asks while it may do so for free, follows S[t] exactly when it is right."""

    name = "asking-oracle"

    def act(self, obs, env: TrustNavEnv) -> int:
        if not env.guided and env.at_hand >= 0 and env.n_i < env.reward_config.i_min:
            return encode_action(Move.I, 0.0)
        best = shortest_move(env)
        if env.node >= 0 and env.guided and SYMBOL_MOVE[env.symbols[env.ptr]] == best:
            return encode_action(best, 0.0)  # following right guidance: tau_r 0 (the gate agrees)
        return encode_action(best, 0.9)


def branch_open(env: TrustNavEnv, move: int) -> bool:
    """Whether ``move`` (L, R, U, D) has a corridor from where the robot is (mid-corridor: U and D do)."""
    if env.node < 0:
        return move in (Move.U, Move.D)
    return env.world.next_node[env.node][(env.heading + MOVE_TURNS[move]) % 4] >= 0


def shortest_move(env: TrustNavEnv) -> Move:
    """The move on a shortest path to the target (mid-corridor: U, or D to turn back); the oracle's map."""
    w, target = env.world, env.target
    if env.node < 0:
        return Move.D if w.hops[env.behind][target] < w.hops[env.ahead][target] else Move.U
    row, best, choice = w.next_node[env.node], math.inf, Move.U
    for m in (Move.U, Move.L, Move.R, Move.D):
        nxt = row[(env.heading + MOVE_TURNS[m]) % 4]
        if nxt >= 0 and w.hops[nxt][target] < best:
            best, choice = w.hops[nxt][target], m
    return choice


def make_policy(name: str, seed: int = 0) -> Policy:
    """A baseline by name: random, gullible, skeptical, oracle, asking-oracle or threshold:T (T in 0..0.9).
    ``seed`` seeds the policy's own random choices (random actions, exploring), not the episodes."""
    if name == "random":
        return RandomPolicy(seed)
    if name == "gullible":
        return ThresholdPolicy(0.0, seed, name="gullible")
    if name == "skeptical":
        return ThresholdPolicy(0.9, seed, ask=False, name="skeptical")
    if name == "oracle":
        return OraclePolicy()
    if name == "asking-oracle":
        return AskingOracle()
    if name.startswith("threshold:"):
        try:
            tau_r = float(name.split(":", 1)[1])
        except ValueError:
            tau_r = -1.0
        if not 0.0 <= tau_r <= 0.9:
            raise ValueError(f"policy {name!r}: the threshold must be a number in 0..0.9")
        return ThresholdPolicy(tau_r, seed)
    raise ValueError(f"unknown policy {name!r}; baselines: {', '.join(BASELINES)}, threshold:T")


class LearnedPolicy:
    """A trained model (stable-baselines3) acting deterministically.

    ``decode="outcome"`` (the default) takes the most probable *executed* move: the probabilities of the 50
    (move, tau_r) actions are summed by the move the env would execute for them (``executed_move``: in mode
    paper the chosen move; in mode gated S[t] where tau_h[t] >= tau_r), then the most probable action with
    that outcome is taken. ``decode="argmax"`` is SB3's ``predict(deterministic=True)``, the single most
    probable action: with its probability spread over 10 tau_r levels, a move can lose to one of lower total
    probability (docs/sim.md measures what that costs).
    """

    def __init__(self, model, name: str = "learned", decode: str = "outcome"):
        if decode not in DECODINGS:
            raise ValueError(f"decode must be one of {', '.join(DECODINGS)}, got {decode!r}")
        self.model, self.name, self.decode = model, name, decode
        #: The policy's probability of executing S[t] at the last gateway with guidance (None elsewhere):
        #: a graded follow decision, for trust_metrics' auc_p_follow_right.
        self.follow_probability: float | None = None

    def act(self, obs, env: TrustNavEnv) -> int:
        probs = action_probabilities(self.model, obs)
        mass: dict[int, float] = {}
        outcome = {}
        for (move, level), p in np.ndenumerate(probs):
            out = outcome[move, level] = env.executed_move(move, level / TAU_LEVELS)
            mass[out] = mass.get(out, 0.0) + p
        guided_here = env.node >= 0 and env.guided
        self.follow_probability = (
            float(mass.get(SYMBOL_MOVE[env.symbols[env.ptr]], 0.0)) if guided_here else None
        )
        if self.decode == "argmax":
            action, _ = self.model.predict(obs, deterministic=True)
            return int(action)
        chosen = max(mass, key=mass.__getitem__)
        move, level = max((a for a in outcome if outcome[a] == chosen), key=lambda a: probs[a])
        return int(move) * TAU_LEVELS + int(level)


def action_probabilities(model, obs) -> np.ndarray:
    """P(move, level) under ``model``'s policy at ``obs``, as a (5, 10) array."""
    import torch

    policy = model.policy
    with torch.no_grad():
        dist = policy.get_distribution(policy.obs_to_tensor(obs)[0]).distribution
        return dist.probs[0].cpu().numpy().reshape(len(Move), TAU_LEVELS)
