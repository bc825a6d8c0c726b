"""Pictures of a TrustNav episode: a line of text (``render_mode="ansi"``) or an RGB image
(``"rgb_array"``) of the floor plan, the robot, the bystanders and what was said; ``write_gif`` for a replay.

The image is drawn with Pillow (the ``sim`` extra), small and flat, so a GIF of a whole episode stays a few
tens of kilobytes: corridors in grey, named places as small squares, the target in red, the robot as a blue
disc with a tick for its heading, bystanders as dots (green: not asked yet, grey: asked), and below the map
the event, the remaining guidance with its tau_h, and the words last heard.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from lang2sym.floorplan import HEADINGS

if TYPE_CHECKING:
    from lang2sym.sim.env import TrustNavEnv

WIDTH, MAP_HEIGHT, PANEL_HEIGHT, MARGIN = 480, 300, 86, 16
#: Unit steps (x, y) of the map directions N, E, S, W in image coordinates (y grows downwards).
_STEP = ((0, -1), (1, 0), (0, 1), (-1, 0))


def describe(env: TrustNavEnv) -> str:
    """One line: time, where, target, remaining guidance with tau_h, counters, nearest bystander."""
    w = env.world
    where = w.names[env.node] if env.node >= 0 else f"corridor to {w.names[env.ahead]}"
    guidance = (
        " ".join(f"{s}({t:.2f})" for s, t in zip(env.symbols[env.ptr :], env.tau[env.ptr :], strict=True))
        or "none"
    )
    return (
        f"t={env.t:.1f}s {where} facing {HEADINGS[env.heading]}, target {w.names[env.target]} | "
        f"guidance {guidance} | N_G {env.n_g}/{env.n_gmin} N_I {env.n_i} events {env.events}"
        f"/{env.max_events} | nearest bystander {env.d_h:.1f} m"
    )


def draw(env: TrustNavEnv) -> np.ndarray:
    """The current state as a (MAP_HEIGHT + PANEL_HEIGHT, WIDTH, 3) uint8 image."""
    from PIL import Image, ImageDraw

    image = Image.new("RGB", (WIDTH, MAP_HEIGHT + PANEL_HEIGHT), "white")
    pen = ImageDraw.Draw(image)
    world = env.world
    xs, ys = [p[0] for p in world.pos], [p[1] for p in world.pos]
    scale = min(
        (WIDTH - 2 * MARGIN) / max(1.0, max(xs) - min(xs)),
        (MAP_HEIGHT - 2 * MARGIN) / max(1.0, max(ys) - min(ys)),
    )

    def at(x: float, y: float) -> tuple[float, float]:
        # floor plans have y pointing north (up); the image's y points down
        return MARGIN + (x - min(xs)) * scale, MAP_HEIGHT - MARGIN - (y - min(ys)) * scale

    for a, b in world.corridors:
        pen.line([at(*world.pos[a]), at(*world.pos[b])], fill=(190, 190, 190), width=5)
    for node in world.places_at:
        cx, cy = at(*world.pos[node])
        colour = (220, 30, 30) if node == env.target else (120, 120, 120)
        size = 6 if node == env.target else 3
        pen.rectangle([cx - size, cy - size, cx + size, cy + size], fill=colour)
    for i, walker in enumerate(env.walkers):
        bx, by = at(*walker.position(env.t))
        colour = (160, 160, 160) if i in env.asked else (30, 150, 60)
        pen.ellipse([bx - 3, by - 3, bx + 3, by + 3], fill=colour)
    rx, ry = at(env.x, env.y)
    pen.ellipse([rx - 6, ry - 6, rx + 6, ry + 6], fill=(40, 80, 220))
    dx, dy = _STEP[env.heading]
    pen.line([(rx, ry), (rx + 11 * dx, ry + 11 * dy)], fill=(40, 80, 220), width=3)
    pen.line([(0, MAP_HEIGHT), (WIDTH, MAP_HEIGHT)], fill=(200, 200, 200))
    guidance = " ".join(
        f"{s}({t:.2f})" for s, t in zip(env.symbols[env.ptr :], env.tau[env.ptr :], strict=True)
    )
    target = world.places_at.get(env.target, [world.names[env.target]])[0]
    move, tau_r, decision = env.last_action
    did = f"{move} at tau_r {tau_r:.1f}" if move else "-"
    if decision is not None:
        did += (" (followed S[t], " if decision["followed"] else " (refused S[t], ") + (
            "which was right)" if decision["right"] else "which was wrong)"
        )
    lines = [
        f"event {env.events}/{env.max_events}: {env.last_event}   target {target}   N_G {env.n_g} "
        f"(min {env.n_gmin})   asked {env.n_i}",
        f"did: {did}",
        f"guidance: {guidance or 'none'}",
        *textwrap.wrap(f'heard: "{env.last_text}"' if env.last_text else "heard: nothing yet", 78)[:2],
    ]
    for k, line in enumerate(lines):
        pen.text((6, MAP_HEIGHT + 4 + 16 * k), line, fill=(0, 0, 0))
    return np.asarray(image, dtype=np.uint8)


def write_gif(frames: list[np.ndarray], out: str | Path, fps: int = 2) -> None:
    """Write ``frames`` as a looping GIF (atomically, through ``lang2sym.io.atomic_write``)."""
    import io

    from PIL import Image

    from lang2sym.sim.runs import write_bytes

    if not frames:
        raise ValueError("no frames to write")
    images = [Image.fromarray(f).convert("P", palette=Image.Palette.ADAPTIVE, colors=32) for f in frames]
    buffer = io.BytesIO()
    images[0].save(
        buffer, format="GIF", save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0
    )
    write_bytes(out, buffer.getvalue())
