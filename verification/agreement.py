"""The agreement and global_convex checks of SPEC §4: are the two solvers' optima the same?

Both costs are judged by the independent evaluator of `ocp`. Classes:
- ``agree``: |dJ| <= agree_cost_rtol * max(1, |J|) and the state trajectories within agree_state_atol;
- ``distinct_local_minima``: both solutions pass KKT and second order, and cross warm starts
  confirm each: the reference started at the audited u stays there, and the audited solver
  started at the reference's u stays there (skipped for a solver that takes no warm start, such
  as a plugin: `solvers.capabilities`);
- ``audited_failed`` / ``reference_failed``: that solution fails its status, KKT or second-order check,
  or the other solver, started there, leaves it for a lower cost (it was no minimum);
- ``both_failed``.
The check passes for ``agree`` and ``distinct_local_minima``: two valid local minima are a finding
to report (which is lower, by how much), not a defect of either solver.
"""
from __future__ import annotations

import math

import numpy as np

from ocp import Scenario, SolveResult, evaluate_cost, simulate
from ocp.results import finite_controls

from .checks import INFORMATIONAL, CheckOutcome, projected_gradient
from .tolerances import Tolerances

PASSING_CLASSES = ("agree", "distinct_local_minima")


def _judged(scenario: Scenario, result: SolveResult) -> tuple[float, np.ndarray | None]:
    if not finite_controls(result.u, scenario):
        return math.nan, None
    u = np.asarray(result.u, dtype=float)
    return evaluate_cost(scenario, u), simulate(scenario, u)


def _stays(scenario: Scenario, start_cost: float, result: SolveResult, tol: Tolerances) -> tuple[bool, float, str]:
    """Whether a solve warm-started at a solution of cost `start_cost` stayed there; its relative
    cost change (negative: it found a lower cost); and why not. A cross solve that did not
    converge proves nothing, so it did not stay (change NaN)."""
    if result.status != "converged":
        return False, math.nan, f"the cross solve ended {result.status}: {result.message}".rstrip(": ")
    cost, _ = _judged(scenario, result)
    change = (cost - start_cost) / max(1.0, abs(start_cost))
    return bool(abs(change) <= tol.stay_cost_rtol), float(change), ""


def primal_dual_start(scenario: Scenario, u: np.ndarray) -> SolveResult:
    """An IPOPT warm start (primal and multipliers) at a single-shooting solution u.

    The multipliers are the ones a KKT point at u would have: lam_g[k] = -lambda(k+1), the
    costates (17)-(18), and lam_x = -g(k) on the controls, so that IPOPT starts with a small
    barrier parameter at u and, if u is a local minimum, stays there. The layout is the
    stage-wise NLP's (`nlp_reference.formulation`), whose first constraint x(0) - x0 = 0 has the
    multiplier -lambda(0).
    """
    from nlp_reference.formulation import stagewise
    from .costates import costates, gradient, stage_derivatives
    d = stage_derivatives(scenario, u)
    # stationarity in x(k+1): dJ/dx + lam_g[k] - f_x(k+1)^T lam_g[k+1] = 0, so lam_g[k] = -lambda(k+1) (17)-(18)
    lam = costates(d.dJdx, d.fx)
    # stationarity in x(0): dJ/dx(0) + lam_g0 - f_x(0)^T lam_g[0] = 0, so lam_g0 = -lambda(0), (17) at k = 0
    lam_start = d.dJdx0 + d.fx[0].T @ lam[0]
    # stationarity in u(k): dJ/du - f_u(k)^T lam_g[k] + lam_x = 0, so lam_x = -g(k) (16)
    lam_u = -gradient(d.dJdu, d.fu, lam)
    nlp = stagewise(scenario.structure)
    lam_x = np.zeros(nlp.size)
    lam_x[nlp.u_index] = lam_u
    lam_g = -np.concatenate([lam_start, lam.reshape(-1)])
    return SolveResult(solver="ipopt", status="converged", u=np.asarray(u), x=d.x, cost=evaluate_cost(scenario, u),
                       extra={"w": nlp.pack(np.asarray(u, dtype=float), d.x), "lam_x_full": lam_x, "lam_g_full": lam_g})


def agreement(scenario: Scenario, audited: SolveResult, ref: SolveResult, audited_ok: bool, ref_ok: bool,
              tol: Tolerances, *, reference: str, audited_restart: str | None, solve) -> CheckOutcome:
    """Classify the audited solution against the reference's (module docstring).

    Parameters
    ----------
    audited_ok, ref_ok : bool
        Each solution passed its status, KKT and second-order checks.
    reference : str
        The reference solver's name: started at the audited u (a primal-dual start).
    audited_restart : str or None
        The audited solver's name when it takes a warm start (then it is started at the
        reference's u), else None.
    solve : callable
        ``solve(name, scenario, warm_start=...) -> SolveResult`` that never raises.
    """
    out = CheckOutcome("agreement", "both")
    J_a, x_a = _judged(scenario, audited)
    J_r, x_r = _judged(scenario, ref)
    audited_ok = audited_ok and audited.status == "converged" and x_a is not None
    ref_ok = ref_ok and ref.status == "converged" and x_r is not None
    gap = J_a - J_r
    state_gap = float(np.max(np.abs(x_a - x_r))) if x_a is not None and x_r is not None else math.nan
    cost_tol = tol.agree_cost_rtol * max(1.0, abs(J_r) if math.isfinite(J_r) else 1.0)
    if not audited_ok and not ref_ok:
        cls = "both_failed"
    elif not audited_ok:
        cls = "audited_failed"
    elif not ref_ok:
        cls = "reference_failed"
    elif abs(gap) <= cost_tol and state_gap <= tol.agree_state_atol:
        cls = "agree"
    else:
        cls = "distinct_local_minima"
        ref_stays, change_r, why = _stays(scenario, J_a, solve(reference, scenario,
                                                               warm_start=primal_dual_start(scenario, audited.u)), tol)
        out.add("cross_reference_from_audited", change_r if ref_stays else abs(change_r), tol.stay_cost_rtol,
                detail=why or f"relative cost change {change_r:+.3e} of the reference ({reference}) started at the audited u")
        if not ref_stays:   # the reference left for a lower cost: the audited u was no minimum; a cross
            # solve that did not converge (change NaN) leaves the audited minimum unconfirmed (audit 24 F3)
            cls = "reference_failed" if change_r > 0 else "audited_failed"
        if audited_restart is not None:
            audited_stays, change_a, why = _stays(scenario, J_r, solve(audited_restart, scenario, warm_start=ref.u), tol)
            out.add("cross_audited_from_reference", change_a if audited_stays else abs(change_a), tol.stay_cost_rtol,
                    detail=why or f"relative cost change {change_a:+.3e} of the audited solver ({audited_restart}) "
                                  "started at the reference's u")
            if not audited_stays and cls == "distinct_local_minima":
                cls = "reference_failed" if change_a < 0 else "audited_failed"
    passed = cls in PASSING_CLASSES
    lower = "" if not math.isfinite(gap) or gap == 0 else ("audited lower" if gap < 0 else "reference lower")
    out.add("class", 0.0 if passed else 1.0, 0.0, detail=cls)
    out.add("cost_gap", gap, INFORMATIONAL, detail=f"J_audited - J_reference; {lower}".rstrip("; "))
    out.add("state_gap", state_gap, INFORMATIONAL, detail="max |x_audited - x_reference|")
    return out


def global_convex(scenario: Scenario, result: SolveResult, convex: SolveResult, tol: Tolerances) -> CheckOutcome:
    """On a convex scenario, `result` matches Clarabel's certified optimum.

    The cost must agree to convex_cost_rtol. The controls must agree to
    convex_u_atol + ||gamma(u)||_2 / mu: on a QP whose reduced Hessian has smallest eigenvalue
    mu > 0, a point with projected gradient gamma (19) lies within ||gamma|| / mu of the optimum,
    so a solver stopped by a gradient test is held to exactly what its test implies.
    """
    from nlp_reference.symbolic import single_shooting
    out = CheckOutcome("global_convex", result.solver)
    J, _ = _judged(scenario, result)
    J_star, _ = _judged(scenario, convex)
    if convex.status != "converged" or not math.isfinite(J_star):
        return out.add("clarabel_status", math.nan, 0.0, detail=f"Clarabel: {convex.status} {convex.message}")
    out.add("cost_error", abs(J - J_star) / max(1.0, abs(J_star)) if math.isfinite(J) else math.inf,
            tol.convex_cost_rtol)
    if not math.isfinite(J):
        return out.add("u_error", math.inf, tol.convex_u_atol)
    u, u_star = np.asarray(result.u, dtype=float), np.asarray(convex.u, dtype=float)
    shooting = single_shooting(scenario)
    free = ((u_star > scenario.u_lower + tol.active) & (u_star < scenario.u_upper - tol.active)).reshape(-1)
    H = shooting.hessian(u_star)
    mu = float(np.linalg.eigvalsh(H[np.ix_(free, free)])[0]) if free.any() else math.inf
    gamma = float(np.linalg.norm(projected_gradient(scenario, u, tol)[0]))
    allowed = tol.convex_u_atol + (gamma / mu if mu > 0 else math.inf)
    return out.add("u_error", float(np.max(np.abs(u - u_star))), allowed,
                   detail=f"allowed = {tol.convex_u_atol:.0e} + ||gamma|| {gamma:.2e} / mu {mu:.2e}")


def reference_agreement(scenario: Scenario, ref: SolveResult, second: SolveResult, tol: Tolerances) -> CheckOutcome:
    """The reference checked by a second NLP solver from the same start (IPOPT and FATROP on the
    same multiple-shooting NLP): ``agree``; ``distinct_local_minima`` (both converged, to
    different points: two interior-point paths may part); ``second_failed`` (the second did not
    converge: nothing said about the reference); ``reference_failed`` (the reference did not
    converge where the second did), the one class that fails: the reference itself is in doubt."""
    out = CheckOutcome("reference_agreement", f"{ref.solver}+{second.solver}")
    J_r, x_r = _judged(scenario, ref)
    J_s, x_s = _judged(scenario, second)
    ok_r, ok_s = ref.status == "converged" and x_r is not None, second.status == "converged" and x_s is not None
    gap = J_s - J_r
    state_gap = float(np.max(np.abs(x_r - x_s))) if ok_r and ok_s else math.nan
    if not ok_s:
        cls = "second_failed"
    elif not ok_r:
        cls = "reference_failed"
    elif abs(gap) <= tol.agree_cost_rtol * max(1.0, abs(J_r)) and state_gap <= tol.agree_state_atol:
        cls = "agree"
    else:
        cls = "distinct_local_minima"
    out.add("class", 1.0 if cls == "reference_failed" else 0.0, 0.0,
            detail=f"{cls} ({ref.solver} {ref.status}, {second.solver} {second.status})")
    out.add("cost_gap", gap, INFORMATIONAL, detail=f"J_{second.solver} - J_{ref.solver}")
    out.add("state_gap", state_gap, INFORMATIONAL, detail=f"max |x_{second.solver} - x_{ref.solver}|")
    return out
