"""The reference's Mission 2 polyline (SPEC §1.4 extension), written apart from the others:
its cost against the independent evaluator, a straight polyline against the axis-1 default,
and the paper solver and IPOPT agreeing on the bundled bent-polyline example."""
from pathlib import Path

import numpy as np
import pytest

from nlp_reference import solve_ipopt
from nlp_reference.symbolic import single_shooting
from ocp import Mission, evaluate_cost, load_scenario
from ocp.models import MODELS
from ocp.random_scenarios import random_scenario, with_polyline
from paper_solver import solve

COST_RTOL = 1e-12
AGREE_COST_RTOL = 1e-7    # paper solver and IPOPT on the example: both converged to one minimum
AGREE_X_ATOL = 1e-3
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "unicycle_polyline.toml"


@pytest.mark.parametrize("model", sorted(MODELS))
def test_casadi_cost_matches_the_evaluator(model):
    s = with_polyline(random_scenario(31, model=model, mission="follow_trajectory", p=2, n_obstacles=2,
                                      horizon=9), 4, n_points=5)
    for seed in range(3):
        u = np.random.default_rng(seed).uniform(s.u_lower, s.u_upper)
        np.testing.assert_allclose(single_shooting(s).cost(u), evaluate_cost(s, u), rtol=COST_RTOL)


@pytest.mark.parametrize("model", ["single_integrator", "unicycle_acc"])
def test_a_straight_polyline_is_the_default_trajectory_in_casadi(model):
    s = random_scenario(8, model=model, mission="follow_trajectory", p=2, n_obstacles=1, horizon=7)
    m, span = s.mission, 500.0
    rows = ((-span, m.trajectory_start - m.desired_speed * span, 0.0),
            (span, m.trajectory_start + m.desired_speed * span, 0.0))
    line = s.replace(mission=Mission("follow_trajectory", None, m.weights, control_weight=m.control_weight,
                                     waypoints=rows))
    u = np.random.default_rng(1).uniform(s.u_lower, s.u_upper)
    np.testing.assert_allclose(single_shooting(line).cost(u), single_shooting(s).cost(u), rtol=COST_RTOL)
    np.testing.assert_allclose(single_shooting(line).gradient(u), single_shooting(s).gradient(u),
                               rtol=1e-9, atol=1e-12)


def test_paper_solver_and_ipopt_agree_on_the_bent_polyline_example():
    s = load_scenario(EXAMPLE)
    assert s.structure[1] == ("follow_trajectory", 4)
    p, q = solve(s), solve_ipopt(s)
    assert p.status == "converged" and q.status == "converged"
    np.testing.assert_allclose(evaluate_cost(s, p.u), evaluate_cost(s, q.u), rtol=AGREE_COST_RTOL)
    np.testing.assert_allclose(np.asarray(p.x)[:, :2], np.asarray(q.x)[:, :2], atol=AGREE_X_ATOL)
    x = np.asarray(p.x)
    assert x[12, 1] > 3.0 and x[16, 1] > 8.0    # it takes the bend, along the second leg (x_d(12) = (11.65, 5.65))
