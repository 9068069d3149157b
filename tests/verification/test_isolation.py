"""Plugins run in their own process with a wall-time limit: a plugin that hangs, dies, raises or
returns garbage becomes a failed result with the reason, and the next call works."""
import time

import numpy as np
import pytest

from ocp import load_bundled
from verification.cli import main
from verification.rows import read_rows
from solvers import get_solver

P = "tests.verification.plugins:"


@pytest.fixture(scope="module")
def scenario():
    return load_bundled("table1-easy-1")


def test_a_hanging_plugin_is_stopped_at_its_limit_and_the_next_call_works(scenario):
    t0 = time.perf_counter()
    r = get_solver(P + "hangs", time_limit_s=0.5)(scenario)
    assert time.perf_counter() - t0 < 5
    assert r.status == "time_limit" and "exceeded its time limit of 0.5 s" in r.message
    assert np.all(np.isnan(r.u))
    again = get_solver(P + "correct", time_limit_s=30)(scenario)
    assert again.status == "converged"


@pytest.mark.parametrize("name,words", [
    ("dies", "process died during the solve (exit code 3)"),
    ("raises", "RuntimeError: planted crash"),
    ("wrong_shape", "'u' has shape (21, 2); expected (K, m) = (20, 2)"),
    ("returns_nan", "'u' contains NaN"),
])
def test_a_failing_plugin_is_an_error_result_with_the_reason(scenario, name, words):
    r = get_solver(P + name, time_limit_s=30)(scenario)
    assert r.status == "error" and words in r.message
    r = get_solver(P + name, time_limit_s=30)(scenario)   # and again: a fresh process if it died
    assert r.status == "error" and words in r.message


def test_a_non_numeric_field_does_not_break_the_call(scenario):
    r = get_solver(P + "unpicklable", time_limit_s=30)(scenario)   # cost is a function
    assert r.status == "converged" and np.isnan(r.extra["reported_cost"])


@pytest.mark.parametrize("name,nit", [("huge_nit", "1" + "0" * 30), ("negative_nit", "-7")])
def test_an_iteration_count_that_is_not_one_is_recorded_as_0_with_a_note(scenario, name, nit):
    r = get_solver(P + name, time_limit_s=30)(scenario)
    assert r.status == "converged" and r.nit == 0
    assert f"plugin nit '{nit}' is not an iteration count" in r.message


def test_a_status_of_100000_characters_is_an_error_with_a_short_message(scenario):
    r = get_solver(P + "long_status", time_limit_s=30)(scenario)
    assert r.status == "error" and "is not in the vocabulary" in r.message and len(r.message) < 1000


def test_integers_beyond_float64_are_not_numbers_not_a_crash(scenario, capsys):
    r = get_solver(P + "huge_cost", time_limit_s=30)(scenario)
    assert r.status == "converged" and np.isnan(r.extra["reported_cost"])   # u is right; the cost is not a number
    r = get_solver(P + "huge_u", time_limit_s=30)(scenario)
    assert r.status == "error" and "'u' is not numeric" in r.message
    assert main(["solve", "fig3", "--solver", P + "huge_u"]) == 1     # a failed solve, not exit 3
    assert "internal error" not in capsys.readouterr().err


def test_complex_or_text_values_are_not_numbers_not_their_real_part(scenario):
    for name in ("complex_u", "string_u"):
        r = get_solver(P + name, time_limit_s=30)(scenario)
        assert r.status == "error" and "'u' is not numeric" in r.message, name
    r = get_solver(P + "string_cost", time_limit_s=30)(scenario)
    assert r.status == "converged" and np.isnan(r.extra["reported_cost"])   # "0.5" is not a cost
    from verification.checks import consistency
    from verification.tolerances import Tolerances
    row = consistency(scenario, "mine", r.u, r.extra["reported_cost"], None, Tolerances()).measurements[0]
    assert row.quantity == "cost_error" and row.value == np.inf and "is not a finite number" in row.detail


def test_the_suite_goes_on_past_a_hanging_plugin(tmp_path):
    config = tmp_path / "c.toml"
    config.write_text("[limits]\nsolve_time_s = 0.15\n[timing]\nrepeats = 1\n")
    out = tmp_path / "out"
    code = main(["audit", "--no-plots", "--solver", P + "hangs", "--suite", "paper", "--family", "paper", "--out", str(out),
                 "--jobs", "2", "--config", str(config)])
    assert code == 1
    frame = read_rows(out)
    mine = frame[(frame["solver"] == P + "hangs") & (frame["check"] == "kkt_paper")]
    assert mine["scenario"].nunique() == 14
    status = mine[mine["quantity"] == "converged_status"]["detail"]
    assert status.str.startswith("time_limit (time_limit: ").all()      # the status, then why (issue 16)
    assert status.str.contains("was stopped").all()
    assert (frame[frame["solver"] == "ipopt"]["check"] == "kkt_ipopt").any()
