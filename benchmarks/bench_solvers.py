"""Part 1: the paper solver, IPOPT and L-BFGS-B on Table I, the paper's figures and a random
family, timed alternately in one process (benchmarks.timing), same initial guess, comparable
tolerances (benchmarks.runners). Writes to the output directory:

- ``solve_times.csv.gz``: one row per (scenario, solver, repeat), the timed seconds (to 1 ns);
- ``solvers.csv``: one row per (scenario, solver): median/p95/min/max, setup, status, cost by the
  independent evaluator, gap to the paper solver's cost and the agreement class, ||gamma||_inf,
  iterations and evaluations;
- ``comparison.csv``: one row per scenario: the three medians and p95s, the ratios IPOPT/paper
  and L-BFGS-B/paper, and the agreement classes.

Run alone: ``.venv/bin/python -m benchmarks.bench_solvers [--repeats R] [--quick]``.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from .accuracy import agreement, cost, projected_gradient_inf
from .csvio import write_rows
from .families import comparison_scenarios, family_of
from .runners import runners_for
from .timing import alternate, summary

SOLVERS = ("paper", "ipopt", "lbfgsb")
RANDOM_SEEDS = range(10)


def _describe(scenario) -> dict:
    return {"family": family_of(scenario.name), "scenario": scenario.name, "K": scenario.horizon,
            "N": len(scenario.obstacles)}


def bench_scenario(scenario, repeats: int) -> tuple[list[dict], list[dict], dict]:
    """Time the three solvers on one scenario; (time rows, solver rows, comparison row)."""
    runners = runners_for(scenario, SOLVERS)
    runs = alternate(runners, repeats)
    base = _describe(scenario)
    time_rows = [dict(base, solver=name, repeat=i, time_s=round(r.time_s, 9), wall_s=round(r.wall_s, 9))
                 for name in SOLVERS for i, r in enumerate(runs[name])]
    last = {name: runs[name][-1] for name in SOLVERS}
    costs = {name: cost(scenario, last[name].u) for name in SOLVERS}
    stats = {name: summary([r.time_s for r in runs[name]]) for name in SOLVERS}
    solver_rows = []
    for name in SOLVERS:
        run = last[name]
        agree = "reference" if name == "paper" else agreement(
            costs["paper"], last["paper"].status, costs[name], run.status)
        solver_rows.append(dict(
            base, solver=name, status=run.status, cost=costs[name],
            cost_gap=costs[name] - costs["paper"], agreement=agree,
            pg_inf=projected_gradient_inf(scenario, run.u), nit=run.nit, nfev=run.nfev, njev=run.njev,
            repeats=repeats, **stats[name],
            wall_median_s=summary([r.wall_s for r in runs[name]])["median_s"],
            setup_s=runners[name].setup_s))
    by = {row["solver"]: row for row in solver_rows}
    comparison = dict(base)
    for name in SOLVERS:
        comparison[f"{name}_median_s"] = stats[name]["median_s"]
        comparison[f"{name}_p95_s"] = stats[name]["p95_s"]
    for name in SOLVERS[1:]:
        comparison[f"{name}_over_paper"] = stats[name]["median_s"] / stats["paper"]["median_s"]
        comparison[f"{name}_agreement"] = by[name]["agreement"]
        comparison[f"{name}_cost_gap"] = by[name]["cost_gap"]
    for name in SOLVERS:
        comparison[f"{name}_nit"] = by[name]["nit"]
        comparison[f"{name}_nfev"] = by[name]["nfev"]
    return time_rows, solver_rows, comparison


def run(out_dir: Path, repeats: int, random_seeds=RANDOM_SEEDS, log=print) -> list[dict]:
    """Benchmark every comparison scenario; write the three CSVs; return the comparison rows."""
    times, solvers, comparisons = [], [], []
    for scenario in comparison_scenarios(random_seeds):
        t0 = time.perf_counter()
        t_rows, s_rows, c_row = bench_scenario(scenario, repeats)
        times += t_rows
        solvers += s_rows
        comparisons.append(c_row)
        log(f"  {scenario.name:18s} paper {c_row['paper_median_s'] * 1e3:8.3f} ms  "
            f"ipopt/paper {c_row['ipopt_over_paper']:6.1f} ({c_row['ipopt_agreement']})  "
            f"lbfgsb/paper {c_row['lbfgsb_over_paper']:6.1f} ({c_row['lbfgsb_agreement']})  "
            f"[{time.perf_counter() - t0:.1f} s]")
    write_rows(out_dir / "solve_times.csv.gz", times)
    write_rows(out_dir / "solvers.csv", solvers)
    write_rows(out_dir / "comparison.csv", comparisons)
    return comparisons


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("--repeats", type=int, default=None)
    parser.add_argument("--quick", action="store_true", help="fewer repeats and random seeds")
    args = parser.parse_args(argv)
    repeats = args.repeats or (15 if args.quick else 300)
    seeds = range(3) if args.quick else RANDOM_SEEDS
    run(args.out, repeats, seeds)


if __name__ == "__main__":
    main()
