"""The search directions of Sec. III-C over a whole suite: the variable metric (the default)
against Fletcher-Reeves and the other directions, on many scenarios rather than the six of
`bench_line_search`, so that the default is chosen on the verifier's random families and not on
the bundled figures.

For every scenario of the suite (closed-loop families excluded: they are not single solves) and
`copies` perturbed copies of it (`verification.timing.perturbed_copy`, the copies the timing
check draws), every direction of `DIRECTIONS` solves once, in turn. Rows per (scenario, copy,
direction): status, nit, nfev, restarts, the solve's wall time, the cost and its difference to
Fletcher-Reeves's, relative. Machine-independent: evaluations and iterations. Times: by
`benchmarks.timing.alternate` (one untimed call per direction, which loads its kernels, then
`repeats` rounds in rotating order, the collector off), the fastest kept (a single solve of
~100 us is mostly noise).

Run: ``.venv/bin/python -m benchmarks.bench_directions [--suite default] [--copies 2] [--out DIR]``;
writes DIR/directions.csv (default reports/benchmark) for `benchmarks.report`.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from paper_solver import PaperSolverOptions, solve

from .csvio import write_rows
from .timing import alternate

# (name, options): the default first, then the alternatives it is compared with.
DIRECTIONS = [
    ("variable_metric", dict()),
    ("variable_metric_5_pairs", dict(vm_memory=5)),
    ("variable_metric_B0.1", dict(restart_b=0.1)),
    ("fletcher_reeves", dict(direction="fletcher_reeves")),
    ("polak_ribiere", dict(direction="polak_ribiere")),
    ("scaled", dict(direction="scaled")),
]
REFERENCE = "fletcher_reeves"
DIFFERENT = 1e-6     # relative cost difference that counts as another local minimum


def _timed_solve(scenario, options) -> tuple[float, object]:
    """(wall seconds of the whole `solve` call, its result)."""
    t0 = time.perf_counter()
    result = solve(scenario, options=options)
    return time.perf_counter() - t0, result


def run(out_dir: Path, suite: str = "default", copies: int = 2, seed: int = 1, repeats: int = 5) -> list[dict]:
    from verification.families import suite_scenarios
    from verification.timing import perturbed_copy
    from verification.tolerances import Config

    config = Config()
    items = [(f, s) for f, s in suite_scenarios(suite, 0) if not f.startswith("closed_loop")]
    options = {name: PaperSolverOptions(**o) for name, o in DIRECTIONS}
    rng = np.random.default_rng(seed)
    rows = []
    t_start = time.perf_counter()
    for n, (family, scenario) in enumerate(items):
        for copy in range(copies + 1):
            s = scenario if copy == 0 else perturbed_copy(scenario, rng, config.timing_perturbation)
            # the project's protocol: an untimed call each (the first loads the kernels), then
            # rounds in rotating order with the collector off; the fastest of the repeats
            runs = alternate({name: lambda o=o: _timed_solve(s, o) for name, o in options.items()}, repeats)
            results = {name: (calls[-1][1], min(t for t, _ in calls)) for name, calls in runs.items()}
            ref = results[REFERENCE][0].cost
            for name, (r, t) in results.items():
                rows.append({"suite": suite, "family": family, "scenario": scenario.name, "copy": copy,
                             "direction": name, "status": r.status, "nit": r.nit, "nfev": r.nfev,
                             "restarts": r.extra["restarts"], "solve_s": t, "cost": r.cost,
                             "cost_rel_diff": (r.cost - ref) / max(abs(ref), 1.0)})
        if (n + 1) % 25 == 0 or n + 1 == len(items):
            print(f"[{n + 1:4d}/{len(items)} scenarios] {time.perf_counter() - t_start:6.1f} s", flush=True)
    write_rows(Path(out_dir) / "directions.csv", rows)
    return rows


def summary(rows: list[dict]) -> list[dict]:
    """Per direction: solves, converged, total evaluations and iterations, the worst iteration
    count, total time, and how often its cost differs from Fletcher-Reeves's (lower, higher)."""
    out = []
    for name in dict.fromkeys(r["direction"] for r in rows):
        mine = [r for r in rows if r["direction"] == name]
        nit = np.array([r["nit"] for r in mine])
        out.append({"direction": name, "solves": len(mine),
                    "converged": sum(r["status"] == "converged" for r in mine),
                    "nfev_total": int(sum(r["nfev"] for r in mine)), "nit_total": int(nit.sum()),
                    "nit_median": float(np.median(nit)), "nit_p95": float(np.percentile(nit, 95)),
                    "nit_max": int(nit.max()), "restarts_total": int(sum(r["restarts"] for r in mine)),
                    "time_total_s": float(sum(r["solve_s"] for r in mine)),
                    "lower_cost": sum(r["cost_rel_diff"] < -DIFFERENT for r in mine),
                    "higher_cost": sum(r["cost_rel_diff"] > DIFFERENT for r in mine)})
    return out


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default="default")
    parser.add_argument("--copies", type=int, default=2, help="perturbed copies per scenario (default 2)")
    parser.add_argument("--repeats", type=int, default=5, help="timed solves per direction (default 5)")
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    args = parser.parse_args(argv)
    if args.copies < 0:
        parser.error(f"--copies {args.copies}: must be >= 0")
    if args.repeats < 1:
        parser.error(f"--repeats {args.repeats}: must be >= 1")
    rows = run(args.out, args.suite, args.copies, repeats=args.repeats)
    for row in summary(rows):
        print(row)


if __name__ == "__main__":
    main()
