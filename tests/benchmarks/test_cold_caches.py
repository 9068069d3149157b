"""benchmarks.bench_cold_caches: one row per thing run before the solve, written as CSV."""
from benchmarks.bench_cold_caches import run
from benchmarks.csvio import read_rows


def test_every_preceding_run_gets_a_row_of_positive_times(tmp_path):
    rows = run(tmp_path, "table1-easy-1", rounds=3)
    assert [r["before"] for r in rows] == ["block", "touched 8 MB", "ipopt", "ipopt, gc off", "slept 2 ms"]
    assert all(r["rounds"] == 3 and 0 < r["median_us"] <= r["p95_us"] for r in rows)
    assert len(read_rows(tmp_path / "cold_caches.csv")) == 5
