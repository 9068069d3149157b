"""Per-solve times of the paper solver alone (warm caches) on the bundled scenarios, and its
compile time: a quick look while profiling; the comparison with the other solvers is `make bench`.

Run: `.venv/bin/python benchmarks/bench_paper_solver.py [--repeats N] [--no-compile] [NAME ...]`.
Compile time is measured in fresh processes: once with an empty numba cache (a real compile), once
loading that cache. Solve times are medians over repeats after one warm-up solve.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from ocp import bundled_scenarios, load_bundled
from paper_solver import solve

_COMPILE = "import time; t=time.perf_counter(); import paper_solver; paper_solver.compile_kernels(); print(time.perf_counter()-t)"


def compile_seconds() -> tuple[float, float]:
    """(cold compile, cache load) seconds, each in a fresh interpreter, imports included."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        runs = [float(subprocess.run([sys.executable, "-c", _COMPILE], env=env, check=True,
                                     capture_output=True, text=True).stdout) for _ in range(2)]
    return runs[0], runs[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("names", nargs="*", default=["fig1", "fig2a", "fig2b", "fig3"] +
                        [f"table1-{s}-{n}" for s in ("easy", "complex") for n in range(1, 6)])
    parser.add_argument("--repeats", type=int, default=200)
    parser.add_argument("--no-compile", action="store_true", help="skip the compile-time measurement")
    args = parser.parse_args()
    unknown = set(args.names) - set(bundled_scenarios())
    if unknown:
        parser.error(f"unknown scenarios {sorted(unknown)}; known: {bundled_scenarios()}")
    if not args.no_compile:
        cold, cached = compile_seconds()
        print(f"compile: {cold:.2f} s cold (empty cache), {cached:.2f} s loading the cache (fresh processes)")
    print(f"{'scenario':18s} {'status':10s} {'nit':>5s} {'nfev':>6s} {'median_us':>10s} {'p95_us':>8s}")
    for name in args.names:
        s = load_bundled(name)
        r = solve(s)  # warm-up
        times = []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            solve(s)
            times.append(time.perf_counter() - t0)
        t = np.array(times) * 1e6
        print(f"{name:18s} {r.status:10s} {r.nit:5d} {r.nfev:6d} {np.median(t):10.1f} {np.percentile(t, 95):8.1f}")


if __name__ == "__main__":
    main()
