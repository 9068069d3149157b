"""The compiled Mission 2 polyline (SPEC §1.4 extension): cost against the independent
evaluator, gradient (16) against CasADi AD and central differences for every model, away from
the switches of the nearest segment; the desired-motion guess against the reference's."""
import numpy as np
import pytest

from nlp_reference.guess import desired_motion
from nlp_reference.parameters import parameter_values
from nlp_reference.symbolic import single_shooting
from ocp import evaluate_cost, simulate
from ocp.models import MODELS
from ocp.random_scenarios import random_scenario, with_polyline
from paper_solver import gradient, initial_controls

COST_RTOL = 1e-12     # compiled J against the evaluator
AD_RTOL = 1e-10       # compiled gradient against CasADi AD (the same function, exact derivatives)
FD_RTOL = 1e-6        # against central differences of the evaluator
STEP = 1e-6
KINK_MARGIN = 1e-6    # every x(k) this much nearer (in d²) to its nearest segment than to any other point

CASES = [(model, p, seed) for model, spec in MODELS.items() for p in spec.space_dims for seed in range(2)]


def polyline_scenario(model, p, seed):
    s = random_scenario(500 + seed, model=model, mission="follow_trajectory", p=p, n_obstacles=1 + seed,
                        horizon=8, walls=seed == 1)
    return with_polyline(s, seed, n_points=3 + seed)


def nearest_margin(points, x):
    """d² to the second-nearest distinct point of the polyline minus d² to the nearest."""
    found = []
    for a, b in zip(points[:-1], points[1:]):
        e = b - a
        tau = min(max(float((x - a) @ e) / float(e @ e), 0.0), 1.0)
        q = a + tau * e
        found.append((float((x - q) @ (x - q)), q))
    found.sort(key=lambda f: f[0])
    others = [d2 for d2, q in found[1:] if np.linalg.norm(q - found[0][1]) > 1e-9]
    return min(others, default=np.inf) - found[0][0]


def away_from_kinks(s, u):
    points = s.mission.polyline()[1]
    x = simulate(s, u)
    return min(nearest_margin(points, x[k, :s.p]) for k in range(1, s.horizon + 1)) > KINK_MARGIN


def controls(s, seed):
    rng = np.random.default_rng(seed)
    lo, hi = s.u_lower, s.u_upper
    return lo + (hi - lo) * rng.uniform(0.05, 0.95, lo.shape)


@pytest.mark.parametrize("model,p,seed", CASES)
def test_compiled_gradient_matches_casadi_ad_and_finite_differences(model, p, seed):
    s = polyline_scenario(model, p, seed)
    u = controls(s, seed)
    assert away_from_kinks(s, u)
    J, g, _ = gradient(s, u)
    np.testing.assert_allclose(J, evaluate_cost(s, u), rtol=COST_RTOL)
    g_ad = single_shooting(s).gradient(u)
    assert np.linalg.norm(g - g_ad) <= AD_RTOL * max(1.0, np.linalg.norm(g_ad))
    g_fd = np.zeros_like(u)
    for idx in np.ndindex(*u.shape):
        h = STEP * max(1.0, abs(u[idx]))
        up, down = u.copy(), u.copy()
        up[idx] += h
        down[idx] -= h
        g_fd[idx] = (evaluate_cost(s, up) - evaluate_cost(s, down)) / (2 * h)
    assert np.linalg.norm(g - g_fd) <= FD_RTOL * max(np.linalg.norm(g_fd), 1e-12)


@pytest.mark.parametrize("model", sorted(MODELS))
def test_the_desired_motion_follows_the_polyline_as_the_reference_does(model):
    s = polyline_scenario(model, 2, 1)
    u_ref, _ = desired_motion(s, parameter_values(s))
    np.testing.assert_allclose(initial_controls(s), u_ref, atol=1e-12)


def test_the_single_integrator_guess_is_the_velocity_of_x_d():
    s = polyline_scenario("single_integrator", 2, 0)
    times, points = s.mission.polyline()
    x = simulate(s, initial_controls(s))
    # unclipped by the box (|v| = v_d < u_max), it moves exactly along x_d from x_d(0) = x(0)
    assert np.all(np.abs(initial_controls(s)) < s.u_upper)
    x_d = np.array([[np.interp(k * s.dt, times, points[:, i]) for i in range(2)] for k in range(s.horizon + 1)])
    np.testing.assert_allclose(x[:, :2] - x[0, :2], x_d - x_d[0], atol=1e-12)


@pytest.mark.parametrize("model", sorted(MODELS))
def test_a_straight_polyline_compiles_to_the_default_trajectory(model):
    """Known answer: the axis-1 trajectory written as a straight polyline reaching past both
    ends gives the compiled J and gradient of the default Mission 2 to rounding."""
    from ocp import Mission
    s = random_scenario(12, model=model, mission="follow_trajectory", p=2, n_obstacles=1, horizon=7)
    m, span = s.mission, 500.0
    rows = ((-span, m.trajectory_start - m.desired_speed * span, 0.0),
            (span, m.trajectory_start + m.desired_speed * span, 0.0))
    line = s.replace(mission=Mission("follow_trajectory", None, m.weights, control_weight=m.control_weight,
                                     waypoints=rows))
    u = controls(s, 4)
    J, g, _ = gradient(s, u)
    J_line, g_line, _ = gradient(line, u)
    np.testing.assert_allclose(J_line, J, rtol=COST_RTOL)
    np.testing.assert_allclose(g_line, g, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(initial_controls(line), initial_controls(s), atol=1e-12)
