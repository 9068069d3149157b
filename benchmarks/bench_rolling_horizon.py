"""Rolling-horizon timing (issue 6, part 2): per-step solve time of the paper solver and of IPOPT
as closed-loop controllers (Sec. IV) on fig1, fig2a and fig3, each warm started from its own
shifted previous plan.

Run: `.venv/bin/python benchmarks/bench_rolling_horizon.py [--runs R] [--out reports/benchmark]`
(part of `make bench`). Each round runs one whole closed loop per controller, in alternating
order (benchmarks.timing.alternate), after a warm-up round; the per-step times of all rounds are
pooled. Writes rolling_horizon.csv into the output folder and prints the table.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.timing import alternate  # noqa: E402
from closed_loop import get_controller, metrics, run_closed_loop  # noqa: E402
from ocp import load_bundled  # noqa: E402

SCENARIOS = ("fig1", "fig2a", "fig3")
CONTROLLERS = ("paper", "ipopt")
TARGET_P95_MS = 1.0   # issue 6: paper solver per-step p95 <= 1 ms


def measure(name: str, runs: int) -> list[dict]:
    scenario = load_bundled(name)
    controllers = {c: get_controller(c) for c in CONTROLLERS}
    results = alternate({c: (lambda c=c: run_closed_loop(scenario, controllers[c], solver_name=c))
                         for c in CONTROLLERS}, repeats=runs)
    rows = []
    for c, closed in results.items():
        times = np.array([plan.solve_time_s for run in closed for plan in run.plans]) * 1e3
        nit = np.array([plan.nit for run in closed for plan in run.plans])
        m = metrics(closed[0])
        rows.append({"scenario": name, "controller": c, "steps": closed[0].steps, "runs": runs,
                     "step_median_ms": float(np.median(times)), "step_p95_ms": float(np.percentile(times, 95)),
                     "step_max_ms": float(times.max()), "nit_median": float(np.median(nit)),
                     "nit_max": int(nit.max()), "collision": m["collision"],
                     "closed_loop_J": m["closed_loop_cost"]})
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=20, help="closed-loop runs per controller (default 20)")
    parser.add_argument("--out", default="reports/benchmark", help="folder for rolling_horizon.csv")
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error(f"--runs must be >= 1, got {args.runs}")
    rows = []
    for name in SCENARIOS:
        print(f"rolling horizon: {name} ({args.runs} runs per controller)", file=sys.stderr, flush=True)
        rows += measure(name, args.runs)
    table = pd.DataFrame(rows)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "rolling_horizon.csv", index=False)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    paper = table[table["controller"] == "paper"]
    worst = paper.loc[paper["step_p95_ms"].idxmax()]
    verdict = "PASS" if worst["step_p95_ms"] <= TARGET_P95_MS else "FAIL"
    print(f"target: paper per-step p95 <= {TARGET_P95_MS} ms on {', '.join(SCENARIOS)}: {verdict} "
          f"(worst {worst['scenario']} {worst['step_p95_ms']:.3f} ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
