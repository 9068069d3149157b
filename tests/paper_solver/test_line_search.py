"""The one-dimensional search of Sec. III-D on costs whose answers are known: on a quadratic
along the line, the first estimate is the exact line minimum and the interpolation that would
only confirm it is not evaluated; with exact line searches, conjugate gradients (22)-(24) end in
as many iterations as the Hessian has distinct eigenvalues. Known-good call counts: they must
not grow."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, evaluate_cost
from paper_solver import solve


def quadratic(weights, K=10):
    """Mission 1 (10) without obstacles, wide box: J = sum a_i (u_i - v_d e_1)^2, Hessian
    2 diag(a) on every stage."""
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-5.0, -5.0), (5.0, 5.0))
    return Scenario("q", K, 1.0, vehicle, Mission("move_along_axis", 2.0, weights))


@pytest.mark.parametrize("weights,iterations", [((0.03, 0.03), 1), ((0.03, 0.05), 2)])
def test_exact_line_searches_on_a_quadratic(weights, iterations):
    s = quadratic(weights)
    r = solve(s, warm_start=np.tile([0.5, 1.0], (s.horizon, 1)))
    assert r.status == "converged" and r.nit == iterations
    # per iteration: phi(alpha0), the first estimate (the line minimum), one doubled step to
    # see it exceeded; the interpolation is predicted to gain nothing and is skipped; then
    # the gradient at the new iterate. Plus the gradient at the start.
    assert r.njev == iterations + 1
    assert r.nfev == 1 + 4 * iterations
    np.testing.assert_allclose(r.u, np.tile([2.0, 0.0], (s.horizon, 1)), atol=1e-12)
    assert evaluate_cost(s, r.u) < 1e-24


def test_a_saturating_step_still_finds_the_box_optimum():
    # v_d above the bound: the line minimum of J(sat(u + alpha p)) is a kink, not a parabola.
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.5, 1.0))
    s = Scenario("kink", 8, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.03, 0.05)))
    r = solve(s, warm_start=np.zeros((8, 2)))
    assert r.status == "converged"
    np.testing.assert_allclose(r.u, np.tile([1.5, 0.0], (8, 1)), atol=1e-9)
    assert r.nfev <= 40
