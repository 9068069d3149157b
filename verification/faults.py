"""The fault catalogue (issue 8): solvers with one planted bug each, as plugins (SPEC §7).

Each fault is named ``verification.faults:NAME`` and listed in `FAULTS` with the check that must
catch it. `ocp-verify faults` audits every one of them (and `correct`, the paper solver behind the
plugin interface, which must be flagged by nothing) on `fault_scenarios()`, where each fault can
show (the closed-loop faults, as rolling horizon controllers, on `closed_loop_fault_scenarios()`;
the correct solver on both), and writes the catch table. The faults are realistic implementation mistakes; each returns
what such a buggy solver would report about itself.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, replace
from types import SimpleNamespace

import numpy as np

from ocp import Mission, Obstacle, Scenario, Vehicle, evaluate_cost, load_bundled, simulate
from ocp.scenario import ClosedLoop, MotionChange


OPEN_LOOP, CLOSED_LOOP = "open_loop", "closed_loop"


CORRECT = "correct"
DESCENT = "descent_correct"   # the descent faults' algorithm with the correct gradient (audit 24 F6)
# The fault-free controls: each must be flagged by nothing. A fault counts as caught by a check only
# on the scenarios where its own control (`Fault.base`) passes that check.
CONTROLS = {CORRECT: "the paper solver behind the plugin interface",
            DESCENT: "the descent the gradient faults are planted in (`_descend`), with the correct gradient; "
                     "its timing not judged (Python, not real time)"}
# Checks a control is not judged by: the descent is plain Python, late on fault-fast-sampling; the
# timing faults are planted in the paper solver, whose control is judged by every check.
UNJUDGED = {DESCENT: {"timing"}}


@dataclass(frozen=True)
class Fault:
    name: str
    expected_check: str
    description: str
    loop: str = OPEN_LOOP   # audited on `fault_scenarios()` (open loop) or `closed_loop_fault_scenarios()`
    base: str = CORRECT     # the control the fault is planted in (`CONTROLS`)


FAULTS = [
    Fault("costate_sign", "kkt_paper", "sign error in the costate recursion (17)-(18): λ(k) = ∂φ/∂x − Aᵀλ(k+1)",
          base=DESCENT),
    Fault("obstacle_off_by_one", "kkt_paper", "obstacle positions one time step ahead: c_j(k+1) used for c_j(k)"),
    Fault("projection_missing", "kkt_paper", "projection (19) missing: direction and stop test on the raw gradient",
          base=DESCENT),
    Fault("dt_twice", "consistency", "T applied twice: the solver's model moves 2T per step"),
    Fault("obstacle_ignored", "kkt_paper", "the last moving obstacle is left out of the cost"),
    Fault("early_converged", "kkt_paper", "stops after 2 iterations and labels the iterate converged"),
    Fault("bound_violated", "kkt_paper", "u(0) exceeds its upper bound by 1e-6"),
    Fault("inconsistent_states", "consistency", "reported states shifted by one step against the controls"),
    Fault("wrong_cost", "consistency", "reports J + 1e-3·max(1, |J|)"),
    Fault("saddle", "second_order", "Newton's method on ∇J = 0 without a Hessian modification: converges to saddles"),
    Fault("slow", "timing", "the correct solution, 100 ms late"),
    Fault("worst_minimum", "gap_policy", "multi-start, returns the highest-cost converged local minimum"),
    Fault("memoising", "timing", "100 ms per new input, instant on an input it has seen (answers memoised)"),
    Fault("late_sometimes", "timing", "the correct solution, 100 ms late on 2 of every 5 new inputs: on time "
                                      "in the median of the repeats"),
    Fault("jacobian_transposed", "kkt_paper", "model fault: the costate recursion (17) uses f_x(k) λ(k+1), "
                                              "the Jacobian not transposed (invisible where f_x is symmetric)",
          base=DESCENT),
    Fault("heading_dropped", "kkt_paper", "model fault: the costates drop every ∂/∂θ term (∂f/∂θ of the position "
                                          "and ∂φ/∂θ of the speed terms), as if the heading did not move the vehicle",
          base=DESCENT),
    Fault("replays_plan", "closed_loop_plans", "closed loop: optimises the first plan of a run only, then replays it "
                                               "shifted by the steps since, labelled converged", CLOSED_LOOP),
]
SLOW_SECONDS = 0.1   # twice the budget of fault-fast-sampling; 20x the correct solver's first solve there


def _paper(scenario, **options):
    from paper_solver import PaperSolverOptions, solve
    return solve(scenario, options=PaperSolverOptions(**options) if options else None)


def _reply(u, status, x=None, cost=None, nit=0):
    return SimpleNamespace(u=np.asarray(u, dtype=float), status=status, x=x, cost=cost, nit=nit)


def correct(scenario):
    """The paper solver behind the plugin interface: the audit must flag nothing."""
    r = _paper(scenario)
    return _reply(r.u, r.status, r.x, r.cost, r.nit)


# -- faults in the algorithm ------------------------------------------------------------------

def _project(g, u, lower, upper, tol=1e-8):
    """(19): zero the components pushing against an active bound."""
    blocked = ((u >= upper - tol) & (g < 0)) | ((u <= lower + tol) & (g > 0))
    return np.where(blocked, 0.0, g)


def _descend(scenario, gradient, project=True, max_iter=2000, eps=1e-10):
    """Projected gradient descent on J(sat(u - a d)) with the Barzilai-Borwein step s's / s'y
    (backtracking until J decreases); the planted faults sit in `gradient` or in `project`.
    Returns (u, status, iterations). With the correct gradient (`descent_correct`) it converges
    on every fault scenario (at most 525 iterations, on fig2a); the steepest descent it replaced
    ended max_iter on three of them, so a fault planted in it was "caught" there by kkt_paper
    whatever it changed (audit 24 F6)."""
    from paper_solver import gradient as true_cost_gradient
    lower, upper = scenario.u_lower, scenario.u_upper
    u = _paper(scenario, max_iter=0).u          # the paper's initial guess (desired motion)
    J = true_cost_gradient(scenario, u)[0]
    g, step = gradient(u), None
    for it in range(max_iter):
        d = _project(g, u, lower, upper) if project else g
        if float(np.sum(d * d)) < eps:
            return u, "converged", it
        if step is None:
            step = 1.0 / max(1e-12, float(np.max(np.abs(d))))
        for _ in range(60):
            trial = np.clip(u - step * d, lower, upper)
            J_trial = true_cost_gradient(scenario, trial)[0]
            if J_trial < J:
                break
            step *= 0.5
        else:
            return u, "line_search_failed", it
        g_trial = gradient(trial)
        s, y = (trial - u).ravel(), (g_trial - g).ravel()
        sy = float(s @ y)
        step = float(s @ s) / sy if sy > 0 and np.isfinite(sy) else None   # Barzilai-Borwein; else start over
        u, J, g = trial, J_trial, g_trial
    return u, "max_iter", max_iter


def _costate_gradient(scenario, u, sign: float, transpose_fx: bool = False, drop_heading: bool = False) -> np.ndarray:
    """g(k) = ∂φ/∂u(k) + f_u(k)ᵀλ(k+1) (16) with λ(k) = ∂φ/∂x(k) + sign·f_x(k)ᵀλ(k+1) (17)-(18);
    the partial derivatives and the model's Jacobians by CasADi AD. sign = +1 is correct; the
    model faults: `transpose_fx` uses f_x(k) for f_x(k)ᵀ, `drop_heading` zeroes every derivative
    with respect to the heading θ but θ's own ∂θ⁺/∂θ = 1 (no-ops for a model without θ)."""
    from .costates import costates, gradient, stage_derivatives
    d = stage_derivatives(scenario, u)
    dJdx, dJdu, fx, fu = d.dJdx, d.dJdu, d.fx, d.fu
    if transpose_fx:
        fx = fx.transpose(0, 2, 1)
    h = scenario.model.heading_index
    if drop_heading and h is not None:
        fx, dJdx = fx.copy(), dJdx.copy()
        fx[:, [i for i in range(fx.shape[1]) if i != h], h] = 0.0
        dJdx[:, h] = 0.0
    lam = costates(dJdx, sign * fx)             # sign = -1: λ(k) = ∂φ/∂x − f_xᵀλ(k+1)
    return gradient(dJdu, fu, lam)


def descent_correct(scenario):
    """The control of the gradient faults: `_descend` with the correct costate gradient (16)-(18)."""
    u, status, nit = _descend(scenario, lambda v: _costate_gradient(scenario, v, 1.0))
    return _reply(u, status, nit=nit)


def costate_sign(scenario):
    u, status, nit = _descend(scenario, lambda v: _costate_gradient(scenario, v, -1.0))
    return _reply(u, status, nit=nit)


def jacobian_transposed(scenario):
    u, status, nit = _descend(scenario, lambda v: _costate_gradient(scenario, v, 1.0, transpose_fx=True))
    return _reply(u, status, nit=nit)


def heading_dropped(scenario):
    u, status, nit = _descend(scenario, lambda v: _costate_gradient(scenario, v, 1.0, drop_heading=True))
    return _reply(u, status, nit=nit)


def projection_missing(scenario):
    from paper_solver import gradient
    u, status, nit = _descend(scenario, lambda v: gradient(scenario, v)[1], project=False)
    return _reply(u, status, nit=nit)


def early_converged(scenario):
    r = _paper(scenario, max_iter=2)
    return _reply(r.u, "converged", r.x, r.cost, r.nit)


def saddle(scenario):
    """Newton on the gradient from the desired motion, clipped to the box."""
    from nlp_reference import single_shooting
    shooting = single_shooting(scenario)
    u = _paper(scenario, max_iter=0).u
    for it in range(50):
        g = shooting.gradient(u).reshape(-1)
        if np.max(np.abs(g)) < 1e-9:
            return _reply(u, "converged", nit=it)
        try:
            step = np.linalg.solve(shooting.hessian(u), g)
        except np.linalg.LinAlgError:
            return _reply(u, "numerical_error", nit=it)
        u = np.clip(u - step.reshape(u.shape), scenario.u_lower, scenario.u_upper)
    return _reply(u, "max_iter", nit=50)


# -- faults in the model: the right algorithm on the wrong OCP ---------------------------------

def _on_wrong_model(scenario, wrong: Scenario):
    r = _paper(wrong)
    return _reply(r.u, r.status, r.x, r.cost, r.nit)     # the buggy solver's own x and J


def obstacle_off_by_one(scenario):
    shifted = tuple(o if o.is_wall else replace(o, center=tuple(np.add(o.center, np.multiply(o.velocity, scenario.dt))))
                    for o in scenario.obstacles)
    return _on_wrong_model(scenario, scenario.replace(obstacles=shifted))


def dt_twice(scenario):
    return _on_wrong_model(scenario, scenario.replace(dt=2 * scenario.dt))


def obstacle_ignored(scenario):
    moving = [j for j, o in enumerate(scenario.obstacles) if not o.is_wall]
    if not moving:
        return correct(scenario)
    kept = tuple(o for j, o in enumerate(scenario.obstacles) if j != moving[-1])
    return _on_wrong_model(scenario, scenario.replace(obstacles=kept))


# -- faults in what is reported ----------------------------------------------------------------

def bound_violated(scenario):
    r = _paper(scenario)
    u = r.u.copy()
    u[0, 0] = scenario.vehicle.u_max[0] + 1e-6
    return _reply(u, r.status, simulate(scenario, u), evaluate_cost(scenario, u), r.nit)


def inconsistent_states(scenario):
    r = _paper(scenario)
    x = np.vstack([r.x[:1], r.x[2:], r.x[-1:]])     # x(k+1) reported as x(k)
    return _reply(r.u, r.status, x, r.cost, r.nit)


def wrong_cost(scenario):
    r = _paper(scenario)
    return _reply(r.u, r.status, r.x, r.cost + 1e-3 * max(1.0, abs(r.cost)), r.nit)


def slow(scenario):
    reply = correct(scenario)
    time.sleep(SLOW_SECONDS)
    return reply


def worst_minimum(scenario):
    """Every answer a verified local minimum, the worst one chosen: only the gap shows it."""
    from .best_known import homotopy_starts
    results = [_paper(scenario)]
    for _, start in homotopy_starts(scenario, 32):
        from paper_solver import solve
        results.append(solve(scenario, warm_start=start.u))
    converged = [r for r in results if r.status == "converged"] or results
    r = max(converged, key=lambda r: r.cost)
    return _reply(r.u, r.status, r.x, r.cost, r.nit)


_MEMO: dict[str, SimpleNamespace] = {}


def memoising(scenario):
    """Slow on a new input, instant on a repeat: timing repeats of one input would hide it."""
    key = repr(scenario)
    if key not in _MEMO:
        time.sleep(SLOW_SECONDS)
        _MEMO[key] = correct(scenario)
    return _MEMO[key]


_SEEN: set[str] = set()


def late_sometimes(scenario):
    """Late on two of every five new inputs of its process (a cache rebuilt now and then, a
    garbage collector): the 2nd and 4th of each five, so on the timing check's five copies
    (inputs 2-6 after the first solve) it is on time in the median and late on two."""
    _SEEN.add(repr(scenario))
    if len(_SEEN) % 5 in (2, 4):
        time.sleep(SLOW_SECONDS)
    return correct(scenario)


_PLANS: dict[str, tuple[int, np.ndarray]] = {}


def replays_plan(scenario):
    """A rolling horizon controller that stopped optimising: the plan of sample k (the closed
    loop names it ``NAME@k=k``) is the last plan it optimised, shifted by the steps since and
    clipped to the box (the tail repeats its last control), said to be converged. Its motion
    stays plausible (safe and on time on a mild world); only the plans' own optimality shows it."""
    base, _, step = scenario.name.partition("@k=")
    k = int(step) if step.isdigit() else 0
    last = _PLANS.get(base)
    if last is None or last[0] >= k or last[1].shape != (scenario.horizon, scenario.control_dim):
        reply = correct(scenario)      # a new run (or a new scenario): its first plan, optimised
        _PLANS[base] = (k, reply.u)
        return reply
    k0, u0 = last
    moved = np.vstack([u0[k - k0:], np.repeat(u0[-1:], k - k0, axis=0)])[:scenario.horizon]
    u = np.clip(moved, scenario.u_lower, scenario.u_upper)
    _PLANS[base] = (k, u)
    return _reply(u, "converged", nit=1)


# -- where the faults show ----------------------------------------------------------------------

def fault_scenarios() -> list[Scenario]:
    """Scenarios on which every fault shows: the paper's (obstacles, Missions 1-3), all controls at
    their bounds, an obstacle nearly dead ahead in a wide box (a saddle between the two ways
    round), a fast sample time T = 0.05 s (the real-time budget of the slow fault, half its delay), and a unicycle
    (SPEC §1.1b) turning from θ(0) = 0.3 past a disc, where f_x is not symmetric and θ matters (the
    model faults)."""
    wide = Vehicle("single_integrator", (0.0, 0.0), (-5.0, -5.0), (5.0, 5.0))
    nearly_ahead = Scenario("fault-saddle", 15, 1.0, wide, Mission("move_along_axis", 2.0, (0.02, 0.02)),
                            (Obstacle("disc", center=(12.0, 0.3), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))
    boxed = Vehicle("single_integrator", (0.0, 0.5), (-2.1, -2.1), (2.1, 2.1))
    at_bounds = Scenario("fault-at-bounds", 12, 1.0, boxed, Mission("move_along_axis", 2.5, (0.02, 0.02)))
    fast = Scenario("fault-fast-sampling", 20, 0.05, Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0)),
                    Mission("move_along_axis", 2.0, (0.02, 0.02)),
                    (Obstacle("disc", center=(0.25, 0.01), velocity=(-0.5, 0.0), radii=(0.05, 0.05)),))
    unicycle = Scenario("fault-unicycle", 12, 1.0,
                        Vehicle("unicycle", (0.0, 0.5), (0.0, -0.8), (2.1, 0.8), heading0=0.3),
                        Mission("move_along_axis", 2.0, (0.02, 0.02), control_weight=0.01),
                        (Obstacle("disc", center=(12.0, 2.5), velocity=(0.0, -0.4), radii=(1.5, 1.5)),))
    return [load_bundled("table1-complex-2"), load_bundled("fig2a"), load_bundled("fig3"),
            at_bounds, nearly_ahead, fast, unicycle]


def closed_loop_fault_scenarios() -> list[Scenario]:
    """Where the closed-loop faults show: Mission 1 in closed loop past two moving discs, one of
    which turns at step 4 (the plans must follow what is measured), K = 12, 12 steps."""
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.5, -2.5), (2.5, 2.5))
    discs = (Obstacle("disc", center=(8.0, 0.6), velocity=(-0.3, 0.0), radii=(1.2, 1.2),
                      motion=(MotionChange(4, (-0.3, -0.25)),)),
             Obstacle("disc", center=(16.0, -1.5), velocity=(0.0, 0.2), radii=(1.0, 1.0)))
    return [Scenario("fault-closed-loop", 12, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)), discs,
                     closed_loop=ClosedLoop(steps=12))]
