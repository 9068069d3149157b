"""The reference against the paper solver: IPOPT started at the paper solver's solution stays
there; on convex scenarios IPOPT, the paper solver and Clarabel agree."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, bundled_scenarios, evaluate_cost, load_bundled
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


SHIFTED_REFERENCE = [("single_integrator", "follow_trajectory", 2.5, -3.0),  # x_d(0) = -3, not x1(0)
                     ("double_integrator", "follow_trajectory", 2.0, -3.0)]


@pytest.mark.parametrize("model,mission,bound,start", [c + (None,) for c in CONVEX] + SHIFTED_REFERENCE)
def test_convex_scenarios_agree_across_three_solvers(model, mission, bound, start):
    v0 = (0.4, -0.3) if model == "double_integrator" else None
    vehicle = Vehicle(model, (0.0, 0.8), (-bound, -bound), (bound, bound), v0=v0)
    a_u = 0.02 if model == "double_integrator" else 0.0
    s = Scenario("qp", 12, 1.0, vehicle, Mission(mission, 2.0, (0.05, 0.08), control_weight=a_u,
                                                  trajectory_start=start))
    c = solve_convex(s)
    r = solve_ipopt(s)
    p = solve(s, options=PaperSolverOptions(eps=1e-18, max_iter=20000))
    assert c.status == "converged" and r.status == "converged"
    assert p.projected_gradient_inf <= 1e-7   # as far as J resolves (the line search then stops)
    J = evaluate_cost(s, c.u)
    for other in (r, p):
        assert abs(evaluate_cost(s, other.u) - J) <= CONVEX_COST_RTOL * max(1.0, abs(J))
        np.testing.assert_allclose(other.u, c.u, atol=CONVEX_U_ATOL)
    if bound < 2.0:   # the cases built to have active bounds do have them
        assert np.any(np.isclose(np.abs(c.u), bound, rtol=0, atol=1e-9))
