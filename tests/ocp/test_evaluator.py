"""The independent evaluator on cases whose cost is known by hand, and the model registry."""
import numpy as np
import pytest

from ocp import Mission, Obstacle, Scenario, Vehicle, evaluate_cost, simulate
from ocp.models import MODELS
from ocp.random_scenarios import random_scenario

RTOL = 1e-13


def mission1(**kw):
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    return Scenario("m1", 4, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.05)), **kw)


@pytest.mark.parametrize("name", sorted(n for n, m in MODELS.items() if m.is_linear))
@pytest.mark.parametrize("p", [2, 3])
def test_model_step_equals_its_matrices(name, p):
    model = MODELS[name]
    rng = np.random.default_rng(1)
    n = model.state_dim(p)
    a, b = model.matrices(p, 0.7)
    x, u = rng.normal(size=n), rng.normal(size=p)
    np.testing.assert_allclose(model.step(x, u, 0.7, ()), a @ x + b @ u, rtol=1e-15, atol=1e-15)


def test_mission1_desired_motion_costs_nothing():
    s = mission1()
    assert evaluate_cost(s, np.tile([2.0, 0.0], (4, 1))) == 0.0


def test_mission1_cost_by_hand():
    s = mission1()
    u = np.tile([1.0, 0.5], (4, 1))
    assert evaluate_cost(s, u) == pytest.approx(4 * (0.02 * 1.0 + 0.05 * 0.25), rel=RTOL)


def test_obstacle_penalty_is_e_at_centre_and_one_on_boundary():
    K = 1
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    base = Mission("move_along_axis", 0.0, (0.02, 0.02))
    at_centre = Obstacle("ellipse", center=(1.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 1.0))
    s = Scenario("c", K, 1.0, vehicle, base, (at_centre,))
    u = np.array([[1.0, 0.0]])  # x(1) = (1, 0): the centre
    assert evaluate_cost(s, u) == pytest.approx(0.02 * 1.0 + np.e, rel=RTOL)
    on_boundary = Obstacle("ellipse", center=(-1.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 1.0))
    s = Scenario("b", K, 1.0, vehicle, base, (on_boundary,))
    assert evaluate_cost(s, u) == pytest.approx(0.02 + 1.0, rel=RTOL)


def test_moving_obstacle_is_extrapolated_at_constant_speed():
    # (15): the obstacle reaches the vehicle's x(2) = (2, 0) at k = 2 only.
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    o = Obstacle("disc", center=(2.0, 4.0), velocity=(0.0, -2.0), radii=(1.0, 1.0))
    s = Scenario("mv", 2, 1.0, vehicle, Mission("move_along_axis", 1.0, (0.02, 0.02)), (o,))
    u = np.ones((2, 2)) * [1.0, 0.0]
    psi1 = np.exp(-((1 - 2) ** 2 + (0 - 2) ** 2 - 1))
    assert evaluate_cost(s, u) == pytest.approx(psi1 + np.e, rel=RTOL)


def test_wall_penalty():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    wall = Obstacle("wall", normal=(0.0, -1.0), offset=-5.0, scale=2.0)  # x2 <= 5
    s = Scenario("w", 1, 1.0, vehicle, Mission("move_along_axis", 0.0, (0.02, 0.02)), (wall,))
    u = np.array([[0.0, 1.0]])  # x(1) = (0, 1): distance 4 from the wall
    assert evaluate_cost(s, u) == pytest.approx(0.02 + np.exp(-2.0), rel=RTOL)


def test_mission2_and_mission3_by_hand():
    vehicle = Vehicle("single_integrator", (0.0, 1.0), (-3.0, -3.0), (3.0, 3.0))
    s = Scenario("m2", 1, 1.0, vehicle, Mission("follow_trajectory", 2.0, (0.1, 0.3)))
    u = np.array([[1.0, 0.0]])  # x(1) = (1, 1); x_d(1) = (2, 0)
    assert evaluate_cost(s, u) == pytest.approx(0.1 * (1 + 1) + 0.3 * 1, rel=RTOL)
    s = Scenario("m3", 1, 1.0, vehicle, Mission("reach_point", 2.0, (0.5,), target=(3.0, 5.0), smoothing=0.0001))
    u = np.array([[0.0, 0.0]])  # v_d(0) = 2 (3, 4)/5 (eps negligible)
    assert evaluate_cost(s, u) == pytest.approx(0.5 * 4.0, rel=1e-8)


def test_double_integrator_speed_terms_are_state_terms():
    vehicle = Vehicle("double_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0), v0=(2.0, 0.0))
    s = Scenario("di", 2, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02), control_weight=0.5))
    u = np.array([[1.0, 0.0], [0.0, 0.0]])  # v(1) = v(2) = (3, 0); effort 0.5 * 1
    assert evaluate_cost(s, u) == pytest.approx(2 * 0.02 * 1.0 + 0.5, rel=RTOL)
    np.testing.assert_allclose(simulate(s, u)[:, :2], [[0, 0], [2, 0], [5, 0]])


def test_random_scenarios_are_reproducible():
    assert random_scenario(7) == random_scenario(7)
    assert random_scenario(7) != random_scenario(8)


def test_evaluator_rejects_wrong_shape():
    with pytest.raises(ValueError, match="shape"):
        evaluate_cost(mission1(), np.zeros((3, 2)))
