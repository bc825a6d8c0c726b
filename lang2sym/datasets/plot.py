"""Drawing the dataset with matplotlib: a floor plan, and an entry's start, target and gold route on it.

matplotlib is imported by the functions, so importing this module costs nothing.
"""

from __future__ import annotations

import textwrap
from typing import TYPE_CHECKING

from lang2sym.floorplan import STEP, ExecutionError, FloorPlan, turn

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

_TRIANGLE = {"N": "^", "E": ">", "S": "v", "W": "<"}


def draw(plan: FloorPlan, entry: dict | None = None) -> Figure:
    """A figure of ``plan`` alone, or with a dataset entry on it (start and heading, target, gold route, and
    for a misleading entry the place it leads to and a correct route); the entry's text is the title."""
    from matplotlib.figure import Figure

    xs, ys = zip(*plan.nodes.values(), strict=True)
    span_x, span_y = max(xs) - min(xs) + 2, max(ys) - min(ys) + 2
    scale = 11 / max(span_x, span_y)
    figure = Figure(figsize=(max(6.0, span_x * scale), max(4.5, span_y * scale + 1.2)))
    ax = figure.add_subplot()
    _draw_plan(ax, plan)
    if entry is None:
        title = f"{plan.name} ({plan.kind})" if plan.kind else plan.name
        figure.suptitle(title + "\n" + textwrap.fill(plan.description, 100), fontsize=10)
    else:
        _draw_entry(ax, figure, plan, entry)
    ax.set_aspect("equal")
    ax.margins(0.06)
    ax.axis("off")
    return figure


def _draw_plan(ax: Axes, plan: FloorPlan) -> None:
    for a, b in plan.edges:
        (ax_, ay), (bx, by) = plan.nodes[a], plan.nodes[b]
        ax.plot([ax_, bx], [ay, by], color="#d4d4d4", lw=7, solid_capstyle="round", zorder=1)
    xs, ys = zip(*plan.nodes.values(), strict=True)
    ax.scatter(xs, ys, s=18, color="#707070", zorder=2)
    for node, (x, y) in plan.nodes.items():
        ax.annotate(
            node,
            (x, y),
            xytext=(-4, -9),
            textcoords="offset points",
            fontsize=6,
            color="#8a8a8a",
            ha="right",
            zorder=2,
        )
    at_node: dict[str, list[str]] = {}
    for place, node in plan.places.items():
        at_node.setdefault(node, []).append(place)
    for node, places in at_node.items():
        ax.annotate(
            "\n".join(places),
            plan.nodes[node],
            xytext=(5, 5),
            textcoords="offset points",
            fontsize=7,
            color="#1f3b73",
            zorder=5,
            bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "#9fb3d9", "alpha": 0.85},
        )


def _draw_route(
    ax: Axes,
    plan: FloorPlan,
    symbols: list[str],
    start: str,
    heading: str,
    color: str,
    label: str,
    style: str = "-",
    offset: float = 0.1,
    numbered: bool = True,
) -> str | None:
    """Draw the route of ``symbols`` as far as it executes; ``numbered`` writes each symbol at its node.

    Returns the error message when a symbol has no branch, else None.
    """
    error = None
    try:
        plan.execute(symbols, start, heading)
    except ExecutionError as exc:
        error, symbols = str(exc), symbols[: exc.index]
    node, facing = start, heading
    for index, symbol in enumerate(symbols):
        x0, y0 = plan.nodes[node]
        if numbered:
            ax.annotate(
                f"{index + 1}:{symbol}",
                (x0, y0),
                xytext=(6, -12),
                textcoords="offset points",
                fontsize=7,
                color=color,
                fontweight="bold",
                zorder=6,
            )
        route = plan.execute([symbol], node, facing)
        for a, b, move in zip(route.nodes, route.nodes[1:], route.moves, strict=False):
            # Offset each move to its right-hand side so that going back along a corridor stays visible.
            dx, dy = (offset * v for v in STEP[turn(move, "R")])
            (xa, ya), (xb, yb) = plan.nodes[a], plan.nodes[b]
            ax.annotate(
                "",
                xy=(xb + dx, yb + dy),
                xytext=(xa + dx, ya + dy),
                zorder=4,
                arrowprops={
                    "arrowstyle": "-|>",
                    "color": color,
                    "lw": 2,
                    "linestyle": style,
                    "shrinkA": 0,
                    "shrinkB": 3,
                },
            )
        node, facing = route.end, route.heading
    ax.plot([], [], color=color, lw=2, linestyle=style, label=label)
    return error


def _draw_entry(ax: Axes, figure: Figure, plan: FloorPlan, entry: dict) -> None:
    symbols, start, heading = list(entry.get("symbols", [])), entry.get("start"), entry.get("heading")
    target, leads_to = entry.get("target"), entry.get("leads_to")
    misleading = bool(entry.get("misleading"))
    # Arrow sizes follow the shortest corridor so that they never reach past the next node.
    unit = min(
        (
            abs(plan.nodes[a][0] - plan.nodes[b][0]) + abs(plan.nodes[a][1] - plan.nodes[b][1])
            for a, b in plan.edges
        ),
        default=1,
    )
    notes = []
    if start in plan.nodes and heading in STEP:
        x, y = plan.nodes[start]
        dx, dy = STEP[heading]
        ax.annotate(
            "",
            xy=(x + 0.6 * unit * dx, y + 0.6 * unit * dy),
            xytext=(x, y),
            zorder=9,
            arrowprops={"arrowstyle": "-|>", "color": "#0b4d1c", "lw": 3.5, "mutation_scale": 20},
        )
        ax.scatter(
            [x],
            [y],
            s=230,
            marker=_TRIANGLE[heading],
            color="#1a9641",
            edgecolor="#0b4d1c",
            zorder=9,
            label=f"start {start}, facing {heading}",
        )
        if symbols:
            color = "#d7191c" if misleading else "#2b83ba"
            error = _draw_route(ax, plan, symbols, start, heading, color, "gold route", offset=0.1 * unit)
            if error:
                notes.append(f"gold symbols do not execute: {error}")
        if misleading and target in plan.places:
            try:
                correct = plan.shortest_symbols(start, heading, target)
                _draw_route(
                    ax,
                    plan,
                    correct,
                    start,
                    heading,
                    "#1a9641",
                    "a correct route",
                    style="--",
                    offset=-0.1 * unit,
                    numbered=False,
                )
            except ValueError as exc:
                notes.append(str(exc))
    else:
        notes.append(f"start {start!r} / heading {heading!r} not on the plan")
    if target in plan.places:
        tx, ty = plan.nodes[plan.places[target]]
        ax.scatter(
            [tx],
            [ty],
            s=320,
            marker="*",
            color="#fdae61",
            edgecolor="#7f4a00",
            zorder=8,
            label=f"target {target}",
        )
    if misleading and leads_to in plan.places:
        lx, ly = plan.nodes[plan.places[leads_to]]
        ax.scatter(
            [lx], [ly], s=160, marker="X", color="#d7191c", zorder=8, label=f"really leads to {leads_to}"
        )
    flags = [entry.get("split", "?"), entry.get("origin", "?"), entry.get("style", "?")]
    flags += ["misleading"] if misleading else []
    confidence = " ".join(f"{c:g}" for c in entry.get("confidence", []))
    lines = [
        f"{entry.get('id')}  ({plan.name}; {', '.join(map(str, flags))})",
        textwrap.fill(f"\u201c{entry.get('text', '')}\u201d", 100),
        f"gold: {' '.join(symbols) or '(no symbols)'}   confidence: {confidence or '-'}   "
        f"tau_h: {entry.get('tau_h')}",
        *notes,
    ]
    figure.suptitle("\n".join(lines), fontsize=9)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7, frameon=False)
