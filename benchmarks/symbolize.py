"""Throughput of Symbolizer.pipe against spaCy's bare tokenizer, and the CLI's cold start.

    python benchmarks/symbolize.py [--n 10000] [--runs 5]

Both throughputs run in this process on the same texts (the Lang2Sym guidance, cycled to --n), so their
ratio is what counts, not the absolute rates. The cold start is the wall time of whole processes,
compared with a bare `python -c pass` run the same way.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from itertools import cycle, islice
from pathlib import Path

from machine import machine


def guidance_texts(n: int) -> list[str]:
    from lang2sym import datasets

    texts = [entry["text"] for entry in datasets.iter_entries()]  # the one JSON Lines reader
    return list(islice(cycle(texts), n))


def rate(run, texts: list[str]) -> float:
    start = time.perf_counter()
    count = sum(1 for _ in run(texts))
    return count / (time.perf_counter() - start)


def wall(cmd: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000)
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()

    from lang2sym import Symbolizer
    from lang2sym._spacy import import_spacy

    spacy = import_spacy()
    texts = guidance_texts(args.n)
    tokenizer = spacy.blank("en")
    symbolizer = Symbolizer()
    rate(symbolizer.pipe, texts[:200])  # warm both up
    rate(tokenizer.pipe, texts[:200])
    print(f"machine: {machine()}")
    base = rate(lambda t: tokenizer.pipe(t, batch_size=256), texts)
    ours = rate(lambda t: symbolizer.pipe(t, batch_size=256), texts)
    print(f"texts: {len(texts)} (Lang2Sym guidance, mean {sum(map(len, texts)) / len(texts):.0f} chars)")
    print(f"spacy.blank('en').pipe (tokenizer only): {base:10.0f} texts/s")
    print(f"lang2sym Symbolizer.pipe:                {ours:10.0f} texts/s")
    print(f"ratio lang2sym / tokenizer:              {ours / base:10.2f}   (target >= 0.50)")
    two = rate(lambda t: symbolizer.pipe(t, batch_size=256, n_process=2), texts)
    print(f"lang2sym Symbolizer.pipe, n_process=2:   {two:10.0f} texts/s   ({two / ours:.2f}x one process)")

    exe = shutil.which("lang2sym") or str(Path(sys.executable).with_name("lang2sym"))
    python = wall([sys.executable, "-c", "pass"], args.runs)
    helptime = wall([exe, "--help"], args.runs)
    cold = wall([exe, "symbolize", "go left"], args.runs)
    torch = subprocess.run([sys.executable, "-c", "import torch"], capture_output=True).returncode == 0
    print(f"cold start, median of {args.runs} (torch installed: {torch}):")
    print(f"  python -c pass:               {python:6.3f} s")
    print(f"  lang2sym --help:              {helptime:6.3f} s   ({helptime / python:.1f}x python)")
    print(f"  lang2sym symbolize 'go left': {cold:6.3f} s   ({cold / python:.1f}x python; target < 1 s)")


if __name__ == "__main__":
    main()
