"""The compiled single-shooting objective for other optimizers, and the default initial guess:
the same J and gradient (16) as `paper_solver.gradient`, the same start as `solve`."""
import numpy as np
import pytest

from ocp import evaluate_cost, load_bundled
from ocp.random_scenarios import random_scenario
from paper_solver import PaperSolverOptions, gradient, initial_controls, objective, solve


@pytest.mark.parametrize("seed", range(6))
def test_objective_equals_the_gradient_kernel(seed):
    s = random_scenario(300 + seed)
    u = np.random.default_rng(seed).uniform(s.u_lower, s.u_upper)
    fun = objective(s)
    J, g_flat = fun(u.reshape(-1))
    J_ref, g_ref, _ = gradient(s, u)
    assert J == J_ref and J == pytest.approx(evaluate_cost(s, u), rel=1e-12)
    np.testing.assert_array_equal(g_flat, g_ref.reshape(-1))
    _, again = fun(u.reshape(-1))
    assert again is not g_flat and fun.nfev == 2       # a new gradient array per call


def test_objective_refuses_a_wrong_size():
    fun = objective(load_bundled("fig3"))
    with pytest.raises(ValueError, match="u_flat has shape"):
        fun(np.zeros(7))


def test_initial_controls_are_where_solve_starts():
    s = load_bundled("table1-complex-2")
    u0 = initial_controls(s)
    assert np.all(u0 <= s.u_upper) and np.all(u0 >= s.u_lower)
    np.testing.assert_array_equal(u0, solve(s, options=PaperSolverOptions(max_iter=0)).u)
    np.testing.assert_array_equal(u0, np.tile([2.0, 0.0], (s.horizon, 1)))  # Mission 1: (v_d, 0)
