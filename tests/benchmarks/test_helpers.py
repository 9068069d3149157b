"""The benchmark's helpers that are not timing: the log-log fit, the agreement classes, the
alternating order, the CSV round trip, the machine description."""
import numpy as np
import pytest

from benchmarks.accuracy import AGREE, DIFFERENT_MINIMA, FAILED, REF_FAILED, agreement
from benchmarks.csvio import read_rows, write_rows
from benchmarks.fit import loglog_fit
from benchmarks.machine import cpu_model, describe
from benchmarks.timing import alternate, in_blocks, summary


def test_loglog_fit_recovers_a_power_law():
    x = np.array([10.0, 20.0, 50.0, 100.0, 200.0])
    fit = loglog_fit(x, 3e-6 * x ** 1.7)
    assert fit.exponent == pytest.approx(1.7, rel=1e-12)
    assert fit.prefactor == pytest.approx(3e-6, rel=1e-10)
    assert fit.r2 == pytest.approx(1.0) and fit.points == 5


def test_loglog_fit_of_noisy_data_is_the_least_squares_slope():
    x = np.array([1.0, 2.0, 4.0, 8.0])
    y = np.array([1.0, 2.2, 3.9, 8.5])
    slope = np.polyfit(np.log(x), np.log(y), 1)[0]
    fit = loglog_fit(x, y)
    assert fit.exponent == pytest.approx(slope, rel=1e-12)
    assert 0.9 < fit.r2 < 1.0


def test_loglog_fit_drops_unusable_points_and_needs_two_distinct_x():
    fit = loglog_fit([1.0, 2.0, 3.0, -1.0], [1.0, 4.0, np.nan, 5.0])
    assert fit.points == 2 and fit.exponent == pytest.approx(2.0)
    assert np.isnan(loglog_fit([2.0, 2.0], [1.0, 3.0]).exponent)
    with pytest.raises(ValueError, match="same length"):
        loglog_fit([1.0, 2.0], [1.0])


@pytest.mark.parametrize("ref,status_ref,other,status_other,expected", [
    (1.0, "converged", 1.0 + 5e-7, "converged", AGREE),
    (1.0, "converged", 1.0 + 2e-6, "converged", DIFFERENT_MINIMA),
    (1e-3, "converged", 1e-3 + 9e-7, "converged", AGREE),         # absolute below |J| = 1
    (100.0, "converged", 100.0 + 9e-5, "converged", AGREE),       # relative above
    (100.0, "converged", 100.0 + 2e-4, "converged", DIFFERENT_MINIMA),
    (1.0, "converged", 1.0, "max_iter", FAILED),
    (1.0, "converged", np.nan, "converged", FAILED),
    (1.0, "line_search_failed", 1.0, "converged", REF_FAILED),
])
def test_agreement_classes(ref, status_ref, other, status_other, expected):
    assert agreement(ref, status_ref, other, status_other) == expected


def test_alternate_rotates_the_order_and_warms_up_first():
    calls = []
    runners = {name: (lambda name=name: calls.append(name) or name) for name in "abc"}
    results = alternate(runners, repeats=3, warmup=1)
    assert calls[:3] == ["a", "b", "c"]                       # warm-up
    assert calls[3:] == ["a", "b", "c", "b", "c", "a", "c", "a", "b"]
    assert results == {"a": ["a"] * 3, "b": ["b"] * 3, "c": ["c"] * 3}
    with pytest.raises(ValueError, match="repeats"):
        alternate(runners, repeats=0)


def test_in_blocks_runs_each_solver_back_to_back_taking_turns():
    calls = []
    runners = {name: (lambda name=name: calls.append(name) or name) for name in "ab"}
    results = in_blocks(runners, repeats=5, block=2)
    assert calls[:2] == ["a", "b"]                            # warm-up
    assert calls[2:] == ["a", "a", "b", "b", "b", "b", "a", "a", "a", "b"]
    assert results == {"a": ["a"] * 5, "b": ["b"] * 5}
    with pytest.raises(ValueError, match="block"):
        in_blocks(runners, repeats=3, block=0)


def test_summary_median_and_p95():
    s = summary(np.arange(1.0, 101.0))
    assert s["median_s"] == 50.5 and s["p95_s"] == pytest.approx(95.05)
    assert (s["min_s"], s["max_s"]) == (1.0, 100.0)


def test_csv_round_trip_keeps_numbers_and_text(tmp_path):
    rows = [{"scenario": "fig1", "K": 25, "median_s": 1.2345678901234567e-4, "agreement": "agree"},
            {"scenario": "fig3", "K": 25, "median_s": float("nan"), "agreement": "failed"}]
    back = read_rows(write_rows(tmp_path / "x.csv", rows))
    assert back[0] == rows[0]
    assert back[1]["K"] == 25 and np.isnan(back[1]["median_s"])


def test_csv_round_trip_through_gzip(tmp_path):
    rows = [{"solver": "paper", "repeat": i, "time_s": 1e-5 * (i + 1)} for i in range(3)]
    path = write_rows(tmp_path / "t.csv.gz", rows)
    assert path.read_bytes()[:2] == b"\x1f\x8b"
    assert read_rows(path) == rows


def test_cpu_model_reads_the_first_model_name():
    text = "processor\t: 0\nmodel name\t: Intel(R) Xeon(R) Processor\n\nmodel name\t: other\n"
    assert cpu_model(text) == "Intel(R) Xeon(R) Processor"
    info = describe()
    assert {"cpu", "logical_cores", "python", "numpy", "numba", "scipy", "casadi", "ipopt"} <= set(info)
