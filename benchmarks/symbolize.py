"""Throughput of Symbolizer.pipe against spaCy's bare tokenizer and a Matcher + PhraseMatcher pipeline over
lang2sym's own lexicon (the peer-engine proxy), and the cold start of the CLI against spaCy's own.

    python benchmarks/symbolize.py [--n 10000] [--rounds 5] [--runs 7] [--eval-dir DIR] [--no-pure]

The texts are the Lang2Sym guidance plus the route corpora (R2R, Map Task, SCOUT under
``$LANG2SYM_EVAL_DIR`` or ``--eval-dir``), cycled to ``--n``. All three pipelines run in this process on the
same texts, one after another in each of ``--rounds`` rounds, so their ratios are what counts, not the
absolute rates. With the compiled engine (``lang2sym/_engine.py``) the pure-Python engine is measured too,
against the tokenizer in a child process (``LANG2SYM_PURE=1``), and the two ratios compared. CPU time (this
process's) is printed beside wall time: on a shared machine CPU time is the fairer figure. The cold start
compares whole processes, ``lang2sym symbolize "go left"`` against ``python -c "import spacy;
spacy.blank('en')"`` with torch kept out of spaCy's import (as lang2sym does), run alternately; CPU time is
the children's user + system time.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time
from itertools import cycle, islice
from pathlib import Path

from machine import machine

ROUTE_CORPORA = ("routes/r2r.jsonl", "routes/maptask.jsonl", "routes/scout.jsonl")
#: spaCy's import and a blank English pipeline, with torch hidden the way lang2sym/pipeline/_spacy.py hides it
SPACY_FLOOR = "import sys; sys.modules['torch'] = None; import spacy; spacy.blank('en')"


def benchmark_texts(n: int, eval_dir: Path | None) -> tuple[list[str], str]:
    """``n`` texts (the guidance, then the route corpora, cycled) and a line saying what they are."""
    from lang2sym import datasets
    from lang2sym.evaluation import eval_dir as default_eval_dir

    texts = [entry["text"] for entry in datasets.iter_entries()]  # the one JSON Lines reader
    own = len(texts)
    folder = eval_dir or default_eval_dir()
    found = [folder / name for name in ROUTE_CORPORA if (folder / name).is_file()]
    for path in found:
        with open(path, encoding="utf-8") as f:
            texts.extend(str(json.loads(line).get("text", "")) for line in f if line.strip())
    corpora = f"{len(texts) - own} route-corpus texts from {folder}" if found else "no route corpora found"
    chosen = list(islice(cycle(texts), n))
    words = sum(len(t.split()) for t in chosen) / len(chosen)
    return chosen, f"{n} texts: {own} Lang2Sym guidance + {corpora}, cycled; mean {words:.1f} words"


def proxy_pipeline(spacy):
    """``spacy.blank("en")`` + one component running a Matcher and a PhraseMatcher built from lang2sym's
    rules: every phrase of every rule (on LOWER), the token regexes, and the shapes of the parser's main
    rules over the lexicon's word classes. It only finds and keeps the matches (a lower bound on a peer
    engine, which would go on to decide something with them)."""
    from spacy.language import Language
    from spacy.matcher import Matcher, PhraseMatcher

    from lang2sym.rules.ruleset import RuleSet

    rules = RuleSet.default()
    nlp = spacy.blank("en")
    words: dict[str, list[str]] = {}
    for rule in rules:
        for phrase in rule.words:
            if " " not in phrase:
                words.setdefault(rule.category, []).append(phrase.lower())

    def one_of(category: str, op: str | None = None) -> dict:
        token = {"LOWER": {"IN": words[category]}}
        return {**token, "OP": op} if op else token

    phrases = PhraseMatcher(nlp.vocab, attr="LOWER")
    n_phrases = 0
    for rule in rules:
        if rule.words:
            phrases.add(rule.id, [nlp.make_doc(p) for p in rule.words])
            n_phrases += len(rule.words)
    matcher = Matcher(nlp.vocab)
    for rule in rules:
        if rule.regex and rule.category not in ("pause_mark", "markup"):  # those two match the text
            matcher.add(rule.id, [[{"LOWER": {"REGEX": rule.regex}}]])
    shapes = {
        "ordinal_turn": [one_of("determiner", "?"), one_of("ordinal"), one_of("direction")],
        "verb_turn": [one_of("turn_verb"), one_of("determiner", "?"), one_of("direction")],
        "straight": [one_of("motion_verb"), one_of("straight")],
        "along": [one_of("along_prep"), one_of("determiner", "?"), one_of("path_noun")],
        "count": [one_of("count_prep"), one_of("number"), one_of("count_noun")],
        "at_nth": [one_of("place_prep"), one_of("determiner"), one_of("ordinal"), one_of("count_noun")],
        "negated": [one_of("negation"), one_of("turn_verb")],
        "side": [one_of("determiner"), one_of("direction"), {"LOWER": {"IN": ["side", "hand"]}}],
        "copula_side": [one_of("copula"), {"LOWER": "on"}, one_of("determiner"), one_of("direction")],
        "repeat": [one_of("direction"), one_of("repeat")],
    }
    for name, pattern in shapes.items():
        matcher.add(name, [pattern])

    @Language.factory("bench_lexicon_matchers")
    def make(nlp, name):
        def find(doc):
            doc.user_data["matches"] = matcher(doc) + phrases(doc)
            return doc

        return find

    nlp.add_pipe("bench_lexicon_matchers")
    return nlp, n_phrases, len(matcher)


def measure(run, texts: list[str]) -> tuple[float, float]:
    """(texts per second of wall time, texts per second of this process's CPU time)."""
    wall, cpu = time.perf_counter(), time.process_time()
    count = sum(1 for _ in run(texts))
    return count / (time.perf_counter() - wall), count / (time.process_time() - cpu)


def component_shares(symbolizer, texts: list[str], rounds: int = 3) -> dict[str, float]:
    """CPU microseconds per text of each stage of ``symbolizer.nlp`` (the tokenizer, then each component; the
    last one builds the Guidance), each the best of ``rounds`` passes over the same Docs, with the settings
    of ``Symbolizer.pipe`` (no span groups)."""
    nlp, settings = symbolizer.nlp, symbolizer.component_cfg()
    best: dict[str, float] = {}

    def clock(name: str, work):
        start = time.process_time()
        out = work()
        spent = (time.process_time() - start) * 1e6 / len(texts)
        best[name] = min(best.get(name, spent), spent)
        return out

    for _ in range(rounds):
        docs = clock("tokenizer", lambda: [nlp.make_doc(t) for t in texts])
        for name, component in nlp.pipeline:
            kwargs = settings.get(name, {})
            docs = clock(name, lambda c=component, d=docs, k=kwargs: [c(doc, **k) for doc in d])
    return best


def engine_vs_tokenizer(symbolizer, tokenizer, texts: list[str], rounds: int) -> tuple[float, float]:
    """Median over ``rounds`` of lang2sym's texts/s over the tokenizer's, in the same round (CPU, wall)."""
    for run in (tokenizer.pipe, symbolizer.pipe):
        measure(run, texts[:500])
    pairs = [(measure(tokenizer.pipe, texts), measure(symbolizer.pipe, texts)) for _ in range(rounds)]
    return (
        statistics.median(ours[1] / tok[1] for tok, ours in pairs),
        statistics.median(ours[0] / tok[0] for tok, ours in pairs),
    )


def pure_engine_ratios(args) -> tuple[float, float]:
    """:func:`engine_vs_tokenizer` for the pure-Python engine, measured by this script in a child process."""
    cmd = [sys.executable, __file__, "--pure-child", "--n", str(args.n), "--rounds", str(args.rounds)]
    if args.eval_dir:
        cmd += ["--eval-dir", str(args.eval_dir)]
    child = subprocess.run(
        cmd, env={**os.environ, "LANG2SYM_PURE": "1"}, check=True, capture_output=True, text=True
    )
    cpu, wall = json.loads(child.stdout)
    return cpu, wall


def child_times(cmd: list[str]) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of one run of ``cmd``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000)
    parser.add_argument("--rounds", type=int, default=5, help="passes over the texts per pipeline")
    parser.add_argument("--runs", type=int, default=7, help="cold starts per command")
    parser.add_argument("--eval-dir", type=Path, default=None)
    parser.add_argument("--no-processes", action="store_true", help="skip the n_process=2 run")
    parser.add_argument("--no-pure", action="store_true", help="skip the pure-Python engine's run")
    parser.add_argument("--pure-child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()

    from lang2sym import Symbolizer, _engine
    from lang2sym.pipeline._spacy import import_spacy

    spacy = import_spacy()
    texts, described = benchmark_texts(args.n, args.eval_dir)
    tokenizer = spacy.blank("en")
    if args.pure_child:
        print(json.dumps(engine_vs_tokenizer(Symbolizer(), tokenizer, texts, args.rounds)))
        return
    proxy, n_phrases, n_patterns = proxy_pipeline(spacy)
    symbolizer = Symbolizer()
    pipelines = {
        'spacy.blank("en").pipe (tokenizer only)': lambda t: tokenizer.pipe(t, batch_size=256),
        f"Matcher ({n_patterns} patterns) + PhraseMatcher ({n_phrases} phrases)": lambda t: proxy.pipe(
            t, batch_size=256
        ),
        "lang2sym Symbolizer.pipe": lambda t: symbolizer.pipe(t, batch_size=256),
    }
    for run in pipelines.values():  # warm up: caches, lazy imports
        measure(run, texts[:500])
    print(f"machine: {machine()}")
    print(f"engine: {_engine.ENGINE} (the modules of lang2sym/_engine.py compiled by mypyc, or pure Python)")
    print(described)
    results: dict[str, list[tuple[float, float]]] = {name: [] for name in pipelines}
    for _ in range(args.rounds):
        for name, run in pipelines.items():
            results[name].append(measure(run, texts))
    names = list(pipelines)
    base, peer, ours = names

    def ratio(a: str, b: str, k: int) -> float:  # median over rounds of the same-round ratio
        return statistics.median(x[k] / y[k] for x, y in zip(results[a], results[b], strict=True))

    print(f"throughput, median of {args.rounds} rounds (texts/s)")
    print(f"  {'pipeline':<52} {'CPU':>9} {'wall':>9} {'x tok CPU':>10} {'x tok wall':>10}")
    for name in names:
        cpu = statistics.median(r[1] for r in results[name])
        wall = statistics.median(r[0] for r in results[name])
        vs_tok = (ratio(name, base, 1), ratio(name, base, 0))
        print(f"  {name:<52} {cpu:>9.0f} {wall:>9.0f} {vs_tok[0]:>10.3f} {vs_tok[1]:>10.3f}")
    print(
        f"  lang2sym / proxy: {ratio(ours, peer, 1):.2f}x CPU, {ratio(ours, peer, 0):.2f}x wall "
        "(targets: lang2sym >= 0.15x the tokenizer and >= 2.7x the proxy; stretch 0.30x the tokenizer)"
    )
    if not args.no_pure and _engine.ENGINE == "compiled":
        pure = pure_engine_ratios(args)
        this = (ratio(ours, base, 1), ratio(ours, base, 0))
        print(
            f"  {'lang2sym, pure-Python engine (a child, LANG2SYM_PURE=1)':<52} {'':>9} {'':>9} "
            f"{pure[0]:>10.3f} {pure[1]:>10.3f}"
        )
        print(f"  compiled / pure engine: {this[0] / pure[0]:.2f}x CPU, {this[1] / pure[1]:.2f}x wall")
    if not args.no_processes:
        two = measure(lambda t: symbolizer.pipe(t, batch_size=256, n_process=2), texts)
        one = statistics.median(r[0] for r in results[ours])
        print(f"  Symbolizer.pipe, n_process=2: {two[0]:.0f} texts/s wall ({two[0] / one:.2f}x one process)")

    shares = component_shares(symbolizer, texts[: min(len(texts), 5000)])
    total = sum(shares.values())
    print(f"where a text's CPU time goes (best of 3 passes, {total:.0f} us a text in all)")
    for name, us in shares.items():
        print(f"  {name:<24} {us:7.1f} us  {100 * us / total:5.1f}%")

    exe = shutil.which("lang2sym") or str(Path(sys.executable).with_name("lang2sym"))
    commands = {
        "python -c \"import spacy; spacy.blank('en')\" (torch hidden)": [sys.executable, "-c", SPACY_FLOOR],
        "lang2sym symbolize 'go left'": [exe, "symbolize", "go left"],
    }
    times: dict[str, list[tuple[float, float]]] = {name: [] for name in commands}
    for _ in range(args.runs):  # alternately, so that load changes hit both alike
        for name, cmd in commands.items():
            times[name].append(child_times(cmd))
    torch = subprocess.run([sys.executable, "-c", "import torch"], capture_output=True).returncode == 0
    print(f"cold start, median of {args.runs} alternate runs (torch installed: {torch})")
    floor, cli = commands
    for name in commands:
        wall = statistics.median(t[0] for t in times[name])
        cpu = statistics.median(t[1] for t in times[name])
        print(f"  {name:<60} wall {wall:6.3f} s   CPU {cpu:6.3f} s")
    for k, what in ((1, "CPU"), (0, "wall")):
        cold = statistics.median(t[k] for t in times[cli]) / statistics.median(t[k] for t in times[floor])
        print(f"  ratio lang2sym / spaCy ({what}): {cold:.2f}   (target <= 1.2)")
    print(f"load average at the end: {', '.join(f'{x:.1f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
