"""Determinism (issue 8): two runs of the default suite give identical rows, timing aside.

The runs are of a sample of the suite, the first scenario of every family, so that every kind of
check and solver path is run twice without running the whole suite twice."""
import pandas as pd


from verification.families import suite_scenarios
from verification.rows import TIMING_CHECKS, TIMING_COLUMNS, to_frame
from verification.executors import run_tasks
from verification.runner import Task, provenance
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
    sample, taken = [], {}
    for i, (family, _) in enumerate(suite):   # the first scenario of every family
        if taken.get(family, 0) < 1:
            taken[family] = taken.get(family, 0) + 1
            sample.append(i)
    tasks = [Task(i, suite[i][0], suite[i][1], "paper", config, "default", prov) for i in sample]
    first, _ = run_tasks(tasks, jobs=2, progress=False)
    second, _ = run_tasks(tasks, jobs=2, progress=False)
    a, b = _without_timing(to_frame(first)), _without_timing(to_frame(second))
    assert len(a) > 100 and len(taken) >= 10
    pd.testing.assert_frame_equal(a, b)
