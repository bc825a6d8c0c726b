"""Where an episode happens: the floor plans of a profile, and the start/target choices on each."""

from __future__ import annotations

from functools import lru_cache

from lang2sym.floorplan import HEADINGS, FloorPlan
from lang2sym.sim.profiles import Profile
from lang2sym.sim.world import World, world_for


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
