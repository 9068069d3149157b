"""Built-in controllers for the rolling horizon: a solver with a per-solve wall-time budget.

The paper solver spends its budget with the anytime property (Sec. III-E): at the limit it
returns its best feasible iterate, status ``time_limit``. IPOPT gets the budget as
``max_wall_time``. A plugin (``MODULE:ATTR``) is called as it is, and over-budget solves are
counted by the metrics.
"""
from __future__ import annotations

import math

from .controller import Solver


def paper_controller(budget_s: float = math.inf) -> Solver:
    """The paper solver stopped at the budget with its best feasible iterate (Sec. III-E)."""
    from paper_solver import PaperSolverOptions, compile_kernels, solve

    compile_kernels()  # compile (or load the cache) now, not inside the first step
    options = PaperSolverOptions(time_limit_s=budget_s)

    def control(scenario, warm_start=None):
        return solve(scenario, options=options, warm_start=warm_start)

    return control


def ipopt_controller(budget_s: float = math.inf) -> Solver:
    from nlp_reference import IpoptOptions, solve_ipopt

    options = IpoptOptions(max_wall_time=budget_s)

    def control(scenario, warm_start=None):
        return solve_ipopt(scenario, options=options, warm_start=warm_start)

    return control


def get_controller(spec: str, budget_s: float = math.inf, hard_limit_s: float = 60.0) -> Solver:
    """``paper``, ``ipopt`` or ``MODULE:ATTR`` (a plugin of SPEC §7) as a controller.

    `budget_s` is the per-solve budget; `hard_limit_s` stops a plugin's process when a solve
    takes longer than that (the plan then falls back), and caps the built-ins' budget too.
    """
    if not budget_s > 0:
        raise ValueError(f"budget = {budget_s!r} s; must be > 0")
    limit = min(budget_s, hard_limit_s)
    if spec == "paper":
        return paper_controller(limit)
    if spec == "ipopt":
        return ipopt_controller(limit)
    from verification.solvers import get_solver  # plugins: the same loading, isolation and distrust as audits
    return get_solver(spec, time_limit_s=hard_limit_s)
