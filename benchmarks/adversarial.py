"""Microseconds per character of `Symbolizer` on stress shapes, at growing lengths up to MAX_CHARS.

    python benchmarks/adversarial.py [--sizes 1000 5000 20000] [--runs 3] [--only commas hedges ...]

Each shape is one unit repeated to the length (cut there). A stage that is linear in the text's length
keeps the microseconds per character flat, so the ratio of the largest size to the smallest is what counts
(target: at most 2); a stage with a quadratic scan shows a ratio near the size ratio (20 for 20k / 1k).
Every figure is the best of --runs runs in this process, in CPU time of the process (a busy machine's
other processes do not count), so the ratios compare like with like; the "guidance" row (dataset texts
joined into one text) is the ordinary-text baseline of the same run.
The slowest single text within MAX_CHARS is printed last (target: under 1 s).
"""

from __future__ import annotations

import argparse
import json
import random
import time
from collections.abc import Callable
from importlib import resources

from machine import machine

# One unit each, repeated: the shapes named in issue 10 and those found quadratic while fixing it.
UNITS = {
    "commas": ",",
    "turn left no right": "turn left no right ",
    "I think maybe": "I think maybe ",
    "I think maybe turn left": "I think maybe turn left ",
    "Sorry, right.": "Sorry, right. ",
    "fillers uh um": "uh um ",
    "the the the": "the ",
    "ordinal runs": "the second third fourth fifth ",
    "number runs": "one two three 4 5 6 ",
    "past 100 blocks twice": "go past 100 blocks twice ",
    "digits": "1234567890",
    "punctuation mix": "(),.;:!?\"'",
    "don't": "don't ",
    "don't .. or ..": "don't turn left or right or ",
    "at the end, , ,": "at the end, , , , , , , , turn left, ",
    "twice three times": "turn left twice three times four times ",
    "go left I mean right": "go left I mean right ",
    "actually": "go straight actually left ",
    "what uh who uh": "what uh who uh ",
    "take the the .. no": "take the the second left no the third ",
    "hyphen chain a-no-b": "a-no-b-",
    # Every "maybe" hedges all the phrases to the end of its (one, unpunctuated) sentence, so the output's
    # cue-to-symbol links grow with the square of the length: the work follows the output, not the input.
    "maybe .. and then ..": "maybe go left and then right and ",
    "<pause 1111": None,  # "<pause " and a run of digits
}


def _repeat(unit: str) -> Callable[[int], str]:
    return lambda n: (unit * (n // len(unit) + 1))[:n]


def _joined(texts: list[str]) -> Callable[[int], str]:
    def make(n: int) -> str:
        out, size = [], 0
        for text in texts:
            out.append(text)
            size += len(text) + 1
            if size >= n:
                break
        return " ".join(out)[:n]

    return make


def _guidance_texts() -> list[str]:
    folder = resources.files("lang2sym.data").joinpath("guidance")
    files = sorted((f for f in folder.iterdir() if f.name.endswith(".jsonl")), key=lambda f: f.name)
    texts = [json.loads(line)["text"] for f in files for line in f.read_text("utf-8").splitlines() if line]
    return texts * (1 + 40_000 // sum(map(len, texts)))


def _asr_texts() -> list[str]:
    """Realizer output in the "asr" voice (lower case, no punctuation) with every kind of cue: joined, it
    is one long unpunctuated sentence, as a speech recogniser gives a monologue."""
    from lang2sym.realizer import CuePlan, realize

    rng = random.Random(7)
    plan = CuePlan(hesitation=0.3, hedge=0.3, repair=0.3, repetition=0.2)
    texts, size = [], 0
    while size < 40_000:
        symbols = [rng.choice(("U", "L", "R", "D", "U*")) for _ in range(rng.randint(1, 4))]
        texts.append(realize(symbols, plan, rng=rng, voice="asr").text)
        size += len(texts[-1]) + 1
    return texts


def shapes() -> dict[str, Callable[[int], str]]:
    """Shape name -> a function giving that shape's text of exactly n characters."""
    out = {"guidance (baseline)": _joined(_guidance_texts()), "asr speech, joined": _joined(_asr_texts())}
    for name, unit in UNITS.items():
        out[name] = _repeat(unit) if unit else (lambda n: ("<pause " + "1" * n)[:n])
    return out


def best_time(run: Callable[[str], object], text: str, runs: int) -> float:
    best = float("inf")
    for _ in range(runs):
        start = time.process_time()
        run(text)
        best = min(best, time.process_time() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000, 20_000])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--only", nargs="+", help="shape names to run (default: all)")
    args = parser.parse_args()

    from lang2sym import MAX_CHARS, Symbolizer

    symbolizer = Symbolizer()
    symbolizer("warm up: go straight, uh, I think it's the second left")
    sizes = sorted(n for n in args.sizes if n <= MAX_CHARS)
    print(f"machine: {machine()}")
    print(f"CPU us/char of Symbolizer()(text), best of {args.runs}; ratio = largest size / smallest size")
    head = "".join(f"{n:>10,}" for n in sizes)
    print(f"{'shape':<26}{head}{'ratio':>8}")
    slowest = (0.0, "", 0)
    for name, make in shapes().items():
        if args.only and name not in args.only:
            continue
        row = []
        for n in sizes:
            text = make(n)
            seconds = best_time(symbolizer, text, args.runs)
            row.append(seconds / len(text) * 1e6)
            slowest = max(slowest, (seconds, name, len(text)))
        cells = "".join(f"{us:>10.1f}" for us in row)
        print(f"{name:<26}{cells}{row[-1] / row[0]:>8.2f}", flush=True)
    seconds, name, n = slowest
    print(f"slowest single text: {name!r} at {n:,} characters, {seconds:.3f} s (target < 1 s)")


if __name__ == "__main__":
    main()
