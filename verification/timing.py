"""The ``timing`` check of SPEC §4.1: how long a solver takes on a scenario, measured on perturbed
copies seeded at run time so that neither a memo of answers nor a fast wrong answer helps."""
from __future__ import annotations

import math
import secrets
from dataclasses import replace

import numpy as np

from ocp import Scenario, SolveResult

from . import checks


def perturbed_copy(scenario: Scenario, rng: np.random.Generator, size: float) -> Scenario:
    """A copy of `scenario` with x(0) moved by up to `size` times one step at full control and
    every obstacle centre by up to `size` times its smallest radius (uniform, per coordinate):
    a new OCP of the same structure, whose answer a memo of the original cannot give."""
    v = scenario.vehicle
    reach = size * scenario.dt * max(1e-9, float(np.max(np.abs(np.concatenate([v.u_min, v.u_max])))))
    x0 = tuple(float(c) for c in np.asarray(v.x0) + rng.uniform(-reach, reach, scenario.p))
    obstacles = tuple(o if o.is_wall else replace(
        o, center=tuple(float(c) for c in np.asarray(o.center)
                        + rng.uniform(-1, 1, scenario.p) * size * min(o.radii)))
        for o in scenario.obstacles)
    return scenario.replace(vehicle=replace(v, x0=x0), obstacles=obstacles)


def timing(task, name: str, solve, first: SolveResult) -> checks.CheckOutcome:
    """The first solve of the scenario (made in a fresh state) and the median, the p95 and the
    late share over solves of perturbed copies (SPEC §4.1). Each copy's seed is drawn from the
    operating system's entropy just before that copy is made, so no process, a plugin's
    included, can know a copy before it is sent, nor replay a run's copies in a later run: a
    memo of answers (kept in memory or on disk) does not help. The seeds are in the rows'
    detail, to rebuild a copy (`perturbed_copy` with ``np.random.default_rng(seed)``). Each
    repeat's answer must be a converged, stationary point of its copy, so a fast wrong answer
    does not help either; at most `late_share` of the repeats may miss the budget, so neither
    does a solver that is fast on most inputs and late on some. Setup time is excluded: a
    plugin's `setup` (per problem structure, `solvers.get_solver`) runs untimed before the first
    solve, on a perturbed copy seeded at run time, never on the scenario itself.

    Parameters
    ----------
    task : task.Task
        The scenario and the run's config.
    name : str
        The solver timed; `solve(name, scenario)` solves with it and never raises.
    first : SolveResult
        Its first solve of the scenario.
    """
    out = checks.CheckOutcome("timing", name)
    tol, config = task.config.tolerances, task.config
    budget = tol.realtime_factor * task.scenario.dt
    seed = first.extra.get("setup_copy_seed")
    setup = (f", after the plugin's untimed setup ({first.setup_time_s:.3g} s) on a perturbed copy (seed {seed})"
             if seed is not None else "")
    out.add("first_solve_s", first.solve_time_s, budget, detail=f"the first solve, in a fresh state{setup} ({first.status})")
    samples, unverified, seeds = [], [], []
    for _ in range(config.timing_repeats):
        seeds.append(secrets.randbits(63))   # drawn now: after the solver's process exists
        copy = perturbed_copy(task.scenario, np.random.default_rng(seeds[-1]), config.timing_perturbation)
        result = solve(name, copy)
        samples.append(result.solve_time_s)
        kkt = checks.kkt_paper(copy, name, result.u, result.status, tol)
        if not kkt.passed:
            unverified.append(f"{result.status if result.status != 'converged' else 'not stationary'} "
                              f"(seed {seeds[-1]})")
    samples = np.array(samples, dtype=float)
    copies = f"{len(samples)} perturbed copies (seeds {', '.join(map(str, seeds))})"
    out.add("median_s", float(np.median(samples)), budget, detail=copies)
    out.add("p95_s", float(np.percentile(samples, 95)), checks.INFORMATIONAL, detail="informational")
    late = int(np.sum(samples > budget))
    allowed = math.floor(tol.late_share * len(samples) + 1e-9)
    out.add("late_repeats", late, allowed,
            detail=f"{late} of {len(samples)} copies over the budget of {budget:g} s; at most {allowed} "
                   f"(late_share {tol.late_share:g}) may be")
    out.add("unverified_repeats", len(unverified), 0.0,
            detail=f"answers that are not converged stationary points of their copy: {unverified}" if unverified
            else "every timed answer is a converged stationary point of its copy")
    return out
