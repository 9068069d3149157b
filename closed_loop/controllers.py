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


def get_controller(spec: str, budget_s: float = math.inf) -> Solver:
    """``paper``, ``ipopt`` or ``MODULE:ATTR`` (a plugin of SPEC §7) as a controller."""
    if not budget_s > 0:
        raise ValueError(f"budget = {budget_s!r} s; must be > 0")
    if spec == "paper":
        return paper_controller(budget_s)
    if spec == "ipopt":
        return ipopt_controller(budget_s)
    from verification.solvers import get_solver  # plugins: the same loading and distrust as audits
    return get_solver(spec)
