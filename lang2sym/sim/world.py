"""The simulated world: a floor plan in metres, fast lookup tables, and bystanders walking its corridors.

Headings and map directions are integers 0..3 for N, E, S, W (the order of ``lang2sym.floorplan.HEADINGS``).
A floor plan's grid coordinates are scaled by ``WorldConfig.metres_per_unit`` to metres. Bystanders walk at a
constant speed along corridors; at a gateway they take a random branch other than the one they came from (at a
dead end they turn back). Their trajectories are piecewise linear *legs* generated lazily from each walker's
own random stream, so where a bystander walks never depends on what the robot does.
"""

from __future__ import annotations

import math
import random
from collections import deque
from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

from lang2sym.floorplan import HEADINGS, FloorPlan

# Quarter turns clockwise of each egocentric symbol; U* turns like U.
QUARTER_TURNS = {"U": 0, "U*": 0, "R": 1, "D": 2, "L": 3}


class Segment(NamedTuple):
    """A directed corridor a -> b: its length (m) and unit direction."""

    length: float
    ux: float
    uy: float


class Leg(NamedTuple):
    """One straight piece of a walker's trajectory: from time t0 to t1, starting at (x0, y0) with velocity
    (vx, vy), along the corridor from node ``start`` to node ``end``."""

    t0: float
    t1: float
    x0: float
    y0: float
    vx: float
    vy: float
    start: int
    end: int

    def position(self, t: float) -> tuple[float, float]:
        return self.x0 + self.vx * (t - self.t0), self.y0 + self.vy * (t - self.t0)


@dataclass(frozen=True)
class WorldConfig:
    """Geometry and motion of the simulation (our choices; see docs/sim.md)."""

    metres_per_unit: float = 5.0  # one grid unit of a floor plan, in metres
    robot_speed: float = 1.0  # m/s
    bystander_speed: tuple[float, float] = (0.8, 1.2)  # m/s, drawn uniformly per bystander
    meet_radius: float = 2.0  # m: a moving robot stops (an event) when a bystander comes this close
    ask_radius: float = 5.0  # m: a bystander this close is at hand and can be asked (>= meet_radius)
    pause_s: float = 3.0  # s: an ask (answered or not) or a blocked move keeps the robot standing this long

    def __post_init__(self) -> None:
        lo, hi = self.bystander_speed
        if self.metres_per_unit <= 0 or self.robot_speed <= 0 or self.meet_radius <= 0:
            raise ValueError("WorldConfig: metres_per_unit, robot_speed and meet_radius must be > 0")
        if self.pause_s < 0:
            raise ValueError(f"WorldConfig.pause_s must be >= 0, got {self.pause_s}")
        if self.ask_radius < self.meet_radius:
            raise ValueError("WorldConfig.ask_radius must be >= meet_radius (a bystander met can be asked)")
        if not 0 < lo <= hi:
            raise ValueError(
                f"WorldConfig.bystander_speed must be 0 < low <= high, got {self.bystander_speed}"
            )


class World:
    """Lookup tables of one floor plan: node positions (m), branches, corridor lengths, hop distances."""

    def __init__(self, plan: FloorPlan, metres_per_unit: float = 5.0):
        self.plan = plan
        self.names: list[str] = list(plan.nodes)
        self.index = {name: i for i, name in enumerate(self.names)}
        n = len(self.names)
        self.pos = [(x * metres_per_unit, y * metres_per_unit) for x, y in plan.nodes.values()]
        # next_node[i][d] = neighbour of node i in map direction d, or -1
        self.next_node = [[-1, -1, -1, -1] for _ in range(n)]
        for i, name in enumerate(self.names):
            for direction, other in plan.neighbours(name).items():
                self.next_node[i][HEADINGS.index(direction)] = self.index[other]
        # branch_bits[node][heading]: 1 where turning L, R, U, D (in that order) has a corridor
        self.branch_bits = [
            [tuple(int(row[(h + QUARTER_TURNS[m]) % 4] >= 0) for m in "LRUD") for h in range(4)]
            for row in self.next_node
        ]
        # hops[a][b]: fewest corridors from a to b (-1: unreachable)
        self.hops = [[dist.get(b, -1) for b in self.names] for dist in map(plan.hop_distances, self.names)]
        self.places_at: dict[int, list[str]] = {}
        for place, node in plan.places.items():
            self.places_at.setdefault(self.index[node], []).append(place)
        # a walker arriving at b from a goes on to one of onward[a][b] (back to a only at a dead end); legs
        # are precomputed per directed corridor: leg[a][b] = Segment(length, unit x, unit y)
        self.onward = [[[] for _ in range(n)] for _ in range(n)]
        self.leg: list[dict[int, Segment]] = [{} for _ in range(n)]
        for b in range(n):
            out = [c for c in self.next_node[b] if c >= 0]
            for c in out:
                length = self.distance(b, c)
                (bx, by), (cx, cy) = self.pos[b], self.pos[c]
                self.leg[b][c] = Segment(length, (cx - bx) / length, (cy - by) / length)
            for a in out:
                self.onward[a][b] = [c for c in out if c != a] or [a]
        # corridors once each, with their lengths, for spawning bystanders uniformly along them
        self.corridors = [(self.index[a], self.index[b]) for a, b in plan.edges]
        self.corridor_lengths = [self.distance(a, b) for a, b in self.corridors]

    def distance(self, a: int, b: int) -> float:
        (ax, ay), (bx, by) = self.pos[a], self.pos[b]
        return math.hypot(ax - bx, ay - by)

    def route(self, node: int, heading: int, target: int) -> tuple[tuple[str, ...], tuple[int, ...]]:
        """The compressed shortest symbols from ``node``/``heading`` to ``target`` and the node each ends at.

        Uses ``FloorPlan.shortest_symbols(..., compress=True)`` (cached): a bystander's "go to the end of the
        hall" is ``U*``.
        """
        return _route(self, node, heading, target)

    def step(self, node: int, heading: int, symbol: str) -> tuple[int, int]:
        """(next node, new heading) after one decision ``symbol`` at ``node``; (-1, heading) if blocked."""
        direction = (heading + QUARTER_TURNS[symbol]) % 4
        nxt = self.next_node[node][direction]
        if nxt < 0:
            return -1, heading
        if symbol == "U*":
            while self.next_node[nxt][direction] >= 0:
                nxt = self.next_node[nxt][direction]
        return nxt, direction


@lru_cache(maxsize=200_000)
def _route(world: World, node: int, heading: int, target: int) -> tuple[tuple[str, ...], tuple[int, ...]]:
    names = world.names
    symbols = tuple(world.plan.shortest_symbols(names[node], HEADINGS[heading], names[target], compress=True))
    ends, here, facing = [], node, heading
    for symbol in symbols:
        here, facing = world.step(here, facing, symbol)
        ends.append(here)
    return symbols, tuple(ends)


@lru_cache(maxsize=64)
def world_for(plan_name: str, metres_per_unit: float) -> World:
    """The World of a shipped floor plan (built once per process)."""
    from lang2sym.datasets import load_floorplan

    return World(load_floorplan(plan_name), metres_per_unit)


_MASK64 = (1 << 64) - 1


class Walker:
    """A bystander's motion: a queue of :class:`Leg` records, generated lazily.

    Each walker draws its turns from its own 64-bit linear congruential stream (``state``): cheap to seed
    per episode, and independent of the robot and of the other walkers.
    """

    __slots__ = ("world", "state", "speed", "legs")

    def __init__(self, world: World, state: int, speed: float, a: int, b: int, offset: float):
        """Start ``offset`` metres along the corridor from node ``a`` towards node ``b`` at time 0."""
        self.world, self.state, self.speed = world, state & _MASK64, speed
        length, ux, uy = world.leg[a][b]
        ax, ay = world.pos[a]
        first = Leg(
            0.0, (length - offset) / speed, ax + ux * offset, ay + uy * offset, ux * speed, uy * speed, a, b
        )
        self.legs: deque[Leg] = deque([first])

    def _extend(self) -> None:
        last = self.legs[-1]
        t1, a, b = last.t1, last.start, last.end
        options = self.world.onward[a][b]
        if len(options) > 1:
            self.state = (self.state * 6364136223846793005 + 1442695040888963407) & _MASK64
            c = options[(self.state >> 33) * len(options) >> 31]
        else:
            c = options[0]
        length, ux, uy = self.world.leg[b][c]
        bx, by = self.world.pos[b]
        speed = self.speed
        self.legs.append(Leg(t1, t1 + length / speed, bx, by, ux * speed, uy * speed, b, c))

    def forget_before(self, t: float) -> None:
        """Drop legs that ended before time ``t`` (time in the simulation only runs forward)."""
        legs = self.legs
        while legs[0].t1 <= t:
            if len(legs) == 1:
                self._extend()
            legs.popleft()

    def position(self, t: float) -> tuple[float, float]:
        self.forget_before(t)
        return self.legs[0].position(t)

    def corridor(self, t: float) -> tuple[int, int]:
        """The (from, to) nodes of the corridor the walker is in at time ``t``."""
        self.forget_before(t)
        leg = self.legs[0]
        return leg.start, leg.end

    def first_meeting(
        self, x: float, y: float, vx: float, vy: float, t0: float, t1: float, r: float
    ) -> float:
        """The first time in [t0, t1) at which a robot at (x, y) at t0 moving at (vx, vy) comes within ``r``
        metres of this walker, or ``inf``."""
        self.forget_before(t0)
        r2 = r * r
        i = 0
        while True:
            if i == len(self.legs):
                self._extend()
            leg = self.legs[i]
            lt0, lt1, wx, wy, wvx, wvy = leg.t0, leg.t1, leg.x0, leg.y0, leg.vx, leg.vy
            if lt0 >= t1:
                return math.inf
            lo = lt0 if lt0 > t0 else t0
            hi = lt1 if lt1 < t1 else t1
            if lo < hi:
                dx = wx + wvx * (lo - lt0) - x - vx * (lo - t0)
                dy = wy + wvy * (lo - lt0) - y - vy * (lo - t0)
                c = dx * dx + dy * dy - r2
                if c <= 0:
                    return lo
                ux, uy = wvx - vx, wvy - vy
                b = dx * ux + dy * uy  # half the linear coefficient
                if b < 0:
                    a = ux * ux + uy * uy
                    disc = b * b - a * c
                    if disc >= 0:
                        t = (-b - math.sqrt(disc)) / a
                        if t < hi - lo:
                            return lo + t
            i += 1


def spawn_walker(world: World, rng: random.Random, config: WorldConfig) -> Walker:
    """A walker at a uniformly random point of the corridors, heading either way, with its own stream."""
    (a, b), length = _pick_corridor(world, rng)
    if rng.random() < 0.5:
        a, b = b, a
    speed = rng.uniform(*config.bystander_speed)
    return Walker(world, rng.getrandbits(64), speed, a, b, rng.random() * length)


def _pick_corridor(world: World, rng: random.Random) -> tuple[tuple[int, int], float]:
    pick = rng.random() * sum(world.corridor_lengths)
    for corridor, length in zip(world.corridors, world.corridor_lengths, strict=True):
        if pick < length:
            return corridor, length
        pick -= length
    return world.corridors[-1], world.corridor_lengths[-1]
