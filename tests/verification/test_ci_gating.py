"""CI gating (issue 16): baseline mode, expected failures, honest exit codes and JUnit kinds."""
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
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


def test_a_baseline_gate_that_passes_on_known_failures_says_pass_in_every_report(failing_run, fast_config_file,
                                                                                tmp_path, capsys):
    """With --baseline, failures in both runs are no regressions: exit 0, but summary.md said FAIL
    and the JUnit had a failure per check. The baseline: the session's audit of the same plugin
    (`failing_run`, exit 1)."""
    plugin = "tests.verification.plugins:standing_still"
    args = ["audit", "--no-plots", "--solver", plugin, "--suite", "paper", "--jobs", "1", "--config", fast_config_file,
            *NO_WALL_TIMES]
    base = failing_run
    out = tmp_path / "again"
    assert main(args + ["--out", str(out), "--baseline", str(base)]) == 0
    summary = (out / "summary.md").read_text()
    assert "**PASS**: 0 regressions against the baseline" in summary
    assert "This run's checks on their own:" in summary and "failing in the baseline too" in summary
    suite, cases = _cases(out / "junit.xml")
    assert suite.get("failures") == "0" and int(suite.get("skipped")) > 0
    assert {c.find("skipped").get("type") for c in cases.values() if c.find("skipped") is not None} == {"baseline_failure"}
    first_line = lambda: (out / "summary.md").read_text().split("\n")[2]  # noqa: E731
    assert main(["report", "--no-plots", str(out)]) == 0 and first_line().startswith("**FAIL**")      # the checks on their own, said so
    assert "regressions.md is there: that gate was judged against a baseline" in capsys.readouterr().err
    assert main(["report", "--no-plots", str(out), "--baseline", str(base)]) == 0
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


def test_compare_runs_judges_gap_timing_and_class_changes_by_their_tolerances(paper_reference):
    _, rows = paper_reference
    assert compare_runs(rows, rows).regressions == [] and compare_runs(rows, rows).improvements == []
    worse = rows.copy()
    gap = (worse["check"] == "optimality_gap") & (worse["quantity"] == "gap") & (worse["role"] == "audited")
    at = gap & (worse["scenario"] == "fig3")
    worse.loc[at, "value"] += 2e-6
    timing = (worse["check"] == "timing") & (worse["quantity"] == "median_s") & (worse["role"] == "audited")
    worse.loc[timing, "value"] *= 3
    cls = (worse["check"] == "agreement") & (worse["quantity"] == "class") & (worse["scenario"] == "fig3")
    worse.loc[cls, "detail"] = "distinct_local_minima"
    kinds = {(c.kind, c.scenario) for c in compare_runs(rows, worse).regressions}
    assert kinds == {("gap", "fig3"), ("timing", "(suite)"), ("class", "fig3")}
    lenient = BaselineTolerances(gap=1e-5, timing_ratio=4.0)
    assert [c.kind for c in compare_runs(rows, worse, lenient).regressions] == ["class"]
    improved = {(c.kind, c.scenario) for c in compare_runs(worse, rows).improvements}
    assert improved == {("gap", "fig3"), ("timing", "(suite)"), ("class", "fig3")}


def test_a_failure_already_in_the_baseline_is_no_regression(paper_reference):
    _, rows = paper_reference
    failing = _worse(rows, "fig1", "kkt_paper", quantity="pg_inf")
    comparison = compare_runs(failing, failing)
    assert comparison.regressions == [] and comparison.known_failures == [("fig1", "kkt_paper")]
    assert [(c.kind, c.scenario, c.check) for c in compare_runs(rows, failing).regressions] == \
        [("new_failure", "fig1", "kkt_paper")]


def test_a_baseline_is_judged_by_this_runs_tolerances_so_edited_ones_hide_nothing(paper_reference, tmp_path):
    """audit 12, F1: a baseline whose audited tolerances were all set to -1 (or 0) "failed" every
    check, so no failure of the new run was a regression (a plugin returning u = 0 passed)."""
    _, rows = paper_reference
    failing = _worse(rows, "fig1", "kkt_paper", quantity="pg_inf")
    for tolerance in (0.0, -1.0):
        edited = rows.copy()
        judged = np.isfinite(edited["tolerance"]) & (edited["role"] == "audited")
        edited.loc[judged, "tolerance"] = tolerance
        edited = recompute_passed(edited)
        assert [(c.kind, c.scenario, c.check) for c in compare_runs(edited, failing).regressions] == \
            [("new_failure", "fig1", "kkt_paper")]
    edited.to_csv(tmp_path / "results.csv", index=False)      # the negative ones: refused outright
    with pytest.raises(BaselineError, match=r"not a run's rows: a negative tolerance on \d+ rows"):
        load_baseline(tmp_path)
    # a tolerance tightened since the baseline makes no regression of its own: the baseline is
    # judged by it too, so a check failing it failed before as well
    tight = rows.copy()
    tight.loc[(tight["check"] == "kkt_paper") & (tight["quantity"] == "pg_inf"), "tolerance"] = 0.0
    tight = recompute_passed(tight)
    comparison = compare_runs(rows, tight)
    assert comparison.regressions == [] and ("fig1", "kkt_paper") in comparison.known_failures


def test_a_baselines_rows_edited_beside_its_store_are_taken_from_the_store(paper_reference, tmp_path, capsys):
    """audit 14, F2: the failing rows of this run copied into the baseline's results file (its
    store left alone) made every failure "failing in both", and u = 0 passed a --baseline gate.
    The store's rows are the baseline now, with a warning naming the difference."""
    import shutil
    out, rows = paper_reference
    copy = tmp_path / "baseline"
    shutil.copytree(out / "store", copy / "store")
    write_rows(rows, copy)                                   # the run as it was: read silently
    assert compare_runs(load_baseline(copy), rows).regressions == []
    assert "differs" not in capsys.readouterr().err
    failing = _worse(rows, "fig1", "kkt_paper", quantity="pg_inf")
    write_rows(failing, copy)                                # the forgery: the failure "was there before"
    assert compare_runs(read_rows(copy / "results.parquet"), failing).regressions == []   # what it hid
    baseline = load_baseline(copy)
    err = capsys.readouterr().err
    assert "differs from its run's store on 1 rows of other values" in err and "taken from the store" in err
    assert [(c.kind, c.scenario, c.check) for c in compare_runs(baseline, failing).regressions] == \
        [("new_failure", "fig1", "kkt_paper")]


def test_a_baseline_results_file_of_junk_is_refused_from_its_first_line(tmp_path):
    """audit 14, F4: 400 MB of zeros as results.csv was parsed whole (13 s, 3 GB) before its
    one-line error; its first line is checked first now."""
    junk = tmp_path / "zeros"
    junk.mkdir()
    with open(junk / "results.csv", "wb") as handle:
        handle.truncate(400 << 20)                   # sparse: no disk, no time
    with pytest.raises(BaselineError, match="no line break in its first 65536 bytes"):
        load_baseline(junk)
    other = tmp_path / "other"
    other.mkdir()
    (other / "results.csv").write_text("a,b,c\n" + "1,2,3\n" * 1000)
    with pytest.raises(BaselineError, match=r"not a results file, columns missing: \['suite'"):
        load_baseline(other)


def test_a_folder_without_a_run_is_a_usage_error(tmp_path):
    with pytest.raises(BaselineError, match="no results.csv"):
        load_baseline(tmp_path)
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "o"), "--baseline", str(tmp_path)]) == 2


def test_a_baseline_without_roles_is_a_usage_error_not_a_silent_pass(paper_reference, tmp_path):
    # without roles, the gap, cost and timing comparisons would find no audited rows and compare nothing
    _, rows = paper_reference
    rows.drop(columns=["role"]).to_csv(tmp_path / "results.csv", index=False)
    with pytest.raises(BaselineError, match=r"results.csv: not a run's rows: column role is missing or not one of audited"):
        load_baseline(tmp_path)
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "o"), "--baseline", str(tmp_path)]) == 2


def test_a_baseline_with_a_blank_cost_where_kkt_passed_is_a_usage_error(paper_reference, tmp_path):
    _, rows = paper_reference
    rows = rows.copy()
    rows.loc[(rows["scenario"] == "fig1") & (rows["role"] == "audited"), "cost"] = float("nan")
    rows.to_csv(tmp_path / "results.csv", index=False)
    with pytest.raises(BaselineError, match=r"column cost is not a number on 1 scenarios whose kkt_paper passed \(e.g. fig1\)"):
        load_baseline(tmp_path)


def test_gaps_and_costs_the_baseline_has_no_number_for_are_listed_as_not_compared(paper_reference):
    from verification.baseline import markdown
    _, rows = paper_reference
    base = rows.copy()
    gap = (base["scenario"] == "fig2a") & (base["check"] == "optimality_gap") & (base["role"] == "audited")
    base.loc[gap, "value"] = float("nan")
    comparison = compare_runs(recompute_passed(base), rows)
    assert comparison.uncompared == [("gap", "fig2a")] and comparison.regressions == []
    text = markdown(comparison, "base", BaselineTolerances())
    assert "1 scenarios whose gap in the baseline is not a number" in text and "fig2a" in text


def test_a_baseline_of_another_seed_names_other_problems_and_is_refused(tmp_path, capsys, fast_config_file):
    from verification.baseline import other_problems
    drawn = {"suite": "paper", "seed": 1, "families": ["random_m1"]}
    others = other_problems(drawn, "paper", 0, ["random_m1"])
    assert "m1-005" in others and len(others) == len(suite_scenarios("paper", 0, ["random_m1"]))
    assert other_problems(drawn, "paper", 1, ["random_m1"]) == []          # the same draw
    assert other_problems(dict(drawn, families=["paper"]), "paper", 0, ["paper"]) == []   # the seed draws nothing there
    assert other_problems(None, "paper", 0, None) == []
    # at the command line: refused before the sweep, naming both seeds (the baseline a partial
    # run of one scenario drawn with seed 1: its store is the one of its rows)
    base = tmp_path / "base"
    args = ["gate", "--no-plots", "--suite", "paper", "--family", "random_m1", "--jobs", "1", "--chunk-size", "1",
            "--config", fast_config_file]
    assert main(args + ["--seed", "1", "--max-chunks", "1", "--out", str(base)]) == 1      # INCOMPLETE
    capsys.readouterr()
    assert main(args + ["--out", str(tmp_path / "o"), "--baseline", str(base)]) == 2
    err = capsys.readouterr().err
    assert "its suite paper seed 1, this run's suite paper seed 0" in err and "m1-0" in err


def test_a_store_of_a_later_sweep_in_the_same_folder_is_not_the_rows_store(paper_reference, tmp_path):
    # a sweep started later in the folder (and interrupted) leaves its manifest beside the old
    # results.csv: its policy and missing chunks must not judge the old rows
    import json
    import shutil
    from verification.baseline import run_store
    out, rows = paper_reference
    assert run_store(out, rows) is not None and run_store(out / "store", rows) is not None
    later = tmp_path / "later"
    shutil.copytree(out, later)
    manifest = json.loads((later / "store" / "manifest.json").read_text())
    manifest["chunks"] = [dict(c, id=c["id"] + 100) for c in manifest["chunks"]]   # chunks not run yet
    (later / "store" / "manifest.json").write_text(json.dumps(manifest))
    assert run_store(later, rows) is None


# -- expected failures ---------------------------------------------------------------------------

def test_expected_failures_skip_listed_failures_and_report_unexpected_passes(paper_reference, tmp_path):
    _, rows = paper_reference
    frame = _worse(rows, "fig1", "kkt_paper", quantity="pg_inf")
    expected = (ExpectedFailure("fig1", "kkt_paper", "planted"), ExpectedFailure("fig2a", "kkt_paper", "fixed since"))
    v = verdict(frame, expected)
    assert v.failed == [] and [e.scenario for e in v.expected] == ["fig1"]
    assert [e.scenario for e in v.unexpected_passes] == ["fig2a"]
    assert v.exit_code == 0 and verdict(frame, expected, strict=True).exit_code == 1
    assert verdict(frame).exit_code == 1
    suite, cases = _cases(write_junit(frame, tmp_path / "j.xml", expected=expected, strict=True))
    assert cases[("paper.fig1", "kkt_paper[paper]")].find("skipped").get("type") == "expected_failure"
    assert "planted" in cases[("paper.fig1", "kkt_paper[paper]")].find("skipped").get("message")
    assert cases[("paper.fig2a", "kkt_paper[paper]")].find("failure").get("type") == "unexpected_pass"
    assert (suite.get("failures"), suite.get("skipped")) == ("1", "1")


@pytest.mark.parametrize("text, match", [
    ("[[expected]]\nscenario = 'a'\ncheck = 'kkt_paper'\n", "'reason' must be a non-empty string"),
    ("[[expected]]\nscenario = 'a'\ncheck = 'kkt'\nreason = 'r'\n", "check 'kkt' is not one of"),
    ("[[expected]]\nscenario = 'a'\ncheck = 'kkt_paper'\nreason = 'r'\nwhy = 1\n", "unknown key 'why'"),
    ("[[expected]]\nscenario = 'a'\ncheck = 'kkt_paper'\nreason = 'r'\nrole = 'both'\n", "role 'both'"),
    ("expected = 'x'\n", "must be an array of tables"),
    ("[[expected]\n", "not valid TOML"),
])
def test_a_malformed_expected_failures_file_names_the_entry_and_key(tmp_path, text, match):
    path = tmp_path / "x.toml"
    path.write_text(text)
    with pytest.raises(ExpectedFailuresError, match=match):
        load_expected(path)
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "o"), "--expected-failures", str(path)]) == 2


@pytest.mark.parametrize("make, match", [
    (lambda p: os.mkfifo(p), "is a FIFO; an expected-failures file must be a regular file"),   # audit 12: hung
    (lambda p: p.write_text("x = " + "[" * 100_000 + "]" * 100_000 + "\n"), "nested more than 32 deep"),  # was exit 3
    (lambda p: p.write_bytes(b"\xef\xbb\xbf[[expected]]\nscenario = 'fig1'\ncheck = 'kkt_paper'\nreason = 'r'\n"
                             b"quantity = 'pg_inf'\nstatus = 'converged'\nfingerprint = 'f'\n"), None),
])
def test_an_expected_failures_file_is_read_within_the_scenario_files_limits(tmp_path, make, match):
    """A FIFO, a device or a deeply nested file is refused at once, in one line (exit 2); a
    byte-order mark is accepted, as in scenario and config files."""
    path = tmp_path / "x.toml"
    make(path)
    if match is None:
        assert load_expected(path)[0].scenario == "fig1"
        return
    with pytest.raises(ExpectedFailuresError, match=match):
        load_expected(path)
    with pytest.raises(ExpectedFailuresError, match="is a device"):
        load_expected("/dev/zero")


@pytest.mark.parametrize("suite", ["hard", "full"])
def test_the_shipped_expected_failures_name_scenarios_and_checks_of_their_suite(suite):
    entries = load_expected(bundled(suite))
    names = {s.name for _, s in suite_scenarios(suite)} | {"(suite)"}   # every family: full's entries span them
    assert entries and all(e.scenario in names and e.check in check_names() and e.reason for e in entries)


# -- honest signals --------------------------------------------------------------------------------

def test_a_reference_failure_is_inconclusive_not_a_failure_of_the_audited_solver(paper_reference, tmp_path):
    _, rows = paper_reference
    frame = _worse(rows, "fig1", "kkt_ipopt", role="reference")
    assert inconclusive(frame).sum() == 1 and not gate_failures(frame).any()
    v = verdict(frame)
    assert v.exit_code == 0 and v.inconclusive == [("fig1", "ipopt", "kkt_ipopt")]
    suite, cases = _cases(write_junit(frame, tmp_path / "j.xml"))
    error = cases[("paper.fig1", "kkt_ipopt[ipopt]")].find("error")
    assert error.get("type") == "reference_failed" and "inconclusive" in error.get("message")
    assert (suite.get("errors"), suite.get("failures")) == ("1", "0")
    both = _worse(frame, "fig1", "kkt_paper", quantity="pg_inf")   # the audited verdict is not softened
    assert verdict(both).exit_code == 1 and verdict(both).failed == [("fig1", "paper", "kkt_paper")]


def test_a_closed_loop_reference_failure_is_inconclusive_too():
    from verification.rows import make_row, to_frame
    info = dict(suite="closed_loop", family="cl", scenario="cl-1", index=0, model="m", mission="x", p=2, K=5,
                n_obstacles=1, git_rev="r", versions="v", machine="h")
    def frame(cls):
        return to_frame([make_row(info, solver="both", role="both", check="closed_loop_agreement", quantity="class",
                                  value=1.0, tolerance=0.0, passed=False, detail=f"{cls}: split at k = 3"),
                         make_row(info, solver="both", role="both", check="closed_loop_agreement",
                                  quantity="cross_reference_from_audited", value=0.1, tolerance=1e-6, passed=False)])
    assert inconclusive(frame("reference_failed")).all() and not gate_failures(frame("reference_failed")).any()
    assert gate_failures(frame("audited_failed")).all() and gate_failures(frame("both_failed")).all()


def test_an_evaluation_error_is_exit_3_and_a_junit_error(paper_reference, tmp_path):
    _, rows = paper_reference
    frame = rows.copy()
    at = frame.index[(frame["scenario"] == "fig1") & (frame["check"] == "consistency")][0]
    frame.loc[at, ["quantity", "value", "tolerance", "detail"]] = ["evaluation_error", math.nan, 0.0,
                                                                    "ZeroDivisionError: planted | tb"]
    v = verdict(recompute_passed(frame))
    assert v.exit_code == 3 and v.word == "ERROR"
    _, cases = _cases(write_junit(recompute_passed(frame), tmp_path / "j.xml"))
    assert cases[("paper.fig1", "consistency[paper]")].find("error").get("type") == "evaluation_error"


def test_a_crash_of_the_verifier_exits_3_with_the_traceback_in_out(tmp_path, monkeypatch, capsys):
    import verification.families

    def broken(*args, **kwargs):
        raise RuntimeError("planted internal error")

    monkeypatch.setattr(verification.families, "suite_scenarios", broken)
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path)]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"ocp-verify: internal error: RuntimeError: planted internal error (traceback in {tmp_path / ERROR_LOG})"]
    log = (tmp_path / ERROR_LOG).read_text()
    assert "Traceback (most recent call last)" in log and "in broken" in log


def test_the_reason_of_a_failed_solve_reaches_the_rows():
    from ocp import load_scenario, bundled_path
    s = load_scenario(bundled_path("fig1"))
    nan = np.full((s.horizon, s.control_dim), np.nan)
    died = SolveResult(solver="p:f", status="error", u=nan, x=np.full((s.horizon + 1, s.state_dim), np.nan),
                       cost=math.nan, message="the plugin's process died: killed by signal SIGKILL")
    outcome = with_reason(checks.consistency(s, "p:f", nan, math.nan, None, Tolerances()), died)
    assert outcome.measurements[0].detail == ("u is missing or not finite "
                                              "(error: the plugin's process died: killed by signal SIGKILL)")


def test_junit_of_an_incomplete_run_skips_what_it_did_not_reach(fast_config_file, tmp_path):
    junit = tmp_path / "j.xml"
    code = main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path), "--jobs", "1", "--chunk-size", "3",
                 "--max-chunks", "1", "--config", fast_config_file, "--junit", str(junit)])
    assert code == 1
    suite, cases = _cases(junit)
    skipped = [c for c in cases.values() if c.find("skipped") is not None]
    assert len(skipped) == 11 and all(c.find("skipped").get("type") == "not_reached" for c in skipped)
    assert suite.get("skipped") == "11" and suite.get("failures") == "0"
    props = {p.get("name"): p.get("value") for p in suite.find("properties")}
    assert props["suite"] == "paper" and props["seed"] == "0" and props["config"] == fast_config_file
    assert props["revision"] and "numpy=" in props["versions"] and props["config_fingerprint"]


def _measured_file(path, frame, run) -> str:
    """Every failing row of `frame` listed as `expected_measured` writes it (its quantity, status,
    fingerprint from the store of `run`, and bound)."""
    from verification.expected_measured import measured, suite_fingerprints, to_toml
    path.write_text(to_toml(measured(frame, suite_fingerprints(run)), ["measured"]))
    return str(path)


def test_summary_and_rebuilt_report_say_pass_where_the_gate_passes_on_expected_failures(
        paper_reference, fast_config_file, tmp_path, capsys):
    """summary.md said FAIL while the gate exited 0 on its expected failures."""
    base, rows = paper_reference
    frame = _worse(rows, "fig1", "kkt_paper", quantity="pg_inf")
    run = tmp_path / "edited"
    write_rows(frame, run)
    listed = _measured_file(tmp_path / "expected.toml", frame, base)
    first_line = lambda folder: (folder / "summary.md").read_text().split("\n")[2]  # noqa: E731
    assert main(["report", "--no-plots", str(run)]) == 0 and first_line(run).startswith("**FAIL**: 1 failing checks")
    assert main(["report", "--no-plots", str(run), "--expected-failures", listed]) == 0
    assert first_line(run).startswith("**PASS**: 0 failing checks")
    assert "kkt_paper[pg_inf] on fig1 (<= " in (run / "summary.md").read_text()
    assert main(["report", str(run), "--expected-failures", str(tmp_path / "absent.toml")]) == 2
    # the gate itself: a plugin's failures listed, exit 0, and its summary.md says so
    out = tmp_path / "gate"
    args = ["audit", "--no-plots", "--solver", PLUGIN, "--suite", "paper", "--out", str(out), "--jobs", "1",
            "--config", fast_config_file, *NO_WALL_TIMES]
    assert main(args) == 1
    failing = verdict(read_rows(out)).failed
    assert failing and first_line(out).startswith(f"**FAIL**: {len(failing)} failing checks")
    assert main(args + ["--expected-failures", _measured_file(tmp_path / "plugin.toml", read_rows(out), out)]) == 0
    assert first_line(out).startswith("**PASS**: 0 failing checks")


def test_a_listed_gap_over_its_tolerance_is_an_expected_failure_not_an_unexpected_pass(paper_reference):
    # a gap row fails no gate by itself (the gap policy judges the share); listed, its failure was
    # counted as an unexpected pass, so --strict-expected failed a gate that should pass
    _, rows = paper_reference
    gaps = rows[rows["check"] == "optimality_gap"].groupby("scenario")["passed"].all()
    within = gaps[gaps].index[0]                       # a scenario whose gap is within its tolerance
    frame = _worse(rows, within, "optimality_gap")
    assert not frame[(frame["scenario"] == within) & (frame["check"] == "optimality_gap")]["passed"].all()
    assert verdict(frame).exit_code == 0               # over tolerance, and the policy allows it
    listed = (ExpectedFailure(within, "optimality_gap", "a known worse minimum"),)
    v = verdict(frame, listed, strict=True)
    assert [e.scenario for e in v.expected] == [within] and v.unexpected_passes == [] and v.exit_code == 0
    v = verdict(rows, listed, strict=True)             # within its tolerance: an unexpected pass
    assert [e.scenario for e in v.unexpected_passes] == [within] and v.exit_code == 1


@pytest.mark.parametrize("junit, match", [("dir", "exists and is not a regular file"),
                                          ("/dev/full", "exists and is not a regular file"),
                                          ("/proc/version", "on the virtual file system")])
def test_an_unusable_junit_file_is_refused_before_the_sweep(tmp_path, capsys, junit, match):
    """audit 12, F7: --junit was opened after the sweep (minutes), then exit 3 or a hang on a FIFO."""
    if junit == "dir":
        junit = str(tmp_path)
    out = tmp_path / "never"
    assert main(["gate", "--suite", "paper", "--no-plots", "--out", str(out), "--junit", junit]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"ocp-verify: error: --junit {junit}") and match in err and "\n" not in err
    assert not out.exists()   # nothing was run


def test_an_unusable_step_summary_is_a_warning_never_a_hang(tmp_path, capsys):
    from verification.baseline import append_to_step_summary, write_markdown
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    assert append_to_step_summary(str(fifo), "x") != ""          # no reader: refused at once, not waited on
    assert append_to_step_summary(str(tmp_path), "x").startswith("cannot open")
    assert append_to_step_summary("/dev/full", "x") == "not a regular file"
    page = tmp_path / "summary.md"
    assert append_to_step_summary(str(page), "a\n") == "" and append_to_step_summary(str(page), "b\n") == ""
    assert page.read_text() == "a\nb\n"
    written = write_markdown("# r", tmp_path / "out", {"GITHUB_STEP_SUMMARY": str(fifo)})
    assert written == [tmp_path / "out" / "regressions.md"]
    assert "warning: GITHUB_STEP_SUMMARY" in capsys.readouterr().err


def test_report_rebuilds_from_the_runs_store_when_its_results_file_was_edited(failing_run, tmp_path, capsys):
    """audit 12, F8: tolerances raised to 1e300 in results.csv made `report` write PASS beside the
    store that holds the run's failing rows."""
    import shutil
    run = tmp_path / "run"
    shutil.copytree(failing_run, run)
    for name in ("results.parquet",):
        (run / name).unlink(missing_ok=True)
    rows = pd.read_csv(run / "results.csv", keep_default_na=False)
    judged = (rows["check"] != "gap_policy") & np.isfinite(rows["tolerance"].astype(float))
    rows.loc[judged, "tolerance"] = 1e300
    rows.to_csv(run / "results.csv", index=False)
    assert main(["report", "--no-plots", str(run)]) == 0
    err = capsys.readouterr().err
    assert "results.csv differs from the run's store on" in err and "the reports are rebuilt from the store" in err
    assert (run / "summary.md").read_text().splitlines()[2].startswith("**FAIL**")
    assert not (run / "plots").exists()   # report --no-plots: the tables and the verdict only
    shutil.rmtree(run / "store")          # without the store the file is all there is: rebuilt from it
    assert main(["report", "--no-plots", str(run)]) == 0 and "differs" not in capsys.readouterr().err
    (run / "store").mkdir()                # a store that cannot be read (audit 14): said, not silent
    (run / "store" / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    assert main(["report", "--no-plots", str(run)]) == 0
    assert "store cannot be read or is another sweep's" in capsys.readouterr().err


def test_compare_exits_3_when_a_scenario_could_not_be_evaluated(paper_reference, tmp_path, monkeypatch, capsys):
    """audit 12: `compare` made an evaluation error a FAIL (exit 1) where `gate` says 3."""
    import verification.sweep
    _, rows = paper_reference
    broken = rows.copy()
    first = broken.index[(broken["scenario"] == "fig1") & (broken["check"] == "consistency")][0]
    broken.loc[first, ["quantity", "passed", "value"]] = ["evaluation_error", False, math.nan]
    monkeypatch.setattr(verification.sweep, "sweep", lambda run, spec: (rows if spec == "paper" else broken, 1.0, 0))
    assert main(["compare", "--solver", "paper", "--solver", "ipopt", "--suite", "paper", "--no-plots",
                 "--out", str(tmp_path)]) == 3
    assert "evaluating 1 scenarios raised" in capsys.readouterr().err
    monkeypatch.setattr(verification.sweep, "sweep", lambda run, spec: (rows, 1.0, 0))
    assert main(["compare", "--solver", "paper", "--solver", "ipopt", "--suite", "paper", "--no-plots",
                 "--out", str(tmp_path / "ok")]) == 0


def test_the_baselines_gap_policy_is_made_again_by_this_runs_policy(paper_reference):
    """audit 13, A1: a baseline run with a stricter gap tolerance (1e-12) kept its gap policy
    failing after its rows were re-judged one by one, so this run's gap-policy failure was
    "failing in both" and a --baseline gate passed; and one share's failure hid another's."""
    from verification.policy import POLICY_CHECK, with_policy
    from verification.tolerances import GapPolicy
    _, rows = paper_reference
    gap = (rows["check"] == "optimality_gap") & (rows["quantity"] == "gap") & (rows["role"] == "audited")
    strict = rows.copy()
    strict.loc[gap, "tolerance"] = 1e-12
    # (level 1: no misses beyond the reference's allowed by the sign test, which at 1e-12
    # finds both solvers over the tolerance everywhere, as often as each other)
    strict = with_policy(recompute_passed(strict), GapPolicy(tolerance=1e-12, discordance_level=1.0))
    assert not strict[strict["check"] == POLICY_CHECK]["passed"].all()        # the strict baseline's policy fails
    worse = rows.copy()
    worse.loc[gap, "value"] = 1.0                                              # every gap over the tolerance
    worse = with_policy(recompute_passed(worse), GapPolicy())
    label = ("(suite)", "gap_policy[optimality_gap_share]")
    judged = compare_runs(strict, worse, policy=GapPolicy())
    assert ("new_failure", *label) in {(c.kind, c.scenario, c.check) for c in judged.regressions}
    assert label not in judged.known_failures
    # without this run's policy the baseline's own verdict stands: the hole the policy closes
    assert label in compare_runs(strict, worse).known_failures


def test_solve_and_compare_name_the_non_default_settings_they_judge_by(paper_reference, tmp_path, monkeypatch,
                                                                        capsys):
    """audit 13, A2/A3: `solve --config` and `compare --config` with pg_inf 1e300 passed u = 0 and
    said nothing about the settings."""
    import json as _json
    import verification.sweep
    loose = tmp_path / "loose.toml"
    loose.write_text("[tolerances]\npg_inf = 1e300\n")
    said = "not the defaults: tolerances.pg_inf 1e+300 (default 1e-05)"
    assert main(["solve", "fig3", "--solver", "tests.verification.plugins:standing_still", "--json",
                 "--config", str(loose)]) == 0
    captured = capsys.readouterr()
    assert said in captured.err and "unverified" not in _json.loads(captured.out)
    _, rows = paper_reference
    monkeypatch.setattr(verification.sweep, "sweep", lambda run, spec: (rows, 1.0, 0))
    assert main(["compare", "--solver", "paper", "--solver", "ipopt", "--suite", "paper", "--no-plots",
                 "--out", str(tmp_path / "c"), "--config", str(loose)]) == 0
    assert said in capsys.readouterr().out.splitlines()[-1]
    assert said in (tmp_path / "c" / "compare.md").read_text()


@pytest.mark.parametrize("name", ["results.csv", "store/manifest.json", "summary.md"])
def test_a_junit_file_among_the_runs_own_files_is_refused(tmp_path, capsys, name):
    """audit 13, C1: --junit OUT/store/manifest.json overwrote the run's evidence and the gate passed."""
    out = tmp_path / "o"
    assert main(["gate", "--suite", "paper", "--no-plots", "--out", str(out), "--junit", str(out / name)]) == 2
    assert "is one of the run's own files in --out" in capsys.readouterr().err and not out.exists()


# -- audit 17: bounds of whole-suite entries, baselines judged otherwise, stores with chunks deleted ----

def _no_reference_anywhere(rows):
    """The paper suite's rows with every reference answer failing kkt_ipopt: reference_coverage 14 of 14."""
    from verification.policy import with_policy
    from verification.tolerances import GapPolicy
    frame = rows.copy()
    frame.loc[(frame["role"] == "reference") & (frame["check"] == "kkt_ipopt"), "passed"] = False
    return with_policy(frame, GapPolicy())


def test_a_suite_entry_excuses_its_share_and_no_more(paper_reference):
    frame = _no_reference_anywhere(paper_reference[1])
    hard = [e for e in load_expected(bundled("hard")) if e.scenario == "(suite)"]
    assert [(e.check, e.at_most) for e in hard] == [("reference_coverage", 0.2728)]
    v = verdict(frame, hard)        # hard.toml's 3 of 11 must not hide 14 of 14 (before: exit 0)
    assert ("(suite)", "paper", "reference_coverage") in v.failed and v.exit_code == 1
    assert [e.check for e in v.exceeded] == ["reference_coverage"] and v.expected == []
    wide = (ExpectedFailure("(suite)", "reference_coverage", "all of them", at_most=1.0),)
    assert verdict(frame, wide).exit_code == 0
    # an entry for one share of the gap policy does not excuse the other
    gaps = paper_reference[1].copy()
    row = (gaps["check"] == "gap_policy") & (gaps["quantity"] == "optimality_gap_share")
    gaps.loc[row, ["value", "passed"]] = [0.6, False]
    closed = (ExpectedFailure("(suite)", "gap_policy", "closed loop", quantity="closed_loop_gap_share", at_most=1.0),)
    assert verdict(gaps, closed).exit_code == 1
    opened = (ExpectedFailure("(suite)", "gap_policy", "open loop", quantity="optimality_gap_share", at_most=0.6),)
    assert verdict(gaps, opened).exit_code == 0


def test_the_junit_skips_a_suite_case_only_within_its_entrys_bound(paper_reference, tmp_path):
    frame = _no_reference_anywhere(paper_reference[1])
    narrow = (ExpectedFailure("(suite)", "reference_coverage", "3 of 11", at_most=0.2728),)
    _, cases = _cases(write_junit(frame, tmp_path / "narrow.xml", expected=narrow))
    case = cases[("(suite).(suite)", "reference_coverage[paper]")]
    assert case.find("failure") is not None and case.find("skipped") is None
    wide = (ExpectedFailure("(suite)", "reference_coverage", "all", at_most=1.0),)
    _, cases = _cases(write_junit(frame, tmp_path / "wide.xml", expected=wide))
    assert cases[("(suite).(suite)", "reference_coverage[paper]")].find("skipped") is not None


@pytest.mark.parametrize("entry, words", [
    ("scenario = '(suite)'\ncheck = 'reference_coverage'", "needs 'at_most'"),
    ("scenario = '(suite)'\ncheck = 'gap_policy'\nat_most = -1", "'at_most' must be a share"),
    ("scenario = '(suite)'\ncheck = 'gap_policy'\nat_most = true", "'at_most' must be a share"),
    ("scenario = '(suite)'\ncheck = 'reference_coverage'\nat_most = 1.0", "below 1 (1 would excuse every"),
    ("scenario = '(suite)'\ncheck = 'reference_coverage'\nat_most = 1" + "0" * 400, "'at_most' must be a share"),
    ("scenario = '(suite)'\ncheck = 'gap_policy'\nat_most = 0.6", "needs 'quantity'"),
    ("scenario = '(suite)'\ncheck = 'reference_coverage'\nquantity = 'inconclusive_share'\nat_most = 0.1\n"
     "role = 'reference'", "role 'reference' would name rows that do not exist"),
    ("scenario = '(suite)'\ncheck = 'gap_policy'\nat_most = 0.6\nquantity = 'share'", "needs 'quantity'"),
    ("scenario = 'fig1'\ncheck = 'reference_coverage'\nat_most = 0.1", "scenario must be '(suite)'"),
    ("scenario = '(suite)'\ncheck = 'kkt_paper'", "never on '(suite)'"),
    ("scenario = 'fig1'\ncheck = 'kkt_paper'\nat_most = 0.1", "on one scenario needs 'quantity', 'status', 'fingerprint'"),
    ("scenario = 'fig1'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\nstatus = 'converged'",
     "on one scenario needs 'fingerprint'"),
    ("scenario = 'fig1'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\nstatus = 1\nfingerprint = 'f'",
     "'status' must be a non-empty string"),
    ("scenario = 'fig1'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\nstatus = 'converged'\nfingerprint = 'f'\n"
     "at_most = nan", "'at_most' must be a finite number"),
    ("scenario = '(suite)'\ncheck = 'reference_coverage'\nquantity = 'inconclusive_share'\nat_most = 0.1\n"
     "status = 'converged'", "'status' and 'fingerprint' name one scenario's solve"),
    ("scenario = '(suite)'\ncheck = 'gap_policy'\nat_most = 0.1\nquantity = ''", "'quantity' must be a non-empty"),
])
def test_a_bad_suite_entry_is_an_error_naming_the_key(tmp_path, entry, words):
    path = tmp_path / "bad.toml"
    path.write_text(f"[[expected]]\n{entry}\nreason = 'r'\n")
    with pytest.raises(ExpectedFailuresError, match="entry 1") as caught:
        load_expected(path)
    assert words in str(caught.value) and str(path) in str(caught.value)


def test_listed_failures_with_no_rows_here_are_named(paper_reference, capsys):
    from verification.gating import print_verdict
    _, rows = paper_reference
    v = verdict(rows, load_expected(bundled("hard")))    # another suite's file: its scenarios are not here
    assert v.exit_code == 0 and len(v.not_run) == 19 and v.expected == []
    assert [e.check for e in v.unexpected_passes] == ["reference_coverage"]   # the one row both suites have
    print_verdict(v, rows, 1.0)
    assert "19 listed expected failures have no rows in this run" in capsys.readouterr().out


def test_a_baseline_judged_under_other_settings_is_refused(paper_reference, tmp_path, capsys):
    base, _ = paper_reference            # judged with [timing] repeats = 1
    code = main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "run"), "--baseline", str(base)])
    err = capsys.readouterr().err
    assert code == 2 and "judged otherwise than this one: timing_repeats 1 (this run 5)" in err
    assert not (tmp_path / "run" / "results.csv").exists()   # refused before the sweep
    short = tmp_path / "short.toml"
    short.write_text("[timing]\nrepeats = 1\n[limits]\nsolve_time_s = 0.5\n")
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "run"), "--baseline", str(base),
                 "--config", str(short)]) == 2
    assert "solve_time_limit_s 60.0 (this run 0.5)" in capsys.readouterr().err


def test_report_refuses_rows_without_their_coverage_row_and_warns_without_a_store(paper_reference, tmp_path, capsys):
    _, rows = paper_reference
    run = tmp_path / "bare"
    write_rows(rows[rows["check"] != "reference_coverage"], run)
    assert main(["report", "--no-plots", str(run)]) == 2
    assert "without their reference_coverage row" in capsys.readouterr().err
    write_rows(rows, run)
    assert main(["report", "--no-plots", str(run)]) == 0
    assert "has no store: the reports are rebuilt from the rows file alone" in capsys.readouterr().err


def test_report_on_a_store_with_chunks_deleted_is_incomplete(paper_reference, tmp_path, capsys):
    import json
    import shutil
    from verification.baseline import with_stored_policy
    from verification.store import read_store
    base, _ = paper_reference
    run = tmp_path / "cut"
    shutil.copytree(base, run)
    manifest_file = run / "store" / "manifest.json"
    manifest = json.loads(manifest_file.read_text())
    gone = manifest["chunks"].pop()                     # the last chunk, from the plan and the parts alike
    for part in (run / "store" / "parts").glob(f"chunk-{gone['id']:05d}*"):
        part.unlink()
    manifest_file.write_text(json.dumps(manifest))
    store = read_store(run / "store")
    write_rows(with_stored_policy(store.frame(), store.manifest), run)   # the rows made to agree with what is left
    assert main(["report", "--no-plots", str(run)]) == 0
    err = capsys.readouterr().err
    names = [s[2] for s in gone["scenarios"]]
    assert f"{len(names)} scenarios of suite 'paper' are in no chunk of the store ({names[0]}" in err
    assert (run / "summary.md").read_text().split("\n")[2].startswith("**INCOMPLETE")


# -- audit 18: baselines without their store, edited manifests, duplicate bounds ---------------------

def _copy_run(base, to):
    import shutil
    shutil.copytree(base, to)
    return to


def test_a_baseline_without_its_store_or_with_another_runs_store_is_refused(paper_reference, tmp_path, capsys):
    import shutil
    base, rows = paper_reference
    bare = tmp_path / "bare"
    bare.mkdir()
    shutil.copy(base / "results.csv", bare / "results.csv")     # the rows alone: how they were judged is unknown
    with pytest.raises(BaselineError, match="comes without its run's store"):
        load_baseline(bare)
    other = _copy_run(base, tmp_path / "other")                 # the store's run and the rows' differ
    write_rows(rows[rows["scenario"] != "fig1"], other)
    with pytest.raises(BaselineError, match="its store is not the run of results"):
        load_baseline(other)
    assert len(load_baseline(base)) == len(rows)                # the run with its store: accepted
    code = main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "run"), "--baseline", str(bare)])
    assert code == 2 and "comes without its run's store" in capsys.readouterr().err


def test_a_baseline_manifest_without_its_settings_is_refused(paper_reference, tmp_path, fast_config_file, capsys):
    import json
    base = _copy_run(paper_reference[0], tmp_path / "base")
    manifest_file = base / "store" / "manifest.json"
    manifest = json.loads(manifest_file.read_text())
    del manifest["config"]
    manifest_file.write_text(json.dumps(manifest))
    code = main(["gate", "--no-plots", "--suite", "paper", "--out", str(tmp_path / "run"), "--baseline", str(base),
                 "--config", fast_config_file])
    assert code == 2 and "its manifest records no --config settings" in capsys.readouterr().err


def test_report_refuses_a_store_whose_manifest_names_another_suite_and_a_suite_unknown_is_incomplete(
        paper_reference, tmp_path, capsys):
    import json
    run = _copy_run(paper_reference[0], tmp_path / "run")
    manifest_file = run / "store" / "manifest.json"
    manifest = json.loads(manifest_file.read_text())
    manifest_file.write_text(json.dumps(dict(manifest, suite="hard2")))    # its rows say paper
    assert main(["report", "--no-plots", str(run)]) == 2
    assert "its manifest names suite 'hard2', its rows paper" in capsys.readouterr().err
    manifest_file.write_text(json.dumps(manifest))
    frame = read_rows(run).assign(suite="mine")                  # a suite this version cannot make, consistently
    write_rows(frame, run)
    for part in (run / "store" / "parts").glob("*.parquet"):
        pd.read_parquet(part).assign(suite="mine").to_parquet(part)
    manifest_file.write_text(json.dumps(dict(manifest, suite="mine")))
    assert main(["report", "--no-plots", str(run)]) == 0
    assert "is not one this version makes" in capsys.readouterr().err
    assert (run / "summary.md").read_text().split("\n")[2].startswith("**INCOMPLETE")


def test_report_with_a_baseline_needs_both_stores(paper_reference, tmp_path, capsys):
    import shutil
    base, _ = paper_reference
    bare = tmp_path / "bare"
    bare.mkdir()
    shutil.copy(base / "results.csv", bare / "results.csv")
    run = _copy_run(base, tmp_path / "run")
    assert main(["report", "--no-plots", str(run), "--baseline", str(bare)]) == 2
    assert "comes without its run's store" in capsys.readouterr().err
    assert main(["report", "--no-plots", str(bare), "--out", str(tmp_path / "r"), "--baseline", str(base)]) == 2
    assert "has no store, so how its run was judged cannot be compared" in capsys.readouterr().err
    assert main(["report", "--no-plots", str(run), "--baseline", str(base)]) == 0    # both stores, judged alike


def test_two_entries_for_one_check_are_an_error(tmp_path):
    path = tmp_path / "dup.toml"
    entry = "[[expected]]\nscenario = '(suite)'\ncheck = 'reference_coverage'\nquantity = 'inconclusive_share'\n"
    path.write_text(f"{entry}at_most = 0.1\nreason = 'a'\n\n{entry}at_most = 0.9\nreason = 'b'\n")
    with pytest.raises(ExpectedFailuresError, match="entry 2: the same check as entry 1"):
        load_expected(path)
    path.write_text("[[expected]]\nscenario = 'fig1'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\nstatus = 'converged'\n"
                    "fingerprint = 'f'\nreason = 'a'\n\n" * 2)
    with pytest.raises(ExpectedFailuresError, match="entry 2: the same check as entry 1"):
        load_expected(path)


def test_an_entry_measured_on_another_problem_is_refused_before_the_sweep(paper_reference, tmp_path, capsys):
    """Audit 24 F2: entries matched by name alone excused failures of another seed's random world.
    An entry carries the fingerprint of the scenario it was measured on; a run whose scenario of
    that name is another problem refuses the file (exit 2) before it sweeps."""
    from verification.expected import other_problems
    from verification.store import fingerprint
    seed0 = {s.name: fingerprint(s) for _, s in suite_scenarios("paper", seed=0, families=["random_m1"])}
    seed1 = {s.name: fingerprint(s) for _, s in suite_scenarios("paper", seed=1, families=["random_m1"])}
    name = sorted(seed0)[0]
    assert name in seed1 and seed1[name] != seed0[name]          # one name, two problems
    path = tmp_path / "seed0.toml"
    path.write_text(f"[[expected]]\nscenario = '{name}'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\n"
                    f"status = 'converged'\nfingerprint = '{seed0[name]}'\nreason = 'measured on seed 0'\n")
    entries = load_expected(path)
    assert other_problems(entries, seed0) == []
    assert other_problems(entries, seed1) == [
        f"kkt_paper[pg_inf] on {name} (status converged): measured on fingerprint {seed0[name]}, this run's {name} is "
        f"{seed1[name]}"]
    out = tmp_path / "o"
    assert main(["gate", "--no-plots", "--suite", "paper", "--family", "random_m1", "--seed", "1", "--out", str(out),
                 "--expected-failures", str(path)]) == 2
    err = capsys.readouterr().err
    assert "1 entries were measured on other problems" in err and seed0[name] in err and "seed 1" in err
    assert not (out / "store").exists()                          # refused before anything ran
    # report rebuilds a run's verdict: the same check against the run's store
    other = tmp_path / "fig1.toml"
    other.write_text("[[expected]]\nscenario = 'fig1'\ncheck = 'kkt_paper'\nquantity = 'pg_inf'\n"
                     "status = 'converged'\nfingerprint = '0123456789abcdef'\nreason = 'another fig1'\n")
    assert main(["report", "--no-plots", str(paper_reference[0]), "--out", str(tmp_path / "r"),
                 "--expected-failures", str(other)]) == 2
    assert "0123456789abcdef" in capsys.readouterr().err


# -- audit 19: the baseline's scenarios of a name are this run's problems, in report too ------------

def test_other_seeds_problems_are_named_and_a_manifest_this_version_cannot_make_is_refused():
    from verification.baseline import other_problems
    seed1 = {"suite": "paper", "seed": 1, "families": ["random_m1"]}
    names = other_problems(seed1, "paper", 0, ["random_m1"])
    assert len(names) > 0 and all(n.startswith("m1-") for n in names)
    assert other_problems(dict(seed1, seed=0), "paper", 0, ["random_m1"]) == []
    with pytest.raises(BaselineError, match="not ones this version makes"):
        other_problems(dict(seed1, families=["random_m1", "bogus"]), "paper", 0, ["random_m1"])


def test_report_with_a_baseline_checks_its_scenarios_are_this_runs(paper_reference, tmp_path, capsys):
    import json
    base = _copy_run(paper_reference[0], tmp_path / "base")
    manifest_file = base / "store" / "manifest.json"
    manifest_file.write_text(json.dumps(dict(json.loads(manifest_file.read_text()), families=["paper", "bogus"])))
    run = _copy_run(paper_reference[0], tmp_path / "run")
    assert main(["report", "--no-plots", str(run), "--baseline", str(base)]) == 2   # before: compared by name
    assert "not ones this version makes" in capsys.readouterr().err
