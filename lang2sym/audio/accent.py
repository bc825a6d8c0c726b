"""Non-rhotic (British-style) pronunciation variants of the dictionary's American English pronunciations.

The shipped dictionary (CMUdict) is rhotic: it writes an /r/ wherever the spelling has one. A non-rhotic
speaker (most of England, Wales, Australia, New Zealand, South Africa; espeak-ng's default voice) says no
/r/ unless a vowel follows it: "floor" is F L AO, "corner" K AO N AH, but "corridor" keeps the /r/ before
its vowel. Giving the recogniser both forms of each word cut espeak-ng's British voice's test WER from 0.217
to 0.196, at a cost of 0.008 on the American voice (docs/audio.md). The rule works on phones, so it covers
every word the dictionary has, and it knows nothing of word boundaries: a linking /r/ ("far away") is the
rhotic form.
"""

from __future__ import annotations

#: The dictionary's vowels (it writes no stress marks).
VOWELS = frozenset(("AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"))
#: Short vowels that glide to a schwa where an /r/ was dropped: "here" HH IH AH, "there" DH EH AH,
#: "tour" T UH AH (the centring diphthongs of non-rhotic English).
_CENTRING = frozenset(("IH", "EH", "UH"))


def non_rhotic(phones: str) -> str:
    """``phones`` as a non-rhotic speaker says them.

    An /r/ after a vowel and not before one is dropped (after IH, EH, UH it leaves a schwa, AH); the
    r-coloured vowel ER not before a vowel becomes AH. The dictionary has no stress marks, so stressed ER
    ("turn", British /ɜː/) gets AH too, the nearest vowel the acoustic model has. Before a vowel ("every"
    EH V ER IY, "corridor" K AO R IH D ER) the /r/ stays.
    """
    said = phones.split()
    out: list[str] = []
    for i, phone in enumerate(said):
        vowel_next = i + 1 < len(said) and said[i + 1] in VOWELS
        if phone == "ER" and not vowel_next:
            out.append("AH")
        elif phone == "R" and out and out[-1] in VOWELS and not vowel_next:
            if out[-1] in _CENTRING:
                out.append("AH")
        else:
            out.append(phone)
    return " ".join(out)


def with_non_rhotic(pronunciations: tuple[str, ...]) -> tuple[str, ...]:
    """``pronunciations`` (in order), then each one's non-rhotic form that is not already among them."""
    out = list(pronunciations)
    for phones in pronunciations:
        variant = non_rhotic(phones)
        if variant not in out:
            out.append(variant)
    return tuple(out)
