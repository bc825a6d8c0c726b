"""Rules as data: the JSONL schema (:mod:`.ruleset`), what each rule category holds (:mod:`.categories`),
the compiled phrase and regex matcher (:mod:`.lexicon`) and a pipeline's rules, compiled once
(:mod:`.store`)."""
