"""Roles, not names (issue 14): FATROP is a second reference that agrees with IPOPT, a run's
reference is chosen by name, `compare` writes its report, and `run_suite` gives the CLI's rows.
The registry's conformance test is tests/solvers/test_registry.py."""
import numpy as np
import pandas as pd
import pytest

from nlp_reference import solve_fatrop, solve_ipopt
from solvers import REFERENCES
from verification import run_suite
from verification.cli import main
from verification.families import suite_scenarios
from verification.rows import read_rows

from .sweep_helpers import comparable

PAPER = {s.name: s for _, s in suite_scenarios("paper")}
CONVEX = [s for f, s in suite_scenarios("default", families=["convex"])][:8]


def test_fatrop_and_ipopt_reach_the_same_point_on_the_paper_and_convex_scenarios():
    for s in list(PAPER.values()) + CONVEX:
        a, b = solve_ipopt(s), solve_fatrop(s)
        assert a.status == b.status == "converged", s.name
        assert abs(a.cost - b.cost) <= 1e-6 * max(1.0, abs(a.cost)), (s.name, a.cost, b.cost)
        assert np.max(np.abs(a.x - b.x)) <= 1e-3, s.name
        assert b.extra["bound_relaxation"] <= 1e-7   # projected back onto the box: a few 1e-8 at most


def test_the_reference_is_chosen_by_name(tmp_path, fast_config_file):
    assert main(["gate", "--no-plots", "--suite", "paper", "--reference", "fatrop", "--out", str(tmp_path), "--jobs", "2",
                 "--config", fast_config_file]) == 0
    frame = read_rows(tmp_path)
    reference = frame[frame["role"] == "reference"]
    assert set(reference["solver"]) == {"fatrop", "fatrop+ipopt"}
    assert set(frame[frame["role"] == "audited"]["solver"]) == {"paper"}
    assert "ipopt" not in set(frame["solver"])     # IPOPT only checks the reference (reference_agreement)
    classes = frame[(frame["check"] == "reference_agreement") & (frame["quantity"] == "class")]
    assert len(classes) == 14 and classes["passed"].all()


def test_an_unknown_reference_is_a_usage_error(tmp_path, capsys):
    assert main(["gate", "--no-plots", "--suite", "paper", "--reference", "paper", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--reference 'paper'" in err[0] and str(list(REFERENCES)) in err[0]


def test_compare_three_solvers_writes_every_table_and_the_profile(tmp_path, fast_config_file):
    code = main(["compare", "--no-plots", "--solver", "paper", "--solver", "ipopt", "--solver", "fatrop", "--suite", "paper",
                 "--family", "paper", "--out", str(tmp_path), "--jobs", "2", "--config", fast_config_file])
    assert code == 0
    text = (tmp_path / "compare.md").read_text()
    for heading in ("## Per family", "## Agreement matrix", "## Worst cases per solver", "## Performance profile"):
        assert heading in text
    table = pd.read_csv(tmp_path / "compare.csv")
    assert set(table["solver"]) == {"paper", "ipopt", "fatrop"} and table["ratio_to_fastest"].min() == 1.0
    assert (tmp_path / "compare_plots" / "performance_profile.png").read_bytes()[:4] == b"\x89PNG"
    for solver in ("paper", "ipopt", "fatrop"):
        assert (tmp_path / solver / "results.csv").is_file()
    assert "| ipopt | fatrop | 14 | 14 | 1 |" in text   # the two interior-point codes agree everywhere


def test_compare_needs_two_solvers(tmp_path):
    assert main(["compare", "--no-plots", "--solver", "paper", "--suite", "paper", "--out", str(tmp_path)]) == 2


def test_two_solvers_whose_folders_would_collide_are_a_usage_error(tmp_path, capsys):
    # pk.b_c:d and pk.b:c_d both make the folder pk.b_c_d: the second run would replace the first's
    assert main(["compare", "--no-plots", "--solver", "pk.b_c:d", "--solver", "pk.b:c_d", "--suite", "paper",
                 "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pk.b_c:d and pk.b:c_d" in err[0] and "pk.b_c_d" in err[0]


def test_the_comparison_of_an_incomplete_run_says_incomplete_not_pass(paper_reference, tmp_path):
    from verification.compare import write_comparison
    _, rows = paper_reference
    write_comparison({"paper": rows, "other": rows}, tmp_path, {"paper": 2, "other": 0})
    text = (tmp_path / "compare.md").read_text()
    assert "paper: INCOMPLETE (2 chunks not run; 0 failing rows in the rest)" in text
    assert "other: PASS (0 failing rows)" in text


def test_run_suite_returns_the_rows_of_the_cli(paper_reference, fast_config_file):
    result = run_suite("paper", solvers=["paper"], reference="ipopt", jobs=1, config=fast_config_file, chunk_size=3)
    assert result.passed and result.summary().startswith("**PASS**")
    pd.testing.assert_frame_equal(comparable(result.rows), comparable(paper_reference[1]))
    # audit 24 F4: the API's verdict says it was judged under the config's settings, as summary.md does
    assert result.settings == ["timing_repeats 1 (default 5)"]
    assert result.summary().endswith("not the defaults: timing_repeats 1 (default 5). Its verdict is the verdict under them.")
    # review of audit 24, R5: an incomplete run's summary says so, as `passed` does
    from verification.api import SuiteResult
    incomplete = SuiteResult(rows=result.rows, missing_chunks=2)
    assert not incomplete.passed and incomplete.summary().startswith("**INCOMPLETE (2 chunks not run)**")


def test_the_cross_starts_follow_the_registry_capabilities():
    from verification.check_registry import cross_starts
    assert cross_starts({"audited": "paper", "reference": "ipopt"}) == dict(reference="ipopt", audited_restart="paper")
    # FATROP takes no primal-dual start: the cross start at the audited answer falls to a reference that does
    assert cross_starts({"audited": "lbfgsb", "reference": "fatrop"}) == dict(reference="ipopt", audited_restart="lbfgsb")
    assert cross_starts({"audited": "my.module:solve", "reference": "ipopt"})["audited_restart"] is None


def _compare_frame(solver, gaps, unknown=()):
    """Rows of an audited `solver` on the scenarios of `gaps` (NaN: no verified answer, its
    kkt_paper failed; a scenario in `unknown`: a verified answer without a best known, the gap
    NaN) with the reference's beside them, and a closed-loop scenario (no gap row)."""
    from verification.rows import make_row, to_frame
    rows = []
    for i, (scenario, gap) in enumerate(gaps.items()):
        info = dict(suite="paper", family="paper", scenario=scenario, index=i, model="single_integrator",
                    mission="move_along_axis", p=2, K=20, n_obstacles=1, git_rev="r", versions="v", machine="m")
        ok = not np.isnan(gap) or scenario in unknown
        rows += [make_row(info, solver=solver, check="kkt_paper", quantity="pg_inf", value=0.0 if ok else np.nan,
                          tolerance=1e-5, passed=ok, role="audited"),
                 make_row(info, solver=solver, check="optimality_gap", quantity="gap", value=gap, tolerance=1e-3,
                          passed=ok and gap <= 1e-3, role="audited"),
                 make_row(info, solver=solver, check="timing", quantity="median_s", value=1e-3, tolerance=1.0,
                          passed=True, role="audited"),
                 make_row(info, solver="ipopt", check="kkt_ipopt", quantity="pg_inf", value=0.0, tolerance=1e-5,
                          passed=True, role="reference")]
    loop = dict(suite="paper", family="closed_loop_paper", scenario="cl-1", index=99, model="single_integrator",
                mission="move_along_axis", p=2, K=20, n_obstacles=1, git_rev="r", versions="v", machine="m")
    rows += [make_row(loop, solver=solver, check="closed_loop_safety", quantity="min_gamma", value=2.0, tolerance=1.0,
                      passed=True, role="audited")]
    return to_frame(rows)


def test_compare_counts_a_scenario_without_an_answer_as_an_infinite_gap():
    """audit 23, F7: the gap columns dropped the scenarios a solver failed, so one that raised on 12
    of 14 showed a largest gap of 5e-10, ahead of a solver that answered all of them."""
    from verification.compare import family_table, worst_cases
    names = [f"s{i}" for i in range(4)]
    frames = {"good": _compare_frame("good", dict(zip(names + ["s4"], [0.0, 1e-4, 2e-4, 0.06, np.nan])), unknown={"s4"}),
              "fails": _compare_frame("fails", dict(zip(names, [5e-10, np.nan, np.nan, np.nan])))}
    everything = family_table(frames)
    loop = everything[everything["family"] == "closed_loop_paper"]
    assert len(loop) == 2 and loop["scenarios"].eq(0).all() and loop["max_gap"].isna().all()   # no gap, none charged
    table = everything[everything["family"] == "paper"].set_index("solver")
    assert table.loc["good", "max_gap"] == 0.06 and table.loc["good", "with_gap"] == 4    # s4: no best known, left out
    assert table.loc["good", "median_gap"] == pytest.approx(1.5e-4) and table.loc["good", "scenarios"] == 5
    assert table.loc["fails", "max_gap"] == np.inf and table.loc["fails", "median_gap"] == np.inf
    assert (table.loc["fails", "with_gap"], table.loc["fails", "scenarios"]) == (1, 4)
    worst = worst_cases(frames, n=3)
    mine = worst[worst["solver"] == "fails"]
    assert list(mine["gap"]) == [np.inf] * 3 and all("kkt_paper" in c for c in mine["failing_checks"])
    assert list(worst[worst["solver"] == "good"]["scenario"]) == ["s3", "s2", "s1"]   # not cl-1, not s4


def test_a_solver_name_too_long_for_a_folder_is_a_usage_error_before_any_work(tmp_path, capsys):
    """audit 23, F9: a valid MODULE:ATTR of 373 characters made compare exit 3 (File name too
    long) after the first solver's whole sweep."""
    long = "m" * 300 + ":solve"
    assert main(["compare", "--no-plots", "--solver", "paper", "--solver", long, "--suite", "paper",
                 "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "more than a file system allows (255)" in err[0]
    assert not list(tmp_path.iterdir())                       # nothing ran


@pytest.mark.parametrize("solvers", [["paper", "paper"], ["pk.b_c:d", "pk.b:c_d"]])
def test_run_suite_refuses_solvers_that_would_share_a_folder(solvers, tmp_path):
    """Review of audit 23: the CLI refused two solvers of one folder, run_suite ran both into it
    (and a repeated name once, silently)."""
    from verification import run_suite
    from verification.validate import UsageError
    with pytest.raises(UsageError, match="would share a folder"):
        run_suite("paper", solvers=solvers, out=tmp_path)
    assert not list(tmp_path.iterdir())
