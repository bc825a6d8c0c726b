# Two entry points: `make demo` (the main job on bundled guidance) and `make test` (everything CI runs).
# Both build .venv themselves on a fresh machine.
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip install --quiet --disable-pip-version-check
STAMP  := $(VENV)/.installed
# The demo installs only what the demo runs (the core package and the audio extra); the test command
# installs everything.
DEMO_STAMP := $(VENV)/.installed-demo
DEMO_EXTRAS := audio
# The hot modules (the list is in lang2sym/_engine.py) are compiled by mypyc at install (setup.py), and the
# Cython helper lang2sym/pipeline/_doc_arrays.pyx against spaCy's headers; when a module of their folders changes, the
# install is redone, so the compiled files never lag behind the sources.
ENGINE := setup.py $(wildcard lang2sym/*.py lang2sym/pipeline/*.py lang2sym/pipeline/*.pyx lang2sym/rules/*.py \
  lang2sym/symbolizer/*.py lang2sym/disfluency/*.py)
APT    := espeak-ng sox asterisk-core-sounds-en-wav alsa-utils

# The lowest spaCy that pyproject.toml allows gets its own small venv (the core package only) and runs the
# component, golden and API tests on the pure-Python engine (LANG2SYM_PURE=1), so the golden test checks both
# engines. Its editable install builds nothing (LANG2SYM_PURE_BUILD=1): the compiled files in the tree are
# .venv's. spaCy 3.7's thinc 8.2 is built against numpy 1, and its CLI imports click,
# which newer typer no longer installs: hence numpy<2, pandas<3 (pandas 3 needs numpy 2) and click.
SPACY_LOWEST := 3.7.5
LOW    := .venv-spacy-lowest
LOW_TESTS := tests/pipeline/test_components.py tests/pipeline/test_spacy_native.py tests/symbolizer/test_golden.py \
  tests/rules/test_rule_scope.py tests/pipeline/test_api.py

.PHONY: demo test test-spacy-lowest lint bench sim-results system-deps clean

$(VENV)/bin/python:
	python3 -m venv $(VENV)

$(DEMO_STAMP): pyproject.toml $(ENGINE) | $(VENV)/bin/python
	$(PIP) -e ".$(if $(DEMO_EXTRAS),[$(DEMO_EXTRAS)])"
	touch $@

$(STAMP): pyproject.toml $(ENGINE) | $(VENV)/bin/python
	# torch first, pinned: 2.13.0 is the CPU wheel on this machine's disk; unpinned, the sim extra's
	# stable-baselines3 would pull a multi-GB CUDA build.
	$(PIP) torch==2.13.0
	$(PIP) -e ".[dev,plot,audio,sim,dask,video]"
	touch $@ $(DEMO_STAMP)

# System packages the audio tests use (espeak-ng speaks test WAVs, sox converts them; the asterisk prompts
# and alsa-utils' WAVs are real human speech).
system-deps:
	@missing=""; for p in $(APT); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing) >/dev/null \
	    || { echo "could not install$$missing (need root or sudo)"; exit 1; }; \
	fi

demo: $(DEMO_STAMP)
	$(VENV)/bin/lang2sym symbolize "go straight and, uh, I think it's the second left" --format table
	$(VENV)/bin/lang2sym symbolize --input datasets/examples/guidance.txt --output demo.jsonl
	$(VENV)/bin/lang2sym analyze datasets/examples/guidance.wav --transcript "Go straight down the hall, then take the second left." --format table
	@echo "(development data: the rules were written while reading these entries; held-out scores: docs/dataset.md)"
	$(VENV)/bin/lang2sym dataset eval --split test --origin written

lint: $(STAMP)
	$(VENV)/bin/ruff check lang2sym cli tests benchmarks datasets setup.py

test: $(STAMP) system-deps lint
	$(VENV)/bin/lang2sym dataset validate
	$(PY) -m pytest
	$(MAKE) --no-print-directory test-spacy-lowest

$(LOW)/.installed: pyproject.toml
	python3 -m venv $(LOW)
	LANG2SYM_PURE_BUILD=1 $(LOW)/bin/python -m pip install --quiet --disable-pip-version-check \
	  "spacy==$(SPACY_LOWEST)" "numpy<2" "pandas<3" click pytest hypothesis -e .
	touch $@

test-spacy-lowest: $(LOW)/.installed
	$(LOW)/bin/python -c "import spacy; assert spacy.__version__ == '$(SPACY_LOWEST)', spacy.__version__"
	LANG2SYM_PURE=1 $(LOW)/bin/python -m pytest -q -p no:cacheprovider $(LOW_TESTS) tests/package/test_engine.py

bench: $(STAMP)
	$(PY) benchmarks/symbolize.py
	$(PY) benchmarks/audio.py

# TrustNav: train PPO (150,000 steps) per profile, mode and seed, evaluate against the baselines -> docs/results.md (~30 min)
sim-results: $(STAMP)
	$(PY) benchmarks/sim_results.py

clean:
	rm -rf $(VENV) $(LOW) build *.egg-info demo.jsonl *__mypyc*.so .mypy_cache lang2sym/pipeline/_doc_arrays.cpp
	find lang2sym -name '*.so' -delete
