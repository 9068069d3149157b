"""`make test`: the test suite in one pytest process per core, each on a share of the test files.

Most of the suite's time is spent waiting on child processes (plugins, compile children, Dask
workers) or in one Python thread, so one pytest process keeps about one of the machine's cores
busy; two processes side by side take about half the time on two cores. The files are dealt
out by their measured time (`WEIGHTS`, seconds of `pytest --durations=0` per file, summed; a
file not listed counts `DEFAULT_WEIGHT`), the longest first, each to the least loaded shard.
Each shard has its own `--basetemp`; session fixtures are computed once per shard that uses them.

Every line a shard prints is passed on at once (undecodable bytes replaced), prefixed with the
shard's number; the exit status is `combined_status` of the shards'. Each shard runs in a
session of its own with its own TMPDIR; Ctrl-C or SIGTERM stops every shard's process group
(SIGINT or SIGTERM, then SIGKILL after `_GRACE_S`). `TEST_SHARDS=1` (or a machine with one
core) runs plain pytest, and so do arguments that name tests or `--basetemp`; other arguments
go to every shard, e.g. ``python -m tests.run_shards -x -k cli``. Each shard keeps pytest's
cache in a directory of its own, started from the project's last failures, and `merge_caches`
writes the run's back into the project's (`CACHE`): ``pytest --lf`` (or ``--lf`` here) after a
sharded run knows the failures of every shard. Arguments that set the cache themselves
(``-p no:cacheprovider``, ``cache_dir``) are passed on and no cache is merged.
"""
from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Seconds per file (`python -m tests.run_shards --durations=0`, two shards side by side, in a fresh clone
# right after its `make install`, as CI runs it: 2026-12-22 00:50, session 17, with other tests running beside
# it), summed over each file's tests: calls, setups, teardowns; only the relative sizes matter. A fresh clone
# compiles what a used checkout has cached: tests/paper_solver/test_models.py registers a model at run time and
# compiles its kernels there (0.5 s cached). The previous weights dealt 209 s against 204 s in this run; these
# deal 200 against 200 (its units).
WEIGHTS = {
    "tests/verification/test_ci_gating.py": 41.8,
    "tests/verification/test_plugin_process.py": 38.6,
    "tests/verification/test_dask_executor.py": 37.3,
    "tests/paper_solver/test_models.py": 35.5,
    "tests/verification/test_verdict.py": 27.1,
    "tests/verification/test_fault_catalogue.py": 26.3,
    "tests/verification/test_store.py": 22.3,
    "tests/verification/test_cli.py": 19.6,
    "tests/paper_solver/test_compile_fixes.py": 15.5,
    "tests/test_run_shards.py": 13.7,
    "tests/verification/test_roles.py": 13.0,
    "tests/verification/test_closed_loop_checks.py": 11.6,
    "tests/verification/test_report.py": 9.6,
    "tests/verification/test_isolation.py": 9.5,
    "tests/verification/test_determinism.py": 7.9,
    "tests/verification/test_ci_recipes.py": 7.7,
    "tests/verification/test_hard_cases.py": 6.6,
    "tests/ocp/test_fuzz_loading.py": 6.2,
    "tests/verification/test_process_hygiene.py": 5.9,
    "tests/benchmarks/test_report.py": 5.4,
    "tests/paper_solver/test_solver.py": 4.4,
    "tests/closed_loop/test_simulate_cli.py": 4.3,
    "tests/verification/test_check_registry.py": 4.3,
    "tests/closed_loop/test_rolling_horizon.py": 3.9,
    "tests/nlp_reference/test_ipopt.py": 3.8,
    "tests/ocp/test_hostile_input.py": 2.9,
    "tests/paper_solver/test_compile.py": 2.6,
    "tests/benchmarks/test_peers.py": 2.3,
    "tests/paper_solver/test_gradient.py": 1.9,
    "tests/paper_solver/test_saddle.py": 1.8,
    "tests/nlp_reference/test_convex.py": 0.8,
    "tests/nlp_reference/test_symbolic.py": 0.8,
    "tests/nlp_reference/test_cross_solver.py": 0.8,
    "tests/paper_solver/test_polyline.py": 0.6,
    "tests/nlp_reference/test_polyline.py": 0.6,
    "tests/paper_solver/test_line_search.py": 0.5,
    "tests/verification/test_checks.py": 0.4,
    "tests/benchmarks/test_helpers.py": 0.4,
    "tests/benchmarks/test_cold_caches.py": 0.3,
    "tests/verification/test_expected_measured.py": 0.2,
    "tests/ocp/test_models.py": 0.2,
}
DEFAULT_WEIGHT = 0.1   # a file whose every test took under 5 ms (not listed by --durations)
CACHE = ROOT / ".pytest_cache"   # pytest's cache of the project (its default cache_dir)
_LASTFAILED, _NODEIDS = Path("v/cache/lastfailed"), Path("v/cache/nodeids")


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
        value = 0                      # refused below, with the same line as 0
    if value < 1:
        raise SystemExit(f"TEST_SHARDS = {raw!r}: expected a whole number >= 1")
    return value


def _relay(number: int, stream, lock: threading.Lock) -> None:
    for line in iter(stream.readline, ""):
        with lock:
            sys.stdout.write(f"[{number}] {line}")
            sys.stdout.flush()


def _plain(argv: list[str]) -> bool:
    """Whether the arguments choose the tests (a path, a node id) or the base temp directory
    themselves: then one plain pytest runs them (dealt out, they would run in every shard)."""
    for arg in argv:
        if arg.startswith("--basetemp"):
            return True
        if not arg.startswith("-") and ("::" in arg or (ROOT / arg).exists() or Path(arg).exists()):
            return True
    return False


def combined_status(codes: list[int]) -> int:
    """The run's exit status: 0 when every shard's is; pytest's 5 (no test collected) of a shard
    that `-k`/`-m` left empty counts as 0 unless every shard's is 5; else the first other one."""
    if codes and all(code == 5 for code in codes):
        return 5
    return next((code for code in codes if code not in (0, 5)), 0)


def _read_json(path: Path, empty):
    """The JSON in `path`, or `empty` when it is absent or unreadable (a cache is advisory)."""
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return empty


def _own_cache(argv: list[str]) -> bool:
    """Whether the arguments leave pytest's cache to this runner."""
    return not any("cacheprovider" in arg or "cache_dir" in arg for arg in argv)


def seed_cache(shard_cache: Path) -> None:
    """Start a shard's cache with the project's last failures (for ``--lf``, ``--ff``)."""
    (shard_cache / _LASTFAILED).parent.mkdir(parents=True, exist_ok=True)
    (shard_cache / _LASTFAILED).write_text(json.dumps(_read_json(CACHE / _LASTFAILED, {})))


def merge_caches(shard_caches: list[Path]) -> dict:
    """Write the failures of a sharded run into the project's cache, as one pytest run would
    leave them, and return them. A test a shard collected is failed when that shard says so; a
    failure new to the run (a collection error, say) is kept; an earlier failure no shard
    collected is kept unless a shard dropped it (its file now collects)."""
    old = _read_json(CACHE / _LASTFAILED, {})
    caches = [(_read_json(c / _LASTFAILED, {}), set(_read_json(c / _NODEIDS, []))) for c in shard_caches]
    collected = set().union(*(ids for _, ids in caches))
    merged = {}
    for failed, ids in caches:
        merged.update({k: v for k, v in failed.items() if k in ids or k not in old})
    merged.update({k: v for k, v in old.items() if k not in collected and all(k in f for f, _ in caches)})
    nodeids = sorted(set(_read_json(CACHE / _NODEIDS, [])) | collected)
    for name, value in ((_LASTFAILED, merged), (_NODEIDS, nodeids)):
        (CACHE / name).parent.mkdir(parents=True, exist_ok=True)
        (CACHE / name).write_text(json.dumps(value, indent=2, sort_keys=True))
    return merged


_GRACE_S = 10.0   # a stopped shard's time to run its teardown before it is killed


def _stop(children: list[subprocess.Popen], signum: int) -> None:
    """Send `signum` to each shard's process group (pytest and every process it started), wait
    up to `_GRACE_S` for them, then kill what is left."""
    for child in children:
        if child.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(child.pid, signum)
    deadline = time.monotonic() + _GRACE_S
    for child in children:
        try:
            child.wait(timeout=max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            pass
    for child in children:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(child.pid, signal.SIGKILL)
        child.wait()


def main(argv: list[str]) -> int:
    count = _shard_count()
    pytest = [sys.executable, "-m", "pytest"]
    if count == 1 or _plain(argv):
        return subprocess.call(pytest + argv, cwd=ROOT)
    shards = deal(test_files(), count)
    lock = threading.Lock()
    children: list[subprocess.Popen] = []

    def on_term(signum, frame):           # a CI timeout, `kill`: stop the shards, not orphan them
        raise SystemExit(128 + signum)
    previous = signal.signal(signal.SIGTERM, on_term)
    own_cache = _own_cache(argv)
    with tempfile.TemporaryDirectory(prefix="ocp-verify-tests-") as tmp:
        relays, caches = [], []
        try:
            for number, files in enumerate(shards, start=1):
                print(f"[{number}] {len(files)} test files", flush=True)
                base = Path(tmp) / f"shard{number}"
                (base / "tmp").mkdir(parents=True)
                # a temp directory per shard: tests that clean up their own kind of folders in
                # the system's would otherwise remove the other shard's
                env = dict(os.environ, TMPDIR=str(base / "tmp"))
                cache = []
                if own_cache:   # a cache per shard: in a shared one the last shard's failures overwrite the others'
                    caches.append(base / "cache")
                    seed_cache(caches[-1])
                    cache = ["-o", f"cache_dir={caches[-1]}"]
                child = subprocess.Popen(pytest + ["--basetemp", str(base / "pytest"), *cache, *argv, *files], cwd=ROOT,
                                         env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                         encoding="utf-8", errors="replace", bufsize=1, start_new_session=True)
                relay = threading.Thread(target=_relay, args=(number, child.stdout, lock), daemon=True)
                relay.start()
                children.append(child)
                relays.append(relay)
            codes = [child.wait() for child in children]
        except KeyboardInterrupt:          # Ctrl-C: the shards, in sessions of their own, get it from here
            _stop(children, signal.SIGINT)
            print("run_shards: interrupted", file=sys.stderr)
            return 130
        except SystemExit as stop:
            _stop(children, signal.SIGTERM)
            print("run_shards: terminated", file=sys.stderr)
            return int(stop.code)
        finally:
            signal.signal(signal.SIGTERM, previous)
        for relay in relays:
            relay.join()
        if caches:
            merge_caches(caches)
    for number, code in enumerate(codes, start=1):
        print(f"[{number}] pytest exit status {code}")
    return combined_status(codes)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
