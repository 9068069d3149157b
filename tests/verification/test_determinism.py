"""Determinism (issue 8): two runs of the default suite give identical rows, timing aside.

The runs are of a stratified sample of the suite — its first chunks, which mix every family in
proportion (`executors.plan_chunks`) — so the test takes a quarter of two whole runs."""
import pandas as pd

from verification.executors import plan_chunks

from verification.families import suite_scenarios
from verification.rows import TIMING_CHECKS, TIMING_COLUMNS, to_frame
from verification.runner import Task, provenance, run_tasks
from verification.tolerances import Config


def _without_timing(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows with every time removed: timing columns, and value, pass and detail of timing checks."""
    f = frame.drop(columns=TIMING_COLUMNS).copy()
    timed = f["check"].isin(TIMING_CHECKS)
    f.loc[timed, "value"], f.loc[timed, "passed"], f.loc[timed, "detail"] = 0.0, True, ""
    return f.reset_index(drop=True)


def test_two_runs_of_the_default_suite_give_the_same_rows():
    config = Config(timing_repeats=1)
    prov = provenance()
    suite = suite_scenarios("default")
    sample = sorted(i for chunk in plan_chunks([family for family, _ in suite], 25)[:2] for i in chunk)
    tasks = [Task(i, suite[i][0], suite[i][1], "paper", config, "default", prov) for i in sample]
    assert {t.family for t in tasks} == {family for family, _ in suite}   # every family is in the sample
    first, _ = run_tasks(tasks, jobs=2, progress=False)
    second, _ = run_tasks(tasks, jobs=2, progress=False)
    a, b = _without_timing(to_frame(first)), _without_timing(to_frame(second))
    assert len(a) > 500
    pd.testing.assert_frame_equal(a, b)
