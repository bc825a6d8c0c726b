"""Recognition WER of the audio front end's route LM, against the general LM, and the LM/decoder study.

    python benchmarks/audio_wer.py [--dev-n 80] [--wer-n 50] [--lm-study] [--compare]

(``benchmarks/audio.py`` runs the WER part too.) Realizer texts spoken by espeak-ng at 30 dB SNR: dev seeds
from 11,000,000 (the LM and decoder settings were chosen on these), test seeds from 10,000,000 (not used
for any choice). The LM text is seeds 0..19,999 of the same generator, so the test is in-domain: the
share of test sentences that occur verbatim in the LM text is printed, and the WER on the others. Voices:
en-us (American English, like the acoustic model) and en (espeak's default, British). Words are compared
in the LM's written form (``domain_lm.lm_words``: filler homophones one way, "no-no" as "no no"); "as
spelled" compares them as the realizer spells them; "no fillers" drops every filler from both sides.
``--lm-study`` decodes the dev sets with each LM and decoder variant that was tried; ``--compare`` decodes
every set with the recognizer before and after the LM filter and the non-rhotic variants (each alone too).
"""

from __future__ import annotations

import argparse
import html
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile as sf

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from audio_helpers import espeak, with_noise  # noqa: E402

from lang2sym.audio.domain_lm import (  # noqa: E402
    SENTENCES,
    corpus,
    lexicon_phrases,
    lm_words,
    realizer_sentence,
)
from lang2sym.audio.reading import load_audio  # noqa: E402
from lang2sym.audio.recognize import recognize  # noqa: E402
from lang2sym.audio.transcript import normalize  # noqa: E402

ALL_FILLERS = {"uh", "um", "er", "erm", "eh", "ah", "hmm", "mm", "uhm", "uhh", "umm", "err"}
WER_VOICES = ("en-us", "en")


def load() -> str:
    return "load average {:.1f} / {:.1f} / {:.1f} (1 / 5 / 15 min)".format(*os.getloadavg())


def wer_set(base: int, n: int, voice: str, folder: Path) -> list[tuple[str, np.ndarray]]:
    out = []
    for k in range(n):
        text = realizer_sentence(base + k)
        clean, rate = sf.read(espeak(html.escape(text), folder / "w.wav", voice), dtype="float32")
        out.append((text, load_audio((with_noise(clean, 30, seed=k), rate)).samples))
    return out


def edit_distance(a: list[str], b: list[str]) -> int:
    row = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, y in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (x != y))
    return row[-1]


def wer_of(decode, items, lm_lines: set[str]) -> dict[str, float]:
    sums = dict.fromkeys(("e", "n", "e_sp", "n_sp", "e_nf", "n_nf", "e_out", "n_out"), 0)
    cpu = 0.0
    for text, samples in items:
        start = time.process_time()
        hyp = " ".join(decode(samples))
        cpu += time.process_time() - start
        ref, got = lm_words(text), lm_words(hyp)
        e = edit_distance(ref, got)
        sums["e"], sums["n"] = sums["e"] + e, sums["n"] + len(ref)
        if " ".join(ref) not in lm_lines:
            sums["e_out"], sums["n_out"] = sums["e_out"] + e, sums["n_out"] + len(ref)
        sums["e_sp"] += edit_distance(normalize(text), normalize(hyp))
        sums["n_sp"] += len(normalize(text))
        ref_nf, got_nf = [w for w in ref if w not in ALL_FILLERS], [w for w in got if w not in ALL_FILLERS]
        sums["e_nf"], sums["n_nf"] = sums["e_nf"] + edit_distance(ref_nf, got_nf), sums["n_nf"] + len(ref_nf)
    seconds = sum(len(s) for _, s in items) / 16_000
    return {
        "wer": sums["e"] / sums["n"],
        "spelled": sums["e_sp"] / sums["n_sp"],
        "no fillers": sums["e_nf"] / sums["n_nf"],
        "out of LM": sums["e_out"] / max(1, sums["n_out"]),
        "words": sums["n"],
        "cpu rtf": cpu / seconds,
    }


def show_wer(name: str, r: dict[str, float]) -> None:
    print(
        f"  {name:<34} WER {r['wer']:.3f}  as spelled {r['spelled']:.3f}  no fillers {r['no fillers']:.3f}  "
        f"out-of-LM sentences {r['out of LM']:.3f}  ({r['words']} words, CPU {r['cpu rtf']:.3f} x real time)"
    )


def show_pooled(results: dict[str, dict[str, float]]) -> None:
    """The WER of every voice's words together, per set kind (dev, test)."""
    for kind in sorted({name.split()[0] for name in results}):
        parts = [r for name, r in results.items() if name.split()[0] == kind]
        errors, words = sum(r["wer"] * r["words"] for r in parts), sum(r["words"] for r in parts)
        print(f"    {kind}, all voices pooled: WER {errors / words:.3f} ({words} words)")


def general_decoder():
    from pocketsphinx import Decoder, get_model_path

    from lang2sym.audio import sphinx

    decoder = Decoder(
        lm=str(Path(get_model_path()) / "en-us" / "en-us.lm.bin"), loglevel="FATAL", dither=True
    )
    return lambda samples: [w.word for w in sphinx.decode(decoder, samples) or []]


def wer(sets: dict[str, list], lm_lines: set[str]) -> None:
    domain = lambda samples: [h.word for h in recognize(samples).heard]  # noqa: E731
    print(f"recognition WER (espeak-ng at 30 dB SNR; LM from seeds 0..{SENTENCES - 1}; {load()}):")
    results = {}
    for name, items in sets.items():
        verbatim = sum(" ".join(lm_words(t)) in lm_lines for t, _ in items)
        results[name] = wer_of(domain, items, lm_lines)
        show_wer(f"{name}, domain LM", results[name])
        print(f"    ({verbatim}/{len(items)} of these sentences occur verbatim in the LM text)")
    show_pooled(results)
    general = general_decoder()
    for name, items in sets.items():
        if name.startswith("test"):
            show_wer(f"{name}, general LM", wer_of(general, items, lm_lines))


# -- the LM and decoder study (dev sets only) ----------------------------------------------------------------
#: Hand-written pronunciations of the LM words the dictionary lacks (a study row; not used by lang2sym).
MISSING_WORDS = {"erm": "ER M", "ensuite": "AA N S W IY T", "gowning": "G AW N IH NG", "icu": "AY S IY Y UW"}
MISSING_WORDS["newsagent"] = "N UW Z EY JH AH N T"


def trim(samples: np.ndarray, margin: float = 0.2) -> np.ndarray:
    """``samples`` without leading and trailing quiet (the pause detector's threshold) beyond ``margin``."""
    from lang2sym.audio.pauses import energy

    level = energy(samples)
    loud = np.flatnonzero(level.db > level.threshold)
    if not len(loud):
        return samples
    start = max(0, int((level.time(loud[0]) - margin) * 16_000))
    return samples[start : int((level.time(loud[-1]) + margin) * 16_000)]


def binary_lm(arpa_writer, stem: Path) -> str:
    """The binary LM that ``arpa_writer`` writes in ARPA form, as ``stem.arpa.bin``."""
    from pocketsphinx import Config, LogMath, NGramModel

    arpa = stem.with_suffix(".arpa")
    with open(arpa, "w", encoding="utf-8") as f:
        arpa_writer(f)
    NGramModel(Config(), LogMath(), str(arpa)).write(str(arpa) + ".bin")
    return str(arpa) + ".bin"


# -- old against new: this round's two changes, on dev and test ----------------------------------------------
def route_decoder(lines: list[str], variants: bool, stem: Path):
    """A recognizer like :func:`recognize`'s on the LM of ``lines``, with or without non-rhotic variants."""
    from pocketsphinx import Decoder

    from lang2sym.audio import sphinx
    from lang2sym.audio.domain_lm import dictionary_text
    from lang2sym.audio.kneser_ney import KneserNey

    model = KneserNey(line.split() for line in lines)
    Path(f"{stem}.dict").write_text(dictionary_text(model.vocabulary, variants), encoding="utf-8")
    lm = binary_lm(model.write_arpa, stem)
    decoder = Decoder(lm=lm, dict=f"{stem}.dict", dither=True, seed=1, loglevel="FATAL")
    return lambda samples: [w.word for w in sphinx.decode(decoder, samples) or []]


def compare(sets: dict[str, list], lm_lines: set[str], folder: Path) -> None:
    """Before (c4b7d71) against now, each change alone, every decoder fresh and fed the sets in one order."""
    from lang2sym.audio.domain_lm import lexicon_phrases, pronounceable_phrases

    sentences = [" ".join(lm_words(realizer_sentence(s))) for s in range(SENTENCES)]
    every = sentences + [" ".join(lm_words(p)) for p in lexicon_phrases()]
    said = sentences + [" ".join(lm_words(p)) for p in pronounceable_phrases()]
    rows = [
        ("before: every lexicon phrase, CMUdict", every, False),
        ("unpronounceable phrases dropped", said, False),
        ("non-rhotic variants alone", every, True),
        ("both (now)", said, True),
    ]
    print(f"old against new on dev and test ({load()}):")
    for k, (name, lines, variants) in enumerate(rows):
        decode = route_decoder([line for line in lines if line], variants, folder / f"cmp{k}")
        results = {set_name: wer_of(decode, items, lm_lines) for set_name, items in sets.items()}
        for set_name, r in results.items():
            show_wer(f"{name} | {set_name}", r)
        show_pooled(results)
    print(f"  ({load()})")


def lm_study(sets: dict[str, list], lm_lines: set[str], folder: Path) -> None:
    from pocketsphinx import Decoder
    from pocketsphinx.lm import ArpaBoLM

    from lang2sym.audio import sphinx
    from lang2sym.audio.domain_lm import dictionary_for, model_path
    from lang2sym.audio.kneser_ney import KneserNey

    def binary(arpa_writer, name: str) -> str:
        return binary_lm(arpa_writer, folder / name)

    def arpabo(text: str, discount: float):
        model = ArpaBoLM(text=text, add_start=True, discount_mass=discount)
        model.compute()
        return model.write

    def kneser_ney(n: int):
        return KneserNey(" ".join(lm_words(realizer_sentence(s))).split() for s in range(n)).write_arpa

    now = {"lm": str(model_path()), "dict": str(dictionary_for(model_path()))}
    old_text = [
        " ".join(normalize(t)) for t in [*map(realizer_sentence, range(SENTENCES)), *lexicon_phrases()]
    ]
    new_text = corpus()
    lw = {"lw": 6.5, "fwdflatlw": 8.5, "bestpathlw": 9.5}
    rows = [  # (name, decoder settings, words to add, trim the audio)
        (
            "before: ArpaBoLM 0.5, spelled text",
            {"lm": binary(arpabo("\n".join(old_text), 0.5), "old")},
            {},
            0,
        ),
        ("ArpaBoLM 0.5, LM text as decoded", {"lm": binary(arpabo(new_text, 0.5), "a5")}, {}, 0),
        ("ArpaBoLM 0.1", {"lm": binary(arpabo(new_text, 0.1), "a1")}, {}, 0),
        ("Kneser-Ney (now)", now, {}, 0),
        ("Kneser-Ney, 5,000 sentences", {"lm": binary(kneser_ney(5000), "kn5")}, {}, 0),
        ("Kneser-Ney, 60,000 sentences", {"lm": binary(kneser_ney(60000), "kn60")}, {}, 0),
        ("Kneser-Ney, language weights x 1.3", {**now, **{k: v * 1.3 for k, v in lw.items()}}, {}, 0),
        ("Kneser-Ney, language weights x 0.7", {**now, **{k: v * 0.7 for k, v in lw.items()}}, {}, 0),
        ("Kneser-Ney, wip 0.2", {**now, "wip": 0.2}, {}, 0),
        ("Kneser-Ney, silprob 0.1", {**now, "silprob": 0.1}, {}, 0),
        ("Kneser-Ney, beams 1e-60/1e-40", {**now, "beam": 1e-60, "pbeam": 1e-60, "wbeam": 1e-40}, {}, 0),
        ("Kneser-Ney, remove_noise", {**now, "remove_noise": True}, {}, 0),
        ("Kneser-Ney, leading/trailing quiet trimmed", now, {}, 1),
        ("Kneser-Ney + the 5 missing words", now, MISSING_WORDS, 0),
    ]
    print(f"LM and decoder study on the dev sets ({load()}):")
    for name, settings, words, trimmed in rows:
        decoder = Decoder(dither=True, seed=1, loglevel="FATAL", **settings)
        for k, (word, phones) in enumerate(words.items()):
            decoder.add_word(word, phones, k == len(words) - 1)  # the last one rebuilds the search

        def decode(samples, d=decoder, t=trimmed):
            return [w.word for w in sphinx.decode(d, trim(samples) if t else samples) or []]

        for set_name, items in sets.items():
            show_wer(f"{name} | {set_name}", wer_of(decode, items, lm_lines))


def wer_sets(dev_n: int, test_n: int, folder: Path) -> dict[str, list]:
    sets = {}
    for voice in WER_VOICES:
        sets[f"dev {voice}"] = wer_set(11_000_000, dev_n, voice, folder)
        sets[f"test {voice}"] = wer_set(10_000_000, test_n, voice, folder)
    return sets


def run(dev_n: int, test_n: int, study: bool, old_new: bool, folder: Path) -> None:
    lm_lines = set(corpus().splitlines())
    sets = wer_sets(dev_n, test_n, folder)
    wer(sets, lm_lines)
    if old_new:
        compare(sets, lm_lines, folder)
    if study:
        lm_study({k: v for k, v in sets.items() if k.startswith("dev")}, lm_lines, folder)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dev-n", type=int, default=80)
    parser.add_argument("--wer-n", type=int, default=50)
    parser.add_argument(
        "--lm-study", action="store_true", help="also the LM/decoder variants on the dev sets"
    )
    parser.add_argument(
        "--compare", action="store_true", help="also this round's changes, old against new, on every set"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run(args.dev_n, args.wer_n, args.lm_study, args.compare, Path(tmp))


if __name__ == "__main__":
    main()
