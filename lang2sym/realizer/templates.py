"""The template entries of the Lang2Sym dataset (``datasets/guidance/template.jsonl``).

For every floor plan, draw (start node, heading, target place), find the route with
``FloorPlan.shortest_symbols`` and let the realizer say it in one of the dataset's styles with a cue plan
that fits the style. About one entry in ten is misleading: the bystander confuses the target with a
neighbouring place and gives the route there (``misleading``/``leads_to``). The floor plans and splits are
read, and every entry is checked, by the dataset's own validator (:mod:`lang2sym.datasets.validation`);
the file is replaced atomically.

    lang2sym dataset generate [--n 1700] [--seed 7] [--path DATASET] [--out FILE]
"""

from __future__ import annotations

import json
import os
import random
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from lang2sym.datasets.reading import dataset_root
from lang2sym.datasets.validation import entry_problems, read_plans_and_splits
from lang2sym.floorplan import HEADINGS, FloorPlan
from lang2sym.io.atomic import atomic_write

from .gold import Realization
from .plan import CuePlan
from .render import realize

MISLEADING_RATE = 0.1
NO_DIRECTION_RATE = 0.015


@dataclass(frozen=True)
class Style:
    """A style of the dataset (its ``style`` field): how often it is used, the realizer voice, its cue plan,
    what it must show."""

    name: str
    weight: float
    voice: str
    cue_free: float  # share of this style's entries spoken without any cue
    plan: CuePlan  # the cue plan of the entries that do have cues
    landmarks: float
    needs: tuple[str, ...] = ()  # cue types one of which an entry with cues must carry


#: The styles of the template entries, one per name of :data:`lang2sym.datasets.STYLES`.
TEMPLATE_STYLES = (
    Style("terse", 0.12, "terse", 1.0, CuePlan(), 0.0),
    Style("confident", 0.12, "confident", 1.0, CuePlan(), 0.3),
    Style(
        "chatty",
        0.14,
        "chatty",
        0.7,
        CuePlan(hesitation=0.25, repetition=0.1),
        0.7,
        ("hesitation", "repetition"),
    ),
    Style(
        "spoken",
        0.18,
        "plain",
        0.0,
        CuePlan(hesitation=0.35, repair=0.15, repetition=0.12, hedge=0.08),
        0.25,
        ("hesitation", "repair", "repetition"),
    ),
    Style("hedged", 0.14, "plain", 0.0, CuePlan(hedge=0.45, hesitation=0.1), 0.3, ("uncertainty",)),
    Style("lost", 0.08, "lost", 0.0, CuePlan(hedge=0.6, hesitation=0.3, repair=0.1), 0.2, ("uncertainty",)),
    Style(
        "non_native",
        0.12,
        "non_native",
        0.5,
        CuePlan(hesitation=0.2, repair=0.1, hedge=0.15),
        0.2,
        ("hesitation", "repair", "uncertainty"),
    ),
    Style(
        "asr",
        0.10,
        "asr",
        0.3,
        CuePlan(hesitation=0.25, repetition=0.15, hedge=0.15, repair=0.1),
        0.2,
        ("hesitation", "repetition", "uncertainty", "repair"),
    ),
)


class GenerationError(RuntimeError):
    """An entry that could not be generated or does not check out."""


def read_inputs(path: str | os.PathLike | None = None) -> tuple[list[FloorPlan], dict[str, str]]:
    """The floor plans (in name order) and the split of each, from the dataset directory ``path`` (default:
    the shipped data). A DatasetError if it is none, a GenerationError lists the validator's problems."""
    plans, split_of, problems = read_plans_and_splits(dataset_root(path))
    if problems:
        listed = "\n".join(f"  {problem}" for problem in problems)
        raise GenerationError(f"the floor plans or splits.json have {len(problems)} problem(s):\n{listed}")
    if not plans:
        raise GenerationError("the dataset has no floor plans (floorplans/*.json)")
    return [plans[name] for name in sorted(plans)], split_of


def neighbouring_places(plan: FloorPlan, target: str) -> list[str]:
    """Places at other nodes closest to ``target``'s node: the places a bystander could confuse it with."""
    target_node = plan.places[target]
    dist = plan.hop_distances(target_node)
    others = [
        (dist[node], place) for place, node in plan.places.items() if node != target_node and node in dist
    ]
    if not others:
        return []
    nearest = min(d for d, _ in others)
    return sorted(p for d, p in others if d <= nearest + 1)


def route_places(plan: FloorPlan, symbols: list[str], start: str, heading: str, destination: str) -> dict:
    """The realizer's ``places``: symbol index -> places at the node that symbol reaches.

    The last symbol's node is named after ``destination`` (the place the speaker believes is there).
    """
    by_node: dict[str, list[str]] = {}
    for place, node in sorted(plan.places.items()):
        by_node.setdefault(node, []).append(place)
    out: dict[int, list[str]] = {}
    for i in range(len(symbols)):
        node = plan.execute(symbols[: i + 1], start, heading).end
        if i == len(symbols) - 1:
            out[i] = [destination]
        elif node in by_node:
            out[i] = [p for p in by_node[node] if p != destination]
    if not symbols:
        out[-1] = [destination]
    return out


def pick_start(plan: FloorPlan, rng: random.Random) -> tuple[str, str]:
    """A start node and heading; mostly facing along a corridor, as a robot in a hall would."""
    start = rng.choice(sorted(plan.nodes))
    branches = sorted(plan.neighbours(start))
    heading = rng.choice(branches) if branches and rng.random() < 0.85 else rng.choice(HEADINGS)
    return start, heading


def make_entry(plan: FloorPlan, split: str, number: int, rng: random.Random, seen: set[str]) -> dict:
    """One checked entry for ``plan``; retries draws until the route, voice and text fit."""
    places = sorted(plan.places)
    if not places:
        raise GenerationError(f"floor plan {plan.name!r} has no places to guide to")
    for _attempt in range(200):
        target = rng.choice(places)
        no_direction = rng.random() < NO_DIRECTION_RATE
        if no_direction:
            start, heading = plan.places[target], rng.choice(HEADINGS)
        else:
            start, heading = pick_start(plan, rng)
            if start == plan.places[target]:
                continue
        misleading = not no_direction and rng.random() < MISLEADING_RATE
        leads_to = None
        goal = target
        if misleading:
            options = [p for p in neighbouring_places(plan, target) if plan.places[p] != start]
            if not options:
                continue
            leads_to = goal = rng.choice(options)
        try:
            symbols = plan.shortest_symbols(start, heading, goal, compress=rng.random() < 0.5)
        except ValueError:
            continue
        if misleading and plan.places[target] in plan.execute(symbols, start, heading).nodes:
            continue  # a wrong route that passes the target on the way is not a confusion of neighbours
        if len(symbols) > 8:
            continue
        style = rng.choices(TEMPLATE_STYLES, weights=[s.weight for s in TEMPLATE_STYLES])[0]
        realization = _realize_in_style(style, symbols, plan, start, heading, target, rng)
        if realization is None or realization.text in seen:
            continue
        seen.add(realization.text)
        entry = {
            "id": f"{plan.name}-t{number:04d}",
            "floorplan": plan.name,
            "start": start,
            "heading": heading,
            "target": target,
            "text": realization.text,
            "symbols": realization.symbols,
            "confidence": realization.confidence,
            "tau_h": realization.tau_h,
            "cues": realization.cues,
            "landmarks": realization.landmarks,
            "phenomena": realization.phenomena,
            "style": style.name,
            "origin": "template",
            "split": split,
            "misleading": misleading,
            "leads_to": leads_to,
        }
        check_entry(entry, plan, split)
        return entry
    raise GenerationError(
        f"floor plan {plan.name!r}: no usable route/text after 200 draws for entry {number}"
    )


def _realize_in_style(
    style: Style,
    symbols: list[str],
    plan: FloorPlan,
    start: str,
    heading: str,
    target: str,
    rng: random.Random,
) -> Realization | None:
    places = route_places(plan, symbols, start, heading, target)
    with_cues = rng.random() >= style.cue_free
    plan_ = style.plan if with_cues else CuePlan()
    plan_ = CuePlan(plan_.hesitation, plan_.hedge, plan_.repair, plan_.repetition, style.landmarks)
    for _ in range(30):
        r = realize(symbols, plan_, rng.randrange(2**32), places=places, voice=style.voice)
        kinds = {c["type"] for c in r.cues if c["symbols"]}
        if not with_cues and r.cues and symbols:
            continue
        if with_cues and symbols and style.needs and not kinds & set(style.needs):
            continue  # a "hedged" entry must hedge, a "spoken" one must hesitate or repair
        return r
    return None


def check_entry(entry: dict, plan: FloorPlan, split: str) -> None:
    """Raise GenerationError if the dataset validator finds anything wrong with the entry."""
    problems = entry_problems(entry, {plan.name: plan}, {plan.name: split})
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise GenerationError(f"{entry['id']}: {problems[0]}{more}")


def generate(plans: list[FloorPlan], splits: Mapping[str, str], n: int, seed: int) -> list[dict]:
    """``n`` entries spread evenly over ``plans`` (deterministic for a seed); ``splits``: plan -> split."""
    if n < 1:
        raise ValueError(f"the number of entries must be at least 1, got {n}")
    missing = [p.name for p in plans if p.name not in splits]
    if missing:
        raise GenerationError(f"floor plan(s) {missing} are in no split of splits.json")
    entries, seen = [], set()
    for k, plan in enumerate(plans):
        count = n // len(plans) + (1 if k < n % len(plans) else 0)
        plan_rng = random.Random(f"{seed}-{plan.name}")  # one plan's entries do not depend on the others
        for number in range(1, count + 1):
            entries.append(make_entry(plan, splits[plan.name], number, plan_rng, seen))
    return entries


def write_entries(entries: list[dict], out: str | os.PathLike) -> None:
    """Write the entries as JSON Lines, replacing ``out`` atomically (its directory is made if needed)."""
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(out) as fh:
        fh.writelines(json.dumps(entry, ensure_ascii=False) + "\n" for entry in entries)
