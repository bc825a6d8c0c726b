"""Recognition WER of the audio front end's route LM, against the general LM, and the LM/decoder study.

    python benchmarks/audio_wer.py [--dev-n 80] [--wer-n 50] [--lm-study]

(``benchmarks/audio.py`` runs the WER part too.) Realizer texts spoken by espeak-ng at 30 dB SNR: dev seeds
from 11,000,000 (the LM and decoder settings were chosen on these), test seeds from 10,000,000 (not used
for any choice). The LM text is seeds 0..19,999 of the same generator, so the test is in-domain: the
share of test sentences that occur verbatim in the LM text is printed, and the WER on the others. Voices:
en-us (American English, like the acoustic model) and en (espeak's default, British). Words are compared
in the LM's written form (``domain_lm.lm_words``: filler homophones one way, "no-no" as "no no"); "as
spelled" compares them as the realizer spells them; "no fillers" drops every filler from both sides.
``--lm-study`` decodes the dev sets with each LM and decoder variant that was tried.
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


def general_decoder():
    from pocketsphinx import Decoder, get_model_path

    from lang2sym.audio import sphinx

    decoder = Decoder(
        lm=str(Path(get_model_path()) / "en-us" / "en-us.lm.bin"), loglevel="FATAL", dither=True
    )
    return lambda samples: [w.word for w in sphinx.decode(decoder, samples) or []]


def wer(sets: dict[str, list], lm_lines: set[str]) -> None:
    domain = lambda samples: [h.word for h in recognize(samples)]  # noqa: E731
    print(f"recognition WER (espeak-ng at 30 dB SNR; LM from seeds 0..{SENTENCES - 1}; {load()}):")
    for name, items in sets.items():
        verbatim = sum(" ".join(lm_words(t)) in lm_lines for t, _ in items)
        show_wer(f"{name}, domain LM", wer_of(domain, items, lm_lines))
        print(f"    ({verbatim}/{len(items)} of these sentences occur verbatim in the LM text)")
    general = general_decoder()
    for name, items in sets.items():
        if name.startswith("test"):
            show_wer(f"{name}, general LM", wer_of(general, items, lm_lines))


# -- the LM and decoder study (dev sets only) ----------------------------------------------------------------
#: Hand-written pronunciations of the LM words the dictionary lacks (a study row; not used by lang2sym).
MISSING_WORDS = {"erm": "ER M", "ensuite": "AA N S W IY T", "gowning": "G AW N IH NG", "icu": "AY S IY Y UW"}
MISSING_WORDS["newsagent"] = "N UW Z EY JH AH N T"
_VOWELS = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"}


def non_rhotic(phones: str) -> str:
    """A British (non-rhotic) variant: no /r/ after a vowel unless a vowel follows ("corridor" K AO R IH D
    AO), ER as AH; after IH, EH, UH the /r/ becomes a schwa ("here" HH IH AH)."""
    out: list[str] = []
    said = phones.split()
    for i, phone in enumerate(said):
        vowel_next = i + 1 < len(said) and said[i + 1] in _VOWELS
        if phone == "ER" and not vowel_next:
            out.append("AH")
        elif phone == "R" and out and out[-1] in _VOWELS and not vowel_next:
            out += ["AH"] if out[-1] in ("IH", "EH", "UH") else []
        else:
            out.append(phone)
    return " ".join(out)


def british_variants(words: set[str]) -> dict[str, str]:
    from lang2sym.audio.lexicon import pronunciations

    variants = {}
    for word in sorted(words):
        said = list(pronunciations(word))
        for phones in list(said):
            variant = non_rhotic(phones)
            if variant not in said:
                said.append(variant)
                variants[f"{word}({len(said)})"] = variant
    return variants


def trim(samples: np.ndarray, margin: float = 0.2) -> np.ndarray:
    """``samples`` without leading and trailing quiet (the pause detector's threshold) beyond ``margin``."""
    from lang2sym.audio.pauses import energy

    level = energy(samples)
    loud = np.flatnonzero(level.db > level.threshold)
    if not len(loud):
        return samples
    start = max(0, int((level.time(loud[0]) - margin) * 16_000))
    return samples[start : int((level.time(loud[-1]) + margin) * 16_000)]


def lm_study(sets: dict[str, list], lm_lines: set[str], folder: Path) -> None:
    from pocketsphinx import Config, Decoder, LogMath, NGramModel
    from pocketsphinx.lm import ArpaBoLM

    from lang2sym.audio import sphinx
    from lang2sym.audio.domain_lm import dictionary_for, model_path
    from lang2sym.audio.kneser_ney import KneserNey

    def binary(arpa_writer, name: str) -> str:
        arpa = folder / f"{name}.arpa"
        with open(arpa, "w", encoding="utf-8") as f:
            arpa_writer(f)
        NGramModel(Config(), LogMath(), str(arpa)).write(str(arpa) + ".bin")
        return str(arpa) + ".bin"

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
    vocabulary = {w for line in new_text.splitlines() for w in line.split()}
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
        ("Kneser-Ney + non-rhotic variants", now, british_variants(vocabulary), 0),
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


def run(dev_n: int, test_n: int, study: bool, folder: Path) -> None:
    lm_lines = set(corpus().splitlines())
    sets = wer_sets(dev_n, test_n, folder)
    wer(sets, lm_lines)
    if study:
        lm_study({k: v for k, v in sets.items() if k.startswith("dev")}, lm_lines, folder)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dev-n", type=int, default=80)
    parser.add_argument("--wer-n", type=int, default=50)
    parser.add_argument(
        "--lm-study", action="store_true", help="also the LM/decoder variants on the dev sets"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run(args.dev_n, args.wer_n, args.lm_study, Path(tmp))


if __name__ == "__main__":
    main()
