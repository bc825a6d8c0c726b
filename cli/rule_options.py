"""``--rules``, ``--add-rules`` and ``--remove-rule``: the rule set ``lang2sym symbolize`` uses."""

from __future__ import annotations

from pathlib import Path

from .errors import fail, warn


def rule_set(replace: Path | None, add: list[Path], remove: list[str]):
    """The shipped rules, or those of ``replace``; minus the ids in ``remove``; plus the rules of the files
    in ``add`` (removal comes first, so that a rule can be replaced by one with the same id).
    None when no option is given (the Symbolizer then uses the shipped rules). Bad files or ids exit 2."""
    from lang2sym.rules.categories import CUE_CATEGORIES, LEXICON_CATEGORIES
    from lang2sym.rules.ruleset import RuleError, RuleSet

    if replace is None and not add and not remove:
        return None
    try:
        rules = RuleSet.from_disk(replace) if replace is not None else RuleSet.default()
    except RuleError as exc:
        fail(str(exc))
    if replace is not None:
        categories = {rule.category for rule in rules}
        for kind, known, effect in (
            ("direction-lexicon", LEXICON_CATEGORIES, "no text will get symbols"),
            ("cue", CUE_CATEGORIES, "no cue will be found"),
        ):
            if not categories & known.keys():
                warn(
                    f"--rules {replace}: no {kind} rules, so {effect}; --rules replaces all the shipped "
                    "rules, --add-rules adds to them"
                )
    where = f"the rules of {replace}" if replace is not None else "the shipped rules"
    for rule_id in remove:
        if rule_id not in rules:
            fail(f"--remove-rule {rule_id}: no rule with this id in {where}")
        rules.remove(rule_id)
    for path in add:
        try:
            extra = RuleSet.from_disk(path)
        except RuleError as exc:
            fail(str(exc))
        for rule in extra:
            if rule.id in rules:
                fail(
                    f"--add-rules {path}: rule id {rule.id!r} is already in {where}; "
                    f"to replace it, give --remove-rule {rule.id} too"
                )
            rules.add(rule)
    return rules
