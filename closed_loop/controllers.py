"""Controllers for the rolling horizon: a registry solver with a per-solve wall-time budget.

The paper solver spends its budget with the anytime property (Sec. III-E): at the limit it
returns its best feasible iterate, status ``time_limit``. IPOPT gets the budget as
``max_wall_time``. A plugin (``MODULE:ATTR``) runs in its own process and is stopped only at the
hard limit; its over-budget solves are counted by the metrics.
"""
from __future__ import annotations

import math

from .controller import Solver


def get_controller(spec: str, budget_s: float = math.inf, hard_limit_s: float = 60.0) -> Solver:
    """``paper``, ``ipopt`` or ``MODULE:ATTR`` (a plugin of SPEC §7) as a controller.

    `budget_s` is the per-solve budget of the built-ins; `hard_limit_s` caps it and stops a
    plugin's process when a solve takes longer (the plan then falls back).
    """
    from solvers import REGISTRY, get_solver  # the registry: same loading, limits and distrust as audits
    if not budget_s > 0:
        raise ValueError(f"budget = {budget_s!r} s; must be > 0")
    builtin = spec in REGISTRY
    return get_solver(spec, time_limit_s=min(budget_s, hard_limit_s) if builtin else hard_limit_s)
