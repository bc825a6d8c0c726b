"""The engine's parts on their own: token features, the Doc contract, the sentence scanner, the sentence
passes, each repair shape and the assembler, each called directly (not only through the Symbolizer); and the
whole of it from two threads at once."""

from concurrent.futures import ThreadPoolExecutor
from itertools import combinations_with_replacement

import pytest
import spacy
from golden_outputs import golden_record, load, own_inputs
from spacy.attrs import IDX, ORTH, SENT_START, SPACY

from lang2sym.disfluency.base import RawCue, covered, word_indices
from lang2sym.disfluency.repair_context import RepairContext, RepairWords, next_same
from lang2sym.disfluency.repair_cutoff import cutoffs
from lang2sym.disfluency.repair_repetition import repetitions
from lang2sym.disfluency.repair_rough_copy import rough_copies
from lang2sym.disfluency.repair_terms import editing_term_repairs
from lang2sym.pipeline import extensions
from lang2sym.pipeline.features import TokenFeatures, features
from lang2sym.rules.lexicon import BIT, PUNCT, WH
from lang2sym.symbolizer import passes
from lang2sym.symbolizer.assemble import Assembler
from lang2sym.symbolizer.classes import GrammarWords
from lang2sym.symbolizer.component import squeeze
from lang2sym.symbolizer.parser import DirectionParser
from lang2sym.symbolizer.scan import RULES, RuleDispatch, SentenceScanner, apply_rule
from lang2sym.symbolizer.segments import Phrase, Segment
from lang2sym.trust import CUE_TYPES, TrustConfig, symbol_confidence


@pytest.fixture(scope="module")
def lexicon(nlp):
    return nlp.get_pipe("lang2sym_symbolizer").lexicon


@pytest.fixture(scope="module")
def feats(nlp, lexicon):
    return lambda text: TokenFeatures(nlp.make_doc(text), lexicon)


# -- token features --------------------------------------------------------------------------------
def test_token_features_hold_the_masks_of_each_word(feats):
    f = feats("Go left, uh, what now?")
    assert f.norms == ["go", "left", ",", "uh", ",", "what", "now", "?"]
    assert f.masks[1] & BIT["direction"] and f.masks[3] & BIT["filler"] and f.masks[5] & WH
    assert f.masks[2] & PUNCT and not f.masks[1] & PUNCT
    assert f.present & BIT["filler"] and not f.present & BIT["cutoff"]
    assert f.heads[0] & BIT["turn_around"]  # "go back" starts with "go"
    assert f.text == "Go left, uh, what now?" and f.chars(1, 2) == (3, 7)


def test_features_are_built_once_and_again_when_the_doc_gets_sentences(nlp, lexicon):
    doc = nlp.make_doc("Turn left. Go straight")
    first = features(doc, lexicon)
    assert features(doc, lexicon) is first and first.own_sentences and first.sent_start[-1] == 3
    doc[2].is_sent_start = False
    doc[3].is_sent_start = False  # now the Doc says: one sentence
    again = features(doc, lexicon)
    assert again is not first and again.sent_start == [0, 0, 0, 0, 0]


# -- the Doc contract ---------------------------------------------------------------------------------
def test_fields_are_registered_and_get_put_use_the_slot_of_doc_underscore():
    doc = spacy.blank("en")("go left")
    for name in extensions.FIELDS:
        assert spacy.tokens.Doc.has_extension(name) and getattr(doc._, name) is None
    extensions.put(doc, extensions.HESITATIONS, ["x"])
    assert doc._.l2s_hesitations == ["x"]
    doc._.l2s_repairs = ["y"]
    assert extensions.get(doc, extensions.REPAIRS) == ["y"]
    doc._.l2s_scope_cues = ["z"]
    assert extensions.get(doc, extensions.SCOPE_CUES) == ["z"]
    assert not spacy.tokens.Doc.has_extension("l2s_hedges")  # the old name is gone


def _reads(doc):
    return doc.to_array([ORTH, SPACY, IDX, SENT_START]).T.tolist() if len(doc) else [[], [], [], []]


def test_the_doc_reads_are_spacys(nlp):
    """What the features read of a Doc (straight from spaCy's structs when the compiled engine runs, else
    through doc.to_array) is what spaCy's own calls give: on the dataset's texts, with and without
    sentences, with sentence starts set by hand, and on Docs of 0 and 1 tokens."""
    from lang2sym import datasets
    from lang2sym.pipeline.features import doc_columns, has_sentences

    sentencizer = spacy.blank("en")
    sentencizer.add_pipe("sentencizer")
    docs = [nlp.make_doc(e["text"]) for e in list(datasets.iter_entries())[:400]]
    docs += [sentencizer(e["text"]) for e in list(datasets.iter_entries())[:100]]
    by_hand = nlp.make_doc("turn left then go straight")
    by_hand[3].is_sent_start = True
    docs += [by_hand, nlp.make_doc(""), nlp.make_doc("left"), nlp.make_doc("  go\n\nleft  ")]
    for doc in docs:
        assert doc_columns(doc) == _reads(doc), doc.text
        assert has_sentences(doc) == doc.has_annotation("SENT_START"), doc.text
    assert any(has_sentences(d) for d in docs) and not all(has_sentences(d) for d in docs)


# -- scanning one sentence ------------------------------------------------------------------------------
def scan(feats, lexicon, text):
    f = feats(text)
    words = GrammarWords(lexicon)
    scanner = SentenceScanner(
        lexicon, words, list(range(len(f))), f.norms, f.masks, f.heads, RuleDispatch(words)
    )
    landmarks: list = []
    return [(s.kind, s.symbols, s.rule) for s in scanner.scan(landmarks)], landmarks


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("take the second left", [("ordinal_turn", ["U", "L"], "sym.ordinal")]),
        (
            "go straight past two intersections",
            [("straight", ["U"], "sym.straight"), ("count", ["U", "U"], "sym.count")],
        ),
        ("the lab is on your left", []),  # a side location: no action, no segment
        ("at the end turn right", [("location", ["U*"], "sym.end"), ("turn", ["R"], "sym.turn")]),
        ("don't turn left", [("negation", [], "sym.negation"), ("turn", ["L"], "sym.turn")]),
        ("turn left twice", [("turn", ["L"], "sym.turn"), ("repeat", [], "sym.repeat")]),
        (
            "go back, then left",
            [
                ("turn_around", ["D"], "sym.turn_around"),
                ("boundary", [], ","),
                ("boundary", [], "then"),
                ("turn", ["L"], "sym.turn"),
            ],
        ),
    ],
)
def test_the_scanner_cuts_a_sentence_into_segments(feats, lexicon, text, segments):
    assert scan(feats, lexicon, text)[0] == segments


def test_each_rule_index_runs_its_rule(feats, lexicon):
    """apply_rule(n) calls RULES[n]'s function (it calls them by name, for speed): on every word of the
    dataset's first 300 texts, each index gives what its rule gives, and each rule finds something."""
    from lang2sym import datasets

    words = GrammarWords(lexicon)
    found_by = [0] * len(RULES)
    for entry in list(datasets.iter_entries())[:300]:
        f = feats(entry["text"])
        scanner = SentenceScanner(
            lexicon, words, list(range(len(f))), f.norms, f.masks, f.heads, RuleDispatch(words)
        )
        for p in range(len(f)):
            for n, (rule, _, _) in enumerate(RULES):
                for after_verb in (False, True):
                    expected = rule(scanner, p, after_verb)
                    assert apply_rule(n, scanner, p, after_verb) == expected, (entry["text"], p, n)
                    found_by[n] += expected is not None
    assert all(found_by), found_by


def test_the_scanner_reports_landmarks_and_skips_side_locations(feats, lexicon):
    segments, landmarks = scan(feats, lexicon, "walk past the cafeteria, the lab is on your left")
    assert landmarks == [(2, 3)] and all(kind != "turn" for kind, _, _ in segments)  # "the cafeteria"


# -- the sentence passes ------------------------------------------------------------------------------
def seg(kind, first, last, symbols=(), rule="", value=0):
    return Segment(kind, first, last, list(symbols), rule, value)


def test_negation_drops_the_next_action_and_remembers_its_turn():
    hints: list = []
    out = passes.negate(
        [seg("negation", 0, 0), seg("turn", 1, 2, ["L"]), seg("boundary", 3, 3), seg("turn", 4, 5, ["R"])],
        hints,
        range(6),
        ["don't", "turn", "left", ",", "turn", "right"],
        frozenset({"or", "nor"}),
    )
    assert [s.kind for s in out] == ["negation", "negated", "boundary", "turn"] and hints == [(2, "L")]


def test_a_bare_ordinal_inherits_the_hinted_turn():
    (out,) = passes.inherit_bare_ordinals([seg("bare_ordinal", 5, 6, value=2)], [(2, "L")])
    assert (out.kind, out.symbols) == ("ordinal_turn", ["U", "L"])


def test_merge_joins_straight_actions_and_puts_a_place_before_its_turn():
    out = passes.merge([seg("straight", 0, 1, ["U"]), seg("count", 2, 4, ["U", "U"], value=2)])
    assert [(s.kind, s.symbols, s.first, s.last) for s in out] == [("count", ["U", "U"], 0, 4)]
    out = passes.merge([seg("turn", 0, 1, ["L"]), seg("location", 2, 4, ["U*"])])
    assert [(s.kind, s.symbols) for s in out] == [("located_turn", ["U*", "L"])]


def test_repeat_and_reorder():
    out = passes.repeat([seg("turn", 0, 1, ["L"], "sym.turn"), seg("repeat", 2, 2, value=3)])
    assert [(s.symbols, s.rule) for s in out] == [(["L", "L", "L"], "sym.turn+sym.repeat")]
    before = [
        seg("before", 0, 0),
        seg("turn", 1, 3, ["R"]),
        seg("boundary", 4, 4),
        seg("straight", 5, 6, ["U"]),
    ]
    assert [s.symbols for s in passes.reorder(before) if s.symbols] == [["U"], ["R"]]


def test_the_parser_runs_scanner_and_passes_per_sentence(feats, lexicon):
    f = feats("Don't take the first left, take the second one. Then go straight")
    parsed = DirectionParser(lexicon).parse(f, [list(range(11)), list(range(11, len(f)))])
    assert [p.symbols for p in parsed.phrases] == [("U", "L"), ("U",)]


# -- the repair shapes ----------------------------------------------------------------------------------
def context(feats, lexicon, text, fillers=()):
    f = feats(text)
    ctx = RepairContext(lexicon, RepairWords(lexicon), f, set(fillers), set(fillers))
    return ctx, word_indices(f.masks, set(fillers))


def spans(ctx, repairs):
    return [
        (r.rule, " ".join(ctx.texts[slice(*r.reparandum)]), " ".join(ctx.texts[slice(*r.repair)]))
        for r in repairs
    ]


def test_editing_term_repairs_find_the_reparandum_by_the_repair(feats, lexicon):
    ctx, ids = context(feats, lexicon, "take the second left , sorry , the third left")
    assert spans(ctx, editing_term_repairs(ctx, ids)) == [("et.sorry", "the second left", "the third left")]
    ctx, ids = context(feats, lexicon, "the border of Germany er Bavaria", fillers=[4])
    assert spans(ctx, editing_term_repairs(ctx, ids)) == [("rep.filler_substitution", "Germany", "Bavaria")]


def test_cutoffs_repetitions_and_rough_copies(feats, lexicon):
    ctx, ids = context(feats, lexicon, "go str-- go straight")
    assert spans(ctx, cutoffs(ctx, ids, set())) == [("rep.cutoff", "go str--", "go")]
    ctx, ids = context(feats, lexicon, "take the the second left")
    assert spans(ctx, repetitions(ctx, ids)) == [("rep.repetition", "the", "the")]
    ctx, ids = context(feats, lexicon, "we should we must go")
    assert spans(ctx, rough_copies(ctx, ids)) == [("rep.rough_copy", "we should", "we")]
    assert next_same(["a", "b", "a", "a"]) == [2, 4, 3, 4]


# -- the assembler --------------------------------------------------------------------------------------
def test_the_assembler_applies_each_cue_by_its_scope(nlp, feats, lexicon):
    f = feats("um go left then maybe right")
    phrases = [Phrase(("L",), 1, 2, "sym.turn"), Phrase(("R",), 5, 5, "sym.turn")]
    g, cue_tokens = Assembler(nlp.get_pipe("lang2sym_symbolizer").config, lexicon).build(
        f,
        phrases,
        [],
        covered([RawCue("filler", 0, 1, "hes.um")]),
        "go left then maybe right",
        hesitations=[RawCue("filler", 0, 1, "hes.um")],
        scope_cues=[RawCue("uncertainty", 4, 5, "unc.probably")],
    )
    assert [c.type for c in g.cues] == ["hesitation", "uncertainty"] and cue_tokens == [(0, 1), (4, 5)]
    assert g.confidences == [0.5, 0.5] and [c.symbols for c in g.cues] == [(0,), (1,)]


@pytest.mark.parametrize("config", [TrustConfig(), TrustConfig(a_hes=0.3, a_rep=0.7, a_unc=0.9)])
def test_the_assemblers_confidence_is_the_trust_modules_product(lexicon, config):
    """The Assembler computes symbol_confidence itself (trust.py is not compiled): the same number for every
    mix of cue types, repair and repetition counted once."""
    assembler = Assembler(config, lexicon)
    for n in range(len(CUE_TYPES) + 1):
        for mix in combinations_with_replacement(CUE_TYPES, n):
            assert assembler.confidence(list(mix)) == symbol_confidence(mix, config), mix
    assert assembler.confidence(["repair", "repetition"]) == config.a_rep


@pytest.mark.parametrize(
    "text",
    [
        "go left",
        " go left",
        "go left ",
        "go  left",
        "go\tleft",
        "go\nleft",
        "go\u00a0left",
        "go\u2028left",
        "",
    ],
)
def test_squeeze_is_split_and_join(text):
    """The fluent text's whitespace squeeze returns most texts as they are, and must equal the plain
    ``" ".join(text.split())`` on any text, with every kind of whitespace."""
    assert squeeze(text) == " ".join(text.split())


def test_squeeze_knows_every_whitespace_character():
    spaces = [chr(c) for c in range(0x110000) if chr(c).isspace()]
    for space in spaces:
        text = f"go{space}left"
        assert squeeze(text) == " ".join(text.split()), hex(ord(space))


# -- reentrant ----------------------------------------------------------------------------------------------
def test_two_threads_symbolizing_at_once_give_the_results_of_one(symbolizer):
    """The dataset and example inputs, in chunks, from two threads with a thread switch every microsecond:
    every record is the golden one."""
    import sys

    previous = sys.getswitchinterval()
    items = list(own_inputs())
    golden = {(rec["set"], rec["id"]): rec for rec in load()}
    chunks = [items[i : i + 40] for i in range(0, len(items), 40)]

    def work(chunk):
        return [golden_record(kind, ident, symbolizer(text).to_dict()) for kind, ident, text in chunk]

    sys.setswitchinterval(1e-6)
    try:
        with ThreadPoolExecutor(2) as pool:
            results = [rec for part in pool.map(work, chunks) for rec in part]
    finally:
        sys.setswitchinterval(previous)
    assert len(results) == len(items)
    assert [rec["id"] for rec in results if rec != golden[rec["set"], rec["id"]]] == []
