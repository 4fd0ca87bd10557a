# Two entry points for a fresh clone: `make demo` and `make test`.
# Each creates .venv (if missing) and installs what it needs: `make demo` the
# runtime dependencies only (sympy, numpy, defusedxml), `make test` the `test` extra (the
# peers: SciPy, Pinocchio, the notebook runner). `make test` after `make demo`
# upgrades the same venv. One stamp per install, each newer than pyproject.toml.
# Conveniences: `make test-fast` (the fast tier, -m "not slow"), `make notebooks`
# (JupyterLab on notebooks/, with the `notebooks` extra: Matplotlib, JAX, CasADi and Dask; not PyTorch,
# a large download: notebook 7 skips its section without it, `pip install 'symkin[torch]'` adds it),
# `make bench`.
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin

STAMP_RUNTIME   = $(VENV)/.installed-runtime
STAMP_TEST      = $(VENV)/.installed-test
STAMP_NOTEBOOKS = $(VENV)/.installed-notebooks

.PHONY: demo test test-fast notebooks bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP_RUNTIME): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

# Each extra includes the runtime dependencies, so it renews that stamp too.
$(STAMP_TEST): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $@ $(STAMP_RUNTIME)

$(STAMP_NOTEBOOKS): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e '.[notebooks]'
	touch $@ $(STAMP_RUNTIME)

demo: $(STAMP_RUNTIME)
	$(BIN)/symkin derive
	$(BIN)/symkin demo

# Everything: the layers contract (import-linter, pyproject.toml), then all three tiers, slow tests
# included, doctests and README.
test: $(STAMP_TEST)
	$(BIN)/lint-imports
	$(BIN)/python -m pytest

# The symbolic and numeric tiers without the slow tests (see conftest.py), on every core (pytest-xdist).
test-fast: $(STAMP_TEST)
	$(BIN)/lint-imports
	$(BIN)/python -m pytest -m "not slow" -n auto

notebooks: $(STAMP_NOTEBOOKS)
	$(BIN)/jupyter lab notebooks/

bench: $(STAMP_RUNTIME)
	$(BIN)/python benchmarks/bench_angular.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
