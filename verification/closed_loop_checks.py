"""Closed-loop checks (issue 5): the audited solver and IPOPT each as the rolling horizon
controller of Sec. IV on the same world, then

- ``closed_loop_safety`` (per controller): no collision (true gamma > 0 at every sample time), no
  fallback (every plan was usable); clearance as gamma and as distance, and gamma between samples;
- ``closed_loop_timing`` (per controller): the slowest re-planning within realtime_factor * kappa T;
- ``closed_loop_agreement``: ``agree`` when both closed-loop paths and costs match; otherwise the
  runs split at the first re-planning whose applied controls differ, where both controllers faced
  the same OCP. Both plans are judged there (projected gradient by CasADi AD, cost by the
  evaluator): both stationary is ``distinct_local_minima`` (passes, the gap reported);
  otherwise ``paper_failed`` / ``ipopt_failed`` / ``both_failed`` (fails).
"""
from __future__ import annotations

import math

import numpy as np

from ocp import evaluate_cost

from .checks import CheckOutcome
from .tolerances import Tolerances

CLOSED_LOOP_CHECKS = ["closed_loop_safety", "closed_loop_timing", "closed_loop_agreement"]


def safety(run, m: dict) -> CheckOutcome:
    out = CheckOutcome("closed_loop_safety", run.solver)
    hits = m["collision_steps"]
    out.add("min_gamma", m["min_gamma"], 0.0, passed=m["min_gamma"] > 0,
            detail=f"collisions at k = {hits}" if hits else "no collision")
    out.add("collisions", len(hits), 0.0)
    distances = [c["min_distance"] for c in m["clearance"] if not math.isnan(c["min_distance"])]
    out.add("min_distance", min(distances, default=math.nan), 0.0, passed=True, detail="informational")
    between = m["collision_between_samples"]
    out.add("min_gamma_between_samples",
            min((c["min_gamma_between_samples"] for c in m["clearance"]
                 if not math.isnan(c["min_gamma_between_samples"])), default=math.nan), 0.0, passed=True,
            detail="informational: the path between samples crosses an obstacle" if between else "informational")
    out.add("fallbacks", m["fallbacks"], 0.0,
            detail=next((p.message for p in run.plans if p.fallback), ""))
    return out


def timing(run, m: dict, tol: Tolerances) -> CheckOutcome:
    out = CheckOutcome("closed_loop_timing", run.solver)
    period = run.replan_every * run.scenario.dt
    out.add("step_median_s", m["solve_time_median_s"], math.inf, passed=True, detail="informational")
    out.add("step_p95_s", m["solve_time_p95_s"], math.inf, passed=True, detail="informational")
    out.add("step_max_s", m["solve_time_max_s"], tol.realtime_factor * period,
            detail=f"real-time factor {m['real_time_factor']:.3g} of kappa T = {period:g} s")
    return out


def _first_split(a, b, atol: float) -> int | None:
    """Index of the first re-planning whose applied controls differ by more than atol."""
    for i, (pa, pb) in enumerate(zip(a.plans, b.plans)):
        k, kappa = pa.k, a.replan_every
        if np.max(np.abs(a.u[k:k + kappa] - b.u[k:k + kappa])) > atol:
            return i
    return None


def agreement(audited, ref, m_audited: dict, m_ref: dict, tol: Tolerances) -> CheckOutcome:
    from nlp_reference import single_shooting
    out = CheckOutcome("closed_loop_agreement", audited.solver)
    ja, jr = m_audited["closed_loop_cost"], m_ref["closed_loop_cost"]
    gap = ja - jr
    dx = float(np.max(np.abs(audited.x - ref.x)))
    if dx <= tol.agree_state_atol and abs(gap) <= tol.closed_loop_cost_rtol * max(1.0, abs(jr)):
        out.add("class", gap, tol.closed_loop_cost_rtol * max(1.0, abs(jr)), passed=True, detail="agree")
        out.add("state_gap", dx, tol.agree_state_atol)
        return out
    i = _first_split(audited, ref, tol.agree_state_atol)
    if i is None:   # paths apart although every applied control matched: cannot happen honestly
        out.add("class", gap, -math.inf, passed=False, detail="both_failed: paths differ with equal controls")
        return out
    pa, pb = audited.plans[i], ref.plans[i]
    ocp = pa.scenario   # the OCP both faced (their states agree up to here)
    shooting = single_shooting(ocp)
    judged = {}
    for name, plan in (("paper", pa), ("ipopt", pb)):
        pg = float(np.max(np.abs(shooting.projected_gradient(plan.u))))
        judged[name] = (not plan.fallback and pg <= tol.pg_inf, pg, evaluate_cost(ocp, plan.u))
    ok_a, ok_r = judged["paper"][0], judged["ipopt"][0]
    cls = ("distinct_local_minima" if ok_a and ok_r else "paper_failed" if ok_r else
           "ipopt_failed" if ok_a else "both_failed")
    plan_gap = judged["paper"][2] - judged["ipopt"][2]
    # tolerance -inf: a failing class fails by the row rule too (rows.row_passes), whatever the gap
    out.add("class", gap, math.inf if cls == "distinct_local_minima" else -math.inf, passed=cls == "distinct_local_minima",
            detail=f"{cls}: split at k = {pa.k}; plan J gap there {plan_gap:+.4g} (||gamma||_inf "
                   f"{judged['paper'][1]:.1e} / {judged['ipopt'][1]:.1e}); closed-loop J gap {gap:+.4g}")
    out.add("split_step", pa.k, math.inf, passed=True, detail="informational")
    return out


def closed_loop_outcomes(task, audited_controller, ipopt_controller) -> tuple[list, dict]:
    """Run both controllers on the task's scenario; (list of (outcome, summary), trajectory)."""
    from closed_loop import metrics, run_closed_loop
    s, tol = task.scenario, task.config.tolerances
    runs = {name: run_closed_loop(s, control, solver_name=name)
            for name, control in ((task.audited, audited_controller), ("ipopt", ipopt_controller))}
    mets = {name: metrics(run) for name, run in runs.items()}
    outcomes = []
    for name, run in runs.items():
        summary = _summary(run, mets[name])
        outcomes += [(safety(run, mets[name]), summary), (timing(run, mets[name], tol), summary)]
    outcomes.append((agreement(runs[task.audited], runs["ipopt"], mets[task.audited], mets["ipopt"], tol),
                     _summary(runs[task.audited], mets[task.audited])))
    trajectory = {"closed_loop": True, "scenario": s.name,
                  "runs": {name: {"x": run.x.tolist(), "u": run.u.tolist()} for name, run in runs.items()}}
    return outcomes, trajectory


def _summary(run, m: dict) -> dict:
    """The row columns of a closed-loop run: worst status, closed-loop J, iterations, median step."""
    statuses = [p.status for p in run.plans]
    worst = next((st for st in statuses if st != "converged"), "converged")
    return dict(status=worst, cost=m["closed_loop_cost"], nit=sum(p.nit for p in run.plans),
                solve_time_s=m["solve_time_median_s"], setup_time_s=math.nan)
