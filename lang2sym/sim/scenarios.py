"""Where an episode happens: the floor plans of a profile, and the start/target choices on each."""

from __future__ import annotations

import random
import zlib
from functools import lru_cache
from typing import Any

from lang2sym.floorplan import HEADINGS, FloorPlan
from lang2sym.sim.profiles import Profile
from lang2sym.sim.world import World, world_for

#: Which scenarios an env draws from: the training share, the held-out share, or both.
SPLITS = ("train", "heldout", "all")
#: One (floor plan, {start, target}) pair in HELDOUT_EVERY is held out, both ways and every start heading.
HELDOUT_EVERY = 5


def split_of(plan: str, start: str, target: str) -> str:
    """ "heldout" or "train" for a (floor plan, start node, target node). A CRC-32 of the names of the plan
    and of the unordered pair, so A -> B and B -> A fall together, the split is the same in every process,
    and it does not move when other plans or pairs are added."""
    a, b = sorted((start, target))
    return "heldout" if zlib.crc32(f"{plan}|{a}|{b}".encode()) % HELDOUT_EVERY == 0 else "train"


def in_split(world: World, choices: list[tuple[int, int, int]], split: str) -> list[tuple[int, int, int]]:
    """The (start, heading, target) triples of ``choices`` that belong to ``split`` (train, heldout, all)."""
    if split not in SPLITS:
        raise ValueError(f"split must be one of {', '.join(SPLITS)}, got {split!r}")
    if split == "all":
        return choices
    names, plan = world.names, world.plan.name
    kept = [c for c in choices if split_of(plan, names[c[0]], names[c[2]]) == split]
    if not kept:
        raise ValueError(f"floor plan {plan!r}: no scenario in split {split!r}")
    return kept


def worlds_for(profile: Profile, floorplan: str | FloorPlan | None, metres_per_unit: float) -> list[World]:
    """The worlds an env draws from: ``floorplan`` (a FloorPlan or a shipped name) if given, otherwise every
    shipped floor plan whose kind is one of the profile's."""
    if isinstance(floorplan, FloorPlan):
        return [World(floorplan, metres_per_unit)]
    if floorplan is not None:
        return [world_for(floorplan, metres_per_unit)]
    names = plans_of_kinds(profile.kinds)
    if not names:
        raise ValueError(f"profile {profile.name!r}: no shipped floor plan of kind {profile.kinds}")
    return [world_for(name, metres_per_unit) for name in names]


def start_choices(
    world: World,
    profile: Profile,
    start_target: str,
    start: str | None,
    target: str | None,
    heading: str | None,
    hops: tuple[int, int],
) -> list[tuple[int, int, int]]:
    """The (start node, heading, target node) triples an episode on ``world`` draws from.

    ``start``/``target`` (and optionally ``heading``) fix one scenario; ``start_target="fixed"`` takes the
    profile's scenario for this plan; otherwise every pair of places ``hops`` corridors apart, with every
    start heading that faces a corridor. A missing heading means every heading that faces a corridor.
    """
    plan = world.plan
    if start is not None or target is not None:
        if start is None or target is None:
            raise ValueError("give both start and target (and optionally heading), or neither")
        fixed = [(start, heading, target)]
    elif start_target == "fixed":
        fixed = [(s, h, t) for p, s, h, t in profile.scenarios if p == plan.name]
        if not fixed:
            raise ValueError(f"profile {profile.name!r} has no fixed scenario on {plan.name!r}")
    else:
        pairs = sampled_pairs(world, *hops)
        if not pairs:
            raise ValueError(f"floor plan {plan.name!r}: no two places {hops[0]}..{hops[1]} corridors apart")
        return pairs
    choices = []
    for s, h, t in fixed:
        node, goal = world.index[plan.node_of(s)], world.index[plan.node_of(t)]
        for d in [h] if h else [d for d in HEADINGS if d in plan.neighbours(plan.node_of(s))]:
            if d not in HEADINGS:
                raise ValueError(f"heading {d!r} is not one of {', '.join(HEADINGS)}")
            choices.append((node, HEADINGS.index(d), goal))
    return choices


def own_scenario(
    worlds: list[World], profile: Profile, scenario: Any, rng: random.Random
) -> tuple[int, tuple[int, int, int]]:
    """The world index and (start, heading, target) of ``reset(options={"scenario": {...}})``: a dict with
    "start" and "target" (places or nodes), optional "heading" (N E S W; else a random one facing a
    corridor) and "floorplan" (required when the env has more than one)."""
    if not isinstance(scenario, dict) or "start" not in scenario or "target" not in scenario:
        raise ValueError(f'options["scenario"] must be a dict with "start" and "target", got {scenario!r}')
    plans = [w.plan.name for w in worlds]
    plan = scenario.get("floorplan", plans[0] if len(plans) == 1 else None)
    if plan not in plans:
        raise ValueError(f'options["scenario"]: "floorplan" must be one of {", ".join(plans)}, got {plan!r}')
    k = plans.index(plan)
    start, target, heading = scenario["start"], scenario["target"], scenario.get("heading")
    try:
        choices = start_choices(worlds[k], profile, "sampled", start, target, heading, (0, 0))
    except KeyError as exc:
        raise ValueError(f'options["scenario"]: {exc.args[0]}') from exc
    if not choices:
        raise ValueError(f'options["scenario"]: no corridor leaves {start!r} on {plan}')
    return k, choices[rng.randrange(len(choices))]


@lru_cache(maxsize=64)
def plans_of_kinds(kinds: tuple[str, ...]) -> tuple[str, ...]:
    """Names of the shipped floor plans of these kinds."""
    from lang2sym.datasets import floorplan_names, load_floorplan

    return tuple(name for name in floorplan_names() if load_floorplan(name).kind in kinds)


@lru_cache(maxsize=64)
def sampled_pairs(world: World, low: int, high: int) -> list[tuple[int, int, int]]:
    """Every (start, heading, target) with two places low..high corridors apart, facing a corridor."""
    nodes = sorted({world.index[n] for n in world.plan.places.values()})
    out = []
    for a in nodes:
        for b in nodes:
            if a != b and low <= world.hops[a][b] <= high:
                out.extend((a, d, b) for d in range(4) if world.next_node[a][d] >= 0)
    return out


@lru_cache(maxsize=100_000)
def n_gmin(world: World, start: int, heading: int, target: int) -> int:
    """N_Gmin: the gateways of ``FloorPlan.shortest_symbols`` (one per symbol, uncompressed)."""
    return len(world.plan.shortest_symbols(world.names[start], HEADINGS[heading], world.names[target]))


@lru_cache(maxsize=64)
def span(world: World) -> float:
    """The largest distance (m) between two nodes: the scale of D_t."""
    return max(world.distance(a, b) for a in range(len(world.names)) for b in range(len(world.names)))
