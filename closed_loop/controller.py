"""The rolling horizon controller of Sec. IV, run against a `World`.

Every kappa steps: measure the obstacles, build the OCP over K steps from the current state with the
constant-speed extrapolation (15), solve it with any solver `(scenario, warm_start) -> SolveResult`,
apply u(0…kappa-1), and warm start the next solve from the plan shifted by kappa steps.
"""
from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

from ocp import Scenario, SolveResult
from ocp import results as st

from .world import RandomMotion, World

Solver = Callable[..., SolveResult]


@dataclass
class Plan:
    """One re-planning: the OCP solved at time `k` and what came of it."""

    k: int
    scenario: Scenario
    u: np.ndarray            # (K, m): the plan the controller used (the fallback if the solve failed)
    status: str
    nit: int
    solve_time_s: float      # wall time of the solver call, setup (compile, NLP build) excluded
    cost: float              # the solver's predicted J of the plan
    fallback: bool           # the solver's u was unusable, the shifted previous plan was applied
    message: str = ""


@dataclass
class ClosedLoopRun:
    """A whole closed-loop run: true states, applied controls, and every plan."""

    scenario: Scenario
    solver: str
    world: World
    replan_every: int
    budget_s: float
    x: np.ndarray            # (S+1, n) true states, x[0] = x(0)
    u: np.ndarray            # (S, m) applied controls
    plans: list[Plan] = field(default_factory=list)

    @property
    def steps(self) -> int:
        return self.u.shape[0]


def shifted(u: np.ndarray, kappa: int) -> np.ndarray:
    """The plan u moved kappa steps ahead, its last control repeated: the next warm start."""
    return np.concatenate([u[kappa:], np.repeat(u[-1:], kappa, axis=0)])


def plan_scenario(scenario: Scenario, world: World, k: int, state: np.ndarray) -> Scenario:
    """The OCP the controller solves at time k: from the current state, with measurements only.

    Mission 2's reference x_d stays a function of absolute time: x_d(k + i) for i = 0…K (the
    axis-1 trajectory starts v_d k T further on; a polyline's waypoint times move k T earlier).
    """
    vehicle = replace(scenario.vehicle, **scenario.model.vehicle_fields(np.asarray(state, dtype=float), scenario.p))
    mission = scenario.mission
    if mission.waypoints is not None:
        mission = replace(mission, waypoints=tuple((row[0] - k * scenario.dt, *row[1:]) for row in mission.waypoints))
    elif mission.type == "follow_trajectory":
        mission = replace(mission, trajectory_start=mission.trajectory_start
                          + mission.desired_speed * k * scenario.dt)
    return scenario.replace(name=f"{scenario.name}@k={k}", vehicle=vehicle, mission=mission,
                            obstacles=world.measure(k))


# A plan whose solver declares it failed is not applied, whatever its u looks like: a controller
# in the field falls back on it too (the open-loop checks fail such a status the same way).
DECLARED_FAILURES = (st.INFEASIBLE, st.NUMERICAL_ERROR, st.ERROR)


def _usable(result: SolveResult, scenario: Scenario) -> str:
    """Why the solver's u cannot be applied, or '' if it can."""
    if result.status in DECLARED_FAILURES:
        return f"the solver declared the plan failed (status {result.status})"
    u = np.asarray(result.u, dtype=float)
    if u.shape != (scenario.horizon, scenario.control_dim):
        return f"u has shape {u.shape}"
    if not np.all(np.isfinite(u)):
        return "u is not finite"
    slack = 1e-9 * (1 + np.abs(scenario.u_upper - scenario.u_lower))
    if np.any(u < scenario.u_lower - slack) or np.any(u > scenario.u_upper + slack):
        return "u violates the control bounds"
    return ""


def run_closed_loop(scenario: Scenario, solver: Solver, *, solver_name: str = "solver",
                    steps: int | None = None, replan_every: int | None = None,
                    budget_s: float = math.inf, world: World | None = None,
                    random_motion: RandomMotion | None = None, progress: bool = False) -> ClosedLoopRun:
    """Run the rolling horizon controller for `steps` sample steps.

    Parameters
    ----------
    scenario : Scenario
        The initial situation and the true obstacle motion (`motion`, `appear`).
    solver : callable
        ``solver(scenario, warm_start=u_or_None) -> SolveResult``, e.g. from `controllers`.
    steps, replan_every : int or None
        S and kappa; default the scenario's ``[closed_loop]`` settings.
    budget_s : float
        The per-solve wall-time budget the solver was built with (recorded; `controllers` applies it).
    world : World or None
        The true world; default built from the scenario (and `random_motion`).
    progress : bool
        Print a line to stderr at every tenth of the run (and on every fallback).

    Returns
    -------
    ClosedLoopRun
        A solver failure never stops the run: the shifted previous plan is applied instead
        (at k = 0: zero controls clipped to the box) and the plan is marked `fallback`.
    """
    steps = scenario.closed_loop.steps if steps is None else int(steps)
    kappa = scenario.closed_loop.replan_every if replan_every is None else int(replan_every)
    if steps < 1:
        raise ValueError(f"steps = {steps}; must be >= 1")
    if not 1 <= kappa <= scenario.horizon:
        raise ValueError(f"replan_every = {kappa}; must be in 1…K = {scenario.horizon}")
    world = world or World(scenario, steps, random_motion)
    if world.steps < steps:
        raise ValueError(f"the world knows {world.steps} steps; the run needs {steps}")
    K, m = scenario.horizon, scenario.control_dim
    x = np.empty((steps + 1, scenario.state_dim))
    x[0] = scenario.initial_state
    u_applied = np.empty((steps, m))
    run = ClosedLoopRun(scenario, solver_name, world, kappa, budget_s, x, u_applied)
    warm = None
    prm = scenario.model.params(scenario.vehicle)
    report_every = max(1, steps // 10)
    for k in range(0, steps, kappa):
        ocp = plan_scenario(scenario, world, k, x[k])
        t0 = time.perf_counter()
        try:
            result = solver(ocp, warm_start=warm)
            wall = time.perf_counter() - t0 - (result.setup_time_s or 0.0)
            reason = _usable(result, ocp)
            status, nit, cost, message = result.status, int(result.nit), float(result.cost), result.message
        except Exception as exc:  # a crashing controller is a failed plan, not a crashed run
            wall, reason = time.perf_counter() - t0, f"the solver raised {type(exc).__name__}: {exc}"
            status, nit, cost, message = st.ERROR, 0, math.nan, reason
        if reason:
            u_plan = warm if warm is not None else np.clip(np.zeros((K, m)), ocp.u_lower, ocp.u_upper)
            fallback = "the shifted previous plan" if warm is not None else "zero controls clipped to the box"
            message = "; ".join(filter(None, [message if message != reason else "", reason, f"applied {fallback}"]))
        else:
            u_plan = np.asarray(result.u, dtype=float)
        run.plans.append(Plan(k, ocp, u_plan, status, nit, wall, cost, bool(reason), message))
        for i in range(min(kappa, steps - k)):
            u_applied[k + i] = u_plan[i]
            x[k + i + 1] = scenario.model.step(x[k + i], u_plan[i], scenario.dt, prm)   # (2), the true vehicle
        warm = shifted(u_plan, kappa)
        if progress and (reason or k % report_every < kappa or k + kappa >= steps):
            print(f"[{solver_name}] k={k:4d}/{steps} {status:18s} nit={nit:4d} {wall * 1e3:8.3f} ms"
                  f"{'  FALLBACK' if reason else ''}", file=sys.stderr, flush=True)
    return run
