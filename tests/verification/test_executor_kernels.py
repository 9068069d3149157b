"""The paper solver's kernels are made ready once, in the process that starts the pool (issue 15,
item 3; compiled in as many child processes as the pool has workers, loaded there): forked
workers inherit them instead of each compiling the same kernels."""
import os

from verification import executors
from verification.executors import Chunk, LocalExecutor


def test_the_parent_compiles_before_the_pool_forks(monkeypatch):
    calls = []
    monkeypatch.setattr(executors, "_ensure_kernels", lambda chunks, jobs=1: calls.append((os.getpid(), [c.id for c in chunks], jobs)))
    results = list(LocalExecutor(2).run([Chunk(0, ()), Chunk(1, ())]))
    assert sorted(chunk.id for chunk, _ in results) == [0, 1]
    assert calls == [(os.getpid(), [0, 1], 2)]   # the workers' own (no-op) calls happen in their processes


def test_a_chunk_asks_for_the_fast_kernels_of_its_model_and_dimension_pairs(monkeypatch):
    import paper_solver
    asked = []
    monkeypatch.setattr(paper_solver, "compile_kernels", lambda parts=None, pairs=None, jobs=1: asked.append((parts, pairs, jobs)))

    class T:   # only what _ensure_kernels reads of a task
        def __init__(self, model, p):
            self.scenario = type("S", (), {"vehicle": type("V", (), {"model": model, "x0": (0.0,) * p})})()

    chunks = [Chunk(0, (T("unicycle", 2), T("single_integrator", 3))), Chunk(1, (T("unicycle", 2),))]
    executors._ensure_kernels(chunks, 2)
    assert asked == [(("fast",), [("single_integrator", 3), ("unicycle", 2)], 2)]   # compiled in 2 processes


def test_the_progress_line_says_fail_only_for_what_fails_the_gate():
    from verification.executors import ChunkResult, progress_line
    from verification.rows import make_row

    def row(scenario, check, quantity, passed, role="audited"):
        return make_row({"scenario": scenario, "index": 0}, solver="paper", check=check, quantity=quantity,
                        value=1.0, tolerance=0.5, passed=passed, role=role)

    class T:
        def __init__(self, name):
            self.scenario = type("S", (), {"name": name})()

    chunk = Chunk(3, (T("a"), T("b")))
    gap = row("a", "optimality_gap", "gap", False)                  # judged by the suite's gap policy
    reference = row("b", "kkt_ipopt", "stationarity", False, role="reference")   # inconclusive
    line = progress_line(2, 9, 1.0, chunk, ChunkResult([gap, reference, row("b", "timing", "ratio", True)], {}, 0.5, ""))
    assert line.endswith("ok (inconclusive kkt_ipopt@b; gap over tolerance optimality_gap@a)")
    kkt = row("b", "kkt_paper", "stationarity", False)
    line = progress_line(2, 9, 1.0, chunk, ChunkResult([gap, kkt], {}, 0.5, ""))
    assert line.endswith("FAIL kkt_paper@b; gap over tolerance optimality_gap@a")
    assert progress_line(2, 9, 1.0, chunk, ChunkResult([], {}, 0.5, "")).endswith("ok")
