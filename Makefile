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

BENCH_STAMP := $(VENV)/.bench-installed

# The peers' packages (the `bench` extra); a failed install leaves the peers to skip themselves.
$(BENCH_STAMP): $(STAMP)
	$(PY) -m pip install --quiet -e ".[test,bench]" || echo "bench extra not installed: its peers will be reported absent"
	touch $(BENCH_STAMP)

# Issue 6 and 15 benchmarks -> reports/benchmark.md (not part of `make test`); BENCH_ARGS=--quick for ~1 min.
bench: $(BENCH_STAMP)
	$(PY) -m benchmarks.run $(BENCH_ARGS)

clean:
	rm -rf $(VENV) build *.egg-info
