"""The recognition path's language model: route guidance as lang2sym's realizer says it, plus the lexicon.

Open recognition with pocketsphinx's general English model gets route talk badly wrong; a trigram model of
the domain gets it mostly right. The model is built in-process from :data:`SENTENCES` realizations (seeds
``0..SENTENCES-1``; benchmarks test on other seeds) and every phrase of the symbolizer's lexicon, smoothed
with Kneser-Ney (:mod:`.kneser_ney`), then kept as a binary file in the user cache directory with a
pronunciation dictionary of just its words (a decoder on the whole dictionary takes 1 s to build, on this
one 0.06 s), each with its non-rhotic variants (:mod:`.accent`), keyed by a hash of everything that went
into them. Building takes a few seconds, once per installation and version.

The model's words are written as the decoder writes them (:func:`lm_words`): lower case, digits as words,
filler spellings the dictionary pronounces alike as one ("umm" is "um"), and a hyphenated word the
dictionary lacks as its parts ("no-no" is "no no"); word error rates are scored on the same form.
"""

from __future__ import annotations

import hashlib
import os
import random
import tempfile
from functools import lru_cache
from importlib import resources
from pathlib import Path

from . import lexicon
from .transcript import normalize

SENTENCES = 20_000
RECIPE = 3  # bump when the text below changes in a way the hash of its inputs cannot see
_SYMBOLS = ("U", "L", "R", "D", "U*")
#: Filler spellings with the same pronunciation in the dictionary as a shorter one: the decoder cannot
#: tell them apart, so the model and the scoring write them one way.
FILLER_SPELLINGS = {"uhh": "uh", "umm": "um", "err": "er"}


def realizer_sentence(seed: int) -> str:
    """One piece of route guidance from the realizer, in a random voice with random cues and places."""
    from lang2sym.realizer import VOICES, CuePlan, realize

    rng = random.Random(seed)
    symbols = [rng.choice(_SYMBOLS) for _ in range(rng.randint(1, 5))]
    plan = CuePlan(
        hesitation=rng.choice((0.0, 0.2, 0.5)),
        hedge=rng.choice((0.0, 0.2, 0.5)),
        repair=rng.choice((0.0, 0.1, 0.3)),
        repetition=rng.choice((0.0, 0.1)),
        landmarks=rng.choice((0.0, 0.3, 0.6)),
    )
    names = _place_names()
    places = {i: [rng.choice(names)] for i in range(len(symbols))}
    return realize(symbols, plan, rng, places=places, voice=rng.choice(VOICES)).text


@lru_cache(maxsize=1)
def _place_names() -> tuple[str, ...]:
    from lang2sym.floorplan import FloorPlan

    folder = resources.files("lang2sym.data").joinpath("floorplans")
    plans = [
        FloorPlan.load(f) for f in sorted(folder.iterdir(), key=lambda f: f.name) if f.name.endswith(".json")
    ]
    return tuple(sorted({place for plan in plans for place in plan.places}))


def lexicon_phrases() -> list[str]:
    """Every word and phrase of the symbolizer's rules (directions, verbs, hedges, fillers, ...)."""
    from lang2sym.rules.ruleset import RuleSet

    return sorted({phrase for rule in RuleSet.default() for phrase in (rule.words or ())})


def pronounceable_phrases() -> list[str]:
    """The lexicon's phrases whose every word (as the decoder writes it) the dictionary can pronounce.

    The others ("n't", "2x", typos the symbolizer tolerates such as "straigt") could never be recognised:
    in the model they would only take probability from the words that can.
    """
    return [p for p in lexicon_phrases() if all(lexicon.pronunciations(w) for w in lm_words(p))]


def lm_words(text: str) -> list[str]:
    """The words of ``text`` as the decoder writes them (see the module docstring)."""
    out: list[str] = []
    for word in normalize(text):
        word = FILLER_SPELLINGS.get(word, word)
        if "-" in word and not lexicon.pronunciations(word):
            parts = [p for p in word.split("-") if p]
            if all(lexicon.pronunciations(p) for p in parts):
                out.extend(parts)
                continue
        out.append(word)
    return out


def corpus() -> str:
    """The language model's text: one normalised sentence a line."""
    lines = [" ".join(lm_words(realizer_sentence(seed))) for seed in range(SENTENCES)]
    lines += [" ".join(lm_words(p)) for p in pronounceable_phrases()]
    return "\n".join(line for line in lines if line) + "\n"


def _key() -> str:
    import pocketsphinx

    from lang2sym import __version__
    from lang2sym.realizer.lexicon import LEXICON_FILE

    digest = hashlib.sha256()
    lexicon = LEXICON_FILE.read_bytes()
    for part in (__version__, str(RECIPE), str(SENTENCES), getattr(pocketsphinx, "__version__", "")):
        digest.update(part.encode() + b"\0")
    digest.update(lexicon)
    digest.update("\n".join(lexicon_phrases()).encode())
    digest.update("\n".join(_place_names()).encode())
    return digest.hexdigest()[:16]


def cache_dir() -> Path:
    """``$LANG2SYM_CACHE``, else ``$XDG_CACHE_HOME/lang2sym``, else ``~/.cache/lang2sym``."""
    if os.environ.get("LANG2SYM_CACHE"):
        return Path(os.environ["LANG2SYM_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "lang2sym"


@lru_cache(maxsize=1)
def model_path() -> Path:
    """The binary domain LM, built on first use and cached (in a temp dir if the cache is read-only); its
    dictionary is :func:`dictionary_for` of it."""
    name = f"route-lm-{_key()}.lm.bin"
    for folder in (cache_dir(), Path(tempfile.gettempdir()) / f"lang2sym-{os.getuid()}"):
        path = folder / name
        if path.is_file() and dictionary_for(path).is_file():
            return path
        try:
            folder.mkdir(parents=True, exist_ok=True)
            _build(path)
            return path
        except OSError:
            continue
    raise OSError("cannot write the domain language model to the cache or the temp directory")


def dictionary_for(model: Path) -> Path:
    """The pronunciation dictionary of the model's words, next to it."""
    return model.with_name(model.name.removesuffix(".lm.bin") + ".dict")


def dictionary_text(words: list[str], variants: bool = True) -> str:
    """The decoder's dictionary of ``words``: the shipped pronunciations and (``variants``) their
    non-rhotic forms. Words the dictionary lacks (a few place names and "erm" in the realizer's text) are
    left out: they stay in the model, unused by the decoder."""
    from .accent import with_non_rhotic

    lines = []
    for word in words:
        said = lexicon.pronunciations(word)
        for k, phones in enumerate(with_non_rhotic(said) if variants else said):
            lines.append(f"{word if k == 0 else f'{word}({k + 1})'} {phones}\n")
    return "".join(lines)


def _build(path: Path) -> None:
    from pocketsphinx import Config, LogMath, NGramModel

    from .kneser_ney import KneserNey

    model = KneserNey(line.split() for line in corpus().splitlines())
    fd, tmp_arpa = tempfile.mkstemp(suffix=".arpa", dir=path.parent)
    tmp_bin, tmp_dict = f"{tmp_arpa}.bin", f"{tmp_arpa}.dict"
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            model.write_arpa(f)
        Path(tmp_dict).write_text(dictionary_text(model.vocabulary), encoding="utf-8")
        NGramModel(Config(), LogMath(), tmp_arpa).write(tmp_bin)
        # atomic, dictionary first: a concurrent process sees a whole model and its dictionary, or none
        os.replace(tmp_dict, dictionary_for(path))
        os.replace(tmp_bin, path)
    finally:
        for tmp in (tmp_arpa, tmp_bin, tmp_dict):
            Path(tmp).unlink(missing_ok=True)
