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

from . import best_known, checks
from .agreement import agreement, global_convex, reference_agreement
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
    best_known: dict | None = None   # the reference-side best-known optimum, when already known
    reference: str = "ipopt"         # the reference's name: a solver with multipliers (solvers.REFERENCES)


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


def perturbed_copy(scenario: Scenario, rng: np.random.Generator, size: float) -> Scenario:
    """A copy of `scenario` with x(0) moved by up to `size` times one step at full control and
    every obstacle centre by up to `size` times its smallest radius (uniform, per coordinate):
    a new OCP of the same structure, whose answer a memo of the original cannot give."""
    from dataclasses import replace
    v = scenario.vehicle
    reach = size * scenario.dt * max(1e-9, float(np.max(np.abs(np.concatenate([v.u_min, v.u_max])))))
    x0 = tuple(float(c) for c in np.asarray(v.x0) + rng.uniform(-reach, reach, scenario.p))
    obstacles = tuple(o if o.is_wall else replace(
        o, center=tuple(float(c) for c in np.asarray(o.center)
                        + rng.uniform(-1, 1, scenario.p) * size * min(o.radii)))
        for o in scenario.obstacles)
    return scenario.replace(vehicle=replace(v, x0=x0), obstacles=obstacles)


def _timing(task: Task, name: str, solve, first: SolveResult) -> checks.CheckOutcome:
    """The first solve of the scenario (made in a fresh state) and the median and p95 over
    solves of seeded perturbed copies (SPEC §4.1): no repeat sees an input it has seen, so a
    memo of answers does not help. Each repeat's answer must be a converged, stationary point
    of its copy, so a fast wrong answer does not help either. Setup time is excluded."""
    from .store import fingerprint
    out = checks.CheckOutcome("timing", name)
    tol, config = task.config.tolerances, task.config
    budget = tol.realtime_factor * task.scenario.dt
    out.add("first_solve_s", first.solve_time_s, budget, detail=f"the first solve, in a fresh state ({first.status})")
    rng = np.random.default_rng([task.index, int(fingerprint(task.scenario)[:12], 16)])
    samples, unverified = [], []
    for _ in range(config.timing_repeats):
        copy = perturbed_copy(task.scenario, rng, config.timing_perturbation)
        result = solve(name, copy)
        samples.append(result.solve_time_s)
        kkt = checks.kkt_paper(copy, name, result.u, result.status, tol)
        if not kkt.passed:
            unverified.append(result.status if result.status != "converged" else "not stationary")
    samples = np.array(samples, dtype=float)
    out.add("median_s", float(np.median(samples)), budget, detail=f"{len(samples)} perturbed copies")
    out.add("p95_s", float(np.percentile(samples, 95)), checks.INFORMATIONAL, detail="informational")
    out.add("unverified_repeats", len(unverified), 0.0,
            detail=f"answers that are not converged stationary points of their copy: {unverified}" if unverified
            else "every timed answer is a converged stationary point of its copy")
    return out


def second_reference(reference: str) -> str:
    """The other NLP reference, which checks the reference itself (``reference_agreement``) and
    adds its answer to the best-known candidates: FATROP for IPOPT, IPOPT for anything else."""
    return "fatrop" if reference == "ipopt" else "ipopt"


def best_known_context(config: Config, revision: str, reference: str = "ipopt") -> str:
    """What a cached best-known entry depends on besides the scenario: the reference, the
    tolerances and policy that verify its candidates, and the code."""
    from .store import fingerprint
    return fingerprint((reference, config.tolerances, config.gap_policy, revision))


def _best_known(task: Task, solve, ref: SolveResult, ref_ok: bool, convex, second: SolveResult) -> dict:
    """The reference-side best-known entry: given with the task (the store's cache), remembered
    by this process, or searched now."""
    if task.best_known is not None:
        return task.best_known
    from .store import fingerprint
    key = f"{fingerprint(task.scenario)}|{best_known_context(task.config, task.provenance[0], task.reference)}"
    return best_known.memoised(key, lambda: best_known.search(task.scenario, task.config, solve, ref, ref_ok,
                                                              convex, second))[0]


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
    role = outcome.role or {"both": "both", "best_known": "best_known"}.get(outcome.solver, "")
    return [make_row(info, solver=outcome.solver, check=outcome.check, quantity=m.quantity, value=m.value,
                     tolerance=m.tolerance, passed=m.passed, detail=m.detail, role=role, **extra)
            for m in outcome.measurements]


def _as(role: str, outcome: checks.CheckOutcome) -> checks.CheckOutcome:
    outcome.role = role
    return outcome


def with_reason(outcome: checks.CheckOutcome, result) -> checks.CheckOutcome:
    """`outcome` with the reason of a failed solve (what it raised, the signal it died of, the
    time limit: ``result.message``) added to the detail of its failing measurements, so that the
    rows, JUnit and the summary say why ``u`` is missing, not only that it is."""
    if not isinstance(result, SolveResult) or result.success or not result.message:
        return outcome
    reason = f"{result.status}: {result.message}"
    for m in outcome.measurements:
        if not m.passed and reason not in m.detail:
            m.detail = f"{m.detail} ({reason})" if m.detail else reason
    return outcome


def _evaluate_closed_loop(task: Task) -> tuple[list[dict], dict | None]:
    """The closed-loop checks: the audited solver and IPOPT as rolling horizon controllers."""
    from closed_loop import get_controller
    limit = task.config.solve_time_limit_s
    solve = functools.partial(_safe_solve, limit_s=limit)
    outcomes, trajectory = closed_loop_outcomes(task, get_controller(task.audited, hard_limit_s=limit),
                                                get_controller(task.reference, hard_limit_s=limit), solve)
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
        R = task.reference
        second_name = second_reference(R)
        audited = solve(name, s, fresh_state=True)
        ref = solve(R, s)
        second = solve(second_name, s)
        reported_cost = audited.extra.get("reported_cost", audited.cost) if name != "paper" else audited.cost
        reported_x = audited.extra.get("reported_x", audited.x) if name != "paper" else audited.x
        outcomes = [
            (_as("audited", checks.consistency(s, name, audited.u, reported_cost, reported_x, tol)), audited),
            (_as("reference", checks.consistency(s, R, ref.u, ref.cost, ref.x, tol)), ref),
            (_as("audited", checks.kkt_paper(s, name, audited.u, audited.status, tol)), audited),
            (_as("reference", checks.kkt_ipopt(s, R, ref.u, ref.x, ref.lam_dyn, ref.lam_u,
                                               ref.status, tol)), ref),
            (_as("audited", checks.second_order(s, name, audited.u, tol)), audited),
            (_as("reference", checks.second_order(s, R, ref.u, tol)), ref),
        ]
        audited_ok = all(o.passed for o, _ in outcomes if o.role == "audited" and o.check in ("kkt_paper", "second_order"))
        ref_ok = all(o.passed for o, _ in outcomes if o.role == "reference" and o.check in ("kkt_ipopt", "second_order"))
        outcomes.append((_as("both", agreement(s, audited, ref, audited_ok, ref_ok, tol,
                                               paper_restart=name == "paper", solve=solve)), None))
        outcomes.append((_as("reference", reference_agreement(s, ref, second, tol)), second))
        convex = solve("clarabel", s) if s.is_convex else None
        if convex is not None:
            outcomes.append((_as("audited", global_convex(s, audited, convex, tol)), audited))
            outcomes.append((_as("reference", global_convex(s, ref, convex, tol)), ref))
        entry = _best_known(task, solve, ref, ref_ok, convex, second)
        search_time = dict(solve_time_s=entry.get("seconds", math.nan))   # in the timing column
        gap_roles = iter(["best_known", "audited", "reference"])   # the order of best_known.outcomes
        for outcome in best_known.outcomes(entry, name, _judged_cost(s, audited), audited_ok,
                                           R, _judged_cost(s, ref), task.config):
            outcomes.append((_as(next(gap_roles), outcome), search_time if outcome.check == "best_known" else None))
        outcomes.append((_as("audited", _timing(task, name, solve, audited)), None))
        outcomes.append((_as("reference", _timing(task, R, solve, ref)), None))
        costs = {id(r): _judged_cost(s, r) for _, r in outcomes if isinstance(r, SolveResult)}  # once per result
        rows = [row for outcome, result in outcomes
                for row in _rows(task, with_reason(outcome, result), result, costs.get(id(result), math.nan))]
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
