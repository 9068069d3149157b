"""Mission 2 along a polyline (SPEC §1.4 extension): the waypoint keys load and every bad input
names key and file; x_d and d[x] have their known answers; a straight polyline costs exactly
what the default axis-1 trajectory costs."""
import math

import numpy as np
import pytest

from ocp import Mission, Scenario, ScenarioError, Vehicle, evaluate_cost, load_scenario
from ocp import trajectory
from ocp.random_scenarios import NONLINEAR_MODEL_NAMES, random_scenario

STRAIGHT_RTOL = 1e-12   # straight polyline against the axis-1 default: the same J up to rounding

GOOD = """
name = "poly"
horizon = 6
dt = 1.0
[vehicle]
model = "unicycle"
x0 = [0.0, 0.0]
heading0 = 0.2
u_min = [0.0, -1.0]
u_max = [2.5, 1.0]
[mission]
type = "follow_trajectory"
weights = [0.02, 0.05]
waypoints = [[0.0, 0.0, 0.0], [3.0, 6.0, 0.0], [6.0, 6.0, 6.0]]
"""


def write(tmp_path, text):
    path = tmp_path / "poly.toml"
    path.write_text(text)
    return path


def test_waypoints_load(tmp_path):
    s = load_scenario(write(tmp_path, GOOD))
    assert s.mission.waypoints == ((0.0, 0.0, 0.0), (3.0, 6.0, 0.0), (6.0, 6.0, 6.0))
    assert s.mission.desired_speed is None and s.mission.trajectory_start is None
    assert s.structure[1] == ("follow_trajectory", 3)
    times, points = s.mission.polyline()
    np.testing.assert_array_equal(times, [0.0, 3.0, 6.0])
    assert points.shape == (3, 2)


WP = "waypoints = [[0.0, 0.0, 0.0], [3.0, 6.0, 0.0], [6.0, 6.0, 6.0]]"
BAD = [
    (WP, "waypoints = [[0.0, 0.0, 0.0]]", "mission.waypoints", "at least 2 points"),
    (WP, "waypoints = [[0.0, 0.0, 0.0], [0.0, 6.0, 0.0]]", r"mission.waypoints\[1\]", "strictly increase"),
    (WP, "waypoints = [[4.0, 0.0, 0.0], [3.0, 6.0, 0.0]]", r"mission.waypoints\[1\]", "strictly increase"),
    (WP, "waypoints = [[0.0, 0.0, 0.0, 1.0], [3.0, 6.0, 0.0, 1.0]]", "mission.waypoints", r"expected 3 numbers each \(p = 2\)"),
    (WP, "waypoints = [[0.0, 0.0, 0.0], [3.0, 6.0]]", r"mission.waypoints\[1\]", "like the first"),
    (WP, "waypoints = [[0.0, nan, 0.0], [3.0, 6.0, 0.0]]", r"mission.waypoints\[0\]", "finite"),
    (WP, "waypoints = [[0.0, 0.0, inf], [3.0, 6.0, 0.0]]", r"mission.waypoints\[0\]", "finite"),
    (WP, 'waypoints = [[0.0, "a", 0.0], [3.0, 6.0, 0.0]]', r"mission.waypoints\[0\]", r"point \[t, x1"),
    (WP, "waypoints = [0.0, 3.0]", r"mission.waypoints\[0\]", r"point \[t, x1"),
    (WP, "waypoints = 3.0", "mission.waypoints", "list of at most 1000 points"),
    (WP, WP + "\ndesired_speed = 2.0", "mission.desired_speed", "not used with mission.waypoints"),
    (WP, WP + "\ntrajectory_start = 1.0", "mission.trajectory_start", "not used with mission.waypoints"),
    (WP, "", "mission.desired_speed", "is required"),
    ('type = "follow_trajectory"', 'type = "move_along_axis"', "mission.waypoints", "only for follow_trajectory"),
]


@pytest.mark.parametrize("old,new,key,words", BAD, ids=[f"{i}" for i in range(len(BAD))])
def test_bad_waypoints_name_key_and_file(tmp_path, old, new, key, words):
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError, match=rf"key '{key}'.*{words}") as info:
        load_scenario(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


def test_desired_position_interpolates_and_holds_the_ends(tmp_path):
    m = load_scenario(write(tmp_path, GOOD)).mission
    for t, want in [(-5.0, (0, 0)), (0.0, (0, 0)), (1.5, (3, 0)), (3.0, (6, 0)), (4.5, (6, 3)),
                    (6.0, (6, 6)), (60.0, (6, 6))]:
        np.testing.assert_allclose(trajectory.desired_position(m, 2, t), want, atol=1e-15)


def test_distance_is_to_the_nearest_segment(tmp_path):
    m = load_scenario(write(tmp_path, GOOD)).mission
    for x, d in [((3.0, -2.0), 2.0), ((8.0, 3.0), 2.0), ((-3.0, -4.0), 5.0), ((6.0, 9.0), 3.0),
                 ((5.0, 1.0), 1.0), ((7.0, -1.0), math.sqrt(2.0))]:
        assert math.sqrt(trajectory.distance_sq(m, np.array(x))) == pytest.approx(d, abs=1e-14)


def test_a_repeated_point_is_a_zero_length_segment():
    m = Mission("follow_trajectory", None, (0.02, 0.02), waypoints=((0, 0, 0), (2, 0, 0), (4, 0, 0), (6, 4, 0)))
    assert trajectory.distance_sq(m, np.array([1.0, 3.0])) == pytest.approx(9.0)
    assert trajectory.distance_sq(m, np.array([-1.0, 1.0])) == pytest.approx(2.0)
    np.testing.assert_allclose(trajectory.desired_position(m, 2, 3.0), (0.0, 0.0))


def straight(scenario: Scenario) -> Scenario:
    """The scenario's axis-1 trajectory as a straight polyline reaching far past both ends."""
    m, span = scenario.mission, 1000.0
    x_start, v_d = m.trajectory_start, m.desired_speed
    rows = ((-span, x_start - v_d * span) + (0.0,) * (scenario.p - 1),
            (span, x_start + v_d * span) + (0.0,) * (scenario.p - 1))
    return scenario.replace(mission=Mission("follow_trajectory", None, m.weights, control_weight=m.control_weight,
                                            waypoints=rows))


@pytest.mark.parametrize("model,p", [("single_integrator", 2), ("double_integrator", 3)]
                         + [(name, 2) for name in NONLINEAR_MODEL_NAMES])
def test_a_straight_polyline_costs_the_default_trajectory(model, p):
    s = random_scenario(77, model=model, mission="follow_trajectory", p=p, n_obstacles=2, horizon=10)
    u = np.random.default_rng(3).uniform(s.u_lower, s.u_upper)
    np.testing.assert_allclose(evaluate_cost(straight(s), u), evaluate_cost(s, u), rtol=STRAIGHT_RTOL)


def test_a_polyline_mission_is_not_convex():
    v = Vehicle("single_integrator", (0.0, 0.0), (-2.0, -2.0), (2.0, 2.0))
    s = Scenario("s", 5, 1.0, v, Mission("follow_trajectory", 2.0, (0.02, 0.02)))
    assert s.is_convex and not straight(s).is_convex


def test_too_many_waypoints_is_one_line_error(tmp_path):
    many = ", ".join(f"[{i}.0, {i}.0, 0.0]" for i in range(1001))
    path = write(tmp_path, GOOD.replace(WP, f"waypoints = [{many}]"))
    with pytest.raises(ScenarioError, match=r"key 'mission.waypoints'.*at most 1000 points") as info:
        load_scenario(path)
    assert str(path) in str(info.value)
