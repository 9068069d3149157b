"""The executors: a worker that dies during a run costs a retry, never a row."""
import functools

import pandas as pd

from verification.executors import Chunk, LocalExecutor, evaluate_chunk
from verification.families import suite_scenarios
from verification.rows import to_frame
from verification.runner import Task, provenance
from verification.tolerances import Config

from .sweep_helpers import comparable, die_once


def test_a_dead_local_worker_is_replaced_and_its_chunk_run_again(tmp_path):
    prov = provenance()
    tasks = [Task(i, family, s, "paper", Config(timing_repeats=1), "paper", prov)
             for i, (family, s) in enumerate(suite_scenarios("paper")[:4])]
    chunks = [Chunk(k, (tasks[2 * k], tasks[2 * k + 1])) for k in range(2)]
    executor = LocalExecutor(2, function=functools.partial(die_once, str(tmp_path / "killed")))
    results = dict((chunk.id, result) for chunk, result in executor.run(chunks))
    assert (tmp_path / "killed").exists() and sorted(results) == [0, 1]
    rows = [row for k in (0, 1) for row in results[k].rows]
    assert all(r["check"] != "evaluation_error" and r["quantity"] != "evaluation_error" for r in rows)
    expected = [row for chunk in chunks for row in evaluate_chunk(chunk).rows]
    pd.testing.assert_frame_equal(comparable(to_frame(rows)), comparable(to_frame(expected)))


def test_a_chunk_whose_worker_always_dies_becomes_failed_rows(tmp_path):
    prov = provenance()
    task = Task(0, "paper", suite_scenarios("paper")[0][1], "paper", Config(timing_repeats=1), "paper", prov)
    executor = LocalExecutor(2, retries=1, function=_always_dies)
    [(chunk, result)] = list(executor.run([Chunk(0, (task,))]))
    assert [r["quantity"] for r in result.rows] == ["evaluation_error"]
    assert "died 2 times" in result.rows[0]["detail"] and not result.rows[0]["passed"]


def _always_dies(chunk):
    import os
    os._exit(17)
