"""Part 1: the paper solver, IPOPT, L-BFGS-B and the available peers of issue 15 (FATROP, OpEn,
acados; benchmarks.peers) on Table I, the paper's figures and a random family, timed
alternately in one process (benchmarks.timing), same initial guess, comparable tolerances
(benchmarks.runners). Writes to the output directory:

- ``solve_times.csv.gz``: one row per (scenario, solver, repeat), the timed seconds (to 1 ns);
- ``solvers.csv``: one row per (scenario, solver): median/p95/min/max, setup, status, cost by the
  independent evaluator, gap to the paper solver's cost, the agreement class (by statuses) and
  the verdict (by the evaluator and the AD projected gradient, benchmarks.accuracy),
  ||gamma||_inf (compiled and AD), iterations, evaluations and evaluations per iteration;
- ``comparison.csv``: one row per scenario: every solver's median and p95, the ratios
  solver/paper, agreement classes and verdicts (``absent`` for a peer that did not run there);
  and the paper solver and IPOPT timed again in blocks (`timing.in_blocks`: each one's calls
  back to back, so each finds its caches warm), ``paper_block_median_s``,
  ``ipopt_block_median_s`` and ``ipopt_over_paper_blocks``;
- ``peers.csv``: one row per peer (and per scenario a peer could not run on): available or not,
  and why.

Run alone: ``.venv/bin/python -m benchmarks.bench_solvers [--repeats R] [--quick] [--solvers …]``.
"""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from . import peers
from .accuracy import agreement, bound_violation, cost, projected_gradient_inf, stationarity, verdict
from .csvio import write_rows
from .families import comparison_scenarios, family_of
from .runners import runners_for
from .timing import alternate, in_blocks, summary

BASE_SOLVERS = ("paper", "ipopt", "lbfgsb")
SOLVERS = BASE_SOLVERS + peers.PEERS
RANDOM_SEEDS = range(10)
ABSENT = "absent"


def _describe(scenario) -> dict:
    return {"family": family_of(scenario.name), "scenario": scenario.name, "K": scenario.horizon,
            "N": len(scenario.obstacles)}


def available_solvers(solvers=SOLVERS) -> tuple[tuple[str, ...], list[dict]]:
    """The solvers of `solvers` that can run here, and one row per peer: available, and why."""
    keep, rows = [], []
    for name in solvers:
        if name in peers.PEERS:
            ok, detail = peers.availability(name)
            rows.append({"peer": name, "scenario": "all", "available": ok, "detail": detail})
            if not ok:
                continue
        keep.append(name)
    return tuple(keep), rows


def bench_scenario(scenario, repeats: int, solvers=BASE_SOLVERS,
                   absent: dict | None = None) -> tuple[list[dict], list[dict], dict]:
    """Time `solvers` on one scenario; (time rows, solver rows, comparison row).

    A peer that cannot run on the scenario is left out (``absent[name]`` says why); the
    comparison row still has its columns, NaN and ``absent``.
    """
    absent = {} if absent is None else absent
    runners = runners_for(scenario, solvers, absent)
    names = [n for n in solvers if n in runners]
    runs = alternate(runners, repeats)
    blocks = in_blocks({name: runners[name] for name in ("paper", "ipopt") if name in runners}, repeats)
    base = _describe(scenario)
    time_rows = [dict(base, solver=name, repeat=i, time_s=round(r.time_s, 9), wall_s=round(r.wall_s, 9))
                 for name in names for i, r in enumerate(runs[name])]
    last = {name: runs[name][-1] for name in names}
    costs = {name: cost(scenario, last[name].u) for name in names}
    station = {name: stationarity(scenario, last[name].u) for name in names}
    stats = {name: summary([r.time_s for r in runs[name]]) for name in names}
    solver_rows = []
    for name in names:
        run = last[name]
        agree = "reference" if name == "paper" else agreement(
            costs["paper"], last["paper"].status, costs[name], run.status)
        judged = "reference" if name == "paper" else verdict(
            costs["paper"], station["paper"][1], costs[name], station[name][1])
        solver_rows.append(dict(
            base, solver=name, status=run.status, cost=costs[name],
            cost_gap=costs[name] - costs["paper"], agreement=agree, verdict=judged,
            pg_inf=projected_gradient_inf(scenario, run.u), pg_inf_ad=station[name][0],
            stationary=station[name][1], bound_violation=bound_violation(scenario, run.u), nit=run.nit, nfev=run.nfev, njev=run.njev,
            evals_per_iter=run.nfev / run.nit if run.nfev >= 0 and run.nit > 0 else math.nan,
            repeats=repeats, **stats[name],
            wall_median_s=summary([r.wall_s for r in runs[name]])["median_s"],
            setup_s=runners[name].setup_s))
    by = {row["solver"]: row for row in solver_rows}
    nan = math.nan
    comparison = dict(base)
    for name in solvers:
        comparison[f"{name}_median_s"] = stats[name]["median_s"] if name in by else nan
        comparison[f"{name}_p95_s"] = stats[name]["p95_s"] if name in by else nan
    for name in solvers[1:]:
        here = name in by
        comparison[f"{name}_over_paper"] = stats[name]["median_s"] / stats["paper"]["median_s"] if here else nan
        comparison[f"{name}_agreement"] = by[name]["agreement"] if here else ABSENT
        comparison[f"{name}_verdict"] = by[name]["verdict"] if here else ABSENT
        comparison[f"{name}_cost_gap"] = by[name]["cost_gap"] if here else nan
    for name in ("paper", "ipopt"):
        comparison[f"{name}_block_median_s"] = summary([r.time_s for r in blocks[name]])["median_s"] \
            if name in blocks else nan
    comparison["ipopt_over_paper_blocks"] = comparison["ipopt_block_median_s"] / comparison["paper_block_median_s"]
    for name in solvers:
        comparison[f"{name}_nit"] = by[name]["nit"] if name in by else -1
        comparison[f"{name}_nfev"] = by[name]["nfev"] if name in by else -1
    return time_rows, solver_rows, comparison


def run(out_dir: Path, repeats: int, random_seeds=RANDOM_SEEDS, log=print, solvers=SOLVERS) -> list[dict]:
    """Benchmark every comparison scenario; write the four CSVs; return the comparison rows."""
    solvers, peer_rows = available_solvers(solvers)
    for row in peer_rows:
        log(f"  peer {row['peer']:7s} {'available' if row['available'] else 'ABSENT'}: {row['detail']}")
    times, solver_rows, comparisons = [], [], []
    for scenario in comparison_scenarios(random_seeds):
        t0 = time.perf_counter()
        absent: dict = {}
        t_rows, s_rows, c_row = bench_scenario(scenario, repeats, solvers, absent)
        peer_rows += [{"peer": name, "scenario": scenario.name, "available": False, "detail": why}
                      for name, why in absent.items()]
        times += t_rows
        solver_rows += s_rows
        comparisons.append(c_row)
        ratios = "  ".join(f"{name} {c_row[f'{name}_over_paper']:6.2f} ({c_row[f'{name}_verdict']})"
                           for name in solvers[1:])
        log(f"  {scenario.name:18s} paper {c_row['paper_median_s'] * 1e3:8.3f} ms  {ratios}  "
            f"in blocks: paper {c_row['paper_block_median_s'] * 1e3:.3f} ms, ipopt "
            f"{c_row['ipopt_over_paper_blocks']:.1f}  [{time.perf_counter() - t0:.1f} s]")
    write_rows(out_dir / "solve_times.csv.gz", times)
    write_rows(out_dir / "solvers.csv", solver_rows)
    write_rows(out_dir / "comparison.csv", comparisons)
    if peer_rows:
        write_rows(out_dir / "peers.csv", peer_rows)
    elif (out_dir / "peers.csv").exists():
        (out_dir / "peers.csv").unlink()
    return comparisons


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("--repeats", type=int, default=None)
    parser.add_argument("--quick", action="store_true", help="fewer repeats and random seeds")
    parser.add_argument("--solvers", nargs="+", default=list(SOLVERS), choices=list(SOLVERS),
                        help="which solvers (paper is always first)")
    args = parser.parse_args(argv)
    repeats = args.repeats or (15 if args.quick else 300)
    seeds = range(3) if args.quick else RANDOM_SEEDS
    solvers = ("paper",) + tuple(s for s in args.solvers if s != "paper")
    run(args.out, repeats, seeds, solvers=solvers)


if __name__ == "__main__":
    main()
