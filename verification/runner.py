"""The runner: solve every scenario of a suite with the audited solver and IPOPT (and Clarabel
where convex), run every check, and return one flat row per measurement.

Where scenarios run (a process pool, a Dask cluster) is the business of `executors`. A failed or
crashing solve becomes rows with its status and reason, never an aborted run.
"""
from __future__ import annotations

import functools
import math
import os
import platform
import subprocess
import traceback
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np

from ocp import Scenario, SolveResult, evaluate_cost
from ocp import results as st

from . import checks
from .agreement import agreement, global_convex
from .closed_loop_checks import closed_loop_outcomes
from .families import CLOSED_LOOP_FAMILIES
from .rows import make_row
from .solvers import get_solver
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


def provenance() -> tuple[str, str, str]:
    """(git revision, package versions, machine) of this run."""
    here = Path(__file__).resolve().parent.parent
    try:
        rev = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        rev = "unknown"
    versions = [f"python={platform.python_version()}"]
    for package in ("numpy", "scipy", "numba", "casadi", "cvxpy", "clarabel"):
        try:
            versions.append(f"{package}={metadata.version(package)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{package}=absent")
    machine = f"{platform.machine()} {platform.processor() or platform.system()} cores={os.cpu_count()}"
    return rev, " ".join(versions), machine


def _failed_result(solver: str, scenario: Scenario, reason: str) -> SolveResult:
    K, m = scenario.horizon, scenario.control_dim
    return SolveResult(solver=solver, status=st.ERROR, u=np.full((K, m), np.nan),
                       x=np.full((K + 1, scenario.state_dim), np.nan), cost=math.nan, message=reason)


def _safe_solve(solver: str, scenario: Scenario, *, limit_s: float = math.inf, **kwargs) -> SolveResult:
    """A solve within `limit_s` that never raises: an exception becomes an ``error`` result."""
    try:
        return get_solver(solver, time_limit_s=limit_s)(scenario, **kwargs)
    except Exception as exc:  # the suite records a crashing solver, it does not crash with it
        return _failed_result(solver, scenario, f"{type(exc).__name__}: {exc}")


def _timing(task: Task, name: str, solve) -> checks.CheckOutcome:
    """Median and p95 of the solve time over repeats after a warm-up (setup time excluded)."""
    out = checks.CheckOutcome("timing", name)
    solve()  # warm-up: compilation and NLP construction stay out of the samples
    samples = np.array([solve().solve_time_s for _ in range(task.config.timing_repeats)])
    budget = task.config.tolerances.realtime_factor * task.scenario.dt
    out.add("median_s", float(np.median(samples)), budget)
    out.add("p95_s", float(np.percentile(samples, 95)), math.inf, passed=True, detail="informational")
    return out


def _judged_cost(scenario: Scenario, result: SolveResult) -> float:
    """J of the result's u by the independent evaluator (NaN for a u that is not finite)."""
    return evaluate_cost(scenario, result.u) if np.all(np.isfinite(result.u)) else math.nan


def _rows(task: Task, outcome: checks.CheckOutcome, result: SolveResult | dict | None,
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
                     tolerance=m.tolerance, passed=m.passed, detail=m.detail, **extra)
            for m in outcome.measurements]


def _evaluate_closed_loop(task: Task) -> tuple[list[dict], dict | None]:
    """The closed-loop checks: the audited solver and IPOPT as rolling horizon controllers."""
    from closed_loop import get_controller
    limit = task.config.solve_time_limit_s
    outcomes, trajectory = closed_loop_outcomes(task, get_controller(task.audited, hard_limit_s=limit),
                                                get_controller("ipopt", hard_limit_s=limit))
    rows = [row for outcome, summary in outcomes for row in _rows(task, outcome, summary)]
    return rows, trajectory if task.family == "closed_loop_paper" else None


def evaluate(task: Task) -> tuple[list[dict], dict | None]:
    """Every check on one scenario, as rows, and for paper scenarios the solvers' trajectories
    (``{solver: {"x": …, "u": …}}``, for the figures). Never raises."""
    s, tol, name = task.scenario, task.config.tolerances, task.audited
    solve = functools.partial(_safe_solve, limit_s=task.config.solve_time_limit_s)
    try:
        if task.family in CLOSED_LOOP_FAMILIES:
            return _evaluate_closed_loop(task)
        audited = solve(name, s)
        ref = solve("ipopt", s)
        reported_cost = audited.extra.get("reported_cost", audited.cost) if name != "paper" else audited.cost
        reported_x = audited.extra.get("reported_x", audited.x) if name != "paper" else audited.x
        outcomes = [
            (checks.consistency(s, name, audited.u, reported_cost, reported_x, tol), audited),
            (checks.consistency(s, "ipopt", ref.u, ref.cost, ref.x, tol), ref),
            (checks.kkt_paper(s, name, audited.u, audited.status, tol), audited),
            (checks.kkt_ipopt(s, "ipopt", ref.u, ref.x, ref.extra.get("lam_g"), ref.extra.get("lam_x"),
                              ref.status, tol), ref),
            (checks.second_order(s, name, audited.u, tol), audited),
            (checks.second_order(s, "ipopt", ref.u, tol), ref),
        ]
        by_check = {(o.check, o.solver): o for o, _ in outcomes}
        audited_ok = all(by_check[(c, name)].passed for c in ("kkt_paper", "second_order"))
        ref_ok = all(by_check[(c, "ipopt")].passed for c in ("kkt_ipopt", "second_order"))
        outcomes.append((agreement(s, audited, ref, audited_ok, ref_ok, tol,
                                   paper_restart=name == "paper", solve=solve), None))
        if s.is_convex:
            convex = solve("clarabel", s)
            for result in (audited, ref):
                outcomes.append((global_convex(s, result, convex, tol), result))
        outcomes.append((_timing(task, name, lambda: solve(name, s)), None))
        outcomes.append((_timing(task, "ipopt", lambda: solve("ipopt", s)), None))
        costs = {id(r): _judged_cost(s, r) for _, r in outcomes if r is not None}  # once per result
        rows = [row for outcome, result in outcomes
                for row in _rows(task, outcome, result, costs.get(id(result), math.nan))]
        trajectory = {r.solver: {"x": np.asarray(r.x).tolist(), "u": np.asarray(r.u).tolist()}
                      for r in (audited, ref)} if task.family == "paper" else None
    except Exception as exc:  # a bug in a check must not lose the run: record it as a failed row
        failed = checks.CheckOutcome("consistency", name).add(
            "evaluation_error", math.nan, 0.0, detail=f"{type(exc).__name__}: {exc} | {traceback.format_exc(limit=3)}")
        rows, trajectory = _rows(task, failed, None), None
    return rows, trajectory


def run_tasks(tasks: list[Task], jobs: int = 2, progress=True) -> tuple[list[dict], dict]:
    """Evaluate `tasks` on `jobs` processes (1: in this process), one scenario per chunk of the
    local executor (`executors.run_tasks`), without a store.

    Returns
    -------
    rows : list of dict
        In task order.
    trajectories : dict
        ``{scenario name: {solver: {"x", "u"}}}`` for the paper family.
    """
    from .executors import run_tasks as run_local
    return run_local(tasks, jobs=jobs, progress=progress)
