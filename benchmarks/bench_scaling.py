"""Part 3: how the paper solver's and IPOPT's solve times and iterations grow with the horizon K
and with the number of obstacles N, on the ``crossing`` family (benchmarks.families): several
seeds per point, each timed alternately (benchmarks.timing) from the same initial guess.

Writes to the output directory:
- ``scaling.csv``: one row per (sweep, K, N, seed, solver): median/p95 time, iterations,
  evaluations, status, cost and the agreement with the paper solver's cost;
- ``scaling_fit.csv``: one row per (sweep, solver, quantity): the exponent b of a least-squares
  fit of log(median over seeds) = log c + b log(K or N) (benchmarks.fit);
- ``scaling_K.png``, ``scaling_N.png`` (benchmarks.plots).

Run alone: ``.venv/bin/python -m benchmarks.bench_scaling [--quick]``.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from .accuracy import agreement, cost
from .csvio import write_rows
from .families import crossing_scenario
from .fit import loglog_fit
from .runners import runners_for
from .timing import alternate, summary

SOLVERS = ("paper", "ipopt")
K_VALUES, N_FOR_K = (10, 20, 50, 100, 200), 3
N_VALUES, K_FOR_N = (1, 2, 5, 10, 20, 50), 25
SWEEPS = {"K": [(K, N_FOR_K) for K in K_VALUES], "N": [(K_FOR_N, N) for N in N_VALUES]}
QUANTITIES = {"time": "median_s", "iterations": "nit"}


def bench_point(sweep: str, K: int, N: int, seed: int, repeats: int) -> list[dict]:
    """The rows of one scenario of a sweep, one per solver."""
    scenario = crossing_scenario(seed, K, N)
    runners = runners_for(scenario, SOLVERS)
    runs = alternate(runners, repeats)
    last = {name: runs[name][-1] for name in SOLVERS}
    costs = {name: cost(scenario, last[name].u) for name in SOLVERS}
    rows = []
    for name in SOLVERS:
        run = last[name]
        rows.append(dict(
            sweep=sweep, K=K, N=N, seed=seed, scenario=scenario.name, solver=name, status=run.status,
            nit=run.nit, nfev=run.nfev, cost=costs[name],
            agreement="reference" if name == "paper" else agreement(
                costs["paper"], last["paper"].status, costs[name], run.status),
            repeats=repeats, **summary([r.time_s for r in runs[name]]), setup_s=runners[name].setup_s))
    return rows


def point_medians(rows: list[dict], sweep: str, solver: str, column: str) -> tuple[np.ndarray, np.ndarray]:
    """(x, median over seeds of `column`) per point of `sweep` for `solver`, x = K or N."""
    axis = sweep
    xs = sorted({r[axis] for r in rows if r["sweep"] == sweep and r["solver"] == solver})
    meds = [float(np.median([r[column] for r in rows
                             if r["sweep"] == sweep and r["solver"] == solver and r[axis] == x]))
            for x in xs]
    return np.array(xs, dtype=float), np.array(meds)


def fit_rows(rows: list[dict]) -> list[dict]:
    """The log-log fits of every (sweep, solver, quantity)."""
    out = []
    for sweep in SWEEPS:
        for solver in SOLVERS:
            for quantity, column in QUANTITIES.items():
                x, y = point_medians(rows, sweep, solver, column)
                f = loglog_fit(x, y)
                out.append({"sweep": sweep, "solver": solver, "quantity": quantity,
                            "exponent": f.exponent, "prefactor": f.prefactor, "r2": f.r2,
                            "points": f.points, "fixed": f"N = {N_FOR_K}" if sweep == "K" else f"K = {K_FOR_N}"})
    return out


def run(out_dir: Path, repeats: int, seeds, log=print) -> tuple[list[dict], list[dict]]:
    """Both sweeps; writes scaling.csv, scaling_fit.csv and the two plots."""
    from .plots import scaling_plot
    rows = []
    for sweep, points in SWEEPS.items():
        for K, N in points:
            t0 = time.perf_counter()
            for seed in seeds:
                rows += bench_point(sweep, K, N, seed, repeats)
            mine = [r for r in rows if r["sweep"] == sweep and r["K"] == K and r["N"] == N]
            med = {s: np.median([r["median_s"] for r in mine if r["solver"] == s]) for s in SOLVERS}
            log(f"  {sweep}: K={K:3d} N={N:2d}  paper {med['paper'] * 1e3:8.3f} ms  ipopt {med['ipopt'] * 1e3:8.3f} ms"
                f"  [{time.perf_counter() - t0:.1f} s]")
    fits = fit_rows(rows)
    write_rows(out_dir / "scaling.csv", rows)
    write_rows(out_dir / "scaling_fit.csv", fits)
    for sweep in SWEEPS:
        scaling_plot(rows, fits, sweep, out_dir / f"scaling_{sweep}.png")
    return rows, fits


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("--quick", action="store_true", help="2 seeds and 3 repeats per point")
    args = parser.parse_args(argv)
    run(args.out, 3 if args.quick else 20, range(2) if args.quick else range(7))


if __name__ == "__main__":
    main()
