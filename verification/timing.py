"""The ``timing`` check of SPEC §4.1: how long a solver takes on a scenario, measured on perturbed
copies seeded at run time so that neither a memo of answers nor a fast wrong answer helps."""
from __future__ import annotations

import math
import secrets
from dataclasses import replace

import numpy as np

from ocp import Scenario, SolveResult
from ocp.models import get_model

from . import checks


# Parameters move relative to their size by up to this times `size` (0.2 x 0.05: 1 %), angles by up
# to this many radians times `size`: changes far below what alters a problem's structure or difficulty.
_RELATIVE, _ANGLE = 0.2, 0.2


def perturbed_copy(scenario: Scenario, rng: np.random.Generator, size: float) -> Scenario:
    """A copy of `scenario` that is a new OCP of the same structure, whose answer a memo of the
    original cannot give: x(0) moved by up to `size` times one step at full control, every
    obstacle centre by up to `size` times its smallest radius (uniform, per coordinate), and the
    numbers the answer depends on where x(0) does not matter (audit 23: on an obstacle-free
    Mission 1 the optimum ignores the position, and a memo keyed on the rest answered every copy):
    the initial speeds by up to `size` times one step at full control (v(0), speed(0)), the heading
    θ(0) by up to `_ANGLE` `size` rad, the desired speed by up to `_RELATIVE` `size` of itself, and
    the control box shrunk on each side by up to `_RELATIVE` `size` / 2 of its width (inside every
    valid box, and the answer moves wherever a bound is active)."""
    v, mission = scenario.vehicle, scenario.mission
    reach = size * scenario.dt * max(1e-9, float(np.max(np.abs(np.concatenate([v.u_min, v.u_max])))))

    def moved(values) -> tuple:   # each coordinate by up to `reach`
        return tuple(float(c) for c in np.asarray(values, float) + rng.uniform(-reach, reach, len(values)))
    x0 = moved(v.x0)
    obstacles = tuple(o if o.is_wall else replace(
        o, center=tuple(float(c) for c in np.asarray(o.center)
                        + rng.uniform(-1, 1, scenario.p) * size * min(o.radii)))
        for o in scenario.obstacles)
    changes, takes = dict(x0=x0), get_model(v.model).vehicle_keys   # the initial state the model has
    if "v0" in takes:
        changes["v0"] = moved(v.v0 if v.v0 is not None else (0.0,) * scenario.p)   # default: at rest
    if "speed0" in takes:
        changes["speed0"] = moved((v.speed0 or 0.0,))[0]
    if "heading0" in takes:
        changes["heading0"] = float((v.heading0 or 0.0) + rng.uniform(-1, 1) * _ANGLE * size)
    lower, upper = np.asarray(v.u_min, float), np.asarray(v.u_max, float)
    width = upper - lower
    changes["u_min"] = tuple(float(c) for c in lower + rng.uniform(0, 0.5, len(lower)) * _RELATIVE * size * width)
    changes["u_max"] = tuple(float(c) for c in upper - rng.uniform(0, 0.5, len(upper)) * _RELATIVE * size * width)
    if mission.desired_speed:
        factor = 1 + rng.uniform(-1, 1) * _RELATIVE * size
        mission = replace(mission, desired_speed=float(mission.desired_speed * factor))
    return scenario.replace(vehicle=replace(v, **changes), mission=mission, obstacles=obstacles)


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
