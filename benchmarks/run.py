"""`make bench`: every benchmark of issue 6 in one process, then reports/benchmark.md.

1. the machine (machine.csv);
2. part 1, the paper solver, IPOPT, L-BFGS-B and the peers present (FATROP, OpEn, acados;
   benchmarks.peers) on Table I, the paper's figures and the random family
   (benchmarks.bench_solvers);
3. part 3, scaling with K and N (benchmarks.bench_scaling);
4. part 2, the rolling horizon (benchmarks/bench_rolling_horizon.py), when that module is there;
5. issue 15 item 2, the fast line search against the committed solver (benchmarks.bench_line_search),
   and where a solve's time goes (benchmarks.bench_time_split);
6. issue 15, the directions of Sec. III-C over the default suite (benchmarks.bench_directions);
7. issue 15 item 3, the cold start: ``ocp-verify solve fig1`` with an empty numba cache, then
   cached (benchmarks.bench_cold_start);
8. the report (benchmarks.report), whose targets are printed at the end.

Usage: ``.venv/bin/python -m benchmarks.run [--quick] [--out reports]`` (``--quick``: fewer
repeats, seeds and runs, about a minute; the full run about five minutes on 2 cores).
"""
from __future__ import annotations

import argparse
import datetime
import importlib.util
import os
import sys
import time
import traceback
from pathlib import Path

from . import (THREAD_VARIABLES, bench_cold_start, bench_directions, bench_line_search, bench_scaling,
               bench_solvers, bench_time_split)
from .csvio import read_rows, write_rows
from .machine import describe
from .report import build, targets

FULL = {"repeats": 300, "random_seeds": range(10), "scaling_repeats": 20, "scaling_seeds": range(7), "rolling_runs": 20,
        "line_search_repeats": 1000, "direction_copies": 2, "split_repeats": 1000}
QUICK = {"repeats": 15, "random_seeds": range(3), "scaling_repeats": 3, "scaling_seeds": range(2), "rolling_runs": 3,
         "line_search_repeats": 15, "direction_copies": 0, "split_repeats": 15}


def _machine_rows(quick: bool) -> list[dict]:
    info = describe()
    info["date"] = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    info["quick"] = str(quick)
    info["threads"] = ", ".join(f"{v}={os.environ.get(v, 'unset')}" for v in THREAD_VARIABLES)
    try:
        info["load_average_at_start"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        pass
    return [{"key": k, "value": v} for k, v in info.items()]


def _rolling_horizon(out_dir: Path, runs: int) -> None:
    """Run benchmarks/bench_rolling_horizon.py (part 2) if it exists; a failure is reported, and
    leaves no stale rolling_horizon.csv behind."""
    path = Path(__file__).with_name("bench_rolling_horizon.py")
    csv = out_dir / "rolling_horizon.csv"
    if csv.exists():
        csv.unlink()
    if not path.exists():
        print("rolling horizon: benchmarks/bench_rolling_horizon.py not present, skipped")
        return
    spec = importlib.util.spec_from_file_location("benchmarks.bench_rolling_horizon", path)
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
        module.main(["--out", str(out_dir), "--runs", str(runs)])
    except Exception:  # part 2 belongs to another module; its failure must not lose parts 1 and 3
        traceback.print_exc()
        print("rolling horizon: FAILED (see above); the report has no rolling-horizon section")
        if csv.exists():
            csv.unlink()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats, seeds and runs")
    parser.add_argument("--out", type=Path, default=Path("reports"),
                        help="writes OUT/benchmark.md and OUT/benchmark/*.csv, *.png (default reports)")
    parser.add_argument("--skip", nargs="*", default=[], choices=["solvers", "scaling", "rolling", "line_search", "time_split", "directions",
                                                                   "cold_start"],
                        help="parts not to rerun (their CSVs, if any, are kept and reported)")
    args = parser.parse_args(argv)
    plan = QUICK if args.quick else FULL
    out_dir = args.out / "benchmark"
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    write_rows(out_dir / "machine.csv", _machine_rows(args.quick))
    if "solvers" not in args.skip:
        print(f"part 1: paper solver vs IPOPT, L-BFGS-B and the peers ({plan['repeats']} alternating repeats per scenario)")
        bench_solvers.run(out_dir, plan["repeats"], plan["random_seeds"])
    if "scaling" not in args.skip:
        print(f"part 3: scaling with K and N ({len(plan['scaling_seeds'])} seeds, {plan['scaling_repeats']} repeats)")
        bench_scaling.run(out_dir, plan["scaling_repeats"], plan["scaling_seeds"])
    if "rolling" not in args.skip:
        print(f"part 2: rolling horizon ({plan['rolling_runs']} runs per controller)")
        _rolling_horizon(out_dir, plan["rolling_runs"])
    if "line_search" not in args.skip:
        print(f"issue 15 item 2: the fast line search against the committed solver "
              f"({plan['line_search_repeats']} alternating repeats)")
        bench_line_search.run(out_dir, plan["line_search_repeats"])
    if "time_split" not in args.skip:
        print(f"issue 15: where a solve's time goes ({plan['split_repeats']} rounds of solve and its entry point)")
        bench_time_split.run(out_dir, plan["split_repeats"])
    if "directions" not in args.skip:
        print(f"issue 15: the directions of Sec. III-C over suite 'default' ({plan['direction_copies']} perturbed "
              "copies per scenario)")
        bench_directions.run(out_dir, "default", plan["direction_copies"])
    if "cold_start" not in args.skip:
        print("issue 15 item 3 and issue 16 item 7: cold start (ocp-verify solve fig1 and gate --suite default "
              "with an empty numba cache, then cached)")
        bench_cold_start.run(out_dir, "fig1", 5, all_models=True, gate=True)
    build(out_dir, args.out / "benchmark.md", command="make bench")
    print(f"\nwrote {args.out / 'benchmark.md'} and {out_dir}/ in {time.perf_counter() - t0:.0f} s")
    comparison = read_rows(out_dir / "comparison.csv") if (out_dir / "comparison.csv").exists() else None
    rolling = read_rows(out_dir / "rolling_horizon.csv") if (out_dir / "rolling_horizon.csv").exists() else None
    for t in targets(comparison, rolling):
        print(f"  {t['verdict']:12s} {t['target']}: {t['measured']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
