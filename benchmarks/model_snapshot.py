"""Snapshot of the paper solver's results (cost, iterations, status) on every bundled scenario
and every scenario of a suite, for before/after equality checks of refactorings (issue 13).

    python -m benchmarks.model_snapshot OUT.json [--suite default]

Closed-loop scenarios are solved as open-loop OCPs (their file's OCP).
"""
from __future__ import annotations

import json
import sys

import numpy as np


def snapshot(suite: str = "default") -> dict:
    from ocp import bundled_scenarios, load_bundled
    from paper_solver import solve
    from verification.families import suite_scenarios

    rows = {}
    cases = [("bundled", load_bundled(n)) for n in bundled_scenarios()] + suite_scenarios(suite)
    for family, s in cases:
        r = solve(s)
        rows[f"{family}/{s.name}"] = {"cost": float(r.cost).hex(), "nit": int(r.nit), "nfev": int(r.nfev),
                                      "status": r.status, "u_sum": float(np.sum(r.u)).hex()}
    return rows


if __name__ == "__main__":
    out = sys.argv[1]
    suite = sys.argv[sys.argv.index("--suite") + 1] if "--suite" in sys.argv else "default"
    rows = snapshot(suite)
    with open(out, "w") as f:
        json.dump(rows, f, indent=1, sort_keys=True)
    print(f"{len(rows)} results -> {out}")
