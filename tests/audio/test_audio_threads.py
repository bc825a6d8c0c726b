"""analyze_audio from several threads at once: no crash, and the results of a serial run.

pocketsphinx decoders are not thread-safe (two threads on one decoder: SIGSEGV), so each thread has its own;
and a decoder's front end is reset per utterance, so a result never depends on what the decoder heard
before. The first calls of all, from several threads at once, also race in the lazy imports of spaCy: each
case runs in a fresh process so that they really are the first.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("soundfile")
pytest.importorskip("pocketsphinx")

WAV = Path(__file__).parents[2] / "datasets" / "examples" / "guidance.wav"
TRANSCRIPT = "Go straight down the hall, then take the second left."

SCRIPT = f"""
import sys, threading
from concurrent.futures import ThreadPoolExecutor
from lang2sym import analyze_audio

def one(k):
    barrier.wait()  # every thread's first call at the same moment
    transcript = {TRANSCRIPT!r} if k % 2 else None  # alignment and recognition side by side
    return analyze_audio({str(WAV)!r}, transcript=transcript).to_dict()

n = int(sys.argv[1])
barrier = threading.Barrier(n)
with ThreadPoolExecutor(n) as pool:
    together = list(pool.map(one, range(n)))
barrier = threading.Barrier(1)
alone = [one(k) for k in range(n)]
assert together == alone, "threads gave other results than a serial run"
print("same", [r["symbols"] for r in together])
"""


@pytest.mark.parametrize("threads", [2, 4])
def test_threads_at_once_give_the_serial_results(threads):
    proc = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(threads)], capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stderr[-2000:]  # a crash is -11 (SIGSEGV)
    assert proc.stdout.startswith("same"), proc.stdout


def test_a_decoders_result_does_not_depend_on_what_it_decoded_before():
    from lang2sym.audio import sphinx
    from lang2sym.audio.reading import load_audio
    from lang2sym.audio.recognize import recognizer

    samples = load_audio(WAV).samples
    decoder = recognizer()
    runs = [[(w.word, w.start, w.end) for w in sphinx.decode(decoder, samples)] for _ in range(3)]
    assert runs[0] == runs[1] == runs[2]
