"""The checks of SPEC §4 on one solution: consistency, kkt_paper, kkt_ipopt, second_order.

Every quantity is recomputed here from the returned u (and, for IPOPT, x and the multipliers):
costs by the independent evaluator of `ocp`, derivatives by CasADi AD of the OCP written in
`nlp_reference.symbolic`. Nothing a solver reports about its own quality is trusted.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ocp import Scenario, evaluate_cost, simulate
from ocp.results import finite_controls
from nlp_reference.parameters import control_dim, model_params, parameter_layout, parameter_values
from nlp_reference.cache import StructureCache
from nlp_reference.symbolic import cost_expression, single_shooting, step

from .tolerances import Tolerances


@dataclass
class Measurement:
    """One quantity of a check against its named tolerance."""

    quantity: str
    value: float
    tolerance: float
    passed: bool
    detail: str = ""


@dataclass
class CheckOutcome:
    """The measurements of one check for one solver."""

    check: str
    solver: str
    measurements: list[Measurement] = field(default_factory=list)
    role: str = ""   # rows.ROLES: set by the runner, which knows who is audited and who the reference

    @property
    def passed(self) -> bool:
        return bool(self.measurements) and all(m.passed for m in self.measurements)

    def add(self, quantity: str, value: float, tolerance: float, detail: str = ""):
        """Record a quantity. It passes when value <= tolerance (NaN fails); a tolerance of +inf
        marks an informational quantity, which always passes. This is the only pass rule, so
        `rows.row_passes` can recompute every verdict from the saved value and tolerance."""
        value, tolerance = float(value), float(tolerance)
        ok = math.isinf(tolerance) and tolerance > 0 or value <= tolerance
        self.measurements.append(Measurement(quantity, value, tolerance, bool(ok), detail))
        return self


INFORMATIONAL = math.inf  # the tolerance of a quantity that is reported, not judged


def _bound_violation(scenario: Scenario, u: np.ndarray) -> float:
    return float(max(0.0, np.max(u - scenario.u_upper), np.max(scenario.u_lower - u)))


# Headings further apart than this are compared as they are: beyond it, the float remainder by
# 2 pi loses the angle (a heading of 3e16 rad has no angle left), so no wrap can be trusted.
_WRAP_LIMIT = 1e6


def _state_difference(scenario: Scenario, x: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """|x - expected| per entry; on a model's heading (`heading_index`, a state its dynamics and
    cost read only through cos, sin and tan) the distance on the circle, so a heading reported
    wrapped into (-pi, pi] is the same state: a multiple of 2 pi is no error and anything else
    still is. Differences over `_WRAP_LIMIT` rad are not wrapped."""
    diff = np.abs(x - expected)
    h = scenario.model.heading_index
    if h is not None:
        with np.errstate(invalid="ignore"):
            d = x[:, h] - expected[:, h]
            wrapped = np.abs(np.remainder(d + np.pi, 2.0 * np.pi) - np.pi)
            diff[:, h] = np.where(np.abs(d) <= _WRAP_LIMIT, wrapped, np.abs(d))
    return diff


def consistency(scenario: Scenario, solver: str, u, reported_cost, reported_x, tol: Tolerances) -> CheckOutcome:
    """What the solver reported against the recomputation from its u: cost and states."""
    out = CheckOutcome("consistency", solver)
    if not finite_controls(u, scenario):
        return out.add("finite_u", math.nan, 0.0, detail="u is missing or not finite")
    J = evaluate_cost(scenario, u)
    if reported_cost is not None and np.ndim(reported_cost) == 0:
        err = abs(float(reported_cost) - J) / max(1.0, abs(J))
        if math.isfinite(err):
            why = ""
        elif math.isfinite(float(reported_cost)):   # audit 24 F7: then it is the recomputed J that is not
            why = f"J recomputed from u is {J!r} (the reported cost {float(reported_cost)!r} is finite)"
        else:
            why = (f"the reported cost {float(reported_cost)!r} is not a finite number (a plugin's cost that was "
                   f"not a real number arrives as nan); J recomputed from u is {J!r}")
        out.add("cost_error", err if math.isfinite(err) else math.inf, tol.cost_rtol, detail=why)
    if reported_x is not None:
        x = np.asarray(reported_x, dtype=float)
        expected = simulate(scenario, u)
        err = float(np.max(_state_difference(scenario, x, expected))) if x.shape == expected.shape else math.inf
        out.add("state_error", err if math.isfinite(err) else math.inf, tol.state_atol,
                detail="" if x.shape == expected.shape else f"x has shape {x.shape}, expected {expected.shape}")
    if not out.measurements:
        out.add("cost_error", 0.0, tol.cost_rtol, detail="nothing reported to compare")
    return out


def active_set(scenario: Scenario, u: np.ndarray, g: np.ndarray, tol: Tolerances) -> tuple[np.ndarray, np.ndarray]:
    """Multiplier-aware activity (SPEC §4.1): which controls are at a bound.

    A control near its upper (lower) bound is at it when its gradient is negative (positive) —
    the bound holds it against descent, and -g_i is its multiplier — and it is within
    `tol.active` of the bound, or within `tol.active_max` with the decrease left by moving
    there, distance·|g|, at most `tol.active_product` (Tolerances). A control near a bound with the gradient pointing into
    the box is free, however close it is.

    Returns
    -------
    at_upper, at_lower : ndarray of bool, shape (K, m)
    """
    to_upper, to_lower = scenario.u_upper - u, u - scenario.u_lower
    def near(distance):
        return (distance <= tol.active) | ((distance <= tol.active_max) & (distance * np.abs(g) <= tol.active_product))
    at_upper, at_lower = near(to_upper) & (g < 0), near(to_lower) & (g > 0)
    return at_upper, at_lower


def projected_gradient(scenario: Scenario, u: np.ndarray, tol: Tolerances) -> tuple[np.ndarray, np.ndarray]:
    """The projected gradient (19) of J at any u, with multiplier-aware activity; (gamma, g)."""
    g = single_shooting(scenario).gradient(u)
    at_upper, at_lower = active_set(scenario, u, g, tol)
    return np.where(at_upper | at_lower, 0.0, g), g


def kkt_paper(scenario: Scenario, solver: str, u, status: str, tol: Tolerances) -> CheckOutcome:
    """First-order conditions (21) of a single-shooting solution: feasible and ||gamma||_inf small,
    gamma (19) recomputed by CasADi AD with multiplier-aware activity; plus whether the solver
    claimed convergence."""
    out = CheckOutcome("kkt_paper", solver)
    out.add("converged_status", 0.0 if status == "converged" else 1.0, 0.0, detail=status)
    if not finite_controls(u, scenario):
        return out.add("pg_inf", math.nan, tol.pg_inf, detail="u is missing or not finite")
    u = np.asarray(u, dtype=float)
    out.add("bound_violation", _bound_violation(scenario, u), tol.bound)
    gamma, _ = projected_gradient(scenario, u, tol)
    out.add("pg_inf", float(np.max(np.abs(gamma))), tol.pg_inf)
    return out


# At most this many weakly active controls: every face of the cone is tried (2^count eigenproblems).
_EXACT_FACES = 6
_REFINE_STEPS = 300
_COORDINATE_STARTS = 32   # beyond, the weakly active controls of the most negative H_ii (cost: audit 24 review)


def _in_cone(d: np.ndarray, sign: np.ndarray) -> np.ndarray:
    """d with the components that would leave the box (against `sign`) set to zero."""
    return np.where(sign * d < 0, 0.0, d)


def _refined(Hk: np.ndarray, sign: np.ndarray, d: np.ndarray, step: float) -> np.ndarray:
    """Projected gradient descent of the Rayleigh quotient d'Hd/d'd on the cone, from d: each step
    d - step H d, its components that would leave the box set to zero, normalised. It moves to a
    local minimum of the curvature on the cone; every iterate is a direction of the cone."""
    for _ in range(_REFINE_STEPS):
        nxt = _in_cone(d - step * (Hk @ d), sign)
        norm = np.linalg.norm(nxt)
        if norm == 0:
            break
        nxt /= norm
        if np.linalg.norm(nxt - d) <= 1e-12:
            return nxt
        d = nxt
    return d


def _faces(Hk: np.ndarray, sign: np.ndarray):
    """The smallest eigenvector of H on every face of the cone (the free controls with each subset
    of the weakly active ones), where it or its negative lies in the cone. The minimum of the
    curvature over the cone is the smallest eigenvalue of the face its minimiser lies in (a local
    minimum of d'Hd on that face's sphere is its smallest eigenvector), so the minimum over these
    is exact."""
    weak = np.flatnonzero(sign)
    free = sign == 0
    for mask in range(1 << len(weak)):
        on = free.copy()
        on[weak[[bool(mask >> b & 1) for b in range(len(weak))]]] = True
        if not on.any():
            continue
        _, v = np.linalg.eigh(Hk[np.ix_(on, on)])
        d = np.zeros(len(sign))
        d[on] = v[:, 0]
        for candidate in (d, -d):
            if np.all(sign * candidate >= 0):
                yield candidate


def _cone_curvature(H: np.ndarray, keep: np.ndarray, weak_sign: np.ndarray, tol: Tolerances) -> tuple[float, str]:
    """Smallest curvature d'Hd/d'd found on the critical cone of the bound constraints.

    The cone: d_i = 0 on strongly active controls, d_i of the sign that enters the box on weakly
    active ones (`weak_sign` +1 at a lower, -1 at an upper bound, 0 for free controls), free
    otherwise. On the subspace of the free and weakly active controls the smallest eigenvalue is
    exact when at most one control is weakly active (v or -v lies in the cone). With more, the
    minimum over the cone is a copositivity problem: with at most `_EXACT_FACES` weakly active
    controls every face is tried (exact, `_faces`); beyond, the candidates are the free controls'
    smallest eigenvector, each weakly active control moved alone into the box, and the negative
    eigenvectors with their components that would leave the box set to zero, each refined by
    projected gradient descent on the cone (`_refined`; audit 24: the clipped eigenvectors alone
    missed a control whose own curvature was -0.625). A failure always names a direction of the
    cone.
    """
    Hk = H[np.ix_(keep, keep)]
    sign = weak_sign[keep]
    smallest = float(np.linalg.eigvalsh(Hk)[0])   # the eigenvectors only when they are needed
    weak = np.count_nonzero(sign)
    if smallest >= 0 or weak <= 1:
        return smallest, "eigenvalue on the free and weakly active controls"
    curvature = lambda d: float(d @ Hk @ d / (d @ d)) if d @ d > 0 else math.inf   # noqa: E731
    if weak <= _EXACT_FACES:
        worst = min((curvature(d) for d in _faces(Hk, sign)), default=math.inf)
        return worst, f"smallest curvature over the faces of the critical cone ({weak} weakly active controls)"
    eig, vec = np.linalg.eigh(Hk)
    starts = [_in_cone(s * vec[:, j], sign) for j in np.flatnonzero(eig < 0)[:8] for s in (1.0, -1.0)]
    weak_at = np.flatnonzero(sign)
    weak_at = weak_at[np.argsort(np.diag(Hk)[weak_at], kind="stable")[:_COORDINATE_STARTS]]   # most negative first
    starts += [np.where(np.arange(len(sign)) == i, sign[i], 0.0) for i in weak_at]
    free = sign == 0
    if free.any():
        _, v = np.linalg.eigh(Hk[np.ix_(free, free)])
        d = np.zeros(len(sign))
        d[free] = v[:, 0]
        starts.append(d)
    step = 1.0 / max(float(np.max(np.abs(eig))), 1e-300)
    failing = -tol.hessian * max(1.0, float(np.max(np.abs(eig))))   # below it, second_order fails
    worst = math.inf
    for d in starts:
        if d @ d > 0:
            worst = min(worst, curvature(d), curvature(_refined(Hk, sign, d / np.linalg.norm(d), step)))
        if worst < failing:   # a direction of negative curvature is found: the verdict cannot change
            break
    return worst, f"curvature along a direction of the critical cone ({weak} weakly active controls)"


def second_order(scenario: Scenario, solver: str, u, tol: Tolerances) -> CheckOutcome:
    """Second order on the critical cone (SPEC §4.1): J(u) has no direction of negative curvature
    that stays feasible and keeps the first-order change zero — a minimum, not a saddle:
    curvature >= -tol * max(1, ||H_cone||_2), H_cone the Hessian's block of the controls in the
    cone. Strongly active controls (at a bound, multiplier above `tol.weak_multiplier`) are
    fixed; weakly active ones stay in (only moving into the box)."""
    out = CheckOutcome("second_order", solver)
    if not finite_controls(u, scenario):
        return out.add("neg_min_eig_rel", math.nan, tol.hessian, detail="u is missing or not finite")
    u = np.asarray(u, dtype=float)
    shooting = single_shooting(scenario)
    H = shooting.hessian(u)
    if not np.all(np.isfinite(H)):   # e.g. exp overflow of a penalty: no curvature to judge
        return out.add("neg_min_eig_rel", math.nan, tol.hessian, detail="the Hessian is not finite at u")
    H = 0.5 * (H + H.T)
    g = shooting.gradient(u)
    at_upper, at_lower = active_set(scenario, u, g, tol)
    weak = np.abs(g) <= tol.weak_multiplier
    # a control whose box has no width (u_min = u_max) cannot move either way: never in the cone
    # (audit 13: kept as weakly active, its curvature failed the correct answer of paper and IPOPT)
    pinned = np.broadcast_to(scenario.u_upper - scenario.u_lower <= 0.0, u.shape)
    keep = ((~(at_upper | at_lower) | weak) & ~pinned).reshape(-1)
    near_upper = (at_upper | (scenario.u_upper - u <= tol.active))
    near_lower = (at_lower | (u - scenario.u_lower <= tol.active))
    weak_sign = np.where(near_lower & weak, 1.0, np.where(near_upper & weak, -1.0, 0.0)).reshape(-1)
    if not keep.any():
        return out.add("neg_min_eig_rel", 0.0, tol.hessian, detail="every control strongly active")
    # the scale of the cone's own block: a steep curvature along controls that cannot move (a wall
    # acting on a pinned or strongly active control) must not make a saddle's look small (audit 14)
    scale = max(1.0, float(np.max(np.abs(np.linalg.eigvalsh(H[np.ix_(keep, keep)])))))
    curvature, how = _cone_curvature(H, keep, weak_sign, tol)
    n_weak = int(np.count_nonzero(weak_sign))
    # value is -curvature / scale, so that "value <= tolerance" is the pass rule
    return out.add("neg_min_eig_rel", -curvature / scale, tol.hessian,
                   detail=f"{int(keep.sum())} controls in the cone ({n_weak} weakly active); {how}")


class _MultipleShootingPartials:
    """dJ/dx(k), dJ/du(k) and the dynamics Jacobians of one structure, by CasADi AD."""

    _cache = StructureCache()  # LRU of STRUCTURE_CACHE_SIZE structures (nlp_reference.cache)

    def __init__(self, structure: tuple, n: int):
        model, _mission, K, p, _shapes = structure
        layout = parameter_layout(structure)
        X = ca.SX.sym("x", n, K)        # x(1) … x(K)
        U = ca.SX.sym("u", control_dim(model, p), K)   # u(0) … u(K-1)
        P = ca.SX.sym("par", layout.size)
        par = layout.unpack(P)
        states = [par["x0"]] + [X[:, k] for k in range(K)]
        controls = [U[:, k] for k in range(K)]
        J = cost_expression(structure, states, controls, par)
        residual = ca.horzcat(*[states[k + 1] - step(model, states[k], controls[k], par["dt"], p, model_params(par))
                                 for k in range(K)])
        self.layout = layout
        self.partials = ca.Function("partials", [X, U, P], [ca.gradient(J, X), ca.gradient(J, U)])
        # dJ/dx(0): x(0) is a parameter here, a variable fixed by a constraint in the stage-wise NLP
        self.start_partial = ca.Function("start_partial", [X, U, P], [ca.gradient(J, P)[layout.slices()["x0"]]])
        self.residual = ca.Function("residual", [X, U, P], [residual])
        # (g_k)^T lam_k summed: its gradient gives J_g^T lam_g in one reverse sweep
        L = ca.SX.sym("lam", n, K)
        lagrange_term = ca.sum1(ca.sum2(residual * L))
        self.jg_t_lam = ca.Function("jg_t_lam", [X, U, P, L],
                                    [ca.gradient(lagrange_term, X), ca.gradient(lagrange_term, U)])

    @classmethod
    def get(cls, scenario: Scenario) -> "_MultipleShootingPartials":
        key = scenario.structure
        if key not in cls._cache:
            cls._cache[key] = cls(key, scenario.state_dim)
        return cls._cache[key]


def kkt_ipopt(scenario: Scenario, solver: str, u, x, lam_g, lam_x, status: str, tol: Tolerances) -> CheckOutcome:
    """KKT conditions of the multiple-shooting NLP from x, u, lam_g, lam_x, recomputed unscaled
    (CasADi convention L = J + lam_g^T g + lam_x^T w, g_k = x(k+1) - f(x(k), u(k))):
    stationarity, primal feasibility (dynamics, bounds), complementarity and multiplier signs."""
    out = CheckOutcome("kkt_ipopt", solver)
    out.add("converged_status", 0.0 if status == "converged" else 1.0, 0.0, detail=status)
    K, n, m = scenario.horizon, scenario.state_dim, scenario.control_dim
    arrays = [np.asarray(a, dtype=float) if a is not None else None for a in (u, x, lam_g, lam_x)]
    shapes = [(K, m), (K + 1, n), (K, n), (K, m)]
    if any(a is None or a.shape != s or not np.all(np.isfinite(a)) for a, s in zip(arrays, shapes)):
        return out.add("stationarity", math.nan, tol.stationarity, detail="u, x or multipliers missing, mis-shaped or not finite")
    u, x, lam_g, lam_x = arrays
    fns = _MultipleShootingPartials.get(scenario)
    P = parameter_values(scenario)
    X, U, Lg = x[1:].T, u.T, lam_g.T
    dJdx, dJdu = (np.asarray(a) for a in fns.partials(X, U, P))
    jx, ju = (np.asarray(a) for a in fns.jg_t_lam(X, U, P, Lg))
    grad_x = dJdx + jx
    grad_u = dJdu + ju + lam_x.T
    out.add("stationarity", float(max(np.max(np.abs(grad_x)), np.max(np.abs(grad_u)))), tol.stationarity)
    residual = np.asarray(fns.residual(X, U, P))
    x0_error = float(np.max(np.abs(x[0] - scenario.initial_state)))
    out.add("dynamics_residual", max(float(np.max(np.abs(residual))), x0_error), tol.feasibility)
    out.add("bound_violation", _bound_violation(scenario, u), tol.bound)
    to_upper = scenario.u_upper - u
    to_lower = u - scenario.u_lower
    slack = np.where(lam_x > 0, to_upper, to_lower)
    out.add("complementarity", float(np.max(np.abs(lam_x) * np.maximum(slack, 0.0))), tol.complementarity)
    # A positive multiplier belongs to the upper bound, a negative one to the lower bound; an
    # interior-point solution sits a little inside an active bound, so "wrong" means the
    # multiplier's sign points at the farther bound (multipliers of inactive bounds are caught
    # by complementarity above).
    wrong = ((lam_x > 0) & (to_upper > to_lower)) | ((lam_x < 0) & (to_lower > to_upper))
    out.add("multiplier_sign", float(np.max(np.where(wrong, np.abs(lam_x), 0.0))), tol.multiplier_sign)
    return out
