"""CI gating (issue 16): baseline mode, expected failures, honest exit codes and JUnit kinds."""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from ocp import SolveResult
from verification import checks
from verification.baseline import BaselineError, BaselineTolerances, compare_runs, load_baseline
from verification.cli import ERROR_LOG, main
from verification.expected import ExpectedFailure, ExpectedFailuresError, bundled, load_expected
from verification.families import suite_scenarios
from verification.gating import verdict
from verification.junit import write_junit
from verification.policy import gate_failures, inconclusive
from verification.check_registry import names as check_names
from verification.rows import read_rows, recompute_passed, write_rows
from verification.runner import with_reason
from verification.tolerances import Tolerances

PLUGIN = "tests.verification.plugins:slightly_worse"
NO_WALL_TIMES = ["--timing-threshold", "1e9"]   # tests never assert wall times (STYLE habit 9)


def _cases(path):
    suite = ET.parse(path).getroot().find("testsuite")
    return suite, {(c.get("classname"), c.get("name")): c for c in suite.iter("testcase")}


def _worse(frame, scenario, check, role="audited", quantity=None):
    """`frame` with one row of `check` on `scenario` made to fail."""
    frame = frame.copy()
    mask = (frame["scenario"] == scenario) & (frame["check"] == check) & (frame["role"] == role)
    if quantity:
        mask &= frame["quantity"] == quantity
    index = frame[mask & np.isfinite(frame["tolerance"])].index[0]
    frame.loc[index, "value"] = frame.loc[index, "tolerance"] * 10 + 1
    return recompute_passed(frame)


# -- baseline mode -------------------------------------------------------------------------------

# baseline mode on an unchanged run: tests/verification/test_ci_recipes.py (the GitHub job)

def test_baseline_names_the_regression_of_a_slightly_worse_plugin(paper_reference, fast_config_file, tmp_path,
                                                                    capsys):
    base, _ = paper_reference
    out = tmp_path / "run"
    code = main(["audit", "--no-plots", "--solver", PLUGIN, "--suite", "paper", "--out", str(out), "--jobs", "1",
                 "--chunk-size", "3", "--config", fast_config_file, "--baseline", str(base / "store"),
                 *NO_WALL_TIMES])
    text = (out / "regressions.md").read_text()
    printed = capsys.readouterr().out
    assert code == 1
    assert "**FAIL:" in text and "gate: REGRESSED" in printed
    assert "| new_failure | fig3 | kkt_paper | passed | failed | pg_inf=" in text
    assert "| gap | fig3 | optimality_gap |" in text and "| cost | fig3 | cost |" in text
    assert "| class | fig3 | agreement | agree | audited_failed |" in text
    assert "REGRESSION new_failure kkt_paper on fig3" in printed
    summary = (out / "summary.md").read_text()   # the reports say what the exit code says
    count = int(printed.split(f"baseline {base / 'store'}: ")[1].split(" regressions")[0])
    assert f"**REGRESSED**: {count} regressions against the baseline {base / 'store'}" in summary
    suite, cases = _cases(out / "junit.xml")
    regressions = [c for (cls, _), c in cases.items() if cls == "baseline"]
    assert int(suite.get("failures")) > 0 and regressions
    assert all(c.find("failure").get("type") == "regression" for c in regressions)


def test_a_baseline_gate_that_passes_on_known_failures_says_pass_in_every_report(paper_reference, fast_config_file,
                                                                                tmp_path, capsys):
    """With --baseline, failures in both runs are no regressions: exit 0, but summary.md said FAIL
    and the JUnit had a failure per check."""
    plugin = "tests.verification.plugins:standing_still"
    args = ["audit", "--no-plots", "--solver", plugin, "--suite", "paper", "--jobs", "1", "--config", fast_config_file,
            *NO_WALL_TIMES]
    assert main(args + ["--out", str(tmp_path / "base")]) == 1
    out = tmp_path / "again"
    assert main(args + ["--out", str(out), "--baseline", str(tmp_path / "base")]) == 0
    summary = (out / "summary.md").read_text()
    assert "**PASS**: 0 regressions against the baseline" in summary
    assert "This run's checks on their own:" in summary and "failing in the baseline too" in summary
    suite, cases = _cases(out / "junit.xml")
    assert suite.get("failures") == "0" and int(suite.get("skipped")) > 0
    assert {c.find("skipped").get("type") for c in cases.values() if c.find("skipped") is not None} == {"baseline_failure"}
    first_line = lambda: (out / "summary.md").read_text().split("\n")[2]  # noqa: E731
    assert main(["report", str(out)]) == 0 and first_line().startswith("**FAIL**")      # the checks on their own, said so
    assert "regressions.md is there: that gate was judged against a baseline" in capsys.readouterr().err
    assert main(["report", str(out), "--baseline", str(tmp_path / "base")]) == 0
    assert first_line().startswith("**PASS**: 0 regressions against the baseline")   # the gate's verdict again


def test_an_expected_failure_is_not_met_by_an_evaluation_error(paper_reference):
    # a scenario that raised has only its evaluation_error row: it was not evaluated, so its listed
    # failure neither happened nor passed (it was counted as an expected failure and an error at once)
    import pandas as pd
    from verification.expected import classify
    _, rows = paper_reference
    index = rows[rows["scenario"] == "fig3"]["index"].iloc[0]
    frame = rows[rows["scenario"] != "fig3"]
    error = frame.iloc[:1].copy()
    error[["scenario", "index", "check", "quantity", "passed", "value", "role"]] = [
        "fig3", index, "consistency", "evaluation_error", False, math.nan, "audited"]
    kinds = classify(pd.concat([frame, error], ignore_index=True), (ExpectedFailure("fig3", "consistency", "r"),))
    assert [e.scenario for e in kinds["not_run"]] == ["fig3"] and not kinds["failed"] and not kinds["passed"]
