"""`make test`: the test suite in one pytest process per core, each on a share of the test files.

Most of the suite's time is spent waiting on child processes (plugins, compile children, Dask
workers) or in one Python thread, so one pytest process keeps about one of the machine's cores
busy; two processes side by side take about half the time on two cores. The files are dealt
out by their measured time (`WEIGHTS`, seconds of `pytest --durations=0` per file, summed; a
file not listed counts `DEFAULT_WEIGHT`), the longest first, each to the least loaded shard.
Each shard has its own `--basetemp`; session fixtures are computed once per shard that uses them.

Every line a shard prints is passed on at once, prefixed with the shard's number; the exit
status is 0 only when every shard's is (else the first non-zero one). `TEST_SHARDS=1` (or a
machine with one core) runs plain pytest; arguments after the script go to every shard, e.g.
``python -m tests.run_shards -x``.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Seconds per file (`python -m tests.run_shards --durations=0`, two shards side by side, 2026-12-21,
# summed over each file's tests: calls, setups, teardowns); only the relative sizes matter.
WEIGHTS = {
    "tests/verification/test_ci_gating.py": 40.6,
    "tests/verification/test_cli.py": 25.0,
    "tests/verification/test_dask_executor.py": 18.5,
    "tests/verification/test_store.py": 18.1,
    "tests/verification/test_fault_catalogue.py": 16.8,
    "tests/paper_solver/test_compile_fixes.py": 11.9,
    "tests/verification/test_isolation.py": 9.2,
    "tests/verification/test_verdict.py": 8.1,
    "tests/verification/test_plugin_process.py": 7.3,
    "tests/verification/test_ci_recipes.py": 6.9,
    "tests/verification/test_closed_loop_checks.py": 5.8,
    "tests/verification/test_check_registry.py": 5.7,
    "tests/verification/test_report.py": 5.6,
    "tests/paper_solver/test_solver.py": 5.6,
    "tests/verification/test_roles.py": 5.3,
    "tests/verification/test_determinism.py": 5.2,
    "tests/benchmarks/test_report.py": 3.6,
    "tests/verification/test_hard_cases.py": 2.9,
    "tests/nlp_reference/test_ipopt.py": 2.9,
    "tests/test_run_shards.py": 2.8,
    "tests/verification/test_process_hygiene.py": 2.6,
    "tests/benchmarks/test_peers.py": 2.4,
    "tests/ocp/test_fuzz_loading.py": 2.2,
    "tests/paper_solver/test_compile.py": 2.2,
    "tests/closed_loop/test_simulate_cli.py": 1.7,
    "tests/closed_loop/test_rolling_horizon.py": 1.5,
    "tests/ocp/test_hostile_input.py": 1.5,
    "tests/nlp_reference/test_cross_solver.py": 1.1,
    "tests/paper_solver/test_gradient.py": 0.8,
    "tests/paper_solver/test_polyline.py": 0.7,
    "tests/nlp_reference/test_convex.py": 0.5,
    "tests/nlp_reference/test_symbolic.py": 0.5,
    "tests/paper_solver/test_models.py": 0.5,
    "tests/nlp_reference/test_polyline.py": 0.4,
    "tests/paper_solver/test_line_search.py": 0.4,
    "tests/benchmarks/test_helpers.py": 0.3,
    "tests/solvers/test_registry.py": 0.3,
    "tests/benchmarks/test_cold_caches.py": 0.2,
    "tests/verification/test_checks.py": 0.2,
    "tests/ocp/test_models.py": 0.2,
    "tests/verification/test_executor_kernels.py": 0.1,
    "tests/verification/test_expected_measured.py": 0.1,
    "tests/paper_solver/test_saddle.py": 0.1,
    "tests/verification/test_families_nonlinear.py": 0.1,
    "tests/ocp/test_polyline.py": 0.1,
    "tests/ocp/test_loading.py": 0.1,
}
DEFAULT_WEIGHT = 0.1   # a file whose every test took under 5 ms (not listed by --durations)


def test_files() -> list[str]:
    """Every test file under tests/, relative to the project root, sorted."""
    return sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tests").rglob("test_*.py"))


def deal(files: list[str], shards: int) -> list[list[str]]:
    """The files dealt into `shards` lists of about equal total weight (longest first, each to
    the lightest shard so far); every file in exactly one list."""
    if shards < 1:
        raise ValueError(f"shards = {shards!r}; must be >= 1")
    lists: list[list[str]] = [[] for _ in range(shards)]
    loads = [0.0] * shards
    for f in sorted(files, key=lambda f: (-WEIGHTS.get(f, DEFAULT_WEIGHT), f)):
        i = loads.index(min(loads))
        lists[i].append(f)
        loads[i] += WEIGHTS.get(f, DEFAULT_WEIGHT)
    return [sorted(shard) for shard in lists if shard]


def _shard_count() -> int:
    raw = os.environ.get("TEST_SHARDS")
    if raw is None:
        return max(1, min(2, os.cpu_count() or 1))
    try:
        value = int(raw)
    except ValueError:
        raise SystemExit(f"TEST_SHARDS = {raw!r}: expected a whole number >= 1") from None
    if value < 1:
        raise SystemExit(f"TEST_SHARDS = {raw!r}: expected a whole number >= 1")
    return value


def _relay(number: int, stream, lock: threading.Lock) -> None:
    for line in iter(stream.readline, ""):
        with lock:
            sys.stdout.write(f"[{number}] {line}")
            sys.stdout.flush()


def main(argv: list[str]) -> int:
    count = _shard_count()
    pytest = [sys.executable, "-m", "pytest"]
    if count == 1:
        return subprocess.call(pytest + argv, cwd=ROOT)
    shards = deal(test_files(), count)
    lock = threading.Lock()
    with tempfile.TemporaryDirectory(prefix="ocp-verify-tests-") as tmp:
        children, relays = [], []
        for number, files in enumerate(shards, start=1):
            print(f"[{number}] {len(files)} test files", flush=True)
            child = subprocess.Popen(pytest + ["--basetemp", str(Path(tmp) / f"shard{number}"), *argv, *files],
                                     cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     bufsize=1)
            relay = threading.Thread(target=_relay, args=(number, child.stdout, lock), daemon=True)
            relay.start()
            children.append(child)
            relays.append(relay)
        try:
            codes = [child.wait() for child in children]
        except KeyboardInterrupt:       # Ctrl-C reached the shards too; stop what is left
            for child in children:
                child.kill()
                child.wait()
            print("run_shards: interrupted", file=sys.stderr)
            return 130
        for relay in relays:
            relay.join()
    for number, code in enumerate(codes, start=1):
        print(f"[{number}] pytest exit status {code}")
    return next((code for code in codes if code != 0), 0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
