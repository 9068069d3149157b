"""The reference against the paper solver: IPOPT started at the paper solver's solution stays
there; on convex scenarios IPOPT, the paper solver and Clarabel agree."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, bundled_scenarios, cost_terms, evaluate_cost, load_bundled
from nlp_reference import solve_convex, solve_ipopt
from paper_solver import PaperSolverOptions, solve
from verification.agreement import primal_dual_start

STAY_COST_RTOL = 1e-8
STAY_U_ATOL = 1e-3     # u on these flat costs is fixed only to about ||gamma|| / mu
CONVEX_COST_RTOL = 1e-7
CONVEX_U_ATOL = 1e-5


@pytest.mark.parametrize("name", bundled_scenarios())
def test_ipopt_started_at_the_paper_solution_stays_there(name):
    s = load_bundled(name)
    p = solve(s)
    r = solve_ipopt(s, warm_start=primal_dual_start(s, p.u))
    assert r.status == "converged"
    assert abs(r.cost - p.cost) <= STAY_COST_RTOL * max(1.0, abs(p.cost))
    np.testing.assert_allclose(r.u, p.u, atol=STAY_U_ATOL)
    assert r.nit <= 5


CONVEX = [
    ("single_integrator", "move_along_axis", 1.5),     # v_d above u_max: active bounds
    ("single_integrator", "follow_trajectory", 2.5),
    ("double_integrator", "move_along_axis", 0.3),     # small acceleration box: active bounds
    ("double_integrator", "follow_trajectory", 2.0),
]


SPEED_LIMITED = [("double_integrator", "move_along_axis", 1.0, None)]   # v_max below v_d: the penalty is active
SHIFTED_REFERENCE = [("single_integrator", "follow_trajectory", 2.5, -3.0),  # x_d(0) = -3, not x1(0)
                     ("double_integrator", "follow_trajectory", 2.0, -3.0)]


@pytest.mark.parametrize("model,mission,bound,start,limited",
                         [c + (None, False) for c in CONVEX] + [c + (False,) for c in SHIFTED_REFERENCE]
                         + [c + (True,) for c in SPEED_LIMITED])
def test_convex_scenarios_agree_across_three_solvers(model, mission, bound, start, limited):
    v0 = (0.4, -0.3) if model == "double_integrator" else None
    limits = dict(v_min=(-0.5, -0.2), v_max=(1.2, 0.2)) if limited else {}
    vehicle = Vehicle(model, (0.0, 0.8), (-bound, -bound), (bound, bound), v0=v0, **limits)
    a_u = 0.02 if model == "double_integrator" else 0.0
    s = Scenario("qp", 12, 1.0, vehicle, Mission(mission, 2.0, (0.05, 0.08), control_weight=a_u,
                                                  trajectory_start=start))
    c = solve_convex(s)
    r = solve_ipopt(s)
    p = solve(s, options=PaperSolverOptions(eps=1e-18, max_iter=20000))
    assert c.status == "converged" and r.status == "converged"
    # as far as J resolves (the line search then stops); the speed-limit penalty is only C¹
    # (its curvature jumps at the limit), which stops the line search a little earlier
    assert p.projected_gradient_inf <= (1e-6 if limited else 1e-7)
    J = evaluate_cost(s, c.u)
    for other in (r, p):
        assert abs(evaluate_cost(s, other.u) - J) <= CONVEX_COST_RTOL * max(1.0, abs(J))
        np.testing.assert_allclose(other.u, c.u, atol=CONVEX_U_ATOL)
    if bound < 2.0 and not limited:   # the cases built to have active bounds do have them
        assert np.any(np.isclose(np.abs(c.u), bound, rtol=0, atol=1e-9))
    if limited:                        # and the speed-limited one exceeds its limits, paying for it
        assert np.max(c.x[1:, 2]) > 1.2 and cost_terms(s, c.u)["speed_limits"] > 1e-4
