"""Rules as data: the JSONL schema (:mod:`.ruleset`), what each rule category holds (:mod:`.categories`),
the phrase and regex matcher they compile to (:mod:`.lexicon`) and that compilation, done once for rules of
the same content (:mod:`.compiled`)."""
