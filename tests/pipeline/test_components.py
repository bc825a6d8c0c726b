"""The spaCy components: registered factories, blank English, other pipelines, serialisation."""

import pytest
import spacy

import lang2sym.pipeline.components  # noqa: F401  (registers the factories)
from lang2sym.pipeline.components import PIPE_NAMES
from lang2sym.rules.lexicon import PUNCT, SPACE


def test_factories_are_registered():
    for name in PIPE_NAMES:
        assert spacy.registry.factories.get(name)


def test_on_blank_english_with_a_sentencizer():
    nlp = spacy.blank("en")
    nlp.add_pipe("sentencizer")
    for name in PIPE_NAMES:
        nlp.add_pipe(name)
    doc = nlp("Go straight and err take the second left")
    g = doc._.l2s_guidance
    assert g.directions == ["U", "U", "L"]
    assert [h.category for h in doc._.l2s_hesitations] == ["filler"]
    assert doc._.l2s_repairs == []


def test_detectors_alone_inside_a_users_pipeline():
    nlp = spacy.blank("en")
    nlp.add_pipe("sentencizer")
    nlp.add_pipe("lang2sym_hesitation")
    nlp.add_pipe("lang2sym_repair")
    ruler = nlp.add_pipe("entity_ruler")
    ruler.add_patterns([{"label": "PLACE", "pattern": "kitchen"}])
    doc = nlp("the the kitchen, um, is left")
    assert [e.text for e in doc.ents] == ["kitchen"]
    (rep,) = doc._.l2s_repairs
    assert rep.type == "repetition" and doc[rep.reparandum[0]].text == "the"
    assert doc._.l2s_hesitations[0].rule == "hes.um"


def test_symbolizer_without_detectors_still_symbolizes():
    nlp = spacy.blank("en")
    nlp.add_pipe("lang2sym_symbolizer")
    g = nlp("take the second left")._.l2s_guidance
    assert g.directions == ["U", "L"] and g.cues == ()


def test_factory_config_sets_affect_values():
    nlp = spacy.blank("en")
    nlp.add_pipe("sentencizer")
    nlp.add_pipe("lang2sym_hesitation")
    nlp.add_pipe("lang2sym_symbolizer", config={"trust": {"a_hes": 0.25}})
    assert nlp("um go left")._.l2s_guidance.confidences == [0.25]


def test_pipeline_to_disk_and_back(tmp_path, nlp):
    nlp.to_disk(tmp_path / "pipe")
    again = spacy.load(tmp_path / "pipe")
    text = "Take a right uhh I mean take a left and go straight"
    assert again(text)._.l2s_guidance == nlp(text)._.l2s_guidance
    for name in PIPE_NAMES:  # each component saves its own rules
        assert (tmp_path / "pipe" / name / "rules.jsonl").exists()


def test_fast_phrase_split_agrees_with_the_tokenizer():
    from lang2sym.pipeline.components import _phrase_tokenizer
    from lang2sym.rules.ruleset import RuleSet

    nlp = spacy.blank("en")
    fast = _phrase_tokenizer(nlp)
    phrases = [w for r in RuleSet.default() for w in r.words] + [
        "gonna go",
        "can't turn",
        "U-turn",
        "2nd left",
    ]
    assert all(fast(p) == [t.text for t in nlp.tokenizer(p)] for p in phrases)


def test_token_view_matches_the_tokens(nlp):
    from lang2sym.pipeline.features import features

    lexicon = nlp.get_pipe("lang2sym_symbolizer").lexicon
    for text in [
        "go left",
        "",
        "  two  spaces ",
        "don't stop!\nnew line\tTab. Next one",
        "U-turn <pause .5> j-- é’s",
    ]:
        doc = nlp(text)
        v = features(doc, lexicon)
        assert v.text == doc.text
        assert v.texts == [t.text for t in doc]
        assert v.whitespace == [t.whitespace_ for t in doc]
        assert v.starts == [t.idx for t in doc]
        assert [bool(m & PUNCT) for m in v.masks] == [t.is_punct for t in doc]
        assert [bool(m & SPACE) for m in v.masks] == [t.is_space for t in doc]
        assert [v.span_text(i, i + 1) for i in range(len(v))] == [t.text for t in doc]
        sentencized = spacy.blank("en")
        sentencized.add_pipe("sentencizer")
        opens = [bool(t.is_sent_start) for t in sentencized(text)]
        assert [v.sent_start[i] == i for i in range(len(v))] == opens


def _pipeline(sentencizer: str):
    """blank English + the four components, with a sentencizer nowhere, first, after them or between."""
    nlp = spacy.blank("en")
    if sentencizer == "first":
        nlp.add_pipe("sentencizer")
    for name in PIPE_NAMES:
        if sentencizer == "between" and name == "lang2sym_uncertainty":
            nlp.add_pipe("sentencizer")
        nlp.add_pipe(name)
    if sentencizer == "after":
        nlp.add_pipe("sentencizer")
    return nlp


@pytest.mark.parametrize("sentencizer", ["none", "first", "after", "between"])
def test_same_result_in_any_pipeline(symbolizer, sentencizer):
    from spec_examples import EXAMPLES

    from lang2sym.datasets import iter_entries

    texts = [text for text, *_ in EXAMPLES] + [e["text"] for e in iter_entries()][::9]
    texts += [
        "I think you turn left. Go straight.",  # a hedge does not reach into the next sentence
        "Turn left. Sorry, turn right.",  # a repair reaches back one sentence
        "Go left? Sorry, I've only just got here.",
        "Maybe turn left! Then right; and straight",
    ]
    nlp = _pipeline(sentencizer)
    for text in texts:
        assert nlp(text)._.l2s_guidance == symbolizer(text), text


def test_a_doc_without_sentences_is_left_as_it_is():
    doc = _pipeline("none")("I think you turn left. Go straight.")
    assert not doc.has_annotation("SENT_START")
    assert doc._.l2s_guidance.confidences == [0.5, 1.0]


def test_sentences_set_after_a_first_component_are_read(symbolizer):
    # a sentencizer that splits at commas, between the detectors: the later ones see its sentences
    nlp = spacy.blank("en")
    nlp.add_pipe("lang2sym_hesitation")
    nlp.add_pipe("sentencizer", config={"punct_chars": [",", "."]})
    for name in PIPE_NAMES[1:]:
        nlp.add_pipe(name)
    g = nlp("I think you turn left, go straight")._.l2s_guidance
    assert g.confidences == [0.5, 1.0]
    assert symbolizer("I think you turn left, go straight").confidences == [0.5, 0.5]
