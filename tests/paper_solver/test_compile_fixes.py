"""The three numba fixes of `paper_solver.numba_compile` and the parallel compile of
`paper_solver.compile_parallel` (issues 15 and 16: the cold start)."""
import os
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest
from numba import njit
from numba.core import caching
from numba.core import inline_closurecall as icc

from paper_solver import numba_compile
from paper_solver.compile_parallel import _groups, compile_in_processes


def test_the_fixes_are_in_force_on_the_numba_they_were_written_for():
    njit(lambda a: a + 1.0)(1.0)   # a compile in this process: fix 1 is applied as it starts
    assert numba_compile.applied == {"one_scope_per_inline": True, "locked_cache_writes": True,
                                     "load_without_refresh": True}
    assert icc.InlineWorker.inline_ir._paper_solver_fix and caching.Cache.load_overload._paper_solver_fix


def test_a_process_that_only_loads_cached_kernels_never_readies_the_compiler(tmp_path):
    # fix 3: a cached solve skips numba's refresh (0.5 s), and fix 1 waits for a compile; a
    # compile afterwards still readies the target and gets fix 1; the solve's answer is the one of
    # this process, its target readied as numba does it unfixed
    code = textwrap.dedent("""
        import sys
        from numba.core import base, event
        refreshes = []
        refresh = base.BaseContext.refresh
        base.BaseContext.refresh = lambda self: (refreshes.append(1), refresh(self))[1]
        import numpy as np
        from numba import njit
        from ocp import load_bundled
        from paper_solver import numba_compile, solve
        r = solve(load_bundled("fig1"))
        print(len(refreshes), numba_compile.applied["one_scope_per_inline"], r.status, r.nit, repr(r.cost))
        print(njit(lambda a: np.sum(np.sort(a)))(np.array([3.0, 1.0])), len(refreshes) > 0,
              numba_compile.applied["one_scope_per_inline"])
    """)
    lines = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PAPER_SOLVER_NUMBA_FIXES="1"),
                           capture_output=True, text=True, check=True).stdout.split("\n")
    loaded, compiled = lines[0].split(), lines[1].split()
    assert loaded[:2] == ["0", "False"]
    assert compiled == ["4.0", "True", "True"]   # the refresh counter counts: a compile refreshed
    from numba.core.registry import cpu_target
    from ocp import load_bundled
    from paper_solver import solve
    cpu_target.target_context.refresh()
    here = solve(load_bundled("fig1"))
    assert loaded[2:] == [here.status, str(here.nit), repr(here.cost)]   # the same iterations, cost to the last digit


def test_inlining_with_one_memo_compiles_the_same_results():
    @njit(inline="always")
    def inner(a, k):
        s = 0.0
        for i in range(a.shape[0]):
            if a[i] > k:
                s += a[i] * k
            else:
                s -= a[i]
        return s

    @njit
    def outer(a):
        return inner(a, 0.5) + inner(a, 0.25) * inner(a, 2.0)

    a = np.linspace(-1.0, 3.0, 17)
    expected = inner.py_func(a, 0.5) + inner.py_func(a, 0.25) * inner.py_func(a, 2.0)
    assert outer(a) == pytest.approx(expected, rel=1e-15)


def test_another_numba_is_left_as_it_is(monkeypatch):
    def inline_ir(self, caller_ir, block, i, callee_ir, callee_freevars, arg_typs=None):
        return "someone else's inliner"

    monkeypatch.setattr(icc.InlineWorker, "inline_ir", inline_ir)
    assert numba_compile._share_scope_in_inline_copies() is False
    assert icc.InlineWorker.inline_ir is inline_ir


def _index_file(tmp_path):
    return caching.IndexDataCacheFile(str(tmp_path), "f-1.py311", source_stamp=(1.0, 10))


def test_a_cache_write_waits_for_another_writer_holding_the_index(tmp_path):
    # The writer A reads the index, takes its time, writes its entry (another process's compile,
    # simulated by the lock it holds). B saves meanwhile. Without the lock B's entry is lost
    # (A writes back the index it read before B's entry); with it, B waits and both survive.
    index_file = _index_file(tmp_path)
    holding = threading.Event()

    def writer_a():
        with numba_compile._exclusive(index_file._index_path + ".lock"):
            holding.set()
            overloads = index_file._load_index()
            time.sleep(0.3)
            overloads["A"] = index_file._data_name(1)
            index_file._save_index(overloads)
            index_file._save_data(overloads["A"], "a")

    a = threading.Thread(target=writer_a)
    a.start()
    holding.wait()
    index_file.save("B", "b")
    a.join()
    assert index_file.load("A") == "a" and index_file.load("B") == "b"


def test_specialisations_are_dealt_to_the_processes():
    pairs = [("m1", 2), ("m2", 2), ("m3", 2), ("m4", 3), ("m5", 2)]
    groups = _groups(pairs, 2)
    assert sorted(p for g in groups for p in g) == sorted(pairs)
    assert sorted(len(g) for g in groups) == [2, 3]
    assert _groups(pairs[:1], 4) == [[("m1", 2)]]
    assert _groups(pairs, 0) == [pairs]


def test_a_child_that_fails_is_a_line_not_an_exception():
    pairs = [("no_such_model", 2), ("nor_this", 3)]
    failures = compile_in_processes(pairs, ("fast",), 2)
    assert len(failures) == 2                                  # one child per pair, each failed
    assert all("failed (exit 1)" in f for f in failures)
    assert any("no_such_model" in f for f in failures) and any("nor_this" in f for f in failures)
    assert len(compile_in_processes(pairs, ("fast",), 1)) == 1   # one child for both
    assert compile_in_processes([], ("fast",), 2) == []


def test_the_cache_probe_compiles_nothing_on_an_empty_cache(tmp_path):
    # a fresh process with an empty cache: the probe says "not cached" at once, writes nothing
    code = textwrap.dedent("""
        import time
        from paper_solver.compile_parallel import load_if_cached
        from paper_solver.solver import _load_or_compile, _warmed
        t = time.perf_counter()
        print(load_if_cached(_load_or_compile, "single_integrator", 2, ("fast",)), len(_warmed), time.perf_counter() - t)
    """)
    out = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path)),
                         capture_output=True, text=True, check=True).stdout.split()
    assert out[:2] == ["False", "0"]
    assert float(out[2]) < 3.0                           # a compile of it takes 10-25 s
    assert not any(path.suffix == ".nbc" for path in tmp_path.rglob("*"))


def test_the_cache_probe_loads_what_is_cached():
    from paper_solver.compile_parallel import load_if_cached
    from paper_solver.solver import _load_or_compile
    from ocp import Mission, Scenario, Vehicle
    from paper_solver import solve
    v = Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0))
    solve(Scenario("p", 3, 1.0, v, Mission("move_along_axis", 1.0, (0.1, 0.1))))   # compiled or loaded here
    assert load_if_cached(_load_or_compile, "single_integrator", 2, ("fast",)) is True


def test_a_cold_start_compiles_in_a_child_and_runs_what_it_loads(tmp_path):
    # numba #10617 here: kernels compiled in the process that runs them ran 1.7x slower than the
    # same kernels loaded from the cache; so the solving process only ever loads them
    code = textwrap.dedent("""
        from paper_solver import algorithm as alg, solver
        solver._warm_up("single_integrator", 2, ("gradient",))      # the cheapest part (~1 s)
        stats = alg.gradient_packed.stats
        print(sum(stats.cache_hits.values()), len(alg.gradient_packed.signatures))
    """)
    run = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path)),
                         capture_output=True, text=True, check=True)
    assert run.stdout.split() == ["1", "1"]       # its one specialisation loaded from the cache, not compiled here
    assert "single_integrator, p = 2, in a child process" in run.stderr
    assert "in this process" not in run.stderr
