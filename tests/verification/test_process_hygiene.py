"""Process hygiene and bounded memory (issue 16, item 6): pool workers die with their parent, and
the caches keyed by problem structure are LRUs of a documented size."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from nlp_reference import guess, ipopt, symbolic
from nlp_reference.cache import STRUCTURE_CACHE_SIZE, StructureCache
from verification import checks

SWEEP = textwrap.dedent("""
    import time
    from verification.executors import Chunk, LocalExecutor

    def sleepy(chunk):
        time.sleep(120)

    if __name__ == "__main__":
        for _ in LocalExecutor(2, function=sleepy).run([Chunk(0, ()), Chunk(1, ())]):
            pass
""")


def _children(pid: int) -> list[int]:
    out = []
    try:
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/children") as f:
                out += [int(c) for c in f.read().split()]
    except OSError:
        pass
    return out


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for a reaper that is not there counts as gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            state = next(line for line in f if line.startswith("State:"))
    except (OSError, StopIteration):
        return False
    return "Z" not in state.split()[1]


def _children_die_with(parent: subprocess.Popen, at_least: int, settle_s: float) -> None:
    """Wait for `at_least` live children of `parent`, give them `settle_s` (past their prctl),
    SIGKILL the parent and assert that the children are gone within 5 s."""
    try:
        deadline, kids = time.monotonic() + 30, []
        while time.monotonic() < deadline and len(kids) < at_least:
            time.sleep(0.1)
            kids = [c for c in _children(parent.pid) if _alive(c)]
        assert len(kids) >= at_least, "the children did not start"
        time.sleep(settle_s)
        parent.send_signal(signal.SIGKILL)
        parent.wait(10)
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline and any(_alive(k) for k in kids):
            time.sleep(0.1)
        assert not any(_alive(k) for k in kids), [k for k in kids if _alive(k)]
    finally:
        parent.kill()
        for k in _children(parent.pid):
            try:
                os.kill(k, signal.SIGKILL)
            except OSError:
                pass


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
def test_pool_workers_die_when_the_parent_is_sigkilled(tmp_path):
    script = tmp_path / "sweep.py"
    script.write_text(SWEEP)
    # the pool's two workers (and its helpers), past their initializer (prctl)
    _children_die_with(subprocess.Popen([sys.executable, str(script)], cwd=os.getcwd()), 2, 0.5)


def test_the_structure_cache_drops_the_least_recently_used():
    cache = StructureCache(maxsize=2)
    cache["a"], cache["b"] = 1, 2
    assert cache["a"] == 1          # a read makes "a" the most recent
    cache["c"] = 3                  # so "b" goes
    assert list(cache) == ["a", "c"] and "b" not in cache
    assert cache.get("b") is None and cache.get("c") == 3
    cache["a"] = 10                 # an overwrite is a use too
    cache["d"] = 4
    assert dict(cache) == {"a": 10, "d": 4}
    with pytest.raises(ValueError, match="maxsize must be >= 1"):
        StructureCache(0)


def test_the_four_structure_caches_are_bounded():
    caches = {"ipopt": ipopt._NLP_CACHE, "guess": guess._GUESS_CACHE, "symbolic": symbolic._SHOOTING_CACHE,
              "checks": checks._MultipleShootingPartials._cache}
    for name, cache in caches.items():
        assert isinstance(cache, StructureCache), name
    assert ipopt._NLP_CACHE.maxsize == 2 * STRUCTURE_CACHE_SIZE  # a cold and a warm NLP per structure
    assert {c.maxsize for n, c in caches.items() if n != "ipopt"} == {STRUCTURE_CACHE_SIZE}


def test_an_evicted_structure_is_rebuilt(monkeypatch):
    """Beyond the bound the oldest structure's functions go, and come back (rebuilt) when needed."""
    monkeypatch.setattr(symbolic, "_SHOOTING_CACHE", StructureCache(maxsize=2))
    structures = [("single_integrator", "move_along_axis", K, 2, ()) for K in (2, 3, 4)]
    first = symbolic._shooting_functions(structures[0])
    assert symbolic._shooting_functions(structures[0]) is first     # cached
    for s in structures[1:]:
        symbolic._shooting_functions(s)
    assert structures[0] not in symbolic._SHOOTING_CACHE and len(symbolic._SHOOTING_CACHE) == 2
    again = symbolic._shooting_functions(structures[0])
    assert again is not first and float(again.cost([1.0] * 4, _params(structures[0]))) == \
        float(first.cost([1.0] * 4, _params(structures[0])))


def _params(structure):
    from nlp_reference.parameters import parameter_values
    from ocp.random_scenarios import random_scenario
    scenario = random_scenario(0, model="single_integrator", mission="move_along_axis", p=2, n_obstacles=0,
                               walls=False, horizon=structure[2], name="lru")
    assert scenario.structure == structure
    return parameter_values(scenario)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
def test_kernel_compiling_children_die_when_the_parent_is_sigkilled(tmp_path):
    # paper_solver.compile_parallel: a parent compiling the kernels in a child (empty cache), killed
    code = ("from paper_solver.compile_parallel import compile_in_processes; "
            "compile_in_processes([('single_integrator', 2)], ('fast',), 1)")
    parent = subprocess.Popen([sys.executable, "-c", code], env=dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path)))
    _children_die_with(parent, 1, 1.0)   # 1 s: past the child's prctl (its first statement after the imports)
