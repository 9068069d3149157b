"""One scenario to verify (`Task`) and how the outcome of a check on it becomes rows.

Shared by the runner, which evaluates tasks, and the executors, which carry them to workers and
turn a task that could not be evaluated into failed rows.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ocp import Scenario, SolveResult

from .checks import CheckOutcome
from .rows import make_row
from .tolerances import Config


@dataclass(frozen=True)
class Task:
    """One scenario to verify."""

    index: int
    family: str
    scenario: Scenario
    audited: str          # "paper" or a plugin MODULE:ATTR
    config: Config
    suite: str
    provenance: tuple     # (git_rev, versions, machine)
    best_known: dict | None = None   # the reference-side best-known optimum, when already known
    reference: str = "ipopt"         # the reference's name: a solver with multipliers (solvers.REFERENCES)


def task_rows(task: Task, outcome: CheckOutcome, result: SolveResult | dict | None,
              cost: float = math.nan) -> list[dict]:
    """The rows of one outcome; `result` fills the status/cost/nit/time columns (a dict of them
    as given, or a SolveResult with the judged `cost`)."""
    s = task.scenario
    info = dict(suite=task.suite, family=task.family, scenario=s.name, index=task.index,
                model=s.vehicle.model, mission=s.mission.type, p=s.p, K=s.horizon,
                n_obstacles=len(s.obstacles), git_rev=task.provenance[0], versions=task.provenance[1],
                machine=task.provenance[2])
    extra = {}
    if isinstance(result, dict):
        extra = result
    elif result is not None:
        extra = dict(status=result.status, cost=cost, nit=result.nit, solve_time_s=result.solve_time_s,
                     setup_time_s=result.setup_time_s)
    return [make_row(info, solver=outcome.solver, check=outcome.check, quantity=m.quantity, value=m.value,
                     tolerance=m.tolerance, passed=m.passed, detail=m.detail, role=outcome.role, **extra)
            for m in outcome.measurements]


def failed_rows(task: Task, quantity: str, detail: str) -> list[dict]:
    """One failed row (value NaN) of the audited solver for a task that could not be evaluated."""
    outcome = CheckOutcome("consistency", task.audited).add(quantity, math.nan, 0.0, detail=detail)
    outcome.role = "audited"
    return task_rows(task, outcome, None)
