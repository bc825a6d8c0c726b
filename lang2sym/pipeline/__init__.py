"""The spaCy pipeline: the Python API (:mod:`.api`: ``Symbolizer``, ``symbolize``, ``build_pipeline``), the
component factories (:mod:`.components`), the tokenizer, the per-Doc token features and the Doc's contract
(:mod:`.extensions`: every ``Doc._`` field the components exchange)."""
