"""What the benchmark checks about each solver's answer: its cost by the independent evaluator,
its projected gradient (19), and whether two solvers reached the same optimum.

Two judgements of a solver against the paper solver:

- `agreement` (issue 6): by the solvers' statuses and the evaluator's costs;
- `verdict` (issue 15, every peer): by the evaluator and the AD projected gradient only, never
  by what a solver says of itself — ``same optimum`` when both answers are stationary
  (`stationary`: ||gamma||_inf of (19) by `verification.checks.projected_gradient` with the
  verification's multiplier-aware activity, at most `Tolerances().pg_inf`) and the costs agree
  within COST_RTOL; ``other minimum`` when both are stationary but the costs differ;
  ``not converged`` otherwise. A u outside the box by at most VERDICT_BOUND_TOL is judged at its
  projection on the box, one further out is not stationary.
"""
from __future__ import annotations

import numpy as np

from ocp import Scenario, evaluate_cost
from paper_solver import gradient
from verification.checks import projected_gradient as ad_projected_gradient
from verification.tolerances import Tolerances

COST_RTOL = 1e-6        # |ΔJ| <= COST_RTOL·max(1, |J|): the same optimum
ACTIVE_BOUND_TOL = 1e-6  # a control this close to a bound counts as at it (IPOPT stays inside)
# Largest bound violation a verdict accepts: FATROP, like IPOPT by default, relaxes its bounds
# and returns controls up to ~2e-8 outside the box (it has no bound_relax_factor option). Such
# a u is judged at its projection on the box (a change of J of ~|g|·2e-8), and the violation
# is reported beside the verdict.
VERDICT_BOUND_TOL = 1e-6

AGREE, DIFFERENT_MINIMA, FAILED, REF_FAILED = "agree", "different_local_minima", "failed", "paper_failed"
SAME_OPTIMUM, OTHER_MINIMUM, NOT_CONVERGED = "same optimum", "other minimum", "not converged"


def projected_gradient_inf(scenario: Scenario, u, active_tol: float = ACTIVE_BOUND_TOL) -> float:
    """||gamma||_inf of (19) at u by the compiled gradient (16), a control within `active_tol` of
    a bound with the gradient pointing out of the box counting as at that bound."""
    u = np.asarray(u, dtype=float)
    _, g, _ = gradient(scenario, u)
    at_upper = (u >= scenario.u_upper - active_tol) & (g < 0)
    at_lower = (u <= scenario.u_lower + active_tol) & (g > 0)
    return float(np.max(np.abs(np.where(at_upper | at_lower, 0.0, g)), initial=0.0))


def cost(scenario: Scenario, u) -> float:
    """J(u) by the independent evaluator of `ocp` (the one every comparison uses)."""
    return float(evaluate_cost(scenario, np.asarray(u, dtype=float)))


def agreement(cost_ref: float, status_ref: str, cost_other: float, status_other: str,
              rtol: float = COST_RTOL) -> str:
    """How the other solver's answer compares with the reference (the paper solver's).

    ``paper_failed`` when the reference did not converge, ``failed`` when the other did not,
    ``agree`` when |ΔJ| <= rtol·max(1, |J_ref|), else ``different_local_minima``.
    """
    if status_ref != "converged" or not np.isfinite(cost_ref):
        return REF_FAILED
    if status_other != "converged" or not np.isfinite(cost_other):
        return FAILED
    if abs(cost_other - cost_ref) <= rtol * max(1.0, abs(cost_ref)):
        return AGREE
    return DIFFERENT_MINIMA


def bound_violation(scenario: Scenario, u) -> float:
    """How far u lies outside the control box (0 inside; inf if u is not finite)."""
    u = np.asarray(u, dtype=float)
    if not np.all(np.isfinite(u)):
        return float("inf")
    return float(max(np.max(u - scenario.u_upper, initial=0.0), np.max(scenario.u_lower - u, initial=0.0), 0.0))


def stationarity(scenario: Scenario, u, tol: Tolerances | None = None) -> tuple[float, bool]:
    """(||gamma||_inf of (19) by CasADi AD, whether it is at most ``tol.pg_inf``) at u, projected
    on the box when it is at most VERDICT_BOUND_TOL outside; a u that is not finite, has the
    wrong shape or lies further out is not stationary."""
    tol = tol or Tolerances()
    u = np.asarray(u, dtype=float)
    if u.shape != scenario.u_lower.shape or bound_violation(scenario, u) > VERDICT_BOUND_TOL:
        return float("nan"), False
    gamma, _ = ad_projected_gradient(scenario, np.clip(u, scenario.u_lower, scenario.u_upper), tol)
    pg = float(np.max(np.abs(gamma), initial=0.0))
    return pg, pg <= tol.pg_inf


def verdict(cost_ref: float, stationary_ref: bool, cost_other: float, stationary_other: bool,
            rtol: float = COST_RTOL) -> str:
    """``same optimum``, ``other minimum`` or ``not converged`` (see the module docstring)."""
    if not (stationary_ref and stationary_other and np.isfinite(cost_ref) and np.isfinite(cost_other)):
        return NOT_CONVERGED
    if abs(cost_other - cost_ref) <= rtol * max(1.0, abs(cost_ref)):
        return SAME_OPTIMUM
    return OTHER_MINIMUM
