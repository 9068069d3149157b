"""The runner: on every scenario of a suite, run every check of the registry
(`check_registry`) that applies there, and return one flat row per measurement.

The checks read the scenario's solves from a context (`OpenLoopContext`, `ClosedLoopContext`),
which makes each solve once, when a check first asks for it: the audited solver's, the
reference's, the second NLP reference's and, where convex, Clarabel's. Where scenarios run (a process pool, a Dask cluster) is the business of `executors`. A failed or
crashing solve becomes rows with its status and reason, never an aborted run.
"""
from __future__ import annotations

import functools
import math
import os
import platform
import secrets
import subprocess
import traceback
from importlib import metadata
from pathlib import Path

import numpy as np

from ocp import Scenario, SolveResult, evaluate_cost
from ocp import results as st
from solvers import BUILTIN, get_solver

from . import best_known, check_registry, checks
from .families import CLOSED_LOOP_TASKS
from .task import Task, failed_rows, task_rows
from .timing import perturbed_copy
from .tolerances import Config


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


def _safe_solve(solver: str, scenario: Scenario, *, limit_s: float = math.inf, **kwargs) -> SolveResult:
    """A solve within `limit_s` that never raises: an exception becomes an ``error`` result."""
    try:
        return get_solver(solver, time_limit_s=limit_s)(scenario, **kwargs)
    except Exception as exc:  # the suite records a crashing solver, it does not crash with it
        return st.failed_result(solver, scenario, f"{type(exc).__name__}: {exc}")


def setup_copy(scenario: Scenario, seed: int, config: Config) -> Scenario:
    """The problem a plugin's setup is given: a perturbed copy of `scenario` (`timing`), without
    its name (audit 21: a setup loaded the scenario itself by the copy's name)."""
    return perturbed_copy(scenario, np.random.default_rng(seed), config.timing_perturbation).replace(name="setup")


def second_reference(reference: str) -> str:
    """The other NLP reference (`solvers.REFERENCES`), which checks the reference itself
    (``reference_agreement``) and adds its answer to the best-known candidates."""
    from solvers import REFERENCES
    return next(r for r in REFERENCES if r != reference)


def best_known_context(config: Config, revision: str, reference: str = "ipopt") -> str:
    """What a cached best-known entry depends on besides the scenario: the reference, the
    tolerances and policy that verify its candidates, and the code."""
    from .store import fingerprint
    return fingerprint((reference, config.tolerances, config.gap_policy, revision))


def _judged_cost(scenario: Scenario, result: SolveResult) -> float:
    """J of the result's u by the independent evaluator (NaN for a u that cannot be judged)."""
    return evaluate_cost(scenario, result.u) if st.finite_controls(result.u, scenario) else math.nan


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


class _Context:
    """What every check of one task reads: the task, its scenario and config, the outcomes so
    far with what fills their row columns."""

    def __init__(self, task: Task, solve):
        self.task, self.scenario, self.config = task, task.scenario, task.config
        self.tolerances = task.config.tolerances
        self.solve = solve      # solve(name, scenario, **kwargs) -> SolveResult, never raises
        self.outcomes: list[tuple[checks.CheckOutcome, object]] = []

    def record(self, outcome: checks.CheckOutcome, columns) -> None:
        self.outcomes.append((outcome, columns))

    def rows(self) -> list[dict]:
        """The rows of every recorded outcome, in order; a solve's J judged once per result."""
        costs = {id(r): _judged_cost(self.scenario, r) for _, r in self.outcomes if isinstance(r, SolveResult)}
        return [row for outcome, r in self.outcomes
                for row in task_rows(self.task, with_reason(outcome, r), r, costs.get(id(r), math.nan))]


class OpenLoopContext(_Context):
    """The open-loop checks' view of one scenario (check_registry.OPEN_LOOP)."""

    def __init__(self, task: Task, solve):
        super().__init__(task, solve)
        self.names = {"audited": task.audited, "reference": task.reference,
                      "second": second_reference(task.reference), "convex": "clarabel"}
        self._results: dict[str, SolveResult] = {}
        self._best_known: dict | None = None

    def result(self, role: str) -> SolveResult:
        """The solve of `role` (audited, reference, second, convex), made on first use; the
        audited solver's in a fresh state (its first solve is timed), after the untimed setup a
        plugin may have, which is given a perturbed copy seeded now, never the scenario itself
        (`solvers.get_solver`: what the setup keeps cannot be this scenario's answer)."""
        if role not in self._results:
            name, fresh, seed = self.names[role], {}, None
            if role == "audited":
                fresh = dict(fresh_state=True)
                if name not in BUILTIN:   # the built-ins have no setup: no copy made for them
                    seed = secrets.randbits(63)
                    fresh["setup_on"] = setup_copy(self.scenario, seed, self.config)
            result = self.solve(name, self.scenario, **fresh)
            if seed is not None and result.setup_time_s > 0:
                result.extra["setup_copy_seed"] = seed
            self._results[role] = result
        return self._results[role]

    columns = result

    def verified(self, role: str) -> bool:
        """The role's answer passed every check recorded so far that verifies a minimum
        (check_registry.Check.verifies_minimum: KKT, second order), and at least one was."""
        verifying = {c.name for c in check_registry.REGISTRY if c.verifies_minimum}
        recorded = [o.passed for o, _ in self.outcomes if o.role == role and o.check in verifying]
        return bool(recorded) and all(recorded)   # no verifying check recorded: nothing verified

    def _entry(self) -> dict:
        """The reference-side best-known entry: given with the task (the store's cache),
        remembered by this process, or searched now."""
        task = self.task
        if task.best_known is not None:
            return task.best_known
        from .store import fingerprint
        key = f"{fingerprint(task.scenario)}|{best_known_context(task.config, task.provenance[0], task.reference)}"
        convex = self.result("convex") if self.scenario.is_convex else None
        search = functools.partial(best_known.search, task.scenario, task.config, self.solve, self.result("reference"),
                                   self.verified("reference"), convex, self.result("second"))
        return best_known.memoised(key, search)[0]

    def best_known_outcomes(self) -> dict[str, checks.CheckOutcome]:
        """``best_known``'s outcome (key ``best_known``) and each role's ``optimality_gap``."""
        if self._best_known is None:
            entry = self._entry()
            audited, ref = self.result("audited"), self.result("reference")
            outs = best_known.outcomes(entry, self.task.audited, _judged_cost(self.scenario, audited),
                                       self.verified("audited"), self.task.reference,
                                       _judged_cost(self.scenario, ref), self.config, self.verified("reference"))
            self._best_known = {"entry": entry, **dict(zip(("best_known", "audited", "reference"), outs))}
        return self._best_known

    def best_known_search_time(self) -> dict:
        """The search's seconds, in the timing column of the ``best_known`` rows."""
        return dict(solve_time_s=self.best_known_outcomes()["entry"].get("seconds", math.nan))

    def trajectory(self) -> dict | None:
        """The audited solver's and the reference's x and u, for the paper family's figures."""
        if self.task.family != "paper":
            return None
        return {r.solver: {"x": np.asarray(r.x).tolist(), "u": np.asarray(r.u).tolist()}
                for r in (self.result("audited"), self.result("reference"))}


class ClosedLoopContext(_Context):
    """The closed-loop checks' view of one scenario (check_registry.CLOSED_LOOP): the audited
    solver and the reference as rolling horizon controllers (Sec. IV) on the same world."""

    def __init__(self, task: Task, solve):
        super().__init__(task, solve)
        self.names = {"audited": task.audited, "reference": task.reference}   # keyed by role: may share a name
        self._runs: dict = {}
        self.setup_failures: dict = {}   # role -> the failed result of its plugin's untimed pre-run

    def run(self, role: str):
        """The closed-loop run of `role`'s controller, made on first use."""
        if role not in self._runs:
            from closed_loop import get_controller, metrics, run_closed_loop
            name = self.names[role]
            controller = get_controller(name, hard_limit_s=self.config.solve_time_limit_s)
            if name not in BUILTIN:   # a plugin's per-structure setup (or its first build), untimed, as the built-ins'
                copy = setup_copy(self.scenario, secrets.randbits(63), self.config)
                first = controller(copy, fresh_state=True, setup_on=copy)
                if first.status in (st.ERROR, st.TIME_LIMIT):   # kept for closed_loop_timing, not dropped
                    self.setup_failures[role] = first
            run = run_closed_loop(self.scenario, controller, solver_name=name)
            self._runs[role] = (run, metrics(run))
        return self._runs[role][0]

    def metrics(self, role: str) -> dict:
        self.run(role)
        return self._runs[role][1]

    def columns(self, role: str) -> dict:
        """The row columns of a closed-loop run: worst status, closed-loop J, iterations, median step."""
        run, m = self.run(role), self.metrics(role)
        worst = next((p.status for p in run.plans if p.status != "converged"), "converged")
        return dict(status=worst, cost=m["closed_loop_cost"], nit=sum(p.nit for p in run.plans),
                    solve_time_s=m["solve_time_median_s"], setup_time_s=math.nan)

    def trajectory(self) -> dict | None:
        """Both closed-loop paths, for the closed_loop_paper family's figures."""
        if self.task.family != "closed_loop_paper":
            return None
        return {"closed_loop": True, "scenario": self.scenario.name,
                "runs": {self.names[role]: {"x": run.x.tolist(), "u": run.u.tolist()}
                         for role, (run, _) in self._runs.items()}}


def evaluate(task: Task) -> tuple[list[dict], dict | None]:
    """Every registered check that applies to the task's scenario, as rows, and for the paper
    families the solvers' trajectories (``{solver: {"x": …, "u": …}}``, for the figures).
    Never raises."""
    solve = functools.partial(_safe_solve, limit_s=task.config.solve_time_limit_s)
    closed = task.family in CLOSED_LOOP_TASKS
    try:
        context = (ClosedLoopContext if closed else OpenLoopContext)(task, solve)
        for check in check_registry.checks_where(check_registry.CLOSED_LOOP if closed else check_registry.OPEN_LOOP):
            if not check.applies(context):
                continue
            for role in check.roles:
                outcome = check.run(context, role)
                outcome.role = role
                context.record(outcome, check.columns(context, role))
        return context.rows(), context.trajectory()
    except Exception as exc:  # a bug in a check must not lose the run: record it as a failed row
        return failed_rows(task, "evaluation_error", f"{type(exc).__name__}: {exc} | {traceback.format_exc(limit=3)}"), None
