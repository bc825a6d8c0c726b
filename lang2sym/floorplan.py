"""Floor plans: gateways on a grid, corridors between them, and the spec's execution model.

A floor plan is a graph. Nodes are gateways (intersections, corners, corridor ends) with integer (x, y)
positions, y growing to the north. Edges are corridors along the grid axes, so every node has at most one
neighbour per map direction (N, E, S, W). Named places (rooms, lifts, the kitchen...) sit at nodes.

The robot stands *at* a node facing a heading. Each symbol is the decision taken at the current node, after
which the robot moves along that branch to the next node (spec section 1, "Execution model"):
``U`` straight on, ``L``/``R`` turn, ``D`` back the way it came, ``U*`` straight on while a straight
branch exists.
"""

from __future__ import annotations

import json
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from importlib.resources.abc import Traversable
from pathlib import Path

HEADINGS = ("N", "E", "S", "W")
SYMBOLS = ("U", "L", "R", "D", "U*")
#: The grid step (dx, dy) of one move in each map direction (y grows to the north).
STEP = {"N": (0, 1), "E": (1, 0), "S": (0, -1), "W": (-1, 0)}
# How many quarter turns clockwise each egocentric symbol makes.
_QUARTER_TURNS = {"U": 0, "U*": 0, "R": 1, "D": 2, "L": 3}


class FloorPlanError(ValueError):
    """A floor plan file that does not describe a valid grid graph."""


class ExecutionError(ValueError):
    """A symbol that has no branch to take at the node the robot stands on."""

    def __init__(self, message: str, index: int, node: str, heading: str):
        super().__init__(message)
        self.index = index
        self.node = node
        self.heading = heading


def turn(heading: str, symbol: str) -> str:
    """The map heading after applying an egocentric ``symbol`` to ``heading``."""
    if heading not in STEP:
        raise ValueError(f"heading {heading!r} is not one of {', '.join(HEADINGS)}")
    if symbol not in _QUARTER_TURNS:
        raise ValueError(f"symbol {symbol!r} is not one of {', '.join(SYMBOLS)}")
    return HEADINGS[(HEADINGS.index(heading) + _QUARTER_TURNS[symbol]) % 4]


def relative_symbol(heading: str, direction: str) -> str:
    """The egocentric symbol (U, R, D, L) that turns a robot facing ``heading`` towards map ``direction``."""
    for heading_arg, name in ((heading, "heading"), (direction, "direction")):
        if heading_arg not in STEP:
            raise ValueError(f"{name} {heading_arg!r} is not one of {', '.join(HEADINGS)}")
    quarter = (HEADINGS.index(direction) - HEADINGS.index(heading)) % 4
    return ("U", "R", "D", "L")[quarter]


def map_to_symbols(directions: Iterable[str], heading: str) -> list[str]:
    """Convert a sequence of map directions taken at successive nodes into egocentric symbols."""
    symbols = []
    for direction in directions:
        symbols.append(relative_symbol(heading, direction))
        heading = direction
    return symbols


@dataclass(frozen=True)
class Route:
    """The result of executing symbols: the nodes visited (start first), each move's heading, the end."""

    nodes: tuple[str, ...]
    moves: tuple[str, ...]
    heading: str

    @property
    def end(self) -> str:
        return self.nodes[-1]


@dataclass
class FloorPlan:
    """A grid graph of gateways and corridors with named places; see the module docstring."""

    name: str
    nodes: dict[str, tuple[int, int]]
    edges: list[tuple[str, str]]
    places: dict[str, str] = field(default_factory=dict)
    kind: str = ""
    description: str = ""

    def __post_init__(self) -> None:
        self._neighbours: dict[str, dict[str, str]] = {node: {} for node in self.nodes}
        for a, b in self.edges:
            for end in (a, b):
                if end not in self.nodes:
                    raise FloorPlanError(f"floor plan {self.name!r}: edge {a}-{b} names unknown node {end!r}")
            direction = self._direction(a, b)
            if direction in self._neighbours[a]:
                raise FloorPlanError(
                    f"floor plan {self.name!r}: node {a!r} has two corridors to the {direction} "
                    f"({self._neighbours[a][direction]!r} and {b!r})"
                )
            self._neighbours[a][direction] = b
            self._neighbours[b][turn(direction, "D")] = a
        for place, node in self.places.items():
            if node not in self.nodes:
                raise FloorPlanError(f"floor plan {self.name!r}: place {place!r} is at unknown node {node!r}")

    def _direction(self, a: str, b: str) -> str:
        (ax, ay), (bx, by) = self.nodes[a], self.nodes[b]
        if (ax == bx) == (ay == by):
            raise FloorPlanError(
                f"floor plan {self.name!r}: corridor {a}-{b} is not along a grid axis "
                f"({ax},{ay})->({bx},{by})"
            )
        if ax == bx:
            return "N" if by > ay else "S"
        return "E" if bx > ax else "W"

    # -- loading -----------------------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data: dict, source: str = "<dict>") -> FloorPlan:
        """A floor plan from JSON: ``name``, ``nodes`` {id: [x, y]}, ``edges`` [[a, b]], ``places``."""
        if not isinstance(data, dict):
            raise FloorPlanError(f"{source}: a floor plan must be a JSON object, got {type(data).__name__}")
        allowed = {"name", "kind", "description", "nodes", "edges", "places"}
        unknown = set(data) - allowed
        if unknown:
            raise FloorPlanError(f"{source}: unknown key(s) {sorted(unknown)}; allowed: {sorted(allowed)}")
        for key in ("name", "nodes", "edges"):
            if key not in data:
                raise FloorPlanError(f"{source}: missing key {key!r}")
        try:
            nodes = {str(k): (int(v[0]), int(v[1])) for k, v in data["nodes"].items()}
            edges = [(str(a), str(b)) for a, b in data["edges"]]
        except (TypeError, ValueError, IndexError, AttributeError) as exc:
            raise FloorPlanError(
                f"{source}: nodes must be {{id: [x, y]}} and edges [[a, b], ...]: {exc}"
            ) from exc
        return cls(
            name=str(data["name"]),
            nodes=nodes,
            edges=edges,
            places={str(k): str(v) for k, v in data.get("places", {}).items()},
            kind=str(data.get("kind", "")),
            description=str(data.get("description", "")),
        )

    @classmethod
    def load(cls, path: str | Path | Traversable, source: str | None = None) -> FloorPlan:
        """Read a floor plan from a JSON file (a path, or a package resource); errors name ``source``
        (default: the path)."""
        path = Path(path) if isinstance(path, str) else path
        source = source or str(path)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise FloorPlanError(f"{source}: cannot read floor plan: {exc}") from exc
        return cls.from_dict(data, source=source)

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "kind": self.kind,
            "description": self.description,
            "nodes": {k: list(v) for k, v in self.nodes.items()},
            "edges": [list(e) for e in self.edges],
            "places": dict(self.places),
        }

    # -- queries -----------------------------------------------------------------------------------
    def neighbours(self, node: str) -> dict[str, str]:
        """Map direction -> neighbouring node, for ``node``."""
        return dict(self._neighbours[node])

    def node_of(self, node_or_place: str) -> str:
        """Resolve a node id or a place name to a node id."""
        if node_or_place in self.nodes:
            return node_or_place
        if node_or_place in self.places:
            return self.places[node_or_place]
        raise KeyError(f"floor plan {self.name!r} has no node or place {node_or_place!r}")

    def execute(self, symbols: Sequence[str], start: str, heading: str) -> Route:
        """Execute egocentric ``symbols`` from ``start`` facing ``heading``.

        Raises :class:`ExecutionError` naming the symbol, node and heading where a symbol has no branch.
        """
        node = self.node_of(start)
        if heading not in STEP:
            raise ValueError(f"heading {heading!r} is not one of {', '.join(HEADINGS)}")
        nodes, moves = [node], []
        for index, symbol in enumerate(symbols):
            if symbol not in _QUARTER_TURNS:
                raise ValueError(f"symbol {index} {symbol!r} is not one of {', '.join(SYMBOLS)}")
            direction = turn(heading, symbol)
            if direction not in self._neighbours[node]:
                raise ExecutionError(
                    f"symbol {index} ({symbol}) has no branch at node {node!r} facing {heading} "
                    f"(branches: {', '.join(sorted(self._neighbours[node])) or 'none'})",
                    index,
                    node,
                    heading,
                )
            while True:
                node = self._neighbours[node][direction]
                nodes.append(node)
                moves.append(direction)
                heading = direction
                if symbol != "U*" or direction not in self._neighbours[node]:
                    break
        return Route(nodes=tuple(nodes), moves=tuple(moves), heading=heading)

    def hop_distances(self, source: str) -> dict[str, int]:
        """Corridor hops from ``source`` (a node or place) to every node it can reach (breadth-first)."""
        source = self.node_of(source)
        dist = {source: 0}
        queue = deque([source])
        while queue:
            node = queue.popleft()
            for nxt in self._neighbours[node].values():
                if nxt not in dist:
                    dist[nxt] = dist[node] + 1
                    queue.append(nxt)
        return dist

    def shortest_symbols(self, start: str, heading: str, target: str, compress: bool = False) -> list[str]:
        """The fewest symbols (U/L/R/D) that take the robot from ``start``/``heading`` to ``target``.

        Ties prefer going straight. With ``compress``, a run of ``U`` that ends where the corridor ends
        becomes one ``U*``. Raises ``ValueError`` if the target cannot be reached.
        """
        start, target = self.node_of(start), self.node_of(target)
        if start == target:
            return []
        seen = {(start, heading)}
        queue: deque[tuple[str, str, list[str]]] = deque([(start, heading, [])])
        while queue:
            node, facing, path = queue.popleft()
            for symbol in ("U", "L", "R", "D"):
                direction = turn(facing, symbol)
                nxt = self._neighbours[node].get(direction)
                if nxt is None or (nxt, direction) in seen:
                    continue
                if nxt == target:
                    result = path + [symbol]
                    return self._compress(result, start, heading) if compress else result
                seen.add((nxt, direction))
                queue.append((nxt, direction, path + [symbol]))
        raise ValueError(f"floor plan {self.name!r}: {target!r} cannot be reached from {start!r}")

    def _compress(self, symbols: list[str], start: str, heading: str) -> list[str]:
        route = self.execute(symbols, start, heading)
        out: list[str] = []
        i = 0
        while i < len(symbols):
            j = i
            while j < len(symbols) and symbols[j] == "U":
                j += 1
            # symbols[i:j] are U; they end at route.nodes[j]. U* fits if the corridor ends there.
            if j - i >= 2 and route.moves[j - 1] not in self._neighbours[route.nodes[j]]:
                out.append("U*")
                i = j
            else:
                out.append(symbols[i])
                i += 1
        return out
