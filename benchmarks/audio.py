"""The audio front end: speed of each path, cold start, pauses and fillers under noise, wrong transcripts.

    python benchmarks/audio.py [--pause-n 30] [--filler-n 40] [--dev-n 80] [--wer-n 50] [--runs 3]
                               [--lm-study]

It runs ``benchmarks/audio_wer.py`` (recognition WER; its docstring gives that method) at the end.

Times are given as wall-clock and as CPU time (``time.process_time`` in this process; for whole processes
the child's user+system time from ``getrusage``), with the load average when they were taken: on a shared
machine the wall time grows with the load, the CPU time much less, so targets are judged on CPU time.

Speech is espeak-ng saying realizer guidance, with white noise added at a set SNR (speech power over noise
power). Silent pauses: interior stretches of the *clean* signal quieter than 1e-3 lasting at least 0.5 s
(SSML breaks and espeak's own pauses); a found pause matches a true one when they overlap. Fillers:
realizer guidance without fillers (seeds from 40,000,000), spliced at a random word boundary with an
espeak "uh", "um" or "er" (a quarter of the utterances get none) and 30-250 ms gaps either side, so the
filler's true time is known; aligned with the filler written in the transcript and without it; a heard
filled pause matches a true filler when they overlap. Wrong transcripts: each of those recordings aligned
with its own transcript, the next one's, a short route phrase, and its own with one left/right swapped:
refused (an alignment error), noted (the "is the transcript this recording's?" note) or passed.
"""

from __future__ import annotations

import argparse
import datetime
import html
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile as sf

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import audio_wer  # noqa: E402
from audio_helpers import espeak, silences, trimmed, with_noise  # noqa: E402
from audio_wer import load  # noqa: E402
from machine import machine  # noqa: E402

from lang2sym import Symbolizer  # noqa: E402
from lang2sym.audio import AudioRequest, analyze_many  # noqa: E402
from lang2sym.audio.domain_lm import (  # noqa: E402
    realizer_sentence,
)
from lang2sym.realizer import VOICES, CuePlan, realize  # noqa: E402

MIN_PAUSE = 0.5
TEN_S_TEXT = (
    'okay so go straight down the hall <break time="700ms"/> and take the second left, then keep going '
    'until you reach the end of the corridor <break time="900ms"/> and turn right, the lab is on your left'
)
HIDE_TORCH = "import sys; sys.modules['torch'] = None; "
FIVE_S_TEXT = "go straight down the hall then take the second left and turn right at the end"
FILLERS = ("uh", "um", "er")
ALL_FILLERS = {"uh", "um", "er", "erm", "eh", "ah", "hmm", "mm", "uhm", "uhh", "umm", "err"}
SHORT_PHRASES = ("keep going", "take the first right", "turn left", "go back the way you came")
WER_VOICES = ("en-us", "en")


def speak(ssml: str, path: Path, voice: str = "en") -> tuple[np.ndarray, int]:
    return sf.read(espeak(ssml, path, voice), dtype="float32")


def timed(call, runs: int) -> tuple[float, float]:
    """Median wall and CPU seconds of ``call`` in this process."""
    wall, cpu = [], []
    for _ in range(runs):
        w, c = time.perf_counter(), time.process_time()
        call()
        wall.append(time.perf_counter() - w)
        cpu.append(time.process_time() - c)
    return statistics.median(wall), statistics.median(cpu)


def process_time(cmd: list[str], runs: int) -> tuple[float, float]:
    """Median wall and CPU (user + system, from getrusage) seconds of a whole process."""
    wall, cpu = [], []
    for _ in range(runs):
        before, w = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        wall.append(time.perf_counter() - w)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(wall), statistics.median(cpu)


# -- speed ---------------------------------------------------------------------------------------------------
def speed(symbolizer: Symbolizer, folder: Path, runs: int) -> None:
    clean, rate = speak(TEN_S_TEXT, folder / "ten.wav")
    path = folder / "ten_noisy.wav"
    sf.write(path, with_noise(clean, 20), rate)
    seconds = len(clean) / rate
    text = html.unescape(
        TEN_S_TEXT.replace('<break time="700ms"/> ', "").replace('<break time="900ms"/> ', "")
    )

    def run(request: AudioRequest):
        return next(analyze_many(symbolizer, [request]))

    first_align = timed(lambda: run(AudioRequest(path, text)), 1)
    first_recognition = timed(lambda: run(AudioRequest(path)), 1)
    words = [w.to_dict() for w in run(AudioRequest(path, text)).audio.words]
    print(
        f"real-time factor on a {seconds:.1f} s file (20 dB SNR), median of {runs}, warm process ({load()}):"
    )
    for name, request in (
        ("words JSON", AudioRequest(path, words=words)),
        ("alignment", AudioRequest(path, text)),
        ("recognition", AudioRequest(path)),
    ):
        wall, cpu = timed(lambda r=request: run(r), runs)
        print(f"  {name:<12} wall {wall / seconds:.4f}  CPU {cpu / seconds:.4f} x real time")
    print(
        f"  first call in the process (decoders built): alignment wall {first_align[0] / seconds:.3f} "
        f"CPU {first_align[1] / seconds:.3f}; recognition wall {first_recognition[0] / seconds:.3f} "
        f"CPU {first_recognition[1] / seconds:.3f} x real time"
    )


def start_up(runs: int) -> None:
    """CPU seconds to build each decoder: on the whole dictionary, or (as now) on just the words needed."""
    import pocketsphinx

    from lang2sym.audio.domain_lm import dictionary_for, model_path

    def cpu(**kwargs) -> float:
        return timed(lambda: pocketsphinx.Decoder(loglevel="FATAL", **kwargs), runs)[1]

    model = str(model_path())
    print(
        f"decoder start-up, CPU s, median of {runs}: aligner on the whole dictionary {cpu(lm=None):.3f}, "
        f"on an empty one (now) {cpu(lm=None, dict=os.devnull):.3f}; route-LM recognizer on the whole "
        f"dictionary {cpu(lm=model):.3f}, on the model's words (now) "
        f"{cpu(lm=model, dict=str(dictionary_for(model_path()))):.3f}"
    )


def first_pass(n: int, folder: Path) -> None:
    """How often the strict grammar pass alone aligns clean synthetic speech (digital silence between
    words), with the noise floor under the recording's level (now) and with a fixed -74 dBFS floor."""
    from lang2sym.audio import align, sphinx
    from lang2sym.audio.reading import load_audio
    from lang2sym.audio.transcript import tokenize

    decoder, items = sphinx.aligner(True), []
    for k in range(n):
        text = realizer_sentence(50_000_000 + k)
        samples, rate = speak(html.escape(text), folder / "clean.wav", ("en", "en-us")[k % 2])
        said = [sphinx.dictionary_words(decoder, t.words, []) for t in tokenize(text)]
        items.append((load_audio((samples, rate)).samples, said, [w for ws in said for w in ws]))
    now, aligned = sphinx.FLOOR_DB, []
    for floor in (now, -200.0):  # -200: the floor's minimum, -74 dBFS, applies
        sphinx.FLOOR_DB = floor
        aligned.append(
            sum(align._matches(align._grammar_pass(decoder, s, said), flat) for s, said, flat in items)
        )
    sphinx.FLOOR_DB = now
    print(
        f"first (strict) pass on {n} clean espeak-ng utterances (en and en-us): aligned {aligned[0]}/{n} "
        f"with the floor {now:.0f} dB under the mean level, {aligned[1]}/{n} with a fixed -74 dBFS floor"
    )


class FallbackCounter:
    """Counts the alignments that needed the lenient decoder (the strict pass found no right path)."""

    def __init__(self):
        from lang2sym.audio import sphinx

        self.sphinx, self.original, self.calls = sphinx, sphinx.aligner, 0

        def counting(strict: bool = True):
            self.calls += not strict
            return self.original(strict)

        sphinx.aligner = counting

    def take(self) -> int:
        calls, self.calls = self.calls, 0
        return calls


# -- silent pauses -------------------------------------------------------------------------------------------
def pause_set(n: int, folder: Path) -> list[tuple[Path, str, list[tuple[float, float]]]]:
    """n realizer texts with 1-2 SSML breaks of 0.2-1.2 s at random word boundaries, and their true pauses."""
    rng = random.Random(7)
    items = []
    for k in range(n):
        text = realizer_sentence(20_000_000 + k)
        words = text.split()
        for _ in range(rng.randint(1, 2)):
            if len(words) > 2:
                at = rng.randrange(1, len(words))
                words.insert(at, f'<break time="{rng.randint(200, 1200)}ms"/>')
        ssml = " ".join(w if w.startswith("<break") else html.escape(w) for w in words)
        clean, rate = speak(ssml, folder / f"p{k}.wav")
        items.append((folder / f"p{k}.wav", text, silences(clean, rate, min_s=MIN_PAUSE)))
    return items


def prf(matched: int, found: int, true: int) -> str:
    precision = matched / found if found else 1.0
    recall = matched / true if true else 1.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return f"P {precision:.3f} R {recall:.3f} F1 {f1:.3f} ({true} true, {found} found)"


def ms(values: list[float], q: float) -> str:
    return f"{1000 * float(np.percentile(values, q)):.0f}" if values else "-"


def pause_scores(symbolizer, items, snr: float, folder: Path, transcript: bool) -> str:
    found = true = matched = 0
    onset, offset = [], []
    for k, (path, text, truth) in enumerate(items):
        clean, rate = sf.read(path, dtype="float32")
        noisy = folder / f"n{k}_{snr}.wav"
        sf.write(noisy, with_noise(clean, snr, seed=k), rate)
        request = AudioRequest(noisy, text if transcript else None)
        g = next(analyze_many(symbolizer, [request], errors="return"))
        true += len(truth)
        if isinstance(g, Exception):
            print(f"    {path.name}: {g}")
            continue
        pauses = [(p.start, p.end) for p in g.audio.pauses if p.kind == "silent"]
        found += len(pauses)
        for a, b in truth:
            hits = [(s, e) for s, e in pauses if s < b and e > a]
            if hits:
                matched += 1
                s, e = min(hits, key=lambda h: abs(h[0] - a))
                onset.append(abs(s - a))
                offset.append(abs(e - b))
    return (
        f"{snr:>4.0f} dB: onset error median {ms(onset, 50)} ms, p90 {ms(onset, 90)} ms; offset median "
        f"{ms(offset, 50)} ms, p90 {ms(offset, 90)} ms; {prf(matched, found, true)}"
    )


# -- fillers and wrong transcripts ---------------------------------------------------------------------------
def filler_items(n: int, voice: str, folder: Path) -> list[tuple[np.ndarray, int, str, str, list]]:
    """(audio, rate, transcript without the filler, with it, [true filler interval]) per utterance."""
    items = []
    for k in range(n):
        rng = random.Random(40_000_000 + k)
        symbols = [rng.choice(("U", "L", "R", "D")) for _ in range(rng.randint(2, 4))]
        text = realize(symbols, CuePlan(landmarks=0.3, hedge=0.2), rng, voice=rng.choice(VOICES)).text
        words = text.split()
        at = rng.randrange(1, len(words)) if k % 4 != 3 and len(words) > 1 else None
        filler = rng.choice(FILLERS) if at else None
        parts = [" ".join(words[:at]), filler, " ".join(words[at:])] if at else [text]
        pieces, truth, t, rate = [np.zeros(4410, np.float32)], [], 0.2, 22050
        for j, part in enumerate(parts):
            samples, rate = speak(html.escape(part), folder / "part.wav", voice)
            samples = trimmed(samples, -40.0)
            if j:
                gap = rng.uniform(0.03, 0.25)
                pieces.append(np.zeros(int(gap * rate), np.float32))
                t += int(gap * rate) / rate
            if j == 1:
                truth.append((t, t + len(samples) / rate))
            pieces.append(samples)
            t += len(samples) / rate
        pieces.append(np.zeros(4410, np.float32))
        written = " ".join([*words[:at], filler, *words[at:]]) if at else text
        items.append((np.concatenate(pieces), rate, text, written, truth))
    return items


def filler_scores(symbolizer, items, snr: float, written: bool) -> str:
    found = true = matched = 0
    onset = []
    for k, (audio, rate, text, with_filler, truth) in enumerate(items):
        request = AudioRequest((with_noise(audio, snr, seed=k), rate), with_filler if written else text)
        g = next(analyze_many(symbolizer, [request], errors="return"))
        true += len(truth)
        if isinstance(g, Exception):
            continue
        heard = [(p.start, p.end) for p in g.audio.pauses if p.kind == "filled"]
        found += len(heard)
        for a, b in truth:
            hits = [s for s, e in heard if s < b and e > a]
            if hits:
                matched += 1
                onset.append(min(abs(s - a) for s in hits))
    return f"{snr:>4.0f} dB: {prf(matched, found, true)}; onset error median {ms(onset, 50)} ms"


def wrong_transcripts(symbolizer, items, snr: float) -> str:
    swap = {"left": "right", "right": "left"}
    counts: dict[str, list[int]] = {}  # kind -> [refused, noted, passed]
    for k, (audio, rate, text, _, _) in enumerate(items):
        words = text.split()
        j = next((i for i, w in enumerate(words) if w.strip(".,?!").lower() in swap), None)
        one_word = None
        if j is not None:
            one_word = " ".join([*words[:j], swap[words[j].strip(".,?!").lower()], *words[j + 1 :]])
        samples = with_noise(audio, snr, seed=k)
        for kind, transcript in (
            ("its own", text),
            ("the next recording's", items[(k + 1) % len(items)][2]),
            ("a short phrase", SHORT_PHRASES[k % len(SHORT_PHRASES)]),
            ("one left/right swapped", one_word),
        ):
            if transcript is None:
                continue
            g = next(
                analyze_many(symbolizer, [AudioRequest((samples, rate), transcript)], errors="return")
            )
            outcome = (
                0
                if isinstance(g, Exception)
                else 1
                if any("this recording's" in n for n in g.audio.notes)
                else 2
            )
            counts.setdefault(kind, [0, 0, 0])[outcome] += 1
    return "; ".join(f"{kind}: {r} refused, {n} noted, {p} passed" for kind, (r, n, p) in counts.items())


# -- cold start ----------------------------------------------------------------------------------------------
def cold_start(folder: Path, runs: int) -> None:
    clean, rate = speak(FIVE_S_TEXT.replace("hall", 'hall <break time="800ms"/>'), folder / "five.wav")
    sf.write(folder / "five_n.wav", with_noise(clean, 30), rate)
    exe = shutil.which("lang2sym") or str(Path(sys.executable).with_name("lang2sym"))
    args = ["analyze", str(folder / "five_n.wav"), "--transcript", FIVE_S_TEXT, "--format", "json"]
    # lang2sym hides torch from thinc while spaCy loads (lang2sym/pipeline/_spacy.py); the plain spaCy
    # baseline pays for torch's import whenever torch is installed (the sim extra), so the fair floor hides it
    # too
    baseline = "import spacy; spacy.blank('en')"
    print(f"cold start (whole process, median of {runs}; {load()}):")
    rows = (
        (f"`lang2sym analyze` {len(clean) / rate:.1f} s file --transcript", [exe, *args]),
        (f'`python -c "{baseline}"`', [sys.executable, "-c", baseline]),
        ("the same with torch hidden, as lang2sym does", [sys.executable, "-c", HIDE_TORCH + baseline]),
        ("`lang2sym analyze --help`", [exe, "analyze", "--help"]),
    )
    times = [(name, process_time(cmd, runs)) for name, cmd in rows]
    spacy, hidden = times[1][1], times[2][1]
    for name, (wall, cpu) in times:
        ratio = f"x spaCy: CPU {cpu / spacy[1]:.2f}, torch hidden {cpu / hidden[1]:.2f}"
        print(f"  {name:<48} wall {wall:.2f} s  CPU {cpu:.2f} s  ({ratio})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pause-n", type=int, default=30)
    parser.add_argument("--filler-n", type=int, default=40)
    parser.add_argument("--dev-n", type=int, default=80)
    parser.add_argument("--wer-n", type=int, default=50)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument(
        "--lm-study", action="store_true", help="also the LM/decoder variants on the dev sets"
    )
    args = parser.parse_args()
    print(f"machine: {machine()}; {datetime.datetime.now():%Y-%m-%d %H:%M}; {load()}")
    symbolizer = Symbolizer()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        speed(symbolizer, folder, args.runs)
        start_up(args.runs)
        cold_start(folder, args.runs)
        first_pass(30, folder)
        fallbacks = FallbackCounter()
        items = pause_set(args.pause_n, folder)
        for transcript, name in ((True, "alignment"), (False, "recognition")):
            print(f"silent pauses >= {MIN_PAUSE} s, {name} path, {len(items)} utterances (voice en):")
            for snr in (20, 10):
                print("  " + pause_scores(symbolizer, items, snr, folder, transcript))
                if transcript:
                    print(f"    ({fallbacks.take()} of {len(items)} alignments needed the lenient fallback)")
        for voice in ("en-us", "en"):
            fillers = filler_items(args.filler_n, voice, folder)
            print(f"filled pauses, alignment path, {len(fillers)} utterances, voice {voice}:")
            for written in (False, True):
                for snr in (20, 10):
                    label = "in the transcript" if written else "not in the transcript"
                    print(f"  filler {label:<21} {filler_scores(symbolizer, fillers, snr, written)}")
                    print(
                        f"    ({fallbacks.take()} of {len(fillers)} alignments needed the lenient fallback)"
                    )
            for snr in (20, 10):
                print(f"  transcripts at {snr} dB: {wrong_transcripts(symbolizer, fillers, snr)}")
            fallbacks.take()
        audio_wer.run(args.dev_n, args.wer_n, args.lm_study, False, folder)


if __name__ == "__main__":
    main()
