"""Each check fails when it should, on deliberately wrong solutions, with the number that caused
it; and the agreement classes on constructed cases of each class."""
import dataclasses

import numpy as np
import pytest

from ocp import Mission, Obstacle, Scenario, Vehicle, load_bundled
from nlp_reference import IpoptOptions, solve_ipopt
from paper_solver import PaperSolverOptions, solve
from verification import checks
from verification.agreement import agreement, global_convex
from verification.runner import _safe_solve
from verification.tolerances import Tolerances

TOL = Tolerances()


def measurement(outcome, quantity):
    return next(m for m in outcome.measurements if m.quantity == quantity)


@pytest.fixture(scope="module")
def fig3():
    s = load_bundled("fig3")
    return s, solve(s), solve_ipopt(s)


def test_correct_solutions_pass_every_check(fig3):
    s, p, r = fig3
    assert checks.consistency(s, "paper", p.u, p.cost, p.x, TOL).passed
    assert checks.kkt_paper(s, "paper", p.u, p.status, TOL).passed
    assert checks.kkt_ipopt(s, "ipopt", r.u, r.x, r.lam_dyn, r.lam_u, r.status, TOL).passed
    assert checks.second_order(s, "paper", p.u, TOL).passed
    assert checks.second_order(s, "ipopt", r.u, TOL).passed


def test_non_stationary_u_fails_kkt_paper(fig3):
    s, p, _ = fig3
    u = p.u.copy()
    u[5, 1] += 0.3
    out = checks.kkt_paper(s, "paper", u, "converged", TOL)
    assert not out.passed
    assert measurement(out, "pg_inf").value > 100 * TOL.pg_inf


def test_bound_violated_by_1e_3_fails(fig3):
    s, p, r = fig3
    u = p.u.copy()
    u[0, 0] = s.vehicle.u_max[0] + 1e-3
    out = checks.kkt_paper(s, "paper", u, "converged", TOL)
    assert not out.passed
    assert measurement(out, "bound_violation").value == pytest.approx(1e-3, rel=1e-6)
    u = r.u.copy()
    u[0, 0] = s.vehicle.u_max[0] + 1e-3
    out = checks.kkt_ipopt(s, "ipopt", u, r.x, r.lam_dyn, r.lam_u, r.status, TOL)
    assert measurement(out, "bound_violation").value == pytest.approx(1e-3, rel=1e-6) and not out.passed


def test_wrong_multiplier_signs_fail_kkt_ipopt():
    s = Scenario("bounded", 8, 1.0, Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1)),
                 Mission("move_along_axis", 3.0, (0.02, 0.02)))   # v_d above the bound: u_1 at u_max
    r = solve_ipopt(s)
    lam_x = r.lam_u
    assert np.all(lam_x[:, 0] > 1e-3)                            # active upper bounds: positive
    out = checks.kkt_ipopt(s, "ipopt", r.u, r.x, r.lam_dyn, -lam_x, r.status, TOL)
    assert not out.passed
    assert measurement(out, "multiplier_sign").value == pytest.approx(np.max(lam_x[:, 0]), rel=1e-9)
    assert measurement(out, "stationarity").value > 1e-3


def symmetric_obstacle(offset=0.0):
    """An obstacle straight ahead on axis 1: the straight path is a saddle; with an offset the
    two ways round are distinct local minima."""
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    o = Obstacle("disc", center=(12.0, offset), velocity=(0.0, 0.0), radii=(2.0, 2.0))
    return Scenario("saddle", 15, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)), (o,))


def test_saddle_point_fails_second_order_only():
    s = symmetric_obstacle()
    # The straight path's optimum, the saddle: the paper solver leaves it (its symmetry probe,
    # issue 15), so it is found with the lateral control boxed to +-1e-12, where symmetry keeps
    # u_2 = 0 and the probe's gain is below rounding; it is then judged on the original problem.
    v = s.vehicle
    boxed = dataclasses.replace(s, vehicle=dataclasses.replace(v, u_min=(v.u_min[0], -1e-12),
                                                              u_max=(v.u_max[0], 1e-12)))
    p = solve(boxed)
    assert p.status == "converged" and np.max(np.abs(p.u[:, 1])) == 0.0
    assert checks.kkt_paper(s, "paper", p.u, p.status, TOL).passed
    out = checks.second_order(s, "paper", p.u, TOL)
    assert not out.passed
    assert measurement(out, "neg_min_eig_rel").value > 1e-3


def test_cost_reported_wrongly_and_inconsistent_states_fail_consistency(fig3):
    s, p, _ = fig3
    out = checks.consistency(s, "paper", p.u, p.cost * 1.01, p.x, TOL)
    assert not out.passed
    assert measurement(out, "cost_error").value == pytest.approx(0.01 * p.cost / max(1, p.cost), rel=1e-6)
    x = p.x.copy()
    x[7, 0] += 0.05
    out = checks.consistency(s, "paper", p.u, p.cost, x, TOL)
    assert not out.passed
    assert measurement(out, "state_error").value == pytest.approx(0.05, rel=1e-9)


@pytest.mark.parametrize("model", ["unicycle", "unicycle_acc", "bicycle"])
def test_a_heading_is_compared_on_the_circle(model):
    # a heading wrapped into (-pi, pi] (or off by any multiple of 2 pi) is the same state: no
    # error; any other change of it, or of another state, is still one
    from ocp.random_scenarios import random_scenario
    from ocp.evaluator import simulate
    s = random_scenario(3, model=model)
    r = solve(s)
    x = simulate(s, r.u)
    h = s.model.heading_index
    wrapped = x.copy()
    wrapped[:, h] = np.angle(np.exp(1j * x[:, h]))
    wrapped[5, h] += 4 * np.pi
    assert np.max(np.abs(wrapped[:, h] - x[:, h])) > 6.0     # the planted answer differs by turns
    out = checks.consistency(s, "paper", r.u, r.cost, wrapped, TOL)
    assert out.passed and measurement(out, "state_error").value < 1e-9
    huge = wrapped.copy()
    huge[5, h] += 2 * np.pi * 5e15           # 3e16 rad: no angle survives the float remainder
    out = checks.consistency(s, "paper", r.u, r.cost, huge, TOL)
    assert not out.passed and measurement(out, "state_error").value > 1e16
    with np.errstate(all="raise"):           # an infinite heading fails, quietly
        inf = wrapped.copy()
        inf[5, h] = np.inf
        assert not checks.consistency(s, "paper", r.u, r.cost, inf, TOL).passed
    for slot, delta in ((h, 0.05), (h, 2 * np.pi + 0.05), (0, 2 * np.pi)):
        wrong = wrapped.copy()
        wrong[7, slot] += delta
        out = checks.consistency(s, "paper", r.u, r.cost, wrong, TOL)
        assert not out.passed
        assert measurement(out, "state_error").value == pytest.approx(delta if slot == 0 else 0.05, rel=1e-6)


def classify(s, a, r):
    ok_a = checks.kkt_paper(s, "paper", a.u, a.status, TOL).passed and checks.second_order(s, "paper", a.u, TOL).passed
    ok_r = (checks.kkt_ipopt(s, "ipopt", r.u, r.x, r.lam_dyn, r.lam_u, r.status, TOL).passed
            and checks.second_order(s, "ipopt", r.u, TOL).passed)
    return agreement(s, a, r, ok_a, ok_r, TOL, reference="ipopt", audited_restart="paper", solve=_safe_solve)


def cls(outcome):
    return measurement(outcome, "class").detail


def test_agreement_classes(fig3):
    s, p, r = fig3
    assert cls(classify(s, p, r)) == "agree"
    bad_p = solve(s, options=PaperSolverOptions(max_iter=2))
    bad_r = solve_ipopt(s, options=IpoptOptions(max_iter=1))
    assert cls(classify(s, bad_p, r)) == "audited_failed"
    assert cls(classify(s, p, bad_r)) == "reference_failed"
    out = classify(s, bad_p, bad_r)
    assert cls(out) == "both_failed" and not out.passed


def test_two_genuine_distinct_local_minima_left_and_right():
    s = symmetric_obstacle(offset=0.3)
    above = np.tile([2.0, 0.4], (15, 1))
    below = np.tile([2.0, -0.4], (15, 1))
    p = solve(s, warm_start=below)
    r = solve_ipopt(s, warm_start=above)
    assert p.x[8, 1] < 0 < r.x[8, 1]                           # passed on opposite sides
    out = classify(s, p, r)
    assert cls(out) == "distinct_local_minima" and out.passed
    gap = measurement(out, "cost_gap")
    # the obstacle sits above the axis: passing below (the paper solver's side) deviates less
    assert gap.value < 0 and "audited lower" in gap.detail
    assert measurement(out, "cross_reference_from_audited").passed
    assert measurement(out, "cross_audited_from_reference").passed


def test_a_distinct_minimum_whose_cross_solve_fails_is_unconfirmed_not_the_references_failure():
    """Audit 24 F3: the reference started at the audited u ends max_iter. The distinct minimum is
    then not confirmed (README: a cross solve that fails does not confirm): audited_failed, which
    fails the gate, not reference_failed (inconclusive, never a FAIL), as NaN < 0 made it."""
    from ocp import results as st
    s = symmetric_obstacle(offset=0.3)
    p = solve(s, warm_start=np.tile([2.0, -0.4], (15, 1)))
    r = solve_ipopt(s, warm_start=np.tile([2.0, 0.4], (15, 1)))
    ok_a = checks.kkt_paper(s, "paper", p.u, p.status, TOL).passed and checks.second_order(s, "paper", p.u, TOL).passed
    ok_r = (checks.kkt_ipopt(s, "ipopt", r.u, r.x, r.lam_dyn, r.lam_u, r.status, TOL).passed
            and checks.second_order(s, "ipopt", r.u, TOL).passed)
    assert ok_a and ok_r

    def cross_fails(name, scenario, warm_start=None):
        if name == "ipopt":
            return st.failed_result(name, scenario, "planted: no convergence from the audited u", status=st.MAX_ITER)
        return _safe_solve(name, scenario, warm_start=warm_start)
    out = agreement(s, p, r, ok_a, ok_r, TOL, reference="ipopt", audited_restart="paper", solve=cross_fails)
    assert cls(out) == "audited_failed" and not out.passed
    assert not measurement(out, "cross_reference_from_audited").passed


def test_global_convex_holds_each_solver_to_what_its_gradient_test_implies():
    from nlp_reference import solve_convex
    s = Scenario("qp", 12, 1.0, Vehicle("double_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0), v0=(0.5, 0.2)),
                 Mission("move_along_axis", 2.0, (0.03, 0.05), control_weight=0.01))
    c = solve_convex(s)
    p = solve(s)
    assert global_convex(s, p, c, TOL).passed
    wrong = p.u.copy()
    wrong[3, 0] += 1e-3                      # off the optimum by more than its gradient allows
    fake = type(p)(solver="paper", status="converged", u=wrong, x=p.x, cost=p.cost)
    out = global_convex(s, fake, c, TOL)
    assert not measurement(out, "u_error").passed or not measurement(out, "cost_error").passed


def test_a_control_pinned_by_its_box_is_outside_the_second_order_cone():
    """audit 13, B1: u_min = u_max on the lateral control (a vehicle on a rail): the control
    cannot move, yet it was kept as weakly active and its negative curvature (a disc ahead on the
    axis) failed the correct answer of both the paper solver and IPOPT."""
    from nlp_reference import solve_ipopt
    from ocp import Mission, Obstacle, Scenario, Vehicle
    from paper_solver import solve as paper_solve
    rail = Scenario("rail", 20, 1.0, Vehicle("single_integrator", (0.0, 0.0), (0.0, 0.0), (2.1, 0.0)),
                    Mission("move_along_axis", 2.0, (0.02, 0.02)),
                    (Obstacle("disc", center=(12.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))
    tol = Tolerances()
    for result in (paper_solve(rail), solve_ipopt(rail)):
        assert result.status == "converged"
        assert checks.second_order(rail, result.solver, result.u, tol).passed
    free = rail.replace(vehicle=Vehicle("single_integrator", (0.0, 0.0), (0.0, -2.1), (2.1, 2.1)))
    on_axis = paper_solve(rail).u           # with the lateral control free, the same u is a saddle
    assert not checks.second_order(free, "paper", on_axis, tol).passed


def test_a_steep_curvature_along_a_control_that_cannot_move_does_not_hide_a_saddle():
    """audit 14, F1: the scale of the curvature test was the norm of the whole Hessian. A wall
    acting on the pinned axial control (u_min = u_max) made it ~1e8, so the saddle of the straight
    path through a disc (curvature -15 along the free lateral controls) passed at 5.6e-8 < 1e-7.
    The scale is the cone's own block now: the saddle fails, with the wall or without it, and the
    correct answers (paper: gradient; IPOPT: interior point, started from the paper's minimum)
    pass."""
    vehicle = Vehicle("single_integrator", (-20.0, 0.0), (2.0, -2.1), (2.0, 2.1))
    disc = Obstacle("disc", center=(0.0, 0.0), velocity=(0.0, 0.0), radii=(3.0, 3.0))
    wall = Obstacle("wall", normal=(-1.0, 0.0), offset=-20.0002, scale=1e-4)
    base = Scenario("pinned-saddle", 20, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)), (disc,))
    steep = base.replace(obstacles=(disc, wall))
    straight = np.tile([2.0, 0.0], (20, 1))          # through the disc's centre: stationary by symmetry
    for s in (base, steep):
        assert checks.kkt_paper(s, "plugin", straight, "converged", TOL).passed   # first order holds
        out = checks.second_order(s, "plugin", straight, TOL)
        assert not out.passed, out.measurements
        paper = solve(s)
        ipopt = solve_ipopt(s, warm_start=paper.u)
        for result in (paper, ipopt):
            assert result.status == "converged"
            assert checks.kkt_paper(s, result.solver, result.u, result.status, TOL).passed
            assert checks.second_order(s, result.solver, result.u, TOL).passed, result.solver


def test_consistency_says_which_cost_is_not_finite():
    """Audit 24 F7: a finite reported cost against a J that overflows blamed the reported cost."""
    from verification.families import suite_scenarios
    s = dict((sc.name, sc) for _, sc in suite_scenarios("hard"))["hard-wall-overflow"]
    u = np.zeros((s.horizon, s.control_dim))
    out = checks.consistency(s, "x", u, 0.0, None, TOL)
    row = measurement(out, "cost_error")
    assert not row.passed and "J recomputed from u is inf" in row.detail and "0.0 is finite" in row.detail
    row = measurement(checks.consistency(s, "x", u, float("nan"), None, TOL), "cost_error")
    assert "the reported cost nan is not a finite number" in row.detail
