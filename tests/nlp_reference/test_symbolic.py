"""The CasADi model of the OCP against the independent NumPy evaluator, and its AD derivatives
against finite differences, over every model, mission, dimension and obstacle shape."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, evaluate_cost, load_bundled, simulate
from ocp.random_scenarios import random_scenario
from nlp_reference import single_shooting
from nlp_reference.parameters import parameter_layout, parameter_values

from .conftest import SHAPES_BY_DIM, SWEEP, sweep_scenario

COST_RTOL = 1e-12       # two float evaluations of one sum
STATE_ATOL = 1e-12
GRADIENT_RTOL = 1e-6    # AD vs central differences, relative in the 2-norm
HESSIAN_RTOL = 1e-6
FD_STEP = 1e-6


def random_u(scenario, rng, spread=1.2):
    """Controls in (and a little outside) the box: J is defined everywhere."""
    lo, hi = scenario.u_lower, scenario.u_upper
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    return mid + spread * half * rng.uniform(-1, 1, lo.shape)


def central_difference(f, u, h=FD_STEP):
    g = np.zeros(u.size)
    flat = u.reshape(-1)
    for i in range(u.size):
        e = np.zeros(u.size)
        e[i] = h
        g[i] = (f((flat + e).reshape(u.shape)) - f((flat - e).reshape(u.shape))) / (2 * h)
    return g.reshape(u.shape)


@pytest.mark.parametrize("model,mission,p", SWEEP)
@pytest.mark.parametrize("seed", [0, 1])
def test_cost_and_states_equal_the_evaluator(model, mission, p, seed):
    s = sweep_scenario(seed, model, mission, p)
    assert {o.shape for o in s.obstacles} == set(SHAPES_BY_DIM[p])
    ss = single_shooting(s)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        u = random_u(s, rng)
        np.testing.assert_allclose(ss.cost(u), evaluate_cost(s, u), rtol=COST_RTOL)
        np.testing.assert_allclose(ss.cost(u.reshape(-1)), evaluate_cost(s, u), rtol=COST_RTOL)
        np.testing.assert_allclose(ss.states(u), simulate(s, u), rtol=0, atol=STATE_ATOL)


@pytest.mark.parametrize("model,mission,p", SWEEP)
def test_gradient_matches_finite_differences_of_the_evaluator(model, mission, p):
    s = sweep_scenario(7, model, mission, p, horizon=5)
    u = random_u(s, np.random.default_rng(3), spread=0.9)
    g = single_shooting(s).gradient(u)
    assert g.shape == (s.horizon, s.control_dim)
    g_fd = central_difference(lambda v: evaluate_cost(s, v), u)
    assert np.linalg.norm(g - g_fd) <= GRADIENT_RTOL * np.linalg.norm(g_fd)


@pytest.mark.parametrize("model,mission,p", SWEEP[::2] + SWEEP[1::4])
def test_hessian_matches_finite_differences_of_the_gradient(model, mission, p):
    s = sweep_scenario(11, model, mission, p, horizon=4)
    ss = single_shooting(s)
    u = random_u(s, np.random.default_rng(5), spread=0.9)
    H = ss.hessian(u)
    n = s.horizon * s.control_dim
    assert H.shape == (n, n)
    np.testing.assert_allclose(H, H.T, rtol=0, atol=1e-12 * max(1.0, np.abs(H).max()))
    columns = [central_difference(lambda v, i=i: ss.gradient(v).reshape(-1)[i], u).reshape(-1) for i in range(n)]
    H_fd = np.array(columns)
    assert np.linalg.norm(H - H_fd) <= HESSIAN_RTOL * np.linalg.norm(H_fd)


def test_gradient_on_bundled_scenario_near_obstacles():
    s = load_bundled("fig3")
    u = random_u(s, np.random.default_rng(2), spread=0.5)
    g_fd = central_difference(lambda v: evaluate_cost(s, v), u)
    g = single_shooting(s).gradient(u)
    assert np.linalg.norm(g - g_fd) <= GRADIENT_RTOL * np.linalg.norm(g_fd)


def test_projected_gradient_zeroes_only_outward_components_at_bounds():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0))
    s = Scenario("pg", 3, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)))  # v_d > u_max
    ss = single_shooting(s)
    u = (s.u_lower + s.u_upper) / 2
    u[0, 0] = s.u_upper[0, 0]  # Mission 1 pulls u_1 up to v_d: g < 0 at the upper bound -> 0
    u[1, 0] = s.u_lower[1, 0]  # g < 0 at the lower bound points inward -> kept
    g, pg = ss.gradient(u), ss.projected_gradient(u)
    assert g[0, 0] < 0 and g[1, 0] < 0
    assert pg[0, 0] == 0.0
    assert pg[1, 0] == g[1, 0]
    interior = np.ones_like(u, dtype=bool)
    interior[0, 0] = interior[1, 0] = False
    np.testing.assert_array_equal(pg[interior], g[interior])


def test_functions_are_built_once_per_structure():
    s = random_scenario(5, model="double_integrator", mission="reach_point", p=3, horizon=6, n_obstacles=2)
    other = s.replace(dt=0.3, obstacles=tuple(o for o in s.obstacles))
    assert single_shooting(s)._fns is single_shooting(other)._fns


def test_parameter_vector_follows_the_layout():
    s = sweep_scenario(2, "double_integrator", "reach_point", 3)
    layout = parameter_layout(s.structure)
    values = layout.unpack(parameter_values(s))
    np.testing.assert_array_equal(values["x0"], s.initial_state)
    np.testing.assert_array_equal(values["target"], s.mission.target)
    np.testing.assert_array_equal(values["obstacles[2].normal"], s.obstacles[2].normal)
    assert layout.size == sum(size for _, size in layout.entries)


def test_wrong_control_shape_is_a_value_error():
    s = load_bundled("fig1")
    with pytest.raises(ValueError, match=r"u has shape \(3, 2\)"):
        single_shooting(s).cost(np.zeros((3, 2)))
