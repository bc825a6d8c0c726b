"""The components as spaCy citizens: entry points, a saved pipeline loaded by a process that never imports
lang2sym, rules as each component's data (saved, loaded and left out with ``exclude`` like a SpanRuler's
patterns), TrustConfig through the config, cues and phrases as
``doc.spans`` that displaCy shows and spaCy's scorer scores."""

import json
import subprocess
import sys
from importlib.metadata import entry_points

import pytest
import spacy
from golden_outputs import CORPORA, EVAL, golden_record, load, own_inputs
from spacy import displacy
from spacy.training import Example

import lang2sym.pipeline.components  # noqa: F401  (registers the factories)
from lang2sym import RuleError, RuleSet, Symbolizer, TrustConfig
from lang2sym.pipeline.api import build_pipeline
from lang2sym.pipeline.components import PIPE_NAMES

# What the fresh process runs: spaCy only (lang2sym arrives through the entry points of the saved config).
LOAD_AND_SYMBOLIZE = """
import json, sys
import spacy
nlp = spacy.load(sys.argv[1])
texts = json.load(open(sys.argv[2], encoding="utf-8"))
with open(sys.argv[3], "w", encoding="utf-8") as out:
    for doc in nlp.pipe(texts):
        out.write(json.dumps(doc._.l2s_guidance.to_dict(), ensure_ascii=False) + "\\n")
print(",".join(nlp.pipe_names))
"""


def test_every_factory_tokenizer_and_trust_config_has_an_entry_point():
    groups = {
        group: {ep.name: ep.value for ep in entry_points(group=group)} for group in ("spacy_factories",)
    }
    assert set(PIPE_NAMES) <= set(groups["spacy_factories"])
    assert entry_points(group="spacy_tokenizers", name="lang2sym.Tokenizer.v1")
    assert entry_points(group="spacy_misc", name="lang2sym.TrustConfig.v1")


def test_a_saved_pipeline_loads_in_a_fresh_process_with_the_golden_results(tmp_path):
    """``nlp.to_disk(d)``, then ``spacy.load(d)`` in a process whose code imports only spaCy: the output of
    every golden input (dataset, examples and the corpora present) is the recorded one."""
    nlp = Symbolizer().nlp
    nlp.to_disk(tmp_path / "pipe")
    items = list(own_inputs())
    for name in CORPORA:
        if (EVAL / name).is_file():
            from golden_outputs import corpus_inputs

            items.extend(corpus_inputs(name))
    (tmp_path / "texts.json").write_text(json.dumps([text for _, _, text in items]), encoding="utf-8")
    done = subprocess.run(
        [
            sys.executable,
            "-c",
            LOAD_AND_SYMBOLIZE,
            tmp_path / "pipe",
            tmp_path / "texts.json",
            tmp_path / "out",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert done.stdout.strip() == ",".join(PIPE_NAMES)
    outputs = [json.loads(line) for line in (tmp_path / "out").read_text(encoding="utf-8").splitlines()]
    golden = {(rec["set"], rec["id"]): rec for rec in load()}
    records = [golden_record(kind, ident, out) for (kind, ident, _), out in zip(items, outputs, strict=True)]
    changed = [rec["id"] for rec in records if rec != golden[rec["set"], rec["id"]]]
    assert len(records) == len(items) and changed == []


def test_the_saved_folder_holds_each_components_rules_and_no_path(tmp_path, nlp):
    nlp.to_disk(tmp_path / "pipe")
    files = sorted(p.relative_to(tmp_path / "pipe").as_posix() for p in (tmp_path / "pipe").rglob("rules*"))
    assert files == [f"{name}/rules.jsonl" for name in sorted(PIPE_NAMES)]
    for name in PIPE_NAMES:
        saved = RuleSet.from_disk(tmp_path / "pipe" / name / "rules.jsonl")
        assert _dicts(saved) == _dicts(RuleSet.default())
    config = (tmp_path / "pipe" / "config.cfg").read_text()
    assert "rules" not in config and str(tmp_path) not in config
    assert '@misc = "lang2sym.TrustConfig.v1"' in config  # the affect values travel whole


def test_custom_rules_and_affects_travel_with_the_saved_pipeline(tmp_path):
    rules = RuleSet.default()
    rules.add({"id": "unc.reckon_so", "category": "uncertainty", "words": ["reckon so"]})
    nlp = build_pipeline(TrustConfig(a_unc=0.25), rules)
    nlp.to_disk(tmp_path / "pipe")
    again = spacy.load(tmp_path / "pipe")
    assert again("turn left, reckon so")._.l2s_guidance.confidences == [0.25]
    assert spacy.blank("en")("x") is not None  # another pipeline keeps the shipped rules
    assert Symbolizer()("turn left, reckon so").confidences == [1.0]


def _dicts(rules):
    return [rule.to_dict() for rule in rules]


def _blank_with_components():
    nlp = spacy.blank("en", config=lang2sym.pipeline.tokenizer.CONFIG)
    for name in PIPE_NAMES:
        nlp.add_pipe(name)
    return nlp


def test_bytes_round_trip():
    rules = RuleSet.default()
    rules.remove("unc.probably")
    nlp = build_pipeline(rules=rules)
    again = _blank_with_components()
    again.from_bytes(nlp.to_bytes())
    assert again("probably go left")._.l2s_guidance.confidences == [1.0]
    assert all(len(again.get_pipe(name).rules) == len(rules) for name in PIPE_NAMES)


# -- exclude: the two defects of the shared store (issue 17) and each component left out ------------------
RECKON = {"id": "unc.reckon_so", "category": "uncertainty", "words": ["reckon so"]}


def _with_an_added_rule():
    nlp = build_pipeline()
    nlp.get_pipe("lang2sym_symbolizer").add_rules([RECKON])
    return nlp


@pytest.mark.parametrize("left_out", PIPE_NAMES)
def test_a_component_left_out_of_to_disk_and_spacy_load(tmp_path, left_out):
    """Saved without one component and loaded without it: the others keep their own (added) rules. With
    the rules saved once by the first component, leaving that one out was a RuleError at load."""
    nlp = _with_an_added_rule()
    nlp.to_disk(tmp_path / "pipe", exclude=[left_out])
    assert not (tmp_path / "pipe" / left_out).exists()
    again = spacy.load(tmp_path / "pipe", exclude=[left_out])
    assert left_out not in again.pipe_names
    for name in again.pipe_names:
        assert len(again.get_pipe(name).rules) == len(RuleSet.default()) + 1
        assert "unc.reckon_so" in again.get_pipe(name).rules
    if left_out != "lang2sym_symbolizer":
        guidance = again("turn left, reckon so")._.l2s_guidance
        hedged = left_out != "lang2sym_uncertainty"
        assert guidance.directions == ["L"] and guidance.confidences == [0.5 if hedged else 1.0]


@pytest.mark.parametrize("left_out", PIPE_NAMES)
def test_a_component_left_out_of_to_bytes_keeps_the_others_rules(left_out):
    """``nlp.to_bytes(exclude=[name])``: the other components' bytes hold their rules, the added one too
    (it was lost, 174 -> 173, when only the first component's bytes held the rules)."""
    data = _with_an_added_rule().to_bytes(exclude=[left_out])
    again = _blank_with_components()
    again.from_bytes(data, exclude=[left_out])
    for name in PIPE_NAMES:
        expected = len(RuleSet.default()) + (name != left_out)
        assert len(again.get_pipe(name).rules) == expected, name


@pytest.mark.parametrize("name", PIPE_NAMES)
def test_a_component_leaves_out_its_rules_when_told(tmp_path, name):
    component = _with_an_added_rule().get_pipe(name)
    fresh = _blank_with_components().get_pipe(name)
    assert _dicts(fresh.from_bytes(component.to_bytes(exclude=["rules"])).rules) == _dicts(RuleSet.default())
    assert "unc.reckon_so" not in fresh.from_bytes(component.to_bytes(), exclude=["rules"]).rules
    component.to_disk(tmp_path / name, exclude=["rules"])
    assert not (tmp_path / name / "rules.jsonl").exists()
    fresh.from_disk(tmp_path / name, exclude=["rules"])  # nothing to read, nothing read
    component.to_disk(tmp_path / name)
    assert "unc.reckon_so" in fresh.from_disk(tmp_path / name).rules


def test_a_component_folder_without_its_rules_is_an_error_naming_the_file(tmp_path):
    (tmp_path / "lang2sym_repair").mkdir()
    with pytest.raises(RuleError, match="rules.jsonl"):
        _blank_with_components().get_pipe("lang2sym_repair").from_disk(tmp_path / "lang2sym_repair")


def test_identical_rules_are_compiled_once():
    nlp = _with_an_added_rule()
    loaded = _blank_with_components()
    loaded.from_bytes(nlp.to_bytes())
    lexicons = {id(pipeline.get_pipe(n).lexicon) for pipeline in (nlp, loaded) for n in PIPE_NAMES}
    assert len(lexicons) == 2  # one per pipeline (their tokenizers differ), not one per component
    assert len({id(nlp.get_pipe(n).lexicon) for n in PIPE_NAMES}) == 1


def test_rules_are_component_data_shared_by_the_pipeline():
    nlp = build_pipeline()
    assert nlp("probably go left")._.l2s_guidance.confidences == [0.5]
    symbolizer = nlp.get_pipe("lang2sym_symbolizer")
    symbolizer.remove_rule("unc.probably")
    assert nlp("probably go left")._.l2s_guidance.confidences == [1.0]
    nlp.get_pipe("lang2sym_repair").add_rules(
        [{"id": "unc.probably", "category": "uncertainty", "words": ["x"]}]
    )
    assert all(nlp.get_pipe(name).rules is symbolizer.rules for name in PIPE_NAMES)  # one rule set
    nlp.initialize()
    assert nlp("probably go left")._.l2s_guidance.confidences == [1.0]  # initialize without rules keeps them
    nlp.get_pipe("lang2sym_uncertainty").initialize(rules=RuleSet.default())
    assert nlp("probably go left")._.l2s_guidance.confidences == [0.5]


def test_initialize_takes_rule_dicts():
    nlp = spacy.blank("en")
    for name in PIPE_NAMES:
        nlp.add_pipe(name)
    dicts = [r.to_dict() for r in RuleSet.default() if r.id != "hes.um"]
    nlp.initialize()
    nlp.get_pipe("lang2sym_hesitation").initialize(rules=dicts)
    assert nlp("um go left")._.l2s_guidance.confidences == [1.0]


# -- doc.spans -------------------------------------------------------------------------------------
TEXT = "Take a right uhh I mean take a left and go straight, I think"


def test_cues_and_phrases_are_span_groups(nlp):
    doc = nlp(TEXT)
    cues = [(s.text, s.label_, s.id_) for s in doc.spans["lang2sym_cues"]]
    assert cues == [
        ("Take a right", "repair", "et.i_mean"),
        ("uhh", "hesitation", "hes.uh"),
        ("I think", "uncertainty", "unc.i_think"),
    ]
    phrases = [(s.text, s.label_, s.id_) for s in doc.spans["lang2sym_phrases"]]
    assert phrases == [("take a left", "L", "sym.turn"), ("go straight", "U", "sym.straight")]
    g = doc._.l2s_guidance
    assert [(s.start_char, s.end_char) for s in doc.spans["lang2sym_cues"]] == [
        (c.start, c.end) for c in g.cues
    ]


def test_span_keys_are_configurable_and_can_be_off():
    nlp = spacy.blank("en")
    nlp.add_pipe("lang2sym_hesitation")
    nlp.add_pipe("lang2sym_symbolizer", config={"cues_key": "mine", "phrases_key": None})
    doc = nlp("um go left")
    assert [s.label_ for s in doc.spans["mine"]] == ["hesitation"] and "lang2sym_phrases" not in doc.spans


def test_spans_can_be_left_out_per_call_with_the_same_guidance(nlp, symbolizer):
    """The Symbolizer's own calls skip the span groups (it returns only the Guidance); the Guidance is the
    same as with them, and the pipeline called plainly still writes them."""
    texts = [TEXT, "um go left", "go straight, then maybe the second right"]
    off = list(nlp.pipe(texts, component_cfg={"lang2sym_symbolizer": {"spans": False}}))
    on = list(nlp.pipe(texts))
    assert all(not doc.spans for doc in off) and all("lang2sym_cues" in doc.spans for doc in on)
    expected = [doc._.l2s_guidance.to_dict() for doc in on]
    assert [doc._.l2s_guidance.to_dict() for doc in off] == expected
    assert [g.to_dict() for g in symbolizer.pipe(texts)] == expected
    assert [symbolizer(t).to_dict() for t in texts] == expected


@pytest.mark.parametrize("key", ["lang2sym_cues", "lang2sym_phrases"])
def test_displacy_shows_the_spans(nlp, key):
    html = displacy.render(nlp(TEXT), style="span", options={"spans_key": key})
    labels = {"lang2sym_cues": ["repair", "hesitation", "uncertainty"], "lang2sym_phrases": ["L", "U"]}[key]
    assert all(label.upper() in html.upper() for label in labels)
    assert "uhh" in html and "straight" in html


def test_spacys_scorer_scores_the_spans(nlp):
    doc = nlp(TEXT)
    gold = [(s.start_char, s.end_char, s.label_) for s in doc.spans["lang2sym_cues"]]
    perfect = Example.from_dict(nlp.make_doc(TEXT), {"spans": {"lang2sym_cues": gold}})
    scores = nlp.evaluate([perfect])
    assert scores["spans_lang2sym_cues_f"] == 1.0
    wrong = gold[:2] + [(gold[2][0], gold[2][1], "hesitation")]  # the hedge labelled as a hesitation
    half = Example.from_dict(nlp.make_doc(TEXT), {"spans": {"lang2sym_cues": wrong}})
    scores = nlp.evaluate([half])
    assert scores["spans_lang2sym_cues_p"] == pytest.approx(2 / 3) and scores[
        "spans_lang2sym_cues_r"
    ] == pytest.approx(2 / 3)
