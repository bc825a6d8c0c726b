"""The file chores, one home each: :mod:`.atomic` (every output file is written atomically), :mod:`.jsonl`
(every JSON Lines reader) and :mod:`.textfile` (checked text input)."""
