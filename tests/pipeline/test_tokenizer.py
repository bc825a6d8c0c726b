"""The pipeline's tokenizer: spaCy's, except that long runs without whitespace reach spaCy in pieces."""

import spacy

import lang2sym.pipeline.components  # noqa: F401  (registers lang2sym.Tokenizer.v1)
from lang2sym.datasets import iter_entries
from lang2sym.pipeline.tokenizer import MAX_RUN, RunCuttingTokenizer


class _Spy:
    """A spaCy tokenizer that records the texts it is given."""

    def __init__(self, tokenizer):
        self.tokenizer, self.seen = tokenizer, []

    def __call__(self, text):
        self.seen.append(text)
        return self.tokenizer(text)


def test_long_runs_reach_spacy_in_bounded_pieces():
    # spaCy's work on a run grows with the square of its length; here no piece has a run over MAX_RUN,
    # so its work per character is bounded, and every character is tokenized once.
    spy = _Spy(spacy.blank("en").tokenizer)
    text = "go left " + "," * 5000 + " then\n" + "x" * 777 + "(),.;:!?" * 300 + " a-b " + "\u00e9" * 120
    doc = RunCuttingTokenizer(spy)(text)
    assert doc.text == text
    assert "".join(spy.seen) == text
    assert max(len(run) for piece in spy.seen for run in piece.split()) == MAX_RUN
    assert [t.text for t in doc[:3]] == ["go", "left", ","]


def test_text_without_long_runs_is_tokenized_as_by_spacy(nlp):
    plain = spacy.blank("en")
    texts = [e["text"] for e in iter_entries()][::7]
    texts += ["", "  ", "U-turn <pause .5> j-- \u00e9\u2019s", "x" * MAX_RUN]
    for text in texts:
        ours, theirs = nlp.make_doc(text), plain(text)
        assert [(t.text, t.whitespace_) for t in ours] == [(t.text, t.whitespace_) for t in theirs]


def test_saved_pipeline_keeps_the_tokenizer(tmp_path, nlp):
    nlp.to_disk(tmp_path / "pipe")
    again = spacy.load(tmp_path / "pipe")
    assert isinstance(again.tokenizer, RunCuttingTokenizer)
    text = "turn left " + "," * 300
    assert [t.text for t in again(text)] == [t.text for t in nlp(text)]


def test_symbolize_reads_through_a_long_run(symbolizer):
    g = symbolizer("go left " + "," * 19_000 + " then right")
    assert g.directions == ["L", "R"]
