"""Closed-loop checks (issue 5): the audited solver and IPOPT each as the rolling horizon
controller of Sec. IV on the same world, then

- ``closed_loop_safety`` (per controller): no collision (true gamma > 0 at every sample time, and
  no straight-line motion between two samples passing through an obstacle: a step that jumps
  over a thin obstacle collides too, audit 15), no fallback (every plan was usable); clearance
  as gamma and as distance, and gamma between samples;
- ``closed_loop_timing`` (per controller): the slowest re-planning within realtime_factor * kappa T,
  and for a plugin, its untimed set-up run before the loop not failed (error or time limit);
- ``closed_loop_agreement``: ``agree`` when both closed-loop paths and costs match, or when
  every applied control and state matches within ``agree_state_atol`` (the cost gap left is the
  solvers' stopping tolerances, judged by ``closed_loop_gap``); otherwise the runs split at the
  first re-planning whose applied controls differ, where both controllers faced the same OCP
  up to agree_state_atol. Both plans are judged there, each on its own OCP, as open-loop
  answers are: projected gradient (19) with multiplier-aware activity, second order on the critical cone, and cross starts (the reference
  started at the audited plan must stay; the audited solver, when it takes a warm start, started
  at the reference's plan must stay). All confirmed is ``distinct_local_minima``; otherwise ``audited_failed`` /
  ``both_failed`` (fails) or ``reference_failed`` (fails, but inconclusive as in the open loop: the
  reference's failure never fails the audited solver's gate, `policy.inconclusive`);
- ``closed_loop_plans`` (audited controller): every plan converged (no time budget below the hard
  limit: a plan reported ``max_iter`` or ``time_limit`` fails), and every plan it labelled
  ``converged`` is a stationary point of its own OCP (`checks.kkt_paper`: within the box,
  projected gradient (19) by AD with multiplier-aware activity). Agreement judges the plans only
  up to the first split; a controller that stopped optimising after it and replayed its shifted
  plan as "converged" passed every other closed-loop check on cl-fig1 (audit 10: 29 of its 30
  plans were not stationary), and labelled "max_iter" instead it passed too (audit 11);
- ``closed_loop_gap`` (audited controller): the relative gap of the closed-loop costs,
  ``(J_audited - J_reference) / max(1, |J_reference|)``, judged by the gap policy
  (`tolerances.GapPolicy.closed_loop_tolerance` and `share`), so two valid but systematically
  worse plans do not pass as "distinct minima".
"""
from __future__ import annotations

import math

import numpy as np

from ocp import evaluate_cost

from . import checks
from .agreement import _stays, primal_dual_start
from .checks import INFORMATIONAL, CheckOutcome
from .tolerances import Tolerances

def safety(run, m: dict) -> CheckOutcome:
    out = CheckOutcome("closed_loop_safety", run.solver)
    hits = m["collision_steps"]
    out.add("min_gamma", m["min_gamma"], INFORMATIONAL,
            detail=f"informational: collisions at k = {hits}" if hits else "informational: no collision")
    out.add("collisions", len(hits), 0.0, detail="samples with true gamma <= 0")
    distances = [c["min_distance"] for c in m["clearance"] if not math.isnan(c["min_distance"])]
    out.add("min_distance", min(distances, default=math.nan), INFORMATIONAL, detail="informational")
    between = m["collision_between_samples"]
    out.add("min_gamma_between_samples",
            min((c["min_gamma_between_samples"] for c in m["clearance"]
                 if not math.isnan(c["min_gamma_between_samples"])), default=math.nan), INFORMATIONAL,
            detail="informational: the path between samples crosses an obstacle" if between else "informational")
    crossed = m["crossings"]
    shown = ", ".join(f"k = {c['from_k']}..{c['to_k']} through obstacle {c['obstacle']} (gamma {c['min_gamma']:.3g})"
                      for c in crossed[:5]) + (" …" if len(crossed) > 5 else "")
    out.add("crossings_between_samples", len(crossed), 0.0,
            detail=(f"straight-line motion between two samples outside an obstacle passes through it: {shown}"
                    if crossed else "no straight-line path between samples passes through an obstacle"))
    out.add("fallbacks", m["fallbacks"], 0.0,
            detail=next((p.message for p in run.plans if p.fallback), ""))
    return out


def plans(run, tol: Tolerances) -> CheckOutcome:
    """Every applied plan converged (`not_converged`, tolerance 0: fallbacks are safety's) and
    every one labelled converged passes `checks.kkt_paper` for the OCP it was made for
    (`false_convergence`, tolerance 0, with where); the worst ||gamma||_inf informational."""
    out = CheckOutcome("closed_loop_plans", run.solver)
    claimed = [p for p in run.plans if p.status == "converged" and not p.fallback]
    false, worst = [], 0.0
    for plan in claimed:
        kkt = checks.kkt_paper(plan.scenario, run.solver, plan.u, plan.status, tol)
        pg = next((m.value for m in kkt.measurements if m.quantity == "pg_inf"), math.nan)
        worst = max(worst, pg) if math.isfinite(pg) else math.inf
        if not kkt.passed:
            false.append(plan.k)
    shown = ", ".join(map(str, false[:10])) + (" …" if len(false) > 10 else "")
    out.add("false_convergence", len(false), 0.0,
            detail=(f"plans labelled converged that are not stationary for their own OCP, at k = {shown}" if false
                    else f"all {len(claimed)} plans labelled converged are stationary for their own OCP"))
    out.add("pg_inf_worst", worst if claimed else math.nan, INFORMATIONAL,
            detail=f"informational: the largest ||gamma||_inf of the {len(claimed)} plans labelled converged")
    others = [p for p in run.plans if p.status != "converged" and not p.fallback]
    out.add("not_converged", len(others), 0.0,
            detail=(f"plans the controller did not report converged ({others[0].status} first, at k = {others[0].k}); "
                    "the suite's controllers have no time budget below the hard limit, so every plan must converge"
                    if others else "every plan converged (fallbacks are judged by closed_loop_safety)"))
    return out


def timing(run, m: dict, tol: Tolerances, setup_failure=None) -> CheckOutcome:
    """The slowest re-planning within realtime_factor * kappa T; with `setup_failure` (the
    failed result of a plugin's untimed set-up run before the loop) `setup_failed` fails too:
    its plans were then timed with the build the set-up was for."""
    out = CheckOutcome("closed_loop_timing", run.solver)
    if setup_failure is not None:
        out.add("setup_failed", 1, 0.0, detail=f"the untimed set-up run before the loop ended "
                f"{setup_failure.status}: {setup_failure.message}"[:500])
    period = run.replan_every * run.scenario.dt
    out.add("step_median_s", m["solve_time_median_s"], INFORMATIONAL, detail="informational")
    out.add("step_p95_s", m["solve_time_p95_s"], INFORMATIONAL, detail="informational")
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


def _plan_verdict(ocp, plan, tol: Tolerances) -> tuple[bool, str]:
    """A plan judged as an open-loop answer: usable, stationary (multiplier-aware (19)) and no
    saddle (second order on the critical cone)."""
    if plan.fallback:
        return False, "fallback plan"
    kkt = checks.kkt_paper(ocp, "plan", plan.u, "converged", tol)
    second = checks.second_order(ocp, "plan", plan.u, tol)
    pg = next(m.value for m in kkt.measurements if m.quantity == "pg_inf")
    curvature = second.measurements[0].value
    return kkt.passed and second.passed, f"||gamma||_inf {pg:.1e}, -curvature {curvature:.1e}"


def agreement(audited, ref, m_audited: dict, m_ref: dict, tol: Tolerances, solve=None, *,
              reference: str = "ipopt", audited_restart: str | None = None) -> CheckOutcome:
    """Classify the two closed-loop runs (module docstring). `solve(name, scenario, warm_start=…)`
    runs the cross starts at the split: the `reference` solver at the audited plan, and the
    audited solver (`audited_restart`, None when it takes no warm start) at the reference's."""
    out = CheckOutcome("closed_loop_agreement", audited.solver)
    ja, jr = m_audited["closed_loop_cost"], m_ref["closed_loop_cost"]
    gap = ja - jr
    dx = float(np.max(np.abs(audited.x - ref.x)))
    cost_tol = tol.closed_loop_cost_rtol * max(1.0, abs(jr))
    if dx <= tol.agree_state_atol and abs(gap) <= cost_tol:
        out.add("class", 0.0, 0.0, detail="agree")
        out.add("cost_gap", gap, INFORMATIONAL, detail="closed-loop J_audited - J_reference")
        out.add("state_gap", dx, tol.agree_state_atol)
        return out
    i = _first_split(audited, ref, tol.agree_state_atol)
    if i is None and dx <= tol.agree_state_atol:
        # Every applied control and every state within agree_state_atol, only the closed-loop
        # costs apart by more than closed_loop_cost_rtol: the two controllers made the same
        # decisions, and the cost gap is what their stopping tolerances leave. Each converged
        # plan may sit ~1e-5 off the other along a direction nearly flat for its own horizon's
        # J (late, cheap controls) that the realised closed-loop cost does feel (seen on
        # cl-unicycle-000: controls within 5e-5, states within 4e-5, J gap 1.1e-5 of 0.96).
        # That is agreement; how much the gap matters is closed_loop_gap's job.
        out.add("class", 0.0, 0.0, detail="agree: every applied control and state within agree_state_atol; "
                                          f"closed-loop J gap {gap:+.3g} (stopping tolerances)")
        out.add("cost_gap", gap, INFORMATIONAL, detail="closed-loop J_audited - J_reference")
        out.add("state_gap", dx, tol.agree_state_atol)
        return out
    if i is None:   # every applied control within atol, yet the paths drift apart beyond it
        out.add("class", 1.0, 0.0, detail=f"both_failed: paths {dx:.3g} apart although every applied control "
                                          "is within agree_state_atol")
        return out
    pa, pb = audited.plans[i], ref.plans[i]
    # Each plan is judged on the OCP it was made for, from its own controller's measured state:
    # the states agree only to agree_state_atol up to here, and a plan stationary to 1e-10 on its
    # own OCP measured 1.7e-5 on the other's (audit 22, cl-unicycle-002: states 3.2e-5 apart, a
    # false reference_failed, and with it a failing reference_coverage). Each cross start too.
    ocp_a, ocp_r = pa.scenario, pb.scenario
    ok_a, why_a = _plan_verdict(ocp_a, pa, tol)
    ok_r, why_r = _plan_verdict(ocp_r, pb, tol)
    J_a, J_r = evaluate_cost(ocp_a, pa.u), evaluate_cost(ocp_r, pb.u)
    if ok_a and ok_r and solve is not None:   # cross starts, as in the open-loop agreement
        stays, change, why = _stays(ocp_a, J_a, solve(reference, ocp_a, warm_start=primal_dual_start(ocp_a, pa.u)),
                                    tol)
        out.add("cross_reference_from_audited", change if stays else abs(change), tol.stay_cost_rtol,
                detail=why or f"relative cost change {change:+.3e} of the reference ({reference}) started at the audited plan")
        if not stays:   # a lower cost, or no converged cross solve (NaN): the audited plan is unconfirmed
            ok_a, ok_r = (ok_a, False) if change > 0 else (False, ok_r)
        if audited_restart is not None and ok_a and ok_r:
            stays, change, why = _stays(ocp_r, J_r, solve(audited_restart, ocp_r, warm_start=pb.u), tol)
            out.add("cross_audited_from_reference", change if stays else abs(change), tol.stay_cost_rtol,
                    detail=why or f"relative cost change {change:+.3e} of the audited controller ({audited_restart}) "
                                  "started at the reference's plan")
            if not stays:
                ok_a, ok_r = (ok_a, False) if change < 0 else (False, ok_r)
    cls = ("distinct_local_minima" if ok_a and ok_r else "audited_failed" if ok_r else
           "reference_failed" if ok_a else "both_failed")
    out.add("class", 0.0 if cls == "distinct_local_minima" else 1.0, 0.0,
            detail=f"{cls}: split at k = {pa.k}; plan J gap there {J_a - J_r:+.4g}, each on its own OCP (audited {why_a}; "
                   f"ipopt {why_r}); closed-loop J gap {gap:+.4g}")
    out.add("cost_gap", gap, INFORMATIONAL, detail="closed-loop J_audited - J_reference")
    out.add("split_step", pa.k, INFORMATIONAL, detail="informational")
    return out


def closed_loop_gap(audited, m_audited: dict, m_ref: dict, policy) -> CheckOutcome:
    """The audited controller's relative closed-loop cost gap, judged by the gap policy."""
    out = CheckOutcome("closed_loop_gap", audited.solver)
    ja, jr = m_audited["closed_loop_cost"], m_ref["closed_loop_cost"]
    gap = (ja - jr) / max(1.0, abs(jr)) if math.isfinite(jr) else math.nan
    return out.add("gap", gap, policy.closed_loop_tolerance,
                   detail=f"closed-loop J {ja:.6g} against the reference controller's {jr:.6g}")
