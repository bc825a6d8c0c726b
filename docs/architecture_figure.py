"""Draw docs/architecture.png: lang2sym's three data flows (text, audio, simulation) and its layers.

    .venv/bin/python docs/architecture_figure.py            # rewrite docs/architecture.png

Every box and band names the modules it stands for; tests/package/test_architecture.py checks that each one
exists, that every package and root module of lang2sym is named (or listed in INTERNAL) and that no module
imports from a higher layer, so the picture fails CI when the layout drifts from it.
"""

from __future__ import annotations

import sys
from pathlib import Path

#: (row, column, title, modules) of each box; a module is a dotted path below ``lang2sym``.
BOXES: dict[str, tuple[float, float, str, tuple[str, ...]]] = {
    # the text path: the spaCy pipeline
    "text": (0, 0, "text", ()),
    "doc": (
        0,
        1,
        "Doc (tokens + features)",
        ("pipeline.tokenizer", "pipeline.features", "pipeline.extensions"),
    ),
    "cues": (0, 2, "cues\n(disfluency detectors)", ("disfluency", "pipeline.components")),
    "symbols": (
        0,
        3,
        "symbols\n(direction parser)",
        ("symbolizer.scan", "symbolizer.passes", "symbolizer.parser"),
    ),
    "guidance": (0, 4, "Guidance\n(confidence, tau_h)", ("symbolizer.assemble", "trust", "guidance")),
    # the audio path
    "wav": (1, 0, "WAV / FLAC", ("audio.reading",)),
    "heard": (
        1,
        1,
        "transcript + word times\n+ silent pauses",
        ("audio.recognize", "audio.align", "audio.pauses"),
    ),
    "audio_g": (1, 4, "Guidance + audio facts", ("audio.assemble", "audio.analyze")),
    # the simulation path
    "bystander": (2, 0, "bystander\n(mental map, sureness)", ("sim.profiles", "sim.bystanders")),
    "realized": (2, 1, "realizer text\n(what the robot hears)", ("realizer",)),
    "env": (2, 3, "TrustNav-v0 env\n(observation, reward)", ("sim.env", "sim.world", "sim.rewards")),
    "ppo": (2, 4, "PPO policy (tau_r)", ("sim.train", "sim.evaluate", "sim.policies")),
    # the dataset
    "data": (3, 0, "datasets/ (data files)\nlang2sym.data", ()),
    "loader": (3, 1, "load, validate,\nstats, plot", ("datasets",)),
    "eval": (3, 2, "scores: gold labels,\npublic corpora", ("evaluation",)),
}
#: (from, to, label, vertical offset of both ends) arrows.
ARROWS = (
    ("text", "doc", "", 0.0),
    ("doc", "cues", "", 0.0),
    ("cues", "symbols", "fluent\nwords", 0.0),
    ("symbols", "guidance", "", 0.0),
    ("wav", "heard", "", 0.0),
    ("heard", "doc", "transcript with\npause marks", 0.0),
    ("guidance", "audio_g", "", 0.0),
    ("bystander", "realized", "symbols +\ncue plan", 0.0),
    ("realized", "text", "", 0.0),
    ("guidance", "env", "S[t], tau_h", 0.0),
    ("env", "ppo", "observation,\nreward", 0.22),
    ("ppo", "env", "ask, move,\ntau_r", -0.22),
    ("data", "loader", "", 0.0),
    ("loader", "eval", "gold", 0.0),
    ("eval", "symbols", "regression", 0.0),
    ("realized", "data", "template\nentries", 0.0),
)
#: The layers of the package, highest first, drawn as bands below the flows: a module imports only from
#: its own layer or lower ones (tests/package/test_architecture.py checks every import). A module path names
#: itself and everything below it.
LAYERS = (
    ("command line", ("cli",)),
    ("around the pipeline", ("frame", "audio", "sim", "realizer", "datasets", "evaluation")),
    ("the pipeline (spaCy)", ("pipeline.api", "pipeline.components")),
    ("the stages", ("disfluency", "symbolizer")),
    (
        "the Doc",
        (
            "pipeline.tokenizer",
            "pipeline.features",
            "pipeline.extensions",
            "pipeline._spacy",
            "pipeline._doc_arrays",
        ),
    ),
    ("rules as data", ("rules.ruleset", "rules.compiled", "rules.categories", "rules.lexicon")),
    (
        "results and chores",
        ("guidance", "trust", "floorplan", "html_view", "io.atomic", "io.jsonl", "io.textfile"),
    ),
)
#: Root modules of the engine's machinery, in no box: below every layer.
INTERNAL = ("_engine", "frozen")
ROW_NAMES = ("text", "audio", "simulation", "dataset")
COLOURS = ("#dbe9f6", "#fde2c8", "#d9f0d3", "#eadcf0")


def draw(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch

    from lang2sym.io.atomic import save_figure

    width, height, dx, dy = 2.3, 0.95, 3.0, 1.55
    fig, ax = plt.subplots(figsize=(16, 8 + 0.75 * len(LAYERS)))
    ax.set_xlim(-1.3, 4 * dx + width / 2 + 0.3)
    ax.set_ylim(-(len(ROW_NAMES) - 1) * dy - 1.2 - 0.75 * len(LAYERS), 0.9)
    ax.axis("off")

    def centre(key: str) -> tuple[float, float]:
        row, col, *_ = BOXES[key]
        return col * dx, -row * dy

    for row, name in enumerate(ROW_NAMES):
        ax.text(
            -1.25, -row * dy, name, rotation=90, va="center", fontsize=12, fontweight="bold", color="#555"
        )
    for key, (row, _col, title, modules) in BOXES.items():
        x, y = centre(key)
        box = FancyBboxPatch(
            (x - width / 2, y - height / 2), width, height, boxstyle="round,pad=0.04",
            facecolor=COLOURS[int(row)], edgecolor="#444",
        )  # fmt: skip
        ax.add_patch(box)
        ax.text(
            x, y + (0.14 if modules else 0), title, ha="center", va="center", fontsize=10, fontweight="bold"
        )
        if modules:
            ax.text(
                x, y - 0.3, ", ".join(modules), ha="center", va="center", fontsize=7, color="#333", wrap=True
            )

    def edge(key: str, towards: tuple[float, float], lift: float) -> tuple[float, float]:
        """Where the line from the box's centre (raised by ``lift``) to ``towards`` leaves the box."""
        x, y = centre(key)
        y += lift
        vx, vy = towards[0] - x, towards[1] - y
        scale = min(
            (width / 2 + 0.05) / abs(vx) if vx else float("inf"),
            (height / 2 + 0.05 - abs(lift)) / abs(vy) if vy else float("inf"),
        )
        return x + vx * scale, y + vy * scale

    for a, b, label, lift in ARROWS:
        (xa, ya), (xb, yb) = centre(a), centre(b)
        start = edge(a, (xb, yb + lift), lift)
        end = edge(b, (xa, ya + lift), lift)
        ax.annotate("", xy=end, xytext=start, arrowprops={"arrowstyle": "-|>", "color": "#333", "lw": 1.2})
        if label:
            mx, my = (start[0] + end[0]) / 2, (start[1] + end[1]) / 2
            upright = abs(end[1] - start[1]) > abs(end[0] - start[0])
            # beside a steep arrow, on the side away from the boxes it runs past
            left = upright and (end[0] - start[0]) * (end[1] - start[1]) > 0
            ax.text(
                mx + (0 if not upright else -0.12 if left else 0.12),
                my + (0 if upright else 0.22 if lift >= 0 else -0.22), label,
                ha="center" if not upright else "right" if left else "left", va="center",
                fontsize=8, style="italic", color="#224",
                bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5},
            )  # fmt: skip
    base = -(len(ROW_NAMES) - 1) * dy - 0.95
    for i, (title, modules) in enumerate(LAYERS):
        y = base - 0.75 * i
        ax.add_patch(
            FancyBboxPatch(
                (-0.9, y - 0.28), 4 * dx + width / 2 + 0.95, 0.56, boxstyle="round,pad=0.02",
                facecolor="#f2f2f2", edgecolor="#999",
            )
        )  # fmt: skip
        ax.text(-0.75, y, title, va="center", fontsize=10, fontweight="bold")
        ax.text(2.0, y, "   ".join(modules), va="center", fontsize=9, family="monospace")
    ax.text(
        -0.9, base - 0.75 * len(LAYERS) + 0.3,
        "layers, highest first: a module imports from its own layer or lower ones only; below them all: "
        + ", ".join(INTERNAL), fontsize=8, style="italic", color="#444",
    )  # fmt: skip
    ax.set_title(
        "lang2sym: three ways in (text, audio, simulation), one symbolizer, the dataset beside it",
        fontsize=13,
    )
    save_figure(fig, out, dpi=110, bbox_inches="tight")
    plt.close(fig)


def modules() -> list[str]:
    """Every module path the picture names."""
    named = [m for *_, mods in BOXES.values() for m in mods]
    return named + [m for _, mods in LAYERS for m in mods]


if __name__ == "__main__":
    draw(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("architecture.png"))
