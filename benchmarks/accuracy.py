"""What the benchmark checks about each solver's answer: its cost by the independent evaluator,
its projected gradient (19), and whether two solvers reached the same optimum."""
from __future__ import annotations

import numpy as np

from ocp import Scenario, evaluate_cost
from paper_solver import gradient

COST_RTOL = 1e-6        # |ΔJ| <= COST_RTOL·max(1, |J|): the same optimum
ACTIVE_BOUND_TOL = 1e-6  # a control this close to a bound counts as at it (IPOPT stays inside)

AGREE, DIFFERENT_MINIMA, FAILED, REF_FAILED = "agree", "different_local_minima", "failed", "paper_failed"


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
