"""Validating the dataset: every problem in the entries, floor plans and splits, each naming where it is.

An entry is checked field by field against :mod:`.schema`, then for what its values say: cue and landmark
spans inside the text, cue symbol indices, the route (the gold symbols execute from start/heading to the
target's node), the labels (confidences are the cues' affect products, tau_h their rounded mean) and the tags
(they agree with the cues).
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass
from importlib.resources.abc import Traversable
from typing import Any

from lang2sym.floorplan import ExecutionError, FloorPlan, FloorPlanError
from lang2sym.io.jsonl import parse_object
from lang2sym.io.textfile import TextFileError, open_text
from lang2sym.trust import CONFIDENCE_TOLERANCE, CUE_TYPES, TrustConfig, expected_confidence

from .reading import entry_lines, read_floorplan, resolve
from .schema import (
    FIELD_CHECKS,
    ID_PATTERN,
    OPTIONAL_FIELDS,
    SPLITS,
    UNRESOLVED_KEYS,
    UNRESOLVED_KINDS,
    is_int,
)


@dataclass(frozen=True)
class Problem:
    """One thing wrong in the dataset: which entry (or file) and what is wrong with it."""

    location: str  # "written_a.jsonl:12", "splits.json", "floorplans/museum.json"
    message: str
    entry_id: str | None = None

    @property
    def where(self) -> str:
        """The entry id with its file and line, or the file when the id is unknown."""
        return f"{self.entry_id} ({self.location})" if self.entry_id else self.location

    def __str__(self) -> str:
        return f"{self.where}: {self.message}"


def _span_error(span: Any, text: str, name: str) -> str | None:
    if not (isinstance(span, list) and len(span) == 2 and all(is_int(v) for v in span)):
        return f"{name} must be [start, end] with integers, got {span!r}"
    if not 0 <= span[0] < span[1] <= len(text):
        return f"{name} span {span!r} is not inside the text (length {len(text)})"
    return None


def _cuts_word(span: list[int], text: str, name: str) -> str | None:
    """A span that cuts a word is a labelling slip (e.g. the "er" of "corner" found by str.find)."""
    start, end = span
    if start > 0 and text[start - 1].isalnum() and text[start].isalnum():
        return f"{name} span {span!r} starts inside the word around {text[max(0, start - 8) : start + 8]!r}"
    if end < len(text) and text[end - 1].isalnum() and text[end].isalnum():
        return f"{name} span {span!r} ends inside the word around {text[max(0, end - 8) : end + 8]!r}"
    return None


def _cue_problems(cue: Any, k: int, text: str | None, n_symbols: int | None) -> list[str]:
    """What is wrong with cue number ``k``; ``text``/``n_symbols`` are None when those fields are broken."""
    if not isinstance(cue, dict):
        return [f"cue {k} must be an object, got {cue!r}"]
    kind = cue.get("type")
    name = f"cue {k} ({kind})"
    if kind not in CUE_TYPES:
        return [f"cue {k} type {kind!r} is not one of {', '.join(CUE_TYPES)}"]
    allowed = {"type", "start", "end", "text", "symbols"}
    allowed |= {"repair"} if kind in ("repair", "repetition") else set()
    allowed |= {"interregnum"} if kind == "repair" else set()
    out = [f"{name} has unknown key {key!r}" for key in sorted(set(cue) - allowed)]
    missing = [key for key in ("start", "end", "text", "symbols") if key not in cue]
    if kind in ("repair", "repetition") and "repair" not in cue:
        missing.append("repair")
    if missing:
        return out + [f"{name} is missing {', '.join(missing)}"]
    if not (is_int(cue["start"]) and is_int(cue["end"]) and isinstance(cue["text"], str)):
        return out + [f"{name} needs integer start/end and a string text"]
    symbols = cue["symbols"]
    if not isinstance(symbols, list) or not all(is_int(i) for i in symbols):
        out.append(f"{name} symbols must be a list of symbol indices, got {symbols!r}")
    elif n_symbols is not None:
        outside = [i for i in symbols if not 0 <= i < n_symbols]
        if outside:
            out.append(f"{name} lists symbol indices {outside} but the entry has {n_symbols} symbols")
        if len(set(symbols)) != len(symbols):
            out.append(f"{name} lists a symbol index twice: {symbols}")
    if text is None:
        return out
    span = [cue["start"], cue["end"]]
    if (error := _span_error(span, text, f"{name} start/end")) is not None:
        out.append(error)
    elif (actual := text[span[0] : span[1]]) != cue["text"]:
        out.append(f"{name} text {cue['text']!r} differs from text[{span[0]}:{span[1]}] = {actual!r}")
    elif (error := _cuts_word(span, text, f"{name} start/end")) is not None:
        out.append(error)
    spans = {}
    for key in ("interregnum", "repair"):
        if key in cue:
            error = _span_error(cue[key], text, f"{name} {key}")
            if error is None:
                spans[key] = cue[key]
            else:
                out.append(error)
    # The reparandum comes first, then the editing term, then the repair.
    order = [("reparandum", span)] + [(key, spans[key]) for key in ("interregnum", "repair") if key in spans]
    for (a, span_a), (b, span_b) in zip(order, order[1:], strict=False):
        if span_a[1] > span_b[0]:
            out.append(f"{name} {b} {span_b} does not come after the {a} {span_a}")
    return out


def _unresolved_problems(span: dict, k: int, text: str) -> list[str]:
    """An unresolved span (a motion no symbol says): exactly start, end, text, kind; a known kind; inside the
    text, saying what the text says there, not cutting a word."""
    name = f"unresolved {k}"
    if set(span) != UNRESOLVED_KEYS:
        return [f"{name} must have exactly {', '.join(sorted(UNRESOLVED_KEYS))}; has {sorted(span)}"]
    if span["kind"] not in UNRESOLVED_KINDS:
        return [f"{name} kind {span['kind']!r} is not one of {', '.join(UNRESOLVED_KINDS)}"]
    where = [span["start"], span["end"]]
    if (error := _span_error(where, text, name)) is not None:
        return [error]
    if text[where[0] : where[1]] != span["text"]:
        return [f"{name} text {span['text']!r} differs from text[{where[0]}:{where[1]}]"]
    error = _cuts_word(where, text, name)
    return [] if error is None else [error]


def _route_problems(entry: dict, plan: FloorPlan, no_direction: bool) -> list[str]:
    start, heading, target, symbols = entry["start"], entry["heading"], entry["target"], entry["symbols"]
    out = []
    if start not in plan.nodes:
        out.append(f"start {start!r} is not a node of floor plan {plan.name!r}")
    if target not in plan.places:
        out.append(f"target {target!r} is not a place of floor plan {plan.name!r}")
    leads_to = entry["leads_to"]
    if entry["misleading"]:
        if leads_to is None:
            out.append("misleading entry has no leads_to")
        elif leads_to not in plan.places:
            out.append(f"leads_to {leads_to!r} is not a place of floor plan {plan.name!r}")
        elif target in plan.places and plan.places[leads_to] == plan.places[target]:
            out.append(f"leads_to {leads_to!r} is at the target's node {plan.places[target]!r}")
    elif leads_to is not None:
        out.append(f"leads_to is {leads_to!r} but the entry is not misleading (use null)")
    if no_direction:
        if symbols:
            out.append(f"tagged no_direction but has symbols {symbols}")
        return out
    if not symbols:
        return out + ["has no symbols but is not tagged no_direction"]
    if out:  # the route cannot be checked against broken start/target/leads_to
        return out
    try:
        end = plan.execute(symbols, start, heading).end
    except (ExecutionError, ValueError) as exc:
        return [f"gold symbols {' '.join(symbols)} do not execute from {start} facing {heading}: {exc}"]
    route = f"gold symbols {' '.join(symbols)} from {start} facing {heading} end at {end!r}"
    if entry["misleading"]:
        if end != plan.places[leads_to]:
            out.append(f"{route}, not at leads_to {leads_to!r} (node {plan.places[leads_to]!r})")
    elif end != plan.places[target]:
        out.append(f"{route}, not at target {target!r} (node {plan.places[target]!r})")
    return out


def _label_problems(entry: dict, ok: dict[str, bool], cues_ok: bool, config: TrustConfig | None) -> list[str]:
    """Confidence and tau_h against the symbols and the cues."""
    out = []
    symbols = entry.get("symbols") if ok["symbols"] else None
    confidence = entry.get("confidence") if ok["confidence"] else None
    if symbols is not None and confidence is not None:
        if len(confidence) != len(symbols):
            out.append(f"has {len(confidence)} confidences for {len(symbols)} symbols")
            confidence = None
        elif cues_ok:
            expected = expected_confidence(len(symbols), entry["cues"], config)
            if any(abs(a - b) > CONFIDENCE_TOLERANCE for a, b in zip(confidence, expected, strict=True)):
                out.append(f"confidence {confidence} does not follow the cues: expected {expected}")
    if symbols is not None and ok["tau_h"]:
        tau = entry["tau_h"]
        if not symbols:
            if tau is not None:
                out.append(f"tau_h is {tau} but there are no symbols (must be null)")
        elif tau is None:
            out.append("tau_h is null but there are symbols")
        elif confidence is not None:
            mean = sum(confidence) / len(confidence)
            # Either rounding convention of a 5th-decimal tie is accepted: at most 4 decimals, within 0.00005.
            if round(tau, 4) != tau or abs(tau - mean) > 0.5e-4 + 1e-12:
                out.append(f"tau_h {tau} is not the mean confidence {mean:.6g} rounded to 4 decimals")
    return out


def _consistency_problems(entry: dict) -> list[str]:
    """Phenomena tags that must agree with the cues."""
    tags, kinds = set(entry["phenomena"]), {c["type"] for c in entry["cues"]}
    out = []
    for kind in ("hesitation", "repair", "repetition"):
        if (kind in kinds) != (kind in tags):
            out.append(
                f"has a {kind} cue but no {kind!r} tag"
                if kind in kinds
                else f"tagged {kind!r} but has no {kind} cue"
            )
    hedged = bool(tags & {"uncertainty_pre", "uncertainty_post"})
    if ("uncertainty" in kinds) != hedged:
        out.append(
            "has an uncertainty cue but no uncertainty_pre/uncertainty_post tag"
            if not hedged
            else "tagged uncertainty_pre/uncertainty_post but has no uncertainty cue"
        )
    return out


def entry_problems(
    entry: dict, plans: dict[str, FloorPlan], split_of: dict[str, str], config: TrustConfig | None = None
) -> list[str]:
    """What is wrong with one entry (empty when nothing is), given the floor plans by name and the split of
    each plan (:func:`read_plans_and_splits`); ids are checked for their form, not for being unique."""
    out = [f"unknown field {key!r}" for key in entry if key not in FIELD_CHECKS]
    ok: dict[str, bool] = {}
    for name, check in FIELD_CHECKS.items():
        if name not in entry:
            ok[name] = name in OPTIONAL_FIELDS
            if not ok[name]:
                out.append(f"missing field {name!r}")
            continue
        error = check(entry[name])
        ok[name] = error is None
        if error is not None:
            out.append(f"field {name!r} {error}")
    text = entry["text"] if ok["text"] else None
    n_symbols = len(entry["symbols"]) if ok["symbols"] else None

    cues_ok = ok["cues"] and ok["text"] and ok["symbols"]
    if ok["cues"]:
        for k, cue in enumerate(entry["cues"]):
            cue_errors = _cue_problems(cue, k, text, n_symbols)
            cues_ok = cues_ok and not cue_errors
            out += cue_errors
    if ok["landmarks"] and text is not None:
        for k, mark in enumerate(entry.get("landmarks", [])):
            if set(mark) != {"text", "start", "end"}:
                out.append(f"landmark {k} must have exactly text, start, end; has {sorted(mark)}")
            elif (error := _span_error([mark["start"], mark["end"]], text, f"landmark {k}")) is not None:
                out.append(error)
            elif text[mark["start"] : mark["end"]] != mark["text"]:
                out.append(
                    f"landmark {k} text {mark['text']!r} differs from text[{mark['start']}:{mark['end']}]"
                )

    if ok["unresolved"] and text is not None:
        for k, span in enumerate(entry.get("unresolved", [])):
            out += _unresolved_problems(span, k, text)

    if ok["id"] and ok["floorplan"] and ok["origin"]:
        pattern = re.escape(entry["floorplan"]) + ID_PATTERN[entry["origin"]]
        if not re.fullmatch(pattern, entry["id"]):
            digits = "NNN" if entry["origin"] == "written" else "NNNN"
            letter = entry["origin"][0]
            out.append(
                f"id {entry['id']!r} is not <floorplan>-{letter}{digits} for a {entry['origin']} entry"
            )
    if ok["floorplan"] and ok["split"]:
        expected = split_of.get(entry["floorplan"])
        if expected is None:
            out.append(f"floor plan {entry['floorplan']!r} is in no split of splits.json")
        elif expected != entry["split"]:
            out.append(
                f"split is {entry['split']!r} but splits.json puts {entry['floorplan']!r} in {expected!r}"
            )

    out += _label_problems(entry, ok, cues_ok, config)
    if ok["phenomena"] and cues_ok:
        out += _consistency_problems(entry)

    if ok["floorplan"]:
        plan = plans.get(entry["floorplan"])
        if plan is None:
            known = ", ".join(sorted(plans)) or "none"
            out.append(f"unknown floor plan {entry['floorplan']!r}; known floor plans: {known}")
        elif all(
            ok[f] for f in ("start", "heading", "target", "symbols", "misleading", "leads_to", "phenomena")
        ):
            out += _route_problems(entry, plan, "no_direction" in entry["phenomena"])
    return out


def _read_splits(root: Traversable) -> tuple[dict[str, str], list[Problem]]:
    """Floor plan -> split from splits.json (keys starting with '_' are comments)."""
    file = root.joinpath("splits.json")
    if not file.is_file():
        return {}, [Problem("splits.json", "missing: the dataset needs a splits.json")]
    try:
        with open_text(file, "splits.json") as text:
            data = json.load(text.stream)
    except TextFileError as exc:
        return {}, [Problem("splits.json", str(exc).removeprefix("splits.json: "))]
    except json.JSONDecodeError as exc:
        return {}, [Problem("splits.json", f"not valid JSON: {exc}")]
    if not isinstance(data, dict):
        return {}, [Problem("splits.json", "must be an object {split: [floor plan, ...]}")]
    split_of: dict[str, str] = {}
    problems = []
    for split, names in data.items():
        if split.startswith("_"):
            continue
        if split not in SPLITS:
            problems.append(
                Problem("splits.json", f"unknown split {split!r}; valid splits: {', '.join(SPLITS)}")
            )
            continue
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            problems.append(Problem("splits.json", f"split {split!r} must list floor plan names"))
            continue
        for name in names:
            if name in split_of:
                problems.append(
                    Problem("splits.json", f"floor plan {name!r} is in both {split_of[name]!r} and {split!r}")
                )
            else:
                split_of[name] = split
    return split_of, problems


def _read_plans(root: Traversable) -> tuple[dict[str, FloorPlan], list[Problem]]:
    directory = root.joinpath("floorplans")
    plans: dict[str, FloorPlan] = {}
    problems = []
    files = directory.iterdir() if directory.is_dir() else []
    for file in sorted((f for f in files if f.name.endswith(".json")), key=lambda f: f.name):
        location, stem = f"floorplans/{file.name}", file.name[: -len(".json")]
        try:
            plan = read_floorplan(file)
        except FloorPlanError as exc:
            problems.append(Problem(location, str(exc)))
            continue
        if plan.name != stem:
            problems.append(Problem(location, f"name {plan.name!r} differs from the file name {stem!r}"))
        plans[stem] = plan
    return plans, problems


def read_plans_and_splits(root: Traversable) -> tuple[dict[str, FloorPlan], dict[str, str], list[Problem]]:
    """The floor plans of a dataset root by name, the split of each plan (``splits.json``), and every
    problem in them: a file that cannot be read, a plan in no split, a split naming a plan with no file."""
    split_of, problems = _read_splits(root)
    plans, plan_problems = _read_plans(root)
    problems += plan_problems
    for name in sorted(set(plans) - set(split_of)):
        problems.append(
            Problem(f"floorplans/{name}.json", f"floor plan {name!r} is in no split of splits.json")
        )
    for name in sorted(set(split_of) - set(plans)):
        problems.append(Problem("splits.json", f"floor plan {name!r} has no file floorplans/{name}.json"))
    return plans, split_of, problems


def validate(path: str | os.PathLike | None = None, config: TrustConfig | None = None) -> list[Problem]:
    """Every problem in the dataset (empty when it is valid); see :mod:`lang2sym.datasets` for ``path``.

    Checks the schema of docs/dataset-format.md (required fields, types, unknown fields, enums, id format),
    unique ids, splits (disjoint by floor plan, equal to splits.json), cue and landmark spans, cue symbol
    indices, that the gold symbols execute from start/heading to the target's node (to ``leads_to``'s node and
    not the target's for misleading entries; ``no_direction`` entries have no symbols and no route), that the
    confidences are the per-category product of the cues' affects (``config``, default ``TrustConfig()``),
    that tau_h is their mean rounded to 4 decimals (null iff no symbols), and that the hesitation, repair,
    repetition and uncertainty tags agree with the cues.
    """
    source = resolve(path)
    plans, split_of, problems = read_plans_and_splits(source.root)
    first_seen: dict[str, str] = {}
    for location, line in entry_lines(source):
        try:
            entry = parse_object(line)
        except ValueError as exc:
            problems.append(Problem(location, str(exc)))
            continue
        entry_id = entry.get("id") if isinstance(entry.get("id"), str) else None
        messages = entry_problems(entry, plans, split_of, config)
        if entry_id is not None:
            if entry_id in first_seen:
                messages.insert(0, f"duplicate id, first used at {first_seen[entry_id]}")
            else:
                first_seen[entry_id] = location
        problems += [Problem(location, message, entry_id) for message in messages]
    return problems
