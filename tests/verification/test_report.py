"""Tests of the report writers: every table against hand-computed numbers on a synthetic run,
the round trip through saved rows, and that the files (valid PNGs) are written even when pieces
of the run are missing."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from pandas.testing import assert_frame_equal

from verification import check_registry, plots, report, rows, tables

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
INF = math.inf

# (family, scenario, N); the names of the Table I and fig3 scenarios are the bundled ones
SCENARIOS = [("paper", "table1-easy-1", 1), ("paper", "table1-complex-2", 2), ("paper", "fig3", 2),
             ("convex", "c1", 0), ("convex", "c2", 0), ("random_m1", "r1", 3)]
# per-scenario median_s (s) per solver; c2 has no IPOPT timing, r1 also a plugin's
MEDIAN_S = {"table1-easy-1": {"paper": 0.001, "ipopt": 0.010},
            "table1-complex-2": {"paper": 0.004, "ipopt": 0.020},
            "fig3": {"paper": 0.002, "ipopt": 0.030},
            "c1": {"paper": 0.0005, "ipopt": 0.005},
            "c2": {"paper": 0.0015},
            "r1": {"paper": 0.010, "ipopt": 0.040, "myplug": 0.001}}
# agreement class and cost gap J_audited - J_reference
AGREEMENT = {"table1-easy-1": ("agree", 1e-9), "table1-complex-2": ("distinct_local_minima", -0.5),
             "fig3": ("audited_failed", 0.2), "c1": ("agree", 0.0), "c2": ("agree", 2e-9),
             "r1": ("reference_failed", 1.5)}


def info(family: str, scenario: str, n: int, index: int) -> dict:
    return {"suite": "test", "family": family, "scenario": scenario, "index": index,
            "model": "single_integrator", "mission": "move_along_axis", "p": 2, "K": 20,
            "n_obstacles": n, "git_rev": "abc1234", "versions": "numpy=2.0; casadi=3.6",
            "machine": "test-host"}


def synthetic_rows(timing: bool = True) -> list[dict]:
    """A small run: three families, all checks, two failing KKT rows, several agreement classes."""
    out = []
    for index, (family, name, n) in enumerate(SCENARIOS):
        base = info(family, name, n, index)
        row = lambda **kw: out.append(rows.make_row(base, **kw))  # noqa: E731
        for solver in ("paper", "ipopt"):
            row(solver=solver, check="consistency", quantity="cost_error", value=1e-12, tolerance=1e-9,
                passed=True)
            row(solver=solver, check="second_order", quantity="min_eig", value=0.0, tolerance=1e-8,
                passed=True)
        # fig3: the paper solver's projected gradient is 50x its tolerance
        pg = 5e-5 if name == "fig3" else 1e-7
        row(solver="paper", check="kkt_paper", quantity="pg_inf", value=pg, tolerance=1e-6, passed=pg <= 1e-6)
        if name == "r1":
            row(solver="myplug", check="kkt_paper", quantity="pg_inf", value=1e-8, tolerance=1e-6, passed=True)
        row(solver="ipopt", check="kkt_ipopt", quantity="stationarity", value=1e-9, tolerance=1e-6, passed=True)
        # r1: IPOPT's dynamics residual is 3x its tolerance
        feas = 3e-6 if name == "r1" else 1e-10
        row(solver="ipopt", check="kkt_ipopt", quantity="primal_feas", value=feas, tolerance=1e-6,
            passed=feas <= 1e-6)
        cls, gap = AGREEMENT[name]
        ok = cls in ("agree", "distinct_local_minima")
        row(solver="both", check="agreement", quantity="class", value=0.0 if ok else 1.0, tolerance=0.0,
            passed=ok, detail=cls)
        row(solver="both", check="agreement", quantity="cost_gap", value=gap, tolerance=INF, passed=True)
        if family == "convex":
            for solver in ("paper", "ipopt"):
                row(solver=solver, check="global_convex", quantity="cost_rel_gap", value=1e-10,
                    tolerance=1e-6, passed=True)
        if timing:
            for solver, t in MEDIAN_S[name].items():
                row(solver=solver, check="timing", quantity="median_s", value=t, tolerance=INF, passed=True)
                row(solver=solver, check="timing", quantity="p95_s", value=1.5 * t, tolerance=INF, passed=True)
    return out


@pytest.fixture
def frame() -> pd.DataFrame:
    return rows.to_frame(synthetic_rows())


def test_pass_counts(frame):
    table = tables.pass_counts(frame)
    got = {(r.family, r.check): (r.passed, r.total) for r in table.itertuples()}
    expected = {
        ("paper", "consistency"): (6, 6), ("paper", "kkt_paper"): (2, 3), ("paper", "kkt_ipopt"): (3, 3),
        ("paper", "second_order"): (6, 6), ("paper", "agreement"): (2, 3), ("paper", "timing"): (6, 6),
        ("convex", "consistency"): (4, 4), ("convex", "kkt_paper"): (2, 2), ("convex", "kkt_ipopt"): (2, 2),
        ("convex", "second_order"): (4, 4), ("convex", "agreement"): (2, 2),
        ("convex", "global_convex"): (4, 4), ("convex", "timing"): (3, 3),
        ("random_m1", "consistency"): (2, 2), ("random_m1", "kkt_paper"): (2, 2),
        ("random_m1", "kkt_ipopt"): (0, 1), ("random_m1", "second_order"): (2, 2),
        ("random_m1", "agreement"): (0, 1), ("random_m1", "timing"): (3, 3)}
    assert got == expected
    # families in the suite's order, checks in check_registry.names() order within a family
    assert list(dict.fromkeys(table["family"])) == ["paper", "convex", "random_m1"]
    convex_checks = list(table[table["family"] == "convex"]["check"])
    present = set(frame[frame["family"] == "convex"]["check"])
    assert convex_checks == [c for c in check_registry.names() if c in present]


def test_agreement_counts(frame):
    table = tables.agreement_counts(frame)
    expected = pd.DataFrame({"family": ["paper", "convex", "random_m1"], "agree": [1, 2, 0],
                             "distinct_local_minima": [1, 0, 0], "audited_failed": [1, 0, 0],
                             "reference_failed": [0, 0, 1], "both_failed": [0, 0, 0], "total": [3, 2, 1]})
    assert_frame_equal(table, expected)


def test_worst_cases_ranks_failing_rows_by_ratio(frame):
    table = tables.worst_cases(frame)
    # 2 failing KKT rows, then the 2 failing agreement classes (value 1 against tolerance 0: ratio inf)
    assert len(table) == 4
    assert list(table["quantity"][:2]) == ["class", "class"]
    assert np.isinf(table["ratio"][:2]).all()
    assert list(table["scenario"][2:]) == ["fig3", "r1"]
    assert list(table["quantity"][2:]) == ["pg_inf", "primal_feas"]
    np.testing.assert_allclose(table["ratio"][2:], [50.0, 3.0], rtol=1e-12)
    assert not table["passed"].any()
    assert len(tables.worst_cases(frame, n=1)) == 1


def test_worst_cases_without_failures_takes_all_rows(frame):
    table = tables.worst_cases(frame[frame["passed"]], n=3)
    # the largest passing ratios: 1e-7/1e-6 for the five passing kkt_paper rows of the paper solver
    np.testing.assert_allclose(table["ratio"], [0.1, 0.1, 0.1], rtol=1e-12)
    assert table["passed"].all()


def test_disagreements(frame):
    table = tables.disagreements(frame)
    expected = pd.DataFrame({"family": ["paper", "paper", "random_m1"],
                             "scenario": ["table1-complex-2", "fig3", "r1"],
                             "class": ["distinct_local_minima", "audited_failed", "reference_failed"],
                             "cost_gap": [-0.5, 0.2, 1.5], "lower": ["paper", "ipopt", "ipopt"]})
    assert_frame_equal(table, expected)


def test_timing_table(frame):
    table = tables.timing_table(frame)
    assert list(table["family"]) == ["paper", "convex", "random_m1", "all"]
    assert list(table["n_scenarios"]) == [3, 2, 1, 6]
    # paper: medians of (1, 4, 2) and (10, 20, 30) ms; convex: (0.5, 1.5) and (5); r1: 10 and 40;
    # all: median of (1, 4, 2, 0.5, 1.5, 10) = 1.75 and of (10, 20, 30, 5, 40) = 20; plugin ignored
    np.testing.assert_allclose(table["audited_ms"], [2.0, 1.0, 10.0, 1.75], rtol=1e-12)
    np.testing.assert_allclose(table["reference_ms"], [20.0, 5.0, 40.0, 20.0], rtol=1e-12)
    np.testing.assert_allclose(table["reference_over_audited"], [10.0, 5.0, 4.0, 20.0 / 1.75], rtol=1e-12)
    assert set(table["audited"]) == {"paper"} and set(table["reference"]) == {"ipopt"}


def test_table1(frame):
    table = tables.table1(frame)
    assert len(table) == 10
    assert list(table["scenario"][:2]) == ["table1-easy-1", "table1-easy-2"]
    np.testing.assert_allclose(table["paper_1994_s"], [0.04, 0.05, 0.05, 0.06, 0.07, 1.1, 1.22, 1.97, 2.71, 3.26])
    easy1 = table[table["scenario"] == "table1-easy-1"].iloc[0]
    complex2 = table[table["scenario"] == "table1-complex-2"].iloc[0]
    np.testing.assert_allclose([easy1.audited_ms, easy1.reference_ms, easy1.speedup_vs_1994, easy1.reference_over_audited],
                               [1.0, 10.0, 40.0, 10.0], rtol=1e-12)
    np.testing.assert_allclose([complex2.audited_ms, complex2.reference_ms, complex2.speedup_vs_1994],
                               [4.0, 20.0, 305.0], rtol=1e-12)
    measured = table["audited_ms"].notna()
    assert list(table["scenario"][measured]) == ["table1-easy-1", "table1-complex-2"]


def test_time_vs_obstacles_keeps_horizons_apart(frame):
    frame.loc[frame["scenario"] == "fig3", "K"] = 100   # N = 2 as table1-complex-2, another horizon
    table = plots.time_vs_obstacles(frame)
    paper = table[(table["solver"] == "paper") & (table["n_obstacles"] == 2)]
    assert list(paper["K"]) == [20, 100] and list(paper["n_scenarios"]) == [1, 1]
    np.testing.assert_allclose(paper["median_s"], [0.004, 0.002], rtol=1e-12)


def test_verdict_cells_are_coloured():
    for column, text in (("verdict", "caught"), ("gap_policy", "pass"), ("verdict", "clean"), ("x", "6/6"),
                         ("passed", "yes")):
        assert report.verdict_class(column, text) == "pass", (column, text)
    for column, text in (("verdict", "MISSED"), ("verdict", "FALSE ALARM: timing"), ("gap_policy", "FAIL"),
                         ("x", "2/3"), ("passed", "no")):
        assert report.verdict_class(column, text) == "fail", (column, text)
    for column, text in (("collision", "yes"), ("x", "0.5"), ("class", "agree"), ("x", "—")):
        assert report.verdict_class(column, text) == "", (column, text)


def test_time_vs_obstacles(frame):
    table = plots.time_vs_obstacles(frame)
    paper = table[table["solver"] == "paper"]
    ipopt = table[table["solver"] == "ipopt"]
    assert list(paper["n_obstacles"]) == [0, 1, 2, 3]
    np.testing.assert_allclose(paper["median_s"], [0.001, 0.001, 0.003, 0.010], rtol=1e-12)
    np.testing.assert_allclose(ipopt["median_s"], [0.005, 0.010, 0.025, 0.040], rtol=1e-12)
    assert list(paper["n_scenarios"]) == [2, 1, 2, 1]
    assert list(table["solver"].unique()) == ["paper", "ipopt", "myplug"]


def test_performance_profile(frame):
    ratios = plots.performance_ratios(frame).set_index("scenario")
    # fig3: the paper solver's KKT check failed; r1: IPOPT's failed; c2: IPOPT has no time
    expected = {"table1-easy-1": (1, 10), "table1-complex-2": (1, 5), "fig3": (INF, 1), "c1": (1, 10),
                "c2": (1, INF), "r1": (1, INF)}
    for name, (paper, ipopt) in expected.items():
        np.testing.assert_allclose([ratios.loc[name, "paper"], ratios.loc[name, "ipopt"]], [paper, ipopt],
                                   rtol=1e-12)
    curve = plots.profile_curve(ratios.reset_index())
    np.testing.assert_allclose(curve["tau"], [1.0, 5.0, 10.0])
    np.testing.assert_allclose(curve["paper"], [5 / 6, 5 / 6, 5 / 6])
    np.testing.assert_allclose(curve["ipopt"], [1 / 6, 2 / 6, 4 / 6])  # ratios 1; 5; 10, 10


def test_nobody_solved_gives_inf_not_nan():
    frame = rows.to_frame([rows.make_row(info("stress", "s1", 1, 0), solver=s, check="timing",
                                         quantity="median_s", value=0.01, tolerance=INF, passed=True)
                           for s in ("paper", "ipopt")])
    ratios = plots.performance_ratios(frame)
    assert np.isinf(ratios[["paper", "ipopt"]].to_numpy()).all()


def table_functions():
    return {"pass_counts": tables.pass_counts, "agreement_counts": tables.agreement_counts,
            "worst_cases": tables.worst_cases, "disagreements": tables.disagreements,
            "timing_table": tables.timing_table, "table1": tables.table1,
            "time_vs_obstacles": plots.time_vs_obstacles, "performance_ratios": plots.performance_ratios}


def test_rebuilding_from_saved_rows_gives_the_same_tables(frame, tmp_path):
    rows.write_rows(frame, tmp_path / "run")
    saved = rows.read_rows(tmp_path / "run")
    for name, function in table_functions().items():
        assert_frame_equal(function(saved), function(frame), obj=name)
    assert report.summary_markdown(saved, ["plots/a.png"]) == report.summary_markdown(frame, ["plots/a.png"])
    assert report.table1_markdown(saved) == report.table1_markdown(frame)
    first = report.build_reports(frame, tmp_path / "a")
    second = report.build_reports(saved, tmp_path / "b")
    for a, b in zip(first, second):
        if a.suffix in (".md", ".html"):
            assert a.read_text() == b.read_text(), a.name


def test_build_reports_writes_all_files(frame, tmp_path):
    fig3 = report_fig3_trajectories()
    written = report.build_reports(frame, tmp_path, {"fig3": fig3, "c1": fig3, "fig1": {"paper": {}}})
    names = sorted(p.relative_to(tmp_path).as_posix() for p in written)
    # c1 is not a paper scenario and fig1 has no usable states: neither gets a path figure
    assert names == ["plots/performance_profile.png", "plots/solve_time_vs_obstacles.png",
                     "plots/trajectories_fig3.png", "summary.html", "summary.md", "table1.md"]
    for path in written:
        assert path.is_file()
        if path.suffix == ".png":
            assert path.read_bytes()[:8] == PNG_MAGIC
    summary = (tmp_path / "summary.md").read_text()
    html = (tmp_path / "summary.html").read_text()
    assert "| paper | 6/6 | 2/3 | 3/3 | 6/6 | 2/3 | — | 6/6 |" in summary
    assert "abc1234" in summary and "test-host" in summary
    for png in ("plots/performance_profile.png", "plots/trajectories_fig3.png"):
        assert f"]({png})" in summary
        assert f'<img src="{png}"' in html
    # pass counts, agreement, worst cases, disagreements, timing, Table I, provenance
    assert html.count("<table>") == summary.count("\n|---|") == 7
    assert '<td class="fail">2/3</td>' in html and '<td class="pass">6/6</td>' in html and "<style>" in html
    assert '<p class="fail"><strong>FAIL</strong>' in html    # the verdict, first and coloured
    assert summary.index("**FAIL**") < summary.index("Pass counts") < summary.index("Run provenance")
    table1 = (tmp_path / "table1.md").read_text()
    assert "| easy | 1 | table1-easy-1 | 0.04 | 1 | 10 | 40 | 10 |" in table1


def report_fig3_trajectories() -> dict:
    """Straight paths of fig3's K = 25 steps for two solvers (positions, first two columns)."""
    k = np.arange(26.0)
    paper = np.column_stack([-10.0 + k, 0.1 * np.sin(k)])
    ipopt = np.column_stack([-10.0 + k, -0.1 * np.sin(k)])
    return {"paper": {"x": paper.tolist()}, "ipopt": {"x": ipopt.tolist()}}


@pytest.mark.parametrize("kind", ["no timing rows", "no rows at all"])
def test_reports_build_without_timing_rows(kind, tmp_path):
    frame = rows.to_frame(synthetic_rows(timing=False) if kind == "no timing rows" else [])
    written = report.build_reports(frame, tmp_path)
    assert len(written) == 5
    assert all(p.is_file() for p in written)
    assert all(p.read_bytes()[:8] == PNG_MAGIC for p in written if p.suffix == ".png")
    assert tables.timing_table(frame).empty
    assert tables.table1(frame)["audited_ms"].isna().all()
    assert "no data" in (tmp_path / "table1.md").read_text()
    summary = (tmp_path / "summary.md").read_text()
    assert "## Timing: the audited solver vs the reference\n\nMedian" in summary
    assert summary.count("no data") >= 2  # timing and Table I at least


def test_coinciding_paths_are_drawn_in_distinct_styles():
    from closed_loop.figure import path_style
    first, second = path_style(0), path_style(1)
    assert first["linestyle"] != second["linestyle"] and first["lw"] > second["lw"]
    assert second["zorder"] > first["zorder"] and first["alpha"] < 1   # the wider one shows around the other


def test_the_summary_verdict_is_the_gates_with_its_expected_failures(frame, tmp_path):
    """summary.md said FAIL for a gate that passed on its expected failures (exit 0): the word is
    now the gate's exit code's, each expected failure listed with its reason."""
    from verification.expected import ExpectedFailure
    from verification.gating import verdict
    failed = verdict(frame).failed
    assert failed, "the synthetic run has failing checks of the audited solver"
    expected = tuple(ExpectedFailure(scenario, check, f"known: {check}") for scenario, _, check in failed)
    assert verdict(frame, expected).exit_code == 0
    report.build_reports(frame, tmp_path / "plain", plots=False)
    report.build_reports(frame, tmp_path / "listed", plots=False, expected=expected)
    plain = (tmp_path / "plain" / "summary.md").read_text()
    listed = (tmp_path / "listed" / "summary.md").read_text()
    assert plain.startswith("# Verification report\n\n**FAIL**")
    assert listed.startswith("# Verification report\n\n**PASS**: 0 failing checks")
    assert all(f"{check} on {scenario} (known: {check})" in listed for scenario, _, check in failed)
    html = (tmp_path / "listed" / "summary.html").read_text()
    assert '<p class="pass"><strong>PASS</strong>' in html
    # one listed failure too few: FAIL again, naming the one left
    (scenario, solver, check), rest = failed[0], expected[1:]
    assert report.verdict_lines(frame, expected=rest)[0].startswith(f"**FAIL**: 1 failing checks: {check}[{solver}] on {scenario}")


def test_the_summary_says_error_when_an_evaluation_raised(frame):
    error = rows.make_row(info("paper", "table1-easy-1", 1, 0), solver="paper", check="consistency",
                          quantity="evaluation_error", value=math.nan, tolerance=0.0, passed=False, role="audited",
                          detail="ValueError: boom | traceback")
    with_error = pd.concat([frame, rows.to_frame([error])], ignore_index=True)
    lines = report.verdict_lines(with_error)
    assert lines[0].startswith("**ERROR**")
    assert any(line.startswith("Evaluation errors") and "table1-easy-1: ValueError: boom" in line for line in lines)
    assert '<p class="fail"><strong>ERROR</strong>' in report._html_paragraph(lines[0])
    assert report.verdict_lines(with_error, missing=2)[0].startswith("**ERROR**")   # exit 3 before exit 1, as the gate
    assert report.verdict_lines(frame, missing=2)[0].startswith("**INCOMPLETE (2 chunks not run)**")


def test_listed_failures_are_not_shown_again_as_inconclusive(frame):
    from verification.expected import ExpectedFailure, side
    from verification.policy import inconclusive
    ref = frame[inconclusive(frame)].drop_duplicates(["scenario", "check", "role"])
    assert len(ref) >= 1
    listed = tuple(ExpectedFailure(r.scenario, r.check, "known", side(r.role)) for r in ref.itertuples())
    assert any(line.startswith("Inconclusive") for line in report.verdict_lines(frame))
    lines = report.verdict_lines(frame, expected=listed)
    assert not any(line.startswith("Inconclusive") for line in lines)
    assert any(line.startswith("Expected failures") and "agreement on r1 (known)" in line for line in lines)
