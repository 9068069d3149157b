"""The benchmark report and the scaling fits, built from tiny hand-written rows: the targets'
verdicts, the optional rolling-horizon section, the exponents and the plots."""
import math
import numpy as np
import pytest

from ocp import load_bundled
from benchmarks.bench_scaling import fit_rows, point_medians
from benchmarks.csvio import write_rows
from benchmarks.families import PAPER_1994_S, crossing_scenario
from benchmarks.plots import scaling_plot
from benchmarks.report import build, targets


def comparison_row(scenario, family, paper_s, ipopt_ratio, lbfgsb_ratio, ipopt_agreement="agree"):
    return {"family": family, "scenario": scenario, "K": 20, "N": 1,
            "paper_median_s": paper_s, "ipopt_median_s": paper_s * ipopt_ratio,
            "lbfgsb_median_s": paper_s * lbfgsb_ratio, "paper_p95_s": 1.5 * paper_s,
            "ipopt_p95_s": 1.5 * paper_s * ipopt_ratio, "lbfgsb_p95_s": 1.5 * paper_s * lbfgsb_ratio,
            "ipopt_over_paper": ipopt_ratio, "ipopt_agreement": ipopt_agreement, "ipopt_cost_gap": 0.0,
            "lbfgsb_over_paper": lbfgsb_ratio, "lbfgsb_agreement": "agree", "lbfgsb_cost_gap": 0.0,
            "paper_nit": 3, "ipopt_nit": 9, "lbfgsb_nit": 5, "paper_nfev": 15, "ipopt_nfev": 10,
            "lbfgsb_nfev": 6}


ROWS = [comparison_row("table1-easy-1", "table1-easy", 2e-5, 80.0, 10.0),
        comparison_row("table1-complex-1", "table1-complex", 1e-4, 35.0, 5.0),
        comparison_row("table1-complex-2", "table1-complex", 2e-3, 20.0, 0.5),
        comparison_row("table1-complex-3", "table1-complex", 1e-4, 5.0, 4.0, "different_local_minima"),
        comparison_row("fig1", "paper", 5e-4, 6.0, 3.0)]


def test_targets_judge_the_rows():
    ipopt, worst, rolling, lead = targets(ROWS, None)
    assert "IPOPT/paper" in ipopt["target"] and "L-BFGS-B" in lead["target"]
    assert ipopt["verdict"] == "PASS"                         # median of 80, 35, 20 (the 5.0 differs)
    assert "median 35 over 3 of 4 scenarios" in ipopt["measured"]
    assert worst["verdict"] == "FAIL" and "table1-complex-2 2 ms" in worst["measured"]
    assert rolling["verdict"] == "not measured"
    assert lead["verdict"] == "PASS" and "median L-BFGS-B/paper 4.5 over Table I" in lead["measured"]


def test_rolling_horizon_target_needs_all_three_scenarios():
    rows = [{"scenario": s, "controller": c, "step_p95_ms": p}
            for s, p in (("fig1", 0.4), ("fig2a", 0.9), ("fig3", 0.2)) for c in ("paper", "ipopt")]
    t = targets(ROWS, rows)[2]
    assert t["verdict"] == "PASS" and "worst fig2a p95 0.9 ms" in t["measured"]
    assert targets(ROWS, rows[:4])[2]["verdict"] == "FAIL"                 # fig3 missing
    rows[0]["step_p95_ms"] = 1.2
    assert targets(ROWS, rows)[2]["verdict"] == "FAIL"


def test_report_from_tiny_csvs_with_and_without_the_rolling_horizon(tmp_path):
    d = tmp_path / "benchmark"
    write_rows(d / "comparison.csv", ROWS)
    write_rows(d / "machine.csv", [{"key": "cpu", "value": "Test CPU"}, {"key": "date", "value": "today"}])
    text = build(d, tmp_path / "benchmark.md")
    assert (tmp_path / "benchmark.md").read_text() == text
    assert "| cpu | Test CPU |" in text and "on today" in text
    assert "## Table I" in text and f"| table1-easy-1 | 1 | {PAPER_1994_S['table1-easy-1']} | 0.02 |" in text
    assert "## Rolling horizon" not in text and "## Scaling" not in text
    write_rows(d / "rolling_horizon.csv", [{"scenario": "fig1", "controller": "paper", "steps": 30,
                                            "step_median_ms": 0.03, "step_p95_ms": 0.3, "step_max_ms": 0.6}])
    text = build(d, tmp_path / "benchmark.md")
    assert "## Rolling horizon" in text and "| fig1 | paper | 30 | 0.03 | 0.3 | 0.6 |" in text


def scaling_rows():
    rows = []
    for K in (10, 20, 40):
        for seed in range(3):
            for solver, c, b in (("paper", 1e-6, 1.5), ("ipopt", 1e-4, 0.5)):
                t = c * K ** b * (1.0 + 0.1 * (seed - 1))          # the median seed is exact
                rows.append({"sweep": "K", "K": K, "N": 3, "seed": seed, "solver": solver, "median_s": t,
                             "nit": 10 * K, "nfev": 50 * K, "status": "converged", "agreement": "agree"})
    return rows


def test_scaling_fit_uses_the_medians_over_seeds():
    rows = scaling_rows()
    x, y = point_medians(rows, "K", "paper", "median_s")
    np.testing.assert_allclose(x, [10, 20, 40])
    np.testing.assert_allclose(y, 1e-6 * x ** 1.5)
    fits = {(f["sweep"], f["solver"], f["quantity"]): f for f in fit_rows(rows)}
    assert fits["K", "paper", "time"]["exponent"] == pytest.approx(1.5)
    assert fits["K", "ipopt", "time"]["exponent"] == pytest.approx(0.5)
    assert fits["K", "paper", "iterations"]["exponent"] == pytest.approx(1.0)
    assert np.isnan(fits["N", "paper", "time"]["exponent"])          # no N sweep in these rows


def test_scaling_plot_writes_a_png(tmp_path):
    rows = scaling_rows()
    path = scaling_plot(rows, fit_rows(rows), "K", tmp_path / "k.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_crossing_obstacles_cross_the_undeviated_path():
    s = crossing_scenario(3, 30, 4)
    assert s == crossing_scenario(3, 30, 4) and s.horizon == 30 and len(s.obstacles) == 4
    for o in s.obstacles:
        c, w = np.array(o.center), np.array(o.velocity)
        t = -c[1] / w[1] if abs(w[1]) > 0 else None                   # when the centre meets axis 1 (15)
        assert t is not None and 0.1 * 30 < t < 0.95 * 30
        # there the undeviated vehicle (2 per step along axis 1) is within a radius or two
        assert abs(c[0] + w[0] * t - 2.0 * t) < 2.0 * o.radii[0] + 1.5


def line_search_row(scenario, config, ratio, nit, nfev, njev, cost_rel_diff=0.0, pg=1e-6):
    return {"scenario": scenario, "config": config, "lever": f"what {config} adds", "status": "converged",
            "nit": nit, "nfev": nfev, "njev": njev, "extra_evals_per_iter": (nfev - njev) / nit,
            "evals_per_iter": nfev / nit, "median_s": 1e-4 * ratio, "p95_s": 2e-4 * ratio, "repeats": 7,
            "new_over_old": ratio, "cost": 1.0, "cost_rel_diff": cost_rel_diff, "pg_inf_ad": pg}


def test_line_search_targets_and_section(tmp_path):
    from benchmarks.report import line_search_targets
    rows = [line_search_row("fig1", "committed", 1.0, 100, 480, 101),
            line_search_row("fig1", "fast", 0.2, 120, 250, 250),
            line_search_row("table1-complex-1", "committed", 1.0, 20, 100, 21),
            line_search_row("table1-complex-1", "fast", 0.5, 15, 40, 30, cost_rel_diff=1e-3)]
    fig1, c1 = line_search_targets(rows)
    assert (fig1["ratio"], fig1["extra"], fig1["same optimum"]) == ("PASS", "PASS", "PASS")
    assert (c1["ratio"], c1["extra"], c1["same optimum"]) == ("FAIL", "PASS", "FAIL")
    write_rows(tmp_path / "line_search.csv", rows)
    text = build(tmp_path, tmp_path / "benchmark.md")
    assert "## Line search (issue 15, item 2)" in text and "what fast adds" in text
    assert "| table1-complex-1 | 0.5 | FAIL |" in text


def test_the_cold_start_section_judges_the_gate_against_its_targets():
    from benchmarks.report import _cold_start_section
    rows = [{"measure": "cold_gate", "what": "gate, empty cache", "seconds": 61.0, "cpu_seconds": 100.0, "load_1min": 1.0},
            {"measure": "warm_gate", "what": "gate, cached", "seconds": 16.0, "cpu_seconds": 27.0, "load_1min": 1.0},
            {"measure": "cold_solve", "what": "solve", "seconds": 9.5, "cpu_seconds": 9.5, "load_1min": 1.0}]
    lines = {line.split("|")[1].strip(): line for line in _cold_start_section(rows) if line.startswith("| ") and "measure" not in line}
    assert "<= 60 s" in lines["cold_gate"] and lines["cold_gate"].rstrip(" |").endswith("FAIL")
    assert "<= 30 s" in lines["warm_gate"] and lines["warm_gate"].rstrip(" |").endswith("PASS")
    assert lines["cold_solve"].rstrip(" |").endswith("PASS")
    rows[1]["exit_code"] = 1    # a gate that failed is measured, but meets no target
    lines = {line.split("|")[1].strip(): line for line in _cold_start_section(rows) if line.startswith("| ") and "measure" not in line}
    assert "(exit 1: not a pass)" in lines["warm_gate"] and lines["warm_gate"].rstrip(" |").endswith("FAIL")


def test_the_first_solve_is_judged_after_an_install_and_with_an_empty_cache_apart():
    from benchmarks.report import issue15_targets
    rows = [{"measure": "installed_solve", "what": "first after make install", "seconds": 2.5, "cpu_seconds": 2.0,
             "load_1min": 1.0},
            {"measure": "cold_solve", "what": "empty cache", "seconds": 40.0, "cpu_seconds": 35.0, "load_1min": 1.0},
            {"measure": "cached_solve", "what": "cached", "seconds": 2.4, "cpu_seconds": 2.0, "load_1min": 1.0}]
    targets = {t["target"]: t for t in issue15_targets(None, None, rows)}
    installed = next(t for name, t in targets.items() if "fresh install" in name)
    empty = next(t for name, t in targets.items() if "empty kernel cache" in name)
    cached = next(t for name, t in targets.items() if "cached" in name)
    assert (installed["verdict"], empty["verdict"], cached["verdict"]) == ("PASS", "FAIL", "FAIL")
    assert "2.5 s" in installed["measured"] and "40 s" in empty["measured"]
    without = {t["target"]: t for t in issue15_targets(None, None, rows[1:])}
    assert next(t for name, t in without.items() if "fresh install" in name)["verdict"] == "not measured"


def test_the_ipopt_ratio_is_judged_for_both_timing_protocols():
    from benchmarks.report import issue15_targets
    rows = [dict(comparison_row(f"table1-easy-{i}", "table1-easy", 1e-4, 30.0, 5.0), ipopt_over_paper_blocks=ratio)
            for i, ratio in ((1, 95.0), (2, 120.0), (3, 110.0))]
    targets = {t["target"]: t for t in issue15_targets(rows, None, None)}
    alternating = next(t for name, t in targets.items() if "alternating per call" in name)
    blocks = next(t for name, t in targets.items() if "in blocks" in name)
    assert alternating["verdict"] == "FAIL" and "median 30" in alternating["measured"]
    assert blocks["verdict"] == "PASS" and "median 110" in blocks["measured"]
    without = {t["target"]: t for t in issue15_targets([comparison_row("table1-easy-1", "table1-easy", 1e-4, 30.0, 5.0)],
                                                       None, None)}
    assert next(t for name, t in without.items() if "in blocks" in name)["verdict"] == "not measured"


def test_the_time_per_iteration_is_judged_as_a_same_run_ratio_to_the_committed_solver():
    # GRAMPC's 5-7 us came from another run (committed solver 12-25 us there): only the ratio to
    # the committed solver, timed in this run, carries over
    from benchmarks.report import per_iteration_target
    def row(scenario, median_s, nit, config="fast"):
        return {"scenario": scenario, "config": config, "median_s": median_s, "nit": nit}
    committed = [row("table1-complex-1", 100e-6, 10, "committed"), row("table1-complex-2", 200e-6, 20, "committed")]
    fast = [row("table1-complex-1", 25e-6, 10), row("table1-complex-2", 40e-6, 16), row("fig1", 1e-3, 10)]
    t = per_iteration_target(committed + fast)          # 2.5/10 = 0.25, 2.5/10 = 0.25: below 0.28
    assert t["verdict"] == "PASS" and "worst table1-complex-1 0.25 (2.5 µs against 10 µs)" in t["measured"]
    slower = fast[:1] + [row("table1-complex-2", 60e-6, 10)]   # 6/10 = 0.6: over both readings
    t = per_iteration_target(committed + slower)
    assert t["verdict"] == "FAIL" and "worst table1-complex-2 0.60" in t["measured"] and "mildest pairing also missed" in t["measured"]
    assert per_iteration_target(fast)["verdict"] == "not measured"      # no committed solver: no ratio
    assert per_iteration_target(None)["verdict"] == "not measured"


def test_the_cached_solve_shows_numbas_own_start_beside_it():
    from benchmarks.report import issue15_targets
    rows = [{"measure": "cached_solve", "what": "cached", "seconds": 1.1, "cpu_seconds": 1.0, "load_1min": 1.0},
            {"measure": "numba_floor", "what": "numba", "seconds": 0.9, "cpu_seconds": 0.9, "load_1min": 1.0},
            {"measure": "cached_solve_numba_untouched", "what": "", "seconds": 1.6, "cpu_seconds": 1.5, "load_1min": 1.0}]
    cached = next(t for t in issue15_targets(None, None, rows) if "cached" in t["target"])
    assert cached["verdict"] == "FAIL"
    assert "numba's import 0.9 s of it, the project's and the cache load's 0.2 s" in cached["measured"]
    assert "1.6 s with numba untouched (PAPER_SOLVER_NUMBA_FIXES=0)" in cached["measured"]
    rows[0]["seconds"] = 0.95
    assert next(t for t in issue15_targets(None, None, rows) if "cached" in t["target"])["verdict"] == "PASS"


def test_a_report_written_elsewhere_links_the_plots_relative_to_itself(tmp_path):
    rows = [{"sweep": "K", "K": K, "N": 1, "seed": 0, "scenario": f"crossing-K{K}", "solver": "paper",
             "status": "converged", "nit": 5, "nfev": 11, "cost": 0.1, "agreement": "reference", "repeats": 3,
             "median_s": 1e-4 * K, "p95_s": 2e-4 * K, "min_s": 1e-4 * K, "max_s": 2e-4 * K, "setup_s": 0.0}
            for K in (10, 20, 40)]
    data = tmp_path / "rows"
    data.mkdir()
    write_rows(data / "scaling.csv", rows)
    (data / "scaling_K.png").write_bytes(b"png")
    text = build(data, tmp_path / "elsewhere" / "benchmark.md")
    assert "![scaling with K](../rows/scaling_K.png)" in text


def test_the_directions_benchmark_counts_other_minima_and_reports_them(tmp_path):
    # bench_directions on the paper suite without copies: real solves; the summary counts a cost
    # differing from Fletcher-Reeves's as another minimum in the right column, and the report shows it
    from benchmarks import bench_directions
    rows = bench_directions.run(tmp_path, "paper", copies=0, repeats=1)
    names = [name for name, _ in bench_directions.DIRECTIONS]
    assert len(rows) == 14 * len(names) and {r["direction"] for r in rows} == set(names)
    assert all(r["cost_rel_diff"] == 0.0 for r in rows if r["direction"] == "fletcher_reeves")
    planted = [dict(r) for r in rows]
    for r in planted:
        if r["direction"] == "scaled" and r["scenario"] == "fig1":
            r["cost_rel_diff"] = 1e-3                        # a worse minimum
    summary = {s["direction"]: s for s in bench_directions.summary(planted)}
    honest = {s["direction"]: s for s in bench_directions.summary(rows)}
    assert summary["scaled"]["higher_cost"] == honest["scaled"]["higher_cost"] + 1
    assert summary["fletcher_reeves"]["lower_cost"] == summary["fletcher_reeves"]["higher_cost"] == 0
    assert summary["variable_metric"]["converged"] == 14
    assert summary["variable_metric"]["nfev_total"] < summary["fletcher_reeves"]["nfev_total"]
    text = build(tmp_path, tmp_path / "benchmark.md")
    assert "## Directions over a suite (issue 15)" in text and "| variable_metric | 14 | 14 |" in text


def test_each_lever_is_timed_in_a_pair_with_the_committed_solver(monkeypatch, tmp_path):
    # One round through all configurations in a fixed order timed each after its predecessor,
    # mostly the same compiled code: an identical copy of the solver came out at 0.56 of itself.
    # Each configuration must alternate with the committed solver only.
    from benchmarks import bench_line_search as bench
    from paper_solver import solve
    s = load_bundled("table1-complex-1")
    result = solve(s)
    calls = []

    def config(name):
        def f(scenario):
            calls.append(name)
            return result
        return f
    names = ["committed", "fast", "fast+FR", "faithful"]
    monkeypatch.setattr(bench, "_configs", lambda rev: [(n, f"what {n} adds", config(n)) for n in names])
    monkeypatch.setattr(bench.subprocess, "run", lambda *a, **k: None)      # no compiling child
    rows = bench.run(tmp_path, repeats=4, scenarios=["table1-complex-1"])
    timed = calls[len(names):]                                              # after the warm-up round
    neighbours = {(a, b) for a, b in zip(timed, timed[1:]) if a != b and "committed" not in (a, b)}
    assert not neighbours, f"configurations timed next to each other: {sorted(neighbours)}"
    assert {r["config"] for r in rows} == set(names)
    fast = next(r for r in rows if r["config"] == "fast")
    assert fast["new_over_old"] == fast["median_s"] / fast["committed_median_s"]
    assert fast["new_over_old_blocks"] > 0                                   # the default, also in blocks
    assert math.isnan(next(r for r in rows if r["config"] == "fast+FR")["new_over_old_blocks"])


def test_the_time_per_iteration_survives_rows_with_a_blank_committed_median():
    # a hand-merged CSV: the column present, empty in some rows (read back as None)
    from benchmarks.report import per_iteration_target
    rows = [{"scenario": "table1-complex-1", "config": "committed", "median_s": 100e-6, "nit": 10,
             "committed_median_s": None},
            {"scenario": "table1-complex-1", "config": "fast", "median_s": 25e-6, "nit": 10, "committed_median_s": None}]
    assert "0.25" in per_iteration_target(rows)["measured"]


def test_the_time_split_adds_up_and_shows_new_over_old_without_each_part(tmp_path):
    from benchmarks.bench_time_split import split
    # solve 100 us, entry 60 (of it dispatch 4), 20 evaluations of 2 us, pack 25
    parts = split(100e-6, 25e-6, 60e-6, 4e-6, 2e-6, 20)
    assert parts["python_us"] == pytest.approx(44.0) and parts["evaluations_us"] == pytest.approx(40.0)
    assert parts["rest_compiled_us"] == pytest.approx(16.0) and parts["pack_us"] == pytest.approx(25.0)
    assert parts["python_share"] + parts["evaluations_share"] + parts["rest_compiled_share"] == pytest.approx(1.0)
    row = {"scenario": "table1-complex-1", "status": "converged", "nit": 15, "nfev": 20, "repeats": 7,
           "solve_us": 100.0, "entry_us": 60.0, "evaluation_us": 2.0, "solve_p95_us": 120.0, **parts}
    write_rows(tmp_path / "time_split.csv", [row])
    write_rows(tmp_path / "line_search.csv", [line_search_row("table1-complex-1", "committed", 1.0, 20, 100, 21),
                                              line_search_row("table1-complex-1", "fast", 0.5, 15, 20, 20)])
    text = build(tmp_path, tmp_path / "benchmark.md")
    assert "## Where a solve's time goes (issue 15)" in text
    # new/old 0.5; without the Python side (44 %) 0.28, without the evaluations (40 %) 0.3
    assert "| table1-complex-1 | 15 | 20 | 100.0 | 44.0 (44%) | 25.0 | 4.0 | 40.0 (40%; 2.00 each) | 16.0 (16%) | " \
           "0.5 | 0.28 | 0.3 |" in text
    (tmp_path / "time_split.csv").unlink()
    assert "Where a solve's time goes" not in build(tmp_path, tmp_path / "benchmark.md")

