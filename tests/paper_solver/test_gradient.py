"""Gradient (16) by costates (17)-(18) against central finite differences of the independent
evaluator, on seeded random scenarios of every model, mission, dimension and obstacle shape;
and the solver's own cost against the evaluator."""
import numpy as np
import pytest

from ocp import evaluate_cost
from ocp.random_scenarios import MODEL_NAMES, random_scenario
from ocp.scenario import MISSIONS
from paper_solver import gradient

GRAD_RTOL = 1e-6     # relative error of (16) against central differences (issue 2)
COST_RTOL = 1e-12    # solver cost against the independent evaluator
STEP = 1e-6          # central-difference step, relative to max(1, |u|)

CASES = [(model, mission, p, seed) for model in MODEL_NAMES for mission in MISSIONS
         for p in (2, 3) for seed in range(3)]


def random_controls(scenario, rng):
    lo, hi = scenario.u_lower, scenario.u_upper
    return lo + (hi - lo) * rng.uniform(0.05, 0.95, lo.shape)


def central_differences(scenario, u):
    g = np.zeros_like(u)
    for idx in np.ndindex(*u.shape):
        h = STEP * max(1.0, abs(u[idx]))
        up, down = u.copy(), u.copy()
        up[idx] += h
        down[idx] -= h
        g[idx] = (evaluate_cost(scenario, up) - evaluate_cost(scenario, down)) / (2 * h)
    return g


@pytest.mark.parametrize("model,mission,p,seed", CASES)
def test_gradient_matches_finite_differences(model, mission, p, seed):
    s = random_scenario(1000 + seed, model=model, mission=mission, p=p, n_obstacles=2 + seed,
                        horizon=6 + 2 * seed, walls=seed != 1)
    u = random_controls(s, np.random.default_rng(seed))
    J, g, _ = gradient(s, u)
    g_fd = central_differences(s, u)
    err = np.linalg.norm(g - g_fd) / max(np.linalg.norm(g_fd), 1e-12)
    assert err <= GRAD_RTOL, f"relative gradient error {err:.3e} on {s.structure}"


@pytest.mark.parametrize("seed", range(40))
def test_solver_cost_matches_independent_evaluator(seed):
    s = random_scenario(seed)
    u = random_controls(s, np.random.default_rng(seed))
    J, _, _ = gradient(s, u)
    np.testing.assert_allclose(J, evaluate_cost(s, u), rtol=COST_RTOL)


def test_projected_gradient_zeroes_only_outward_components_at_bounds():
    s = random_scenario(3, model="single_integrator", mission="move_along_axis", p=2, n_obstacles=0)
    u = random_controls(s, np.random.default_rng(0))
    u[0, 0] = s.vehicle.u_max[0]       # at the upper bound
    u[1, 1] = s.vehicle.u_min[1]       # at the lower bound
    _, g, gamma = gradient(s, u)
    free = np.ones_like(u, dtype=bool)
    free[0, 0] = free[1, 1] = False
    np.testing.assert_array_equal(gamma[free], g[free])
    # (19): zero exactly where the gradient points out of the box
    assert gamma[0, 0] == (0.0 if g[0, 0] < 0 else g[0, 0])
    assert gamma[1, 1] == (0.0 if g[1, 1] > 0 else g[1, 1])


@pytest.mark.parametrize("model,mission,p,seed", CASES)
def test_gradient_matches_casadi_automatic_differentiation(model, mission, p, seed):
    # The reference writes the same cost in CasADi symbols, independently of the kernels.
    from nlp_reference.symbolic import single_shooting
    s = random_scenario(2000 + seed, model=model, mission=mission, p=p, n_obstacles=1 + 2 * seed,
                        horizon=5 + 3 * seed, walls=seed != 0)
    u = random_controls(s, np.random.default_rng(100 + seed))
    J, g, _ = gradient(s, u)
    ad = single_shooting(s)
    np.testing.assert_allclose(J, ad.cost(u), rtol=COST_RTOL)
    g_ad = ad.gradient(u)
    err = np.linalg.norm(g - g_ad) / max(np.linalg.norm(g_ad), 1e-12)
    assert err <= GRAD_RTOL, f"relative gradient error {err:.3e} against CasADi AD on {s.structure}"


@pytest.mark.parametrize("p", [2, 3])
@pytest.mark.parametrize("mission", MISSIONS)
def test_speed_limit_penalty_gradient_matches_casadi(mission, p):
    """SPEC §1.1 speed limits of the double integrator, with the penalty active on both sides."""
    from dataclasses import replace

    from nlp_reference.symbolic import single_shooting
    from ocp import cost_terms
    s = random_scenario(77, model="double_integrator", mission=mission, p=p, n_obstacles=2, horizon=12)
    s = s.replace(vehicle=replace(s.vehicle, v0=(0.0,) * p, v_min=(-0.3,) * p, v_max=(0.4,) * p, speed_penalty=5.0))
    u = random_controls(s, np.random.default_rng(5)) * 0.2
    u[:4] += 0.7 * s.u_upper[:4]      # speed up past v_max, then down past v_min
    u[4:] += 0.7 * s.u_lower[4:]
    assert cost_terms(s, u)["speed_limits"] > 0.1
    speeds = np.cumsum(u, axis=0) * s.dt + np.asarray(s.vehicle.v0)
    assert (speeds > 0.4).any() and (speeds < -0.3).any()   # both sides of the penalty active
    J, g, _ = gradient(s, u)
    ad = single_shooting(s)
    np.testing.assert_allclose(J, ad.cost(u), rtol=COST_RTOL)
    np.testing.assert_allclose(J, cost_terms(s, u)["total"], rtol=COST_RTOL)
    g_ad = ad.gradient(u)
    assert np.linalg.norm(g - g_ad) / np.linalg.norm(g_ad) <= GRAD_RTOL
