"""Evaluation of the disfluency detectors and the symbolizer: on public corpora nobody here wrote, and on
the Lang2Sym dataset's gold labels.

The corpora live outside the repository, in ``../shared/eval/`` next to it (or in ``$LANG2SYM_EVAL_DIR``):
Disfl-QA and AMI (CC BY 4.0) and route instructions from R2R, HCRC Map Task and ARL SCOUT. Only the
numbers are kept here; see ``docs/evaluation.md`` for the figures and how the spans are matched.

- :mod:`.corpora`: where the corpora are and reading them (re-exported here);
- :mod:`.metrics`: normalisation, span P/R/F with overlap matching, removed-word P/R/F;
- :mod:`.disflqa`, :mod:`.ami`, :mod:`.routes`: one evaluation each, returning a report dataclass;
- :mod:`.lang2sym_dataset`: symbols, confidences, tau_h and task success against the dataset
  (``lang2sym dataset eval``).
"""

from .corpora import ENV_VAR, CorpusError, corpus_files, eval_dir, read_jsonl

__all__ = ["ENV_VAR", "CorpusError", "corpus_files", "eval_dir", "read_jsonl"]
