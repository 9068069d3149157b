"""The convex reference of SPEC §3: the OCP as a QP in cvxpy, solved by Clarabel.

Without obstacles, Missions 1 (10) and 2 (12) are convex quadratics in (x, u) with linear
dynamics (7)-(9) and box bounds: a QP whose optimum Clarabel certifies globally. The model is
written again here, in cvxpy, from the same equations (not from `nlp_reference.symbolic`), so
it checks the CasADi model too.

Duals: ``extra`` keeps cvxpy's ``lam_lower``, ``lam_upper`` (K, m), >= 0 for u >= u_min and
u <= u_max; the result's typed `lam_u` is ``lam_upper - lam_lower``, IPOPT's sign, and `lam_dyn`
(K, n) belongs to x(k+1) - f(x(k), u(k)) = 0, row k, with the same sign as IPOPT's
(Lagrangian J + lamᵀ(x(k+1) - f)).
"""
from __future__ import annotations

import time

import cvxpy as cp
import numpy as np

from ocp import Scenario, SolveResult
from ocp import results as R

from .symbolic import SingleShooting

# cvxpy's status -> the project's status vocabulary; anything else is an error.
CVXPY_STATUS = {
    cp.OPTIMAL: R.CONVERGED,
    cp.OPTIMAL_INACCURATE: R.INACCURATE,
    cp.INFEASIBLE: R.INFEASIBLE,
    cp.INFEASIBLE_INACCURATE: R.INFEASIBLE,
}

# Clarabel's tolerances, far tighter than its 1e-8 defaults: this is the certified reference whose
# u other solvers are compared with, and u converges only like the square root of the gap where
# the Hessian is weak or a bound is weakly active.
CLARABEL_SETTINGS = {"tol_gap_abs": 1e-12, "tol_gap_rel": 1e-12, "tol_feas": 1e-12, "max_iter": 200}


def _refuse_nonconvex(scenario: Scenario) -> None:
    reasons = []
    if scenario.obstacles:
        reasons.append(f"it has {len(scenario.obstacles)} obstacle(s), whose penalties exp(-gamma) are not convex")
    if scenario.mission.type not in ("move_along_axis", "follow_trajectory"):
        reasons.append(f"its mission {scenario.mission.type!r} is not a convex QP (only Missions 1-2 are)")
    if reasons or not scenario.is_convex:
        raise ValueError(f"solve_convex: scenario {scenario.name!r} is not convex: " + "; ".join(reasons or ["Scenario.is_convex is False"]))


def _dynamics(scenario: Scenario, X, U) -> list:
    """(7)-(9) as cvxpy equalities, one per model, in the order x(k+1) - f(x(k), u(k)) = 0."""
    p, T = scenario.p, scenario.dt
    x0 = scenario.initial_state.reshape(1, -1)
    X_prev = cp.vstack([x0, X[:-1]])  # x(0) … x(K-1)
    if scenario.vehicle.model == "single_integrator":
        return [X - (X_prev + T * U) == 0]  # (7)
    if scenario.vehicle.model == "double_integrator":
        return [X[:, :p] - (X_prev[:, :p] + T * X_prev[:, p:]) == 0,  # (7)
                X[:, p:] - (X_prev[:, p:] + T * U) == 0]              # (9)
    raise ValueError(f"solve_convex has no dynamics for vehicle model {scenario.vehicle.model!r}")


def _objective(scenario: Scenario, X, U):
    """J of SPEC §1.2 for Missions 1-2 without obstacles (constants included)."""
    m, p, K, T = scenario.mission, scenario.p, scenario.horizon, scenario.dt
    single = scenario.vehicle.model == "single_integrator"
    terms = []
    if m.type == "move_along_axis":
        a = m.axis_weights(p)
        speed = U if single else X[:, p:2 * p]  # u(k), k = 0…K-1, or v(k), k = 1…K
        desired = np.zeros((K, p))
        desired[:, 0] = m.desired_speed
        terms.append(cp.sum(cp.multiply(np.tile(a, (K, 1)), cp.square(speed - desired))))  # (10)
    else:
        k = np.arange(1, K + 1)
        x_desired = np.zeros((K, p))
        x_desired[:, 0] = m.trajectory_start + m.desired_speed * k * T
        pos = X[:, :p]
        terms.append(m.weights[0] * cp.sum_squares(pos - x_desired))  # (12): a1 ||x - x_d||²
        terms.append(m.weights[1] * cp.sum_squares(pos[:, 1:]))      # (12): a2 d[x]²
    if not single and m.control_weight:
        terms.append(m.control_weight * cp.sum_squares(U))  # a_u ||a(k)||², k = 0…K-1
    if not single and scenario.vehicle.speed_limited:       # SPEC §1.1: convex, c ||max(0, ·)||²
        lower, upper = scenario.vehicle.speed_limits()
        c, V = scenario.vehicle.speed_penalty, X[:, p:2 * p]
        for i in range(p):
            if np.isfinite(upper[i]):
                terms.append(c * cp.sum_squares(cp.pos(V[:, i] - upper[i])))
            if np.isfinite(lower[i]):
                terms.append(c * cp.sum_squares(cp.pos(lower[i] - V[:, i])))
    return cp.sum(terms) if len(terms) > 1 else terms[0]


def solve_convex(scenario: Scenario) -> SolveResult:
    """The global optimum of a convex scenario (no obstacles, Mission 1 or 2) by cvxpy + Clarabel.

    Parameters
    ----------
    scenario : ocp.Scenario
        Must satisfy ``scenario.is_convex``.

    Returns
    -------
    SolveResult
        ``solver="clarabel"``; ``u`` (K, m), ``x`` (K+1, n) with ``x[0] = x(0)``; ``cost`` the
        QP's optimal value (J); ``nit`` Clarabel's iterations; ``setup_time_s`` the cvxpy
        canonicalization; ``projected_gradient_inf`` by the AD gradient of J(u). ``extra``:
        ``cvxpy_status``, ``lam_lower`` and ``lam_upper`` (K, m); the typed ``lam_dyn`` and ``lam_u``.

    Raises
    ------
    ValueError
        The scenario has obstacles or a ``reach_point`` mission.
    """
    _refuse_nonconvex(scenario)
    K, m, n = scenario.horizon, scenario.control_dim, scenario.state_dim
    X = cp.Variable((K, n), name="x")  # rows x(1) … x(K)
    U = cp.Variable((K, m), name="u")  # rows u(0) … u(K-1)
    dynamics = _dynamics(scenario, X, U)
    lower, upper = U >= scenario.u_lower, U <= scenario.u_upper
    problem = cp.Problem(cp.Minimize(_objective(scenario, X, U)), dynamics + [lower, upper])
    t0 = time.perf_counter()
    try:
        problem.solve(solver=cp.CLARABEL, **CLARABEL_SETTINGS)
        failure = None
    except cp.error.SolverError as exc:  # a failed solve is a result, not an exception
        failure = exc
    wall = time.perf_counter() - t0
    stats = problem.solver_stats
    solve_time = float(stats.solve_time) if stats is not None and stats.solve_time is not None else wall
    setup_time = max(wall - solve_time, 0.0)
    status = R.ERROR if failure is not None else CVXPY_STATUS.get(problem.status, R.ERROR)
    if U.value is None:
        return R.failed_result("clarabel", scenario, str(failure) if failure else str(problem.status), status,
                               solve_time_s=solve_time, setup_time_s=setup_time,
                               extra={"cvxpy_status": str(problem.status)})
    u = np.asarray(U.value, dtype=float)
    x = np.vstack([scenario.initial_state, np.asarray(X.value, dtype=float)])
    lam_dyn = np.hstack([np.asarray(c.dual_value, dtype=float).reshape(K, -1) for c in dynamics])
    shooting = SingleShooting(scenario)
    return SolveResult(
        solver="clarabel",
        status=status,
        u=u,
        x=x,
        cost=float(problem.value),
        nit=int(stats.num_iters or 0) if stats is not None else 0,
        solve_time_s=solve_time,
        setup_time_s=setup_time,
        message=str(problem.status),
        projected_gradient_inf=float(np.max(np.abs(shooting.projected_gradient(u)), initial=0.0)),
        lam_dyn=lam_dyn,
        lam_u=np.asarray(upper.dual_value, dtype=float) - np.asarray(lower.dual_value, dtype=float),
        extra={"cvxpy_status": str(problem.status), "lam_lower": np.asarray(lower.dual_value, dtype=float),
               "lam_upper": np.asarray(upper.dual_value, dtype=float)},
    )
