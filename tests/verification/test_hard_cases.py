"""Hard numerical cases (issue 8): both solvers return results with honest statuses, nothing
crashes, and no NaN or Inf reaches the rows without failing them."""
import math

import numpy as np
import pytest

from ocp import STATUSES
from verification.families import suite_scenarios
from verification.report import summary_markdown
from verification.rows import to_frame
from verification.executors import run_tasks
from verification.runner import Task, provenance
from verification.tolerances import Config


@pytest.fixture(scope="module")
def frame():
    config = Config(timing_repeats=1)
    tasks = [Task(i, family, s, "paper", config, "hard", provenance())
             for i, (family, s) in enumerate(suite_scenarios("hard"))]
    rows, _ = run_tasks(tasks, jobs=2, progress=False)
    return to_frame(rows)


def _status(frame, scenario, solver):
    rows = frame[(frame["scenario"] == scenario) & (frame["solver"] == solver) & (frame["check"] == "consistency")]
    return rows["status"].iloc[0]


def test_every_case_is_evaluated_without_a_crash(frame):
    assert frame["scenario"].nunique() == 11
    assert not (frame["quantity"] == "evaluation_error").any()
    assert set(frame["status"].replace("", np.nan).dropna()) <= set(STATUSES)


def test_a_claimed_convergence_is_a_verified_one(frame):
    for scenario in frame["scenario"].unique():
        rows = frame[frame["scenario"] == scenario]
        for solver, check, quantities in (("paper", "kkt_paper", ("pg_inf", "bound_violation")),
                                          ("ipopt", "kkt_ipopt", ("stationarity", "dynamics_residual", "bound_violation"))):
            if _status(frame, scenario, solver) != "converged":
                continue
            verified = rows[(rows["solver"] == solver) & (rows["check"] == check) & rows["quantity"].isin(quantities)]
            assert verified["passed"].all(), (scenario, solver, verified[["quantity", "value"]].to_dict("records"))


def test_no_nan_or_inf_passes_unflagged(frame):
    values = frame["value"].astype(float)
    judged = np.isfinite(frame["tolerance"].astype(float))   # an informational row (tolerance inf) judges nothing
    assert not frame[~np.isfinite(values) & judged]["passed"].any()
    assert (~np.isfinite(values)).any()          # the overflow case does produce them


def test_the_overflow_case_is_a_numerical_error_for_both(frame):
    assert _status(frame, "hard-wall-overflow", "paper") == "numerical_error"
    assert _status(frame, "hard-wall-overflow", "ipopt") == "numerical_error"
    assert "hard-wall-overflow" in summary_markdown(frame)   # listed among the failing rows


@pytest.mark.parametrize("scenario", ["hard-start-inside", "hard-far-away", "hard-tiny-dt", "hard-huge-radii",
                                      "hard-K1", "hard-K1-free", "hard-all-at-bounds"])
def test_the_tractable_cases_agree(frame, scenario):
    rows = frame[(frame["scenario"] == scenario) & (frame["check"] == "agreement") & (frame["quantity"] == "class")]
    assert rows["detail"].iloc[0] == "agree"
    assert frame[(frame["scenario"] == scenario) & (frame["check"] != "timing")]["passed"].all()
