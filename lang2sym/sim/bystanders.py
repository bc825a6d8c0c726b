"""Bystanders: a mental map, the route they give, how sure they are, and what the robot hears them say.

A bystander is a walker (``world.Walker``) with a mental map: the floor plan with the target where they
believe it is (the true target, a neighbouring node, or another place altogether), maybe with left and right
swapped. Asked at a decision node and heading, they give the compressed shortest route in their map, at most
``l_max`` symbols, and a per-symbol confidence

    c_i = familiarity * exp(-d_i^2 / (2 sigma^2)),

d_i being the distance (m) from them to the node symbol i leads to (the last one: their goal), so the peak is
1 for a fully familiar bystander standing on the spot. They say it with ``realize(symbols, CuePlan(...))``,
the plan derived from their mean confidence (an unsure bystander hesitates and hedges more), and the robot
hears the ``Symbolizer`` output on that text: :class:`Hearing`. With ``hearing="true"`` the robot gets the
meant symbols and confidences directly (ablation, speed).
"""

from __future__ import annotations

import math
import random
import zlib
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

from lang2sym.sim.profiles import Profile
from lang2sym.sim.world import Walker, World, WorldConfig, spawn_walker
from lang2sym.trust import TrustConfig

HearingMode = Literal["symbolizer", "true"]
HEARING_MODES = ("symbolizer", "true")
_SWAP = {"L": "R", "R": "L"}
#: Confidences are rounded to this step before they choose a CuePlan (and key the utterance cache).
CONFIDENCE_STEP = 0.1


@dataclass(frozen=True)
class Instruction:
    """Guidance as the robot received it: symbols, per-symbol tau_h, the words (None if not spoken), and
    whether the symbols are the whole route (False when the words hold a motion no symbol says: the
    Symbolizer's ``Guidance.complete``)."""

    symbols: tuple[str, ...]
    tau_h: tuple[float, ...]
    text: str | None = None
    complete: bool = True


@dataclass(frozen=True)
class Said:
    """What a bystander means to say: the route in their map and how sure they are of each step."""

    symbols: tuple[str, ...]
    confidence: tuple[float, ...]
    places: tuple[tuple[str, ...], ...]  # places at the node each symbol leads to (landmarks only)
    variant: int
    voice: str


class Bystander:
    """A walking bystander and their mental map (see the module docstring)."""

    __slots__ = ("walker", "kind", "swap", "familiarity", "mental_target", "variant", "voice")

    def __init__(
        self,
        walker: Walker,
        kind: str,
        swap: bool,
        familiarity: float,
        mental_target: int,
        variant: int,
        voice: str,
    ):
        self.walker = walker
        self.kind = kind  # "right", "displaced" (a neighbouring node) or "other" (another place)
        self.swap = swap
        self.familiarity = familiarity
        self.mental_target = mental_target
        self.variant = variant
        self.voice = voice

    def say(
        self, world: World, node: int, heading: int, target: int, t: float, profile: Profile, l_max: int
    ) -> Said:
        """The route they give at time ``t`` for a robot deciding at ``node`` facing ``heading``."""
        goal, swap, familiarity = self.mental_target, self.swap, self.familiarity
        if profile.sees_target and target in self.walker.corridor(t):
            goal, swap, familiarity = target, False, 1.0  # one corridor away: they can see it
        symbols, ends = world.route(node, heading, goal)
        symbols, ends = symbols[:l_max], ends[:l_max]
        x, y = self.walker.position(t)
        two_sigma2 = 2.0 * profile.sigma_m * profile.sigma_m
        confidence = []
        for end in ends:
            ex, ey = world.pos[end]
            confidence.append(familiarity * math.exp(-((ex - x) ** 2 + (ey - y) ** 2) / two_sigma2))
        if swap:
            symbols = tuple(_SWAP.get(s, s) for s in symbols)
        places = tuple(tuple(world.places_at.get(end, ())) for end in ends)
        return Said(symbols, tuple(confidence), places, self.variant, self.voice)


def spawn_bystanders(
    world: World, profile: Profile, target: int, rng: random.Random, config: WorldConfig
) -> list[Bystander]:
    """The episode's bystanders: h_min..h_max walkers with mental maps drawn from the profile."""
    neighbours = [n for n in world.next_node[target] if n >= 0]
    others = sorted({world.index[node] for node in world.plan.places.values()} - {target})
    out = []
    for _ in range(rng.randint(*profile.bystanders)):
        walker = spawn_walker(world, rng, config)
        u = rng.random()
        if u < profile.p_displaced and neighbours:
            kind, goal = "displaced", neighbours[rng.randrange(len(neighbours))]
        elif u < profile.p_displaced + profile.p_other_place and others:
            kind, goal = "other", others[rng.randrange(len(others))]
        else:
            kind, goal = "right", target
        swap = rng.random() < profile.p_swap
        low, high = profile.unfamiliar if kind != "right" or swap else profile.familiar
        familiarity = rng.uniform(low, high)
        variant = rng.randrange(profile.variants)
        voice = profile.voices[variant % len(profile.voices)]
        out.append(Bystander(walker, kind, swap, familiarity, goal, variant, voice))
    return out


def cue_plan_for(confidence: float, profile: Profile, trust: TrustConfig | None = None):
    """The ``CuePlan`` of a bystander whose mean confidence is ``confidence`` (rounded to CONFIDENCE_STEP).

    Slips (repairs, repetitions) come at the profile's gains times the unsureness 1 - confidence. With
    ``profile.cues == "calibrated"`` (the default) hesitations and hedges are then set so that a phrase's
    expected heard confidence, through the affect values of ``trust`` (spec section 2), is the speaker's
    confidence: hesitations first (a 75%-sure speaker hesitates before half the phrases), then hedges as well
    below A_hes (every phrase hesitated and hedged at A_hes x A_unc and below). With ``"linear"`` (the first
    version) every cue probability is its gain times the unsureness, capped at 1.
    """
    from lang2sym.realizer import CuePlan

    unsure = 1.0 - confidence
    hes, hedge, repair, repetition = (min(1.0, g * unsure) for g in profile.cue_gain)
    if profile.cues == "calibrated":
        trust = trust or TrustConfig()
        slip = repair + (1.0 - repair) * repetition  # the realizer tries a repair, then a repetition
        q = confidence / (1.0 - (1.0 - trust.a_rep) * slip)  # what hesitations and hedges must leave
        hes = min(1.0, max(0.0, (1.0 - q) / (1.0 - trust.a_hes)))
        q /= 1.0 - (1.0 - trust.a_hes) * hes
        hedge = min(1.0, max(0.0, (1.0 - q) / (1.0 - trust.a_unc)))
    return CuePlan(
        hesitation=hes, hedge=hedge, repair=repair, repetition=repetition, landmarks=profile.landmarks
    )


class Hearing:
    """What the robot hears. ``"true"``: the meant symbols and confidences. ``"symbolizer"``: the words of
    ``realize`` run through the ``Symbolizer``; each distinct utterance is realized and symbolized once per
    process (the cache is shared by every env in the process and keyed by everything that fixes the text).
    """

    def __init__(
        self,
        profile: Profile,
        mode: HearingMode = "symbolizer",
        trust: TrustConfig | None = None,
        cache: bool = True,
    ):
        if mode not in HEARING_MODES:
            raise ValueError(f"hearing must be one of {', '.join(HEARING_MODES)}, got {mode!r}")
        self.mode = mode
        self.profile = profile
        self.trust = trust or TrustConfig()
        self.cache = cache  # False: realize and symbolize every time (only to measure what the cache saves)

    def _key(self, said: Said) -> tuple:
        """Everything that fixes the words: the route, its places, the confidence level, variant and voice."""
        mean = sum(said.confidence) / len(said.confidence) if said.confidence else 1.0
        level = round(round(mean / CONFIDENCE_STEP) * CONFIDENCE_STEP, 6)
        return (said.symbols, said.places, level, said.variant, said.voice, self.profile, self.trust)

    def hear(self, said: Said, l_max: int) -> Instruction:
        """The instruction the robot takes from ``said`` (at most ``l_max`` symbols)."""
        if self.mode == "true":
            return Instruction(said.symbols[:l_max], said.confidence[:l_max])
        key = self._key(said)
        cached = _CACHE.get(key) if self.cache else None
        if cached is None:
            text = _realize(key)
            guidance = _symbolizer(self.trust)(text)
            cached = _store(key, text, guidance) if self.cache else _entry(text, guidance)
        text, symbols, tau_h, complete = cached
        return Instruction(symbols[:l_max], tau_h[:l_max], text, complete)

    def prefetch(self, batch: list[Said]) -> int:
        """Realize and symbolize the not yet heard utterances of ``batch`` in one ``Symbolizer.pipe`` call;
        returns how many were new."""
        if self.mode == "true":
            return 0
        keys = list(dict.fromkeys(k for k in map(self._key, batch) if k not in _CACHE))
        texts = [_realize(key) for key in keys]
        for key, text, guidance in zip(keys, texts, _symbolizer(self.trust).pipe(texts), strict=True):
            _store(key, text, guidance)
        return len(keys)


_Heard = tuple[str, tuple[str, ...], tuple[float, ...], bool]  # text, symbols, tau_h, complete
_CACHE: dict[tuple, _Heard] = {}
_CACHE_LIMIT = 500_000


def cache_size() -> int:
    """How many distinct utterances the cache holds (this process)."""
    return len(_CACHE)


def clear_cache() -> None:
    _CACHE.clear()


@lru_cache(maxsize=4)
def _symbolizer(trust: TrustConfig):
    from lang2sym.pipeline.api import Symbolizer

    return Symbolizer(trust)


def _realize(key: tuple) -> str:
    from lang2sym.realizer import realize

    symbols, places, level, variant, voice, profile, trust = key
    seed = zlib.crc32(repr(key[:5]).encode())  # stable across processes, unlike hash()
    where = {i: list(p) for i, p in enumerate(places) if p}
    plan = cue_plan_for(level, profile, trust)
    return realize(list(symbols), plan, seed, trust, where, voice=voice).text


def _entry(text: str, guidance) -> _Heard:
    return text, tuple(guidance.directions), tuple(guidance.confidences), guidance.complete


def _store(key: tuple, text: str, guidance) -> _Heard:
    if len(_CACHE) >= _CACHE_LIMIT:  # a bound on memory for very long runs; hits stay the common case
        _CACHE.clear()
    value = _CACHE[key] = _entry(text, guidance)
    return value
