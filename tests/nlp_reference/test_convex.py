"""The convex reference: Clarabel's certified optimum against IPOPT and a known answer, its
duals against IPOPT's multipliers, and its refusal of non-convex scenarios."""
import numpy as np
import pytest

from ocp import Mission, Obstacle, Scenario, Vehicle, evaluate_cost, load_bundled, simulate
from nlp_reference import solve_convex, solve_ipopt

from .conftest import convex_scenario

COST_RTOL = 1e-7         # IPOPT vs Clarabel on J, relative to max(1, |J|) (SPEC §4 agreement)
CONTROL_ATOL = 1e-5      # IPOPT vs Clarabel on u
EVALUATOR_RTOL = 1e-9    # Clarabel's optimal value vs the evaluator at its u
STATE_ATOL = 1e-8
DUAL_ATOL = 1e-6         # Clarabel's duals vs IPOPT's multipliers
KNOWN_RTOL = 1e-9

CASES = [(model, mission, p, vd)
         for model in ("single_integrator", "double_integrator")
         for mission in ("move_along_axis", "follow_trajectory")
         for p in (2, 3)
         for vd in (1.0, 3.0)]  # v_d = 3 > u_max = 1.5: active upper bounds


@pytest.fixture(scope="module")
def solved():
    cache = {}

    def get(case):
        if case not in cache:
            s = convex_scenario(*case)
            cache[case] = (s, solve_ipopt(s), solve_convex(s))
        return cache[case]
    return get


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c)))
def test_ipopt_matches_the_certified_optimum(solved, case):
    s, ip, cl = solved(case)
    assert cl.solver == "clarabel" and cl.status == "converged"
    assert ip.status == "converged"
    assert abs(ip.cost - cl.cost) <= COST_RTOL * max(1.0, abs(cl.cost))
    np.testing.assert_allclose(ip.u, cl.u, rtol=0, atol=CONTROL_ATOL)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c)))
def test_clarabel_result_is_consistent_with_the_evaluator(solved, case):
    s, _, cl = solved(case)
    K, m, n = s.horizon, s.control_dim, s.state_dim
    assert cl.u.shape == (K, m) and cl.x.shape == (K + 1, n)
    np.testing.assert_allclose(cl.cost, evaluate_cost(s, cl.u), rtol=EVALUATOR_RTOL, atol=1e-12)
    np.testing.assert_allclose(cl.x, simulate(s, cl.u), rtol=0, atol=STATE_ATOL)
    assert cl.projected_gradient_inf <= 1e-6


@pytest.mark.parametrize("case", [c for c in CASES if c[3] == 3.0], ids=lambda c: "-".join(map(str, c)))
def test_duals_match_ipopt_multipliers(solved, case):
    s, ip, cl = solved(case)
    ex = cl.extra
    assert cl.lam_dyn.shape == (s.horizon, s.state_dim)
    assert ex["lam_lower"].min() >= -DUAL_ATOL and ex["lam_upper"].min() >= -DUAL_ATOL
    assert ex["lam_upper"].max() > 10 * DUAL_ATOL  # v_d above u_max: some bound is active
    np.testing.assert_allclose(ex["lam_upper"] - ex["lam_lower"], ip.lam_u, rtol=0, atol=DUAL_ATOL)
    np.testing.assert_allclose(cl.lam_dyn, ip.lam_dyn, rtol=0, atol=DUAL_ATOL)


@pytest.mark.parametrize("vd", [1.0, 3.0])
def test_mission1_single_integrator_known_answer(vd):
    """No obstacles: u(k) = clip(v_d e1) and J = K a1 (clip(v_d) - v_d)²."""
    s = convex_scenario("single_integrator", "move_along_axis", 2, vd)
    u_star = np.tile([min(vd, 1.5), 0.0], (s.horizon, 1))
    J_star = s.horizon * 0.02 * (min(vd, 1.5) - vd) ** 2
    for r in (solve_convex(s), solve_ipopt(s)):
        np.testing.assert_allclose(r.u, u_star, rtol=0, atol=CONTROL_ATOL)
        np.testing.assert_allclose(r.cost, J_star, rtol=KNOWN_RTOL, atol=1e-12)


def test_refuses_obstacles():
    s = load_bundled("fig1")
    with pytest.raises(ValueError, match=r"scenario 'fig1' is not convex: it has 4 obstacle"):
        solve_convex(s)


def test_refuses_reach_point():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.0, -2.0), (2.0, 2.0))
    s = Scenario("m3", 5, 1.0, vehicle, Mission("reach_point", 1.0, (0.02,), target=(5.0, 1.0)))
    with pytest.raises(ValueError, match=r"scenario 'm3' is not convex: its mission 'reach_point'"):
        solve_convex(s)


def test_refuses_one_wall():
    s = convex_scenario("double_integrator", "follow_trajectory", 2, 1.0)
    s = s.replace(obstacles=(Obstacle("wall", normal=(0.0, 1.0), offset=-5.0),))
    with pytest.raises(ValueError, match="obstacle"):
        solve_convex(s)
