"""Where the dataset is and reading it: the guidance entries (as dicts or a DataFrame) and the floor plans.

``path`` is what every reader takes; see :mod:`lang2sym.datasets` for what it may name.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from lang2sym.floorplan import FloorPlan
from lang2sym.io.jsonl import file_lines, json_objects

from .schema import FIELDS, SPLITS

if TYPE_CHECKING:  # pandas is imported only by load(), to keep this module light
    import pandas


class DatasetError(ValueError):
    """A dataset file that cannot be read (bad path, bad JSON line)."""


# -- where the data is -------------------------------------------------------------------------------------
def data_root() -> Traversable:
    """The shipped dataset directory: ``lang2sym.data`` when installed, ``datasets/`` in a source checkout."""
    try:
        return resources.files("lang2sym.data")
    except ModuleNotFoundError:
        # In a source checkout run via PYTHONPATH the package-dir mapping of pyproject.toml does not apply.
        checkout = Path(__file__).resolve().parents[2] / "datasets"
        if checkout.is_dir():
            return checkout
        raise DatasetError(
            "cannot find the Lang2Sym data: the package lang2sym.data is not installed and there is no "
            f"{checkout} directory"
        ) from None


def dataset_root(path: str | os.PathLike | None = None) -> Traversable:
    """The dataset root ``path`` names: a directory holding ``floorplans/`` (and ``splits.json``); None is the
    shipped data. Unlike :func:`resolve`, nothing falls back to the shipped data: a DatasetError says so."""
    if path is None:
        return data_root()
    root = Path(path)
    if not root.joinpath("floorplans").is_dir():
        raise DatasetError(f"{root} is not a dataset directory: it has no floorplans/ directory")
    return root


@dataclass(frozen=True)
class DataSource:
    """What a ``path`` names: the root with ``floorplans/`` and ``splits.json``, and the guidance files."""

    root: Traversable
    files: tuple[Traversable, ...]  # the guidance .jsonl files, in name order


def _jsonl_files(directory: Traversable) -> tuple[Traversable, ...]:
    if not directory.is_dir():
        return ()
    return tuple(sorted((f for f in directory.iterdir() if f.name.endswith(".jsonl")), key=lambda f: f.name))


def resolve(path: str | os.PathLike | Traversable | None) -> DataSource:
    """The root and guidance files ``path`` names (None: the shipped data); a DatasetError if it is absent."""
    if path is None:
        root = data_root()
        return DataSource(root, _jsonl_files(root.joinpath("guidance")))
    if not isinstance(path, Traversable):
        path = Path(path)
    if path.is_dir():
        if path.joinpath("guidance").is_dir():
            return DataSource(path, _jsonl_files(path.joinpath("guidance")))
        parent = Path(path).resolve().parent
        return DataSource(parent if (parent / "floorplans").is_dir() else data_root(), _jsonl_files(path))
    if path.is_file():
        grand = Path(path).resolve().parent.parent
        return DataSource(grand if (grand / "floorplans").is_dir() else data_root(), (path,))
    raise DatasetError(f"dataset path {path} does not exist (give a dataset directory or a .jsonl file)")


# -- guidance entries --------------------------------------------------------------------------------------
def entry_lines(source: DataSource) -> Iterator[tuple[str, str]]:
    """(file:line, text) for every non-blank line of the guidance files."""
    for file in source.files:
        for location, line in file_lines(file, file.name, DatasetError):
            if line.strip():
                yield location, line


def iter_entries(path: str | os.PathLike | None = None) -> Iterator[dict[str, Any]]:
    """Yield every guidance entry (a dict) in file order; see :mod:`lang2sym.datasets` for ``path``.

    Raises :class:`DatasetError` naming the file and line of a line that is not a JSON object.
    """
    yield from json_objects(entry_lines(resolve(path)), DatasetError)


def entry_count(path: str | os.PathLike | None = None) -> int:
    """How many entries (non-blank lines) the guidance files hold, readable or not."""
    return sum(1 for _ in entry_lines(resolve(path)))


def load(split: str | None = None, path: str | os.PathLike | None = None) -> pandas.DataFrame:
    """All guidance entries as a DataFrame, one row per entry, one column per field of the format.

    ``split`` keeps only ``"train"``, ``"dev"`` or ``"test"``; any other value is a ValueError. A missing
    optional ``landmarks`` or ``unresolved`` field reads as an empty list. Columns have dtype object, so a
    null ``tau_h`` or ``leads_to`` is None, as in the file.
    """
    if split is not None and split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; valid splits: {', '.join(SPLITS)}")
    import pandas as pd

    rows = []
    for entry in iter_entries(path):
        if split is not None and entry.get("split") != split:
            continue
        rows.append(
            {**entry, "landmarks": entry.get("landmarks", []), "unresolved": entry.get("unresolved", [])}
        )
    # object columns keep the JSON values as they are (None stays None rather than NaN).
    return pd.DataFrame(rows, columns=list(FIELDS), dtype=object)


# -- floor plans -------------------------------------------------------------------------------------------
def floorplan_names(path: str | os.PathLike | None = None) -> list[str]:
    """The names of the dataset's floor plans (the file names in ``floorplans/``), sorted."""
    directory = resolve(path).root.joinpath("floorplans")
    if not directory.is_dir():
        return []
    return sorted(f.name[: -len(".json")] for f in directory.iterdir() if f.name.endswith(".json"))


def load_floorplan(name: str, path: str | os.PathLike | None = None) -> FloorPlan:
    """The floor plan called ``name``; a ValueError names it and the known plans when there is none."""
    file = resolve(path).root.joinpath("floorplans", f"{name}.json")
    if not file.is_file():
        known = ", ".join(floorplan_names(path)) or "none"
        raise ValueError(f"unknown floor plan {name!r}; known floor plans: {known}")
    return read_floorplan(file)


def read_floorplan(file: Traversable) -> FloorPlan:
    """One floor plan file; a FloorPlanError names it as ``floorplans/<file name>``."""
    return FloorPlan.load(file, source=f"floorplans/{file.name}")
