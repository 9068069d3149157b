"""The rolling horizon controller in closed loop (Sec. IV, Figs. 1-3)."""
import math
from dataclasses import replace

import numpy as np
import pytest

from closed_loop import World, get_controller, metrics, plan_scenario, run_closed_loop, shifted
from closed_loop.metrics import ellipsoid_distance, segment_min_gamma
from ocp import Mission, MotionChange, Obstacle, Scenario, Vehicle, evaluate_cost, load_bundled
from ocp.evaluator import gamma_at

CONTROLLERS = ("paper", "ipopt")
STILL = 0.3        # "practically stands still" (issue 5)
AXIS_TOL = 0.1


@pytest.fixture(scope="module")
def runs():
    """Every paper figure run in closed loop with both controllers, once."""
    out = {}
    for name in ("fig1", "fig2a", "fig2b", "fig3"):
        for solver in CONTROLLERS:
            out[name, solver] = run_closed_loop(load_bundled(name), get_controller(solver), solver_name=solver)
    return out


@pytest.mark.parametrize("solver", CONTROLLERS)
@pytest.mark.parametrize("name", ["fig1", "fig2a", "fig2b", "fig3"])
def test_paper_figures_without_collision(runs, name, solver):
    m = metrics(runs[name, solver])
    assert not m["collision"] and not m["collision_between_samples"]
    assert m["min_gamma"] > 0.5                     # a clear margin, walls included (fig1)
    assert m["fallbacks"] == 0 and set(m["statuses"]) == {"converged"}


@pytest.mark.parametrize("solver", CONTROLLERS)
def test_fig3_waits_for_the_obstacles_then_reaches_the_target(runs, solver):
    run = runs["fig3", solver]
    speed = np.linalg.norm(run.u, axis=1)
    to_target = np.linalg.norm(run.x[:-1, :2] - np.array([16.0, 0.0]), axis=1)
    still = [k for k in range(run.steps - 1) if speed[k] < STILL and speed[k + 1] < STILL and to_target[k] > 5]
    assert still, f"never stood still away from the target; speeds {np.round(speed, 2)}"
    k = still[0]
    assert speed[:k].max() > 1.5                     # it was under way before
    # while it waits the obstacles cross its path: one above, one below, closing in
    ys = run.world.positions[k, :, 1]
    assert ys.min() < 0 < ys.max()
    assert speed[k + 2:].max() > 1.5                 # and then it goes on
    m = metrics(run)
    assert m["time_to_target"] <= run.steps and m["target_distance_final"] < 0.05


@pytest.mark.parametrize("solver", CONTROLLERS)
@pytest.mark.parametrize("name", ["fig2a", "fig2b"])
def test_fig2_returns_to_the_axis_after_the_obstacles(runs, name, solver):
    run = runs[name, solver]
    axis = np.abs(run.x[:, 1])
    assert axis.max() > 1.0                          # it did deviate
    last_close = max(int(np.nanargmin(np.abs(run.world.positions[:, j, 0] - run.x[:, 0])))
                     for j in range(len(run.scenario.obstacles)))
    assert np.all(axis[last_close + 5:] < AXIS_TOL), np.round(axis, 3)
    assert axis[-1] < AXIS_TOL


def test_the_controller_never_sees_the_future():
    s = load_bundled("fig1")
    changed_at = 12
    obstacles = list(s.obstacles)
    obstacles[3] = replace(obstacles[3], motion=obstacles[3].motion + (MotionChange(changed_at, (0.5, 1.5)),))
    control = get_controller("paper")
    a = run_closed_loop(s, control, solver_name="paper")
    b = run_closed_loop(s.replace(obstacles=tuple(obstacles)), control, solver_name="paper")
    before = [(pa, pb) for pa, pb in zip(a.plans, b.plans) if pa.k < changed_at]
    assert len(before) == changed_at
    for pa, pb in before:   # every plan made before the change is unchanged, bit for bit
        assert pa.scenario == pb.scenario
        np.testing.assert_array_equal(pa.u, pb.u)
    assert any(not np.array_equal(pa.u, pb.u) for pa, pb in zip(a.plans, b.plans) if pa.k >= changed_at)


def test_a_tiny_budget_still_gives_feasible_controls():
    s = load_bundled("fig1")
    run = run_closed_loop(s, get_controller("paper", budget_s=1e-6), solver_name="paper", budget_s=1e-6)
    m = metrics(run)
    assert m["steps"] == 30 and m["budget_hits"] >= 1
    assert m["fallbacks"] == 0                       # the anytime iterate is always usable
    lower, upper = np.array(s.vehicle.u_min), np.array(s.vehicle.u_max)
    assert np.all(run.u >= lower) and np.all(run.u <= upper) and np.all(np.isfinite(run.x))


def test_warm_start_is_the_shifted_plan():
    u = np.arange(10.0).reshape(5, 2)
    np.testing.assert_array_equal(shifted(u, 2), [[4, 5], [6, 7], [8, 9], [8, 9], [8, 9]])


def test_mission2_reference_stays_in_absolute_time():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    s = Scenario("free", 10, 1.0, vehicle, Mission("follow_trajectory", 2.0, (0.02, 0.02)))
    world = World(s, 20)
    later = plan_scenario(s, world, 7, np.array([11.0, 0.5]))
    assert later.mission.trajectory_start == 14.0 and later.vehicle.x0 == (11.0, 0.5)
    run = run_closed_loop(s, get_controller("paper"), solver_name="paper", steps=20)
    np.testing.assert_allclose(run.x[:, 0], 2.0 * np.arange(21), atol=1e-4)


def test_a_polyline_reference_stays_in_absolute_time():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-3.0, -3.0), (3.0, 3.0))
    waypoints = ((0.0, 0.0, 0.0), (6.0, 12.0, 0.0), (14.0, 12.0, 16.0))
    s = Scenario("bend", 8, 1.0, vehicle, Mission("follow_trajectory", None, (0.05, 0.05), waypoints=waypoints))
    later = plan_scenario(s, World(s, 14), 5, np.array([10.0, 0.5]))
    assert later.mission.waypoints == ((-5.0, 0.0, 0.0), (1.0, 12.0, 0.0), (9.0, 12.0, 16.0))
    run = run_closed_loop(s, get_controller("paper"), solver_name="paper", steps=14)
    x_d = np.array([[np.interp(k, [0, 6, 14], [0, 12, 12]), np.interp(k, [0, 6, 14], [0, 0, 16])] for k in range(15)])
    np.testing.assert_allclose(run.x, x_d, atol=0.3)   # it follows the bend in time (the corner is cut a little)
    m = metrics(run)
    assert m["trajectory_deviation_max"] < 0.3 and m["axis_distance_max"] < 0.3   # distance to the polyline


def test_replanning_every_kappa_steps_applies_kappa_controls():
    s = load_bundled("fig2a")
    run = run_closed_loop(s, get_controller("paper"), solver_name="paper", steps=20, replan_every=4)
    assert [p.k for p in run.plans] == [0, 4, 8, 12, 16]
    np.testing.assert_array_equal(run.u[4:8], run.plans[1].u[:4])


def test_blind_controller_collides_and_the_metrics_say_when():
    s = load_bundled("fig1")
    run = run_closed_loop(s, get_controller("tests.closed_loop.plugins:straight_ahead"), solver_name="blind")
    m = metrics(run)
    assert m["collision"] and m["min_gamma"] < 0
    k = m["collision_steps"][0]
    assert min(g for g in run.world.gamma(k, run.x[k, :2]) if not math.isnan(g)) <= 0


def test_a_crashing_controller_falls_back_and_the_run_completes():
    s = load_bundled("fig2a")
    run = run_closed_loop(s, get_controller("tests.closed_loop.plugins:raises"), solver_name="crash", steps=5)
    assert run.steps == 5 and all(p.fallback for p in run.plans)
    assert all(p.status == "error" and "planted crash" in p.message for p in run.plans)
    np.testing.assert_array_equal(run.u, 0.0)       # zero clipped to the box, then kept


def test_a_plan_its_solver_declares_failed_is_not_applied():
    # its u is the paper solver's, but a controller in the field would not trust it either
    s = load_bundled("fig2a")
    run = run_closed_loop(s, get_controller("tests.closed_loop.plugins:declares_failure"), solver_name="liar", steps=4)
    assert all(p.fallback and p.status == "numerical_error" for p in run.plans)
    assert all("the solver declared the plan failed (status numerical_error)" in p.message for p in run.plans)
    assert metrics(run)["fallbacks"] == len(run.plans)


def test_closed_loop_cost_of_a_free_run_is_the_open_loop_cost():
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    s = Scenario("free", 8, 1.0, vehicle, Mission("move_along_axis", 1.0, (0.02, 0.02)))
    run = run_closed_loop(s, get_controller("paper"), solver_name="paper", steps=8)
    assert metrics(run)["closed_loop_cost"] == pytest.approx(evaluate_cost(s, run.u), abs=1e-12)


@pytest.mark.parametrize("radii", [(2.0, 1.0), (1.0, 3.0), (1.5, 1.5)])
@pytest.mark.parametrize("r", [(3.0, 0.5), (0.3, -0.2), (-0.1, 2.5), (0.0, 0.2), (0.5, 0.0), (1.9, 0.0), (0.0, 0.0)])
def test_ellipse_distance_matches_a_dense_boundary(radii, r):
    theta = np.linspace(0, 2 * np.pi, 200001)
    boundary = np.stack([radii[0] * np.cos(theta), radii[1] * np.sin(theta)], axis=1)
    nearest = np.min(np.linalg.norm(boundary - np.array(r), axis=1))
    inside = (r[0] / radii[0]) ** 2 + (r[1] / radii[1]) ** 2 < 1
    assert ellipsoid_distance(np.array(r), np.array(radii)) == pytest.approx(-nearest if inside else nearest, abs=1e-6)


THIN = ((-5.0, 0.0), (0.3, 3.0))     # on the axis, 0.3 thick: the undeviated path's samples fall at x = -6, -4
ROUND = ((-5.0, 0.5), (1.5, 1.5))    # a disc the samples see, off the axis (no symmetric saddle)


def obstacle_on_the_way(obstacle) -> Scenario:
    """Mission 1 at 2 m/s from x = -10 with one immobile ellipse (centre, radii) ahead, 8 steps
    in closed loop (audit 15)."""
    vehicle = Vehicle("single_integrator", (-10.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    s = Scenario("thin", 10, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)),
                 (Obstacle("ellipse", obstacle[0], (0.0, 0.0), obstacle[1]),))
    return replace(s, closed_loop=replace(s.closed_loop, steps=8))


@pytest.mark.parametrize("solver", CONTROLLERS)
def test_a_step_over_a_thin_obstacle_is_a_crossing_though_no_sample_collides(solver):
    """Both controllers drive through the thin ellipse between k = 2 and 3 (the OCP penalises
    samples only): the metrics name the interval; around a disc the samples see they do not."""
    m = metrics(run_closed_loop(obstacle_on_the_way(THIN), get_controller(solver), solver_name=solver))
    assert not m["collision"] and m["collision_between_samples"]
    assert [(c["from_k"], c["to_k"], c["obstacle"]) for c in m["crossings"]] == [(2, 3, 0)]
    assert m["crossings"][0]["min_gamma"] < -0.9
    m = metrics(run_closed_loop(obstacle_on_the_way(ROUND), get_controller(solver), solver_name=solver))
    assert not m["collision"] and m["crossings"] == [] and not m["collision_between_samples"]


def test_the_smallest_gamma_between_samples_is_exact():
    """Against 20,001 points of each segment, for moving ellipses, ellipsoids and a wall."""
    rng = np.random.default_rng(3)
    a = np.linspace(0.0, 1.0, 20001)[:, None]
    for p in (2, 3) * 20:
        o = Obstacle("ellipsoid" if p == 3 else "ellipse", (0.0,) * p, (0.0,) * p, tuple(rng.uniform(0.1, 3.0, p)))
        x0, x1, c0, c1 = (rng.uniform(-4, 4, p) for _ in range(4))
        r = ((1 - a) * x0 + a * x1 - ((1 - a) * c0 + a * c1)) / np.asarray(o.radii)
        dense = float(np.min(np.sum(r * r, axis=1)) - 1.0)
        exact = segment_min_gamma(o, x0, x1, c0, c1)
        assert exact <= dense + 1e-12 and exact == pytest.approx(dense, abs=1e-6)
    wall = Obstacle("wall", normal=(0.0, 1.0), offset=-3.0)
    x0, x1 = np.array([0.0, 1.0]), np.array([2.0, -5.0])
    assert segment_min_gamma(wall, x0, x1) == min(gamma_at(wall, x0), gamma_at(wall, x1)) == -2.0
