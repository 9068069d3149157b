# Two commands on a fresh machine: `make verify` (the main job) and `make test` (the test suite).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: install test verify bench clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest

verify: $(STAMP)
	$(VENV)/bin/ocp-verify run --out reports
	$(VENV)/bin/ocp-verify faults --out reports

bench: $(STAMP)
	$(PY) benchmarks/bench_paper_solver.py

clean:
	rm -rf $(VENV) build *.egg-info
