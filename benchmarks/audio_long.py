"""Cost of recognising long recordings: CPU per audio second and peak memory at 1 and 5 minutes.

    python benchmarks/audio_long.py [--minutes 1 5] [--no-whole]

The recordings are built at run time: a few espeak-ng route sentences (en-us) said in turn with silences of
0.6-1.6 s between them, cycled to each length (16 kHz). Each recording is analysed without a transcript
(recognition) in a fresh subprocess, so its peak RSS (``ru_maxrss``) is its own; CPU is the child's user +
system time around the one ``analyze_audio`` call, after a 1 s warm-up call that builds the decoders. The
ratio of the longer file's CPU per audio second to the 1-minute file's is the figure that must stay near 1.
The baseline, in the same run, is the same files decoded whole (one utterance: the chunk limit lifted).
WER is against the words said (a filler or ``[unclear]`` mark the recogniser put in counts as an error).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from audio_wer import edit_distance
from machine import machine

RATE = 16_000
SENTENCES = (
    "go straight down the hall",
    "then turn left at the second door",
    "uh I think it is the third right after the stairs",
    "keep going past the elevators and then turn right",
    "take the first left and it is on your right",
    "go back the way you came",
)

CHILD = r"""
import json, resource, sys, time
import numpy as np
import soundfile as sf
from lang2sym.audio import analyze_audio, chunks
path, whole = sys.argv[1], sys.argv[2] == "1"
if whole:
    chunks.CHUNK_MAX_S = float("inf")
samples, rate = sf.read(path, dtype="float32")
analyze_audio((samples[:rate], rate))  # warm-up: builds the decoders and the symbolizer
start = time.process_time()
g = analyze_audio(path)
cpu = time.process_time() - start
peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"cpu": cpu, "peak_mb": peak_mb, "seconds": g.audio.duration_s,
                  "words": [w.word for w in g.audio.words], "symbols": len(g.symbols)}))
"""


def spoken(folder: Path) -> list[np.ndarray]:
    """Each sentence as 16 kHz float32 samples, said by espeak-ng."""
    import soundfile as sf
    import soxr

    out = []
    for k, text in enumerate(SENTENCES):
        path = folder / f"s{k}.wav"
        subprocess.run(["espeak-ng", "-v", "en-us", "-w", str(path), text], check=True)
        samples, rate = sf.read(path, dtype="float32")
        out.append(soxr.resample(samples, rate, RATE).astype(np.float32))
    return out


def recording(sentences: list[np.ndarray], seconds: float, path: Path) -> list[str]:
    """The sentences in turn with silences of 0.6-1.6 s (seeded), ``seconds`` long, written to ``path``;
    the words said (the last sentence is whole: the recording ends in the silence after it)."""
    import soundfile as sf

    rng = np.random.default_rng(0)
    parts, words, total, k = [], [], 0, 0
    while total < seconds * RATE:
        gap = np.zeros(int(rng.uniform(0.6, 1.6) * RATE), dtype=np.float32)
        parts += [sentences[k % len(sentences)], gap]
        words += SENTENCES[k % len(SENTENCES)].split()
        total += len(parts[-2]) + len(gap)
        k += 1
    sf.write(path, np.concatenate(parts), RATE)
    return words


def wer(truth: list[str], heard: list[str]) -> float:
    """Word error rate: edit distance (fillers and unclear marks count as words) over the truth's length."""
    return edit_distance(truth, heard) / max(len(truth), 1)


def measure(path: Path, whole: bool) -> dict:
    child = subprocess.run(
        [sys.executable, "-c", CHILD, str(path), "1" if whole else "0"],
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(child.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, nargs="+", default=[1.0, 5.0])
    parser.add_argument("--no-whole", action="store_true", help="skip the whole-file baseline")
    args = parser.parse_args()
    print(machine())
    modes = ["chunked"] + ([] if args.no_whole else ["whole"])
    rows: dict[tuple[str, float], dict] = {}
    with tempfile.TemporaryDirectory() as tmp:
        sentences = spoken(Path(tmp))
        for minutes in args.minutes:
            path = Path(tmp) / f"{minutes:g}min.wav"
            truth = recording(sentences, 60 * minutes, path)
            for mode in modes:
                rows[mode, minutes] = measure(path, mode == "whole")
                rows[mode, minutes]["wer"] = wer(truth, rows[mode, minutes]["words"])
    first = args.minutes[0]
    print(
        f"{'mode':8} {'minutes':>7} {'CPU s':>7} {'CPU/audio s':>11} {'x first':>7} {'peak MB':>8} "
        f"{'x first':>7} {'WER':>5}"
    )
    for mode in modes:
        base = rows[mode, first]
        for minutes in args.minutes:
            r = rows[mode, minutes]
            per_s = r["cpu"] / r["seconds"]
            ratio = per_s / (base["cpu"] / base["seconds"])
            print(
                f"{mode:8} {minutes:7g} {r['cpu']:7.1f} {per_s:11.4f} {ratio:7.2f} {r['peak_mb']:8.0f} "
                f"{r['peak_mb'] / base['peak_mb']:7.2f} {r['wer']:5.2f}"
            )


if __name__ == "__main__":
    main()
