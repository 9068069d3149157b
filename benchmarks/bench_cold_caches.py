"""What the alternating protocol costs the paper solver: one solve's wall time after each of
several things ran just before it.

The report's IPOPT/paper ratio is measured twice (`timing.alternate` and `timing.in_blocks`), and
the paper solver's median is several times larger alternating than in a block. This measures why,
on one scenario, in rounds; each round solves once after each of:

- ``block``: the paper solver itself (a block, caches warm);
- ``touched 8 MB``: every byte of an 8 MB array written (the caches evicted, nothing else run);
- ``ipopt``: an IPOPT solve of the same scenario (what alternation does);
- ``ipopt, gc off``: the same with Python's cyclic garbage collector off (is it a collection?);
- ``slept 2 ms``: the process asleep for 2 ms (an idle CPU, as between rolling-horizon samples).

Medians and p95 over the rounds. Run: ``.venv/bin/python -m benchmarks.bench_cold_caches
[--scenario table1-easy-5] [--rounds 200] [--out DIR]``; writes DIR/cold_caches.csv (default
reports/benchmark). Not part of `make bench`.
"""
from __future__ import annotations

import argparse
import gc
import time
from pathlib import Path

import numpy as np

from ocp import load_bundled

from .csvio import write_rows
from .timing import summary


def run(out_dir: Path, scenario: str = "table1-easy-5", rounds: int = 200) -> list[dict]:
    from nlp_reference import solve_ipopt
    from paper_solver import solve

    s = load_bundled(scenario)
    solve(s), solve_ipopt(s)                         # compiled or loaded, the NLP built: not timed
    buffer = np.zeros(8 << 20, dtype=np.uint8)

    def timed() -> float:
        t0 = time.perf_counter()
        solve(s)
        return time.perf_counter() - t0

    def ipopt_without_gc():
        gc.disable()
        try:
            solve_ipopt(s)
        finally:
            gc.enable()

    before = {"block": lambda: None, "touched 8 MB": lambda: buffer.__iadd__(1), "ipopt": lambda: solve_ipopt(s),
              "ipopt, gc off": ipopt_without_gc, "slept 2 ms": lambda: time.sleep(0.002)}
    samples = {name: [] for name in before}
    for _ in range(rounds):
        for name, what in before.items():
            what()
            samples[name].append(timed())
    rows = []
    for name, times in samples.items():
        stats = summary(times)
        rows.append({"scenario": scenario, "before": name, "rounds": rounds, "median_us": stats["median_s"] * 1e6,
                     "p95_us": stats["p95_s"] * 1e6})
    for r in rows:
        print(f"{r['scenario']}  after {r['before']:14s} median {r['median_us']:8.1f} us  p95 {r['p95_us']:8.1f} us")
    write_rows(Path(out_dir) / "cold_caches.csv", rows)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default="table1-easy-5")
    parser.add_argument("--rounds", type=int, default=200)
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    args = parser.parse_args(argv)
    run(args.out, args.scenario, args.rounds)


if __name__ == "__main__":
    main()
