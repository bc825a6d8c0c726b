# cython: language_level=3, boundscheck=False, wraparound=False
"""The two reads of a spaCy Doc that the token features make, straight from the Doc's C structs.

``doc.to_array([ORTH, SPACY, IDX, SENT_START]).T.tolist()`` and ``doc.has_annotation("SENT_START")`` cost a
fixed few microseconds a call in numpy and argument handling, which was 9% of the whole pipeline's time. The
struct layout comes from the spaCy this was built against (``SPACY_VERSION``), so :mod:`lang2sym.pipeline.features`
uses these functions only when that is the spaCy that runs, and ``doc.to_array`` otherwise.
"""

from spacy.tokens.doc cimport Doc
from spacy.typedefs cimport attr_t

cdef extern from *:
    """
    #ifndef LANG2SYM_SPACY_VERSION
    #define LANG2SYM_SPACY_VERSION ""
    #endif
    """
    const char* LANG2SYM_SPACY_VERSION

#: the spaCy version whose headers this was compiled with
SPACY_VERSION = LANG2SYM_SPACY_VERSION.decode("ascii")


def columns(Doc doc):
    """``[orths, spaces, starts, sent_starts]``, each a list with one item per token: what
    ``doc.to_array([ORTH, SPACY, IDX, SENT_START]).T.tolist()`` gives (a sentence start of -1 reads as
    2**64 - 1, as in that unsigned array)."""
    cdef int i
    cdef int n = doc.length
    orths, spaces, starts, opens = [], [], [], []
    for i in range(n):
        orths.append(doc.c[i].lex.orth)
        spaces.append(1 if doc.c[i].spacy else 0)
        starts.append(doc.c[i].idx)
        opens.append(<attr_t>doc.c[i].sent_start)
    return [orths, spaces, starts, opens]


def has_sentences(Doc doc):
    """``doc.has_annotation("SENT_START")``: any token but the first has its sentence start set (a Doc
    of 0 or 1 tokens, or with a ``sents`` hook, always has)."""
    cdef int i
    if doc.length <= 1 or "sents" in doc.user_hooks:
        return True
    for i in range(1, doc.length):
        if doc.c[i].sent_start != 0:
            return True
    return False
