"""The Python API: Guidance, TrustConfig, Symbolizer.pipe, symbolize()."""

import dataclasses

import pytest

from lang2sym import Guidance, TrustConfig, symbolize


def test_symbolize_returns_immutable_guidance():
    g = symbolize("go straight and, uh, I think it's the second left")
    assert isinstance(g, Guidance)
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.tau_h = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.symbols[0].confidence = 1.0


def test_to_dict_is_the_cli_record():
    d = symbolize("Go straight and err take the second left").to_dict()
    assert d["symbols"] == ["U", "U", "L"]
    assert d["confidence"] == [1.0, 0.5, 0.5]
    assert d["tau_h"] == 0.6667
    assert d["cues"] == [
        {"type": "hesitation", "text": "err", "start": 16, "end": 19, "rule": "hes.er", "symbols": [1, 2]}
    ]
    assert d["landmarks"] == [] and d["fluent_text"] == "Go straight and take the second left"


def test_trust_config_validates_values():
    with pytest.raises(ValueError, match="a_hes"):
        TrustConfig(a_hes=0)
    with pytest.raises(ValueError, match="a_unc"):
        TrustConfig(a_unc=1.5)
    with pytest.raises(ValueError, match="min_pause_s"):
        TrustConfig(min_pause_s=-1)
    assert TrustConfig().to_dict() == {"a_hes": 0.5, "a_rep": 0.75, "a_unc": 0.5, "min_pause_s": 0.5}


def test_symbolize_with_a_config():
    g = symbolize("um go left", TrustConfig(a_hes=0.8))
    assert g.confidences == [0.8]


def test_pipe_keeps_order_and_equals_single_calls(symbolizer):
    texts = [
        "turn left",
        "um go right",
        "",
        "take the second left, no, the third",
        "The lab is on your right",
    ] * 30
    assert list(symbolizer.pipe(texts, batch_size=7)) == [symbolizer(t) for t in texts]


def test_pipe_over_processes_gives_the_same_results(symbolizer):
    texts = [f"take the {o} left, uh, then right" for o in ("first", "second", "third")] * 20
    assert list(symbolizer.pipe(texts, batch_size=8, n_process=2)) == [symbolizer(t) for t in texts]


def test_bad_input_is_refused_with_a_clear_error(symbolizer):
    with pytest.raises(TypeError, match="must be a string, got int"):
        symbolizer(3)
    with pytest.raises(ValueError, match="lone surrogate U[+]D800 at index 3"):
        symbolizer("go \ud800")


def test_importing_lang2sym_does_not_import_spacy():
    import subprocess
    import sys

    code = "import sys, lang2sym; assert 'spacy' not in sys.modules; lang2sym.TrustConfig(); print('ok')"
    assert (
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
        == "ok\n"
    )


def test_spacy_is_imported_without_torch():
    import subprocess
    import sys

    code = "import sys; from lang2sym import symbolize; symbolize('go left'); print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out == "False\n"


def test_pipe_over_processes_sends_a_rule_set_to_the_workers():
    from lang2sym import RuleSet, Symbolizer

    rules = RuleSet.default()
    rules.remove("unc.probably")
    symbolizer = Symbolizer(rules=rules)
    texts = ["probably go left", "um go right"] * 10
    assert list(symbolizer.pipe(texts, batch_size=4, n_process=2)) == [symbolizer(t) for t in texts]
    assert symbolizer("probably go left").confidences == [1.0]
