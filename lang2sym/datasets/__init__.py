"""The Lang2Sym dataset: load the guidance entries and floor plans, validate them, count them, draw them.

The data lives in the repository's ``datasets/`` directory, which installs inside the package as
``lang2sym.data``; it is read with :mod:`importlib.resources` so that a plain (non-editable) install works.
Every function takes an optional ``path``: a dataset root (a directory holding ``guidance/``, ``floorplans/``
and ``splits.json``), a directory of ``*.jsonl`` guidance files, or one ``.jsonl`` file. Floor plans and
splits come from the root above the guidance files when it has them, otherwise from the shipped data.

The entry format is ``docs/dataset-format.md``; the labelling rules are the spec (``shared/spec/symbols.md``).

- :mod:`.schema`: the fields, their values and the vocabularies (splits, origins, styles, tags);
- :mod:`.reading`: where the data is, the entries (dicts or a DataFrame), the floor plans;
- :mod:`.validation`: every problem in the dataset; :mod:`.statistics`: the counts;
- :mod:`.plot`: a floor plan or an entry drawn with matplotlib.

The gold-label maths (``expected_confidence``, ``tau_h_of``) is :mod:`lang2sym.trust`'s; the dataset page's
figures are :mod:`.datasheet`'s.
"""

from .reading import DatasetError, data_root, entry_count, floorplan_names, iter_entries, load, load_floorplan
from .schema import FIELDS, OPTIONAL_FIELDS, ORIGINS, PHENOMENA, SPLITS, STYLES
from .statistics import stats
from .validation import Problem, validate

__all__ = [
    "FIELDS", "OPTIONAL_FIELDS", "ORIGINS", "PHENOMENA", "SPLITS", "STYLES", "DatasetError", "Problem",
    "data_root", "entry_count", "floorplan_names", "iter_entries", "load", "load_floorplan", "stats",
    "validate",
]  # fmt: skip
