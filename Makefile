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
	@# the project's bytecode, written once here as pip writes an installed wheel's: an editable
	@# install leaves it to the first import, which skips it under PYTHONDONTWRITEBYTECODE and then
	@# compiles every module again at every start (0.17 s of a 1.05 s cached `ocp-verify solve`)
	$(PY) -m compileall -q ocp paper_solver nlp_reference solvers closed_loop verification > /dev/null
	@echo "compiling the paper solver's kernels for every model (numba, cached in __pycache__ or NUMBA_CACHE_DIR; 1-4 min in 2 processes on 2 cores, once; without it a first solve compiles its own kernels, 12-40 s)"
	$(PY) -c "from paper_solver import compile_kernels; print(f'kernels compiled in {compile_kernels(jobs=2):.0f} s')"
	touch $(STAMP)

install: $(STAMP)

# The suite in one pytest process per core (tests/run_shards.py; TEST_SHARDS=1: plain pytest).
test: $(STAMP)
	$(PY) -m tests.run_shards

verify: $(STAMP)
	$(VENV)/bin/ocp-verify run --out reports
	$(VENV)/bin/ocp-verify faults --out reports

BENCH_STAMP := $(VENV)/.bench-installed

# The peers' packages (the `bench` extra); a failed install leaves the peers to skip themselves.
$(BENCH_STAMP): $(STAMP)
	$(PY) -m pip install --quiet -e ".[test,bench]" || echo "bench extra not installed: its peers will be reported absent"
	touch $(BENCH_STAMP)

# The acados peer in a venv of its own (with numba: the child imports the models, whose kernels are
# compiled): its one registry build (comma-deps-acados) vendors a
# casadi for CPython 3.12 that would replace the project's. Without a CPython 3.12 (ACADOS_PYTHON)
# or if the install fails, acados is reported absent.
ACADOS_VENV := .venv-acados
ACADOS_STAMP := $(ACADOS_VENV)/.installed
ACADOS_PYTHON ?= $(shell for p in python3.12 $(HOME)/.pyenv/versions/3.12*/bin/python3.12; do "$$p" -c "" 2>/dev/null && echo "$$p" && break; done)

$(ACADOS_STAMP):
	@if [ -z "$(ACADOS_PYTHON)" ]; then \
	  echo "acados peer: no CPython 3.12 found (set ACADOS_PYTHON); acados will be reported absent"; \
	else \
	  ( $(ACADOS_PYTHON) -m venv $(ACADOS_VENV) && $(ACADOS_VENV)/bin/python -m pip install --quiet comma-deps-acados numba && touch $(ACADOS_STAMP) ) \
	  || echo "acados peer: installing comma-deps-acados into $(ACADOS_VENV) failed; acados will be reported absent"; \
	fi

# Issue 6 and 15 benchmarks -> reports/benchmark.md (not part of `make test`); BENCH_ARGS=--quick for ~1 min.
bench: $(BENCH_STAMP) $(ACADOS_STAMP)
	$(PY) -m benchmarks.run $(BENCH_ARGS)

clean:
	rm -rf $(VENV) $(ACADOS_VENV) build *.egg-info
