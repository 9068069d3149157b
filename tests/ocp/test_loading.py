"""Scenario files: every bundled one loads; every bad-input path of SPEC §5 names key and file."""
import math

import pytest

from ocp import ScenarioError, bundled_scenarios, load_bundled, load_scenario

GOOD = """
name = "t"
horizon = 5
dt = 1.0
[vehicle]
model = "single_integrator"
x0 = [0.0, 0.0]
u_min = [-2.0, -2.0]
u_max = [2.0, 2.0]
[mission]
type = "reach_point"
desired_speed = 2.0
weights = [0.02]
target = [10.0, 0.0]
[[obstacles]]
shape = "ellipse"
center = [3.0, 1.0]
velocity = [0.0, -0.5]
radii = [1.5, 1.0]
[[obstacles]]
shape = "wall"
normal = [0.0, -1.0]
offset = -5.0
"""


def write(tmp_path, text):
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


def test_every_bundled_scenario_loads():
    names = bundled_scenarios()
    expected = {"fig1", "fig2a", "fig2b", "fig3"} | {f"table1-{s}-{n}" for s in ("easy", "complex") for n in range(1, 6)}
    assert expected <= set(names)
    for name in names:
        s = load_bundled(name)
        assert s.name == name
        assert s.dt == 1.0


def test_good_file_round_trip(tmp_path):
    s = load_scenario(write(tmp_path, GOOD))
    assert s.horizon == 5 and s.p == 2
    assert s.mission.smoothing == pytest.approx(2.0)  # default eps = v_d T
    assert s.obstacles[0].radii == (1.5, 1.0)
    assert s.obstacles[1].is_wall and s.obstacles[1].scale == 1.0


def test_disc_radius_expands_to_radii(tmp_path):
    text = GOOD.replace('shape = "ellipse"', 'shape = "disc"').replace("radii = [1.5, 1.0]", "radius = 1.2")
    assert load_scenario(write(tmp_path, text)).obstacles[0].radii == (1.2, 1.2)


# (replacement in the good file, key the error must name, words it must contain)
BAD = [
    ('horizon = 5', 'horizon = 5\ncolour = "red"', "colour", "unknown key"),
    ('target = [10.0, 0.0]', 'target = [10.0, 0.0]\nspeed = 1.0', "mission.speed", "unknown key"),
    ('radii = [1.5, 1.0]', 'radii = [1.5, 1.0]\nmass = 3.0', r"obstacles\[0\].mass", "unknown key"),
    ('horizon = 5', 'horizon = "5"', "horizon", "integer"),
    ('horizon = 5', 'horizon = 2.5', "horizon", "integer"),
    ('dt = 1.0', 'dt = "fast"', "dt", "number"),
    ('x0 = [0.0, 0.0]', 'x0 = [0.0, "a"]', "vehicle.x0", "list of numbers"),
    ('x0 = [0.0, 0.0]', 'x0 = 0.0', "vehicle.x0", "list of numbers"),
    ('desired_speed = 2.0', 'desired_speed = true', "mission.desired_speed", "number"),
    ('dt = 1.0', 'dt = nan', "dt", "finite"),
    ('dt = 1.0', 'dt = inf', "dt", "finite"),
    ('u_max = [2.0, 2.0]', 'u_max = [2.0, inf]', "vehicle.u_max", "finite"),
    ('center = [3.0, 1.0]', 'center = [nan, 1.0]', r"obstacles\[0\].center", "finite"),
    ('u_min = [-2.0, -2.0]', 'u_min = [-2.0, 3.0]', "vehicle.u_min", "u_min"),
    ('radii = [1.5, 1.0]', 'radii = [1.5, 0.0]', r"obstacles\[0\].radii", "> 0"),
    ('radii = [1.5, 1.0]', 'radii = [-1.5, 1.0]', r"obstacles\[0\].radii", "> 0"),
    ('horizon = 5', 'horizon = 0', "horizon", ">= 1"),
    ('horizon = 5', 'horizon = -3', "horizon", ">= 1"),
    ('dt = 1.0', 'dt = 0.0', "dt", "> 0"),
    ('dt = 1.0', 'dt = -0.5', "dt", "> 0"),
    ('u_max = [2.0, 2.0]', 'u_max = [2.0, 2.0, 2.0]', "vehicle.u_max", "space dimension"),
    ('target = [10.0, 0.0]', 'target = [10.0, 0.0, 1.0]', "mission.target", "space dimension"),
    ('center = [3.0, 1.0]', 'center = [3.0, 1.0, 0.0]', r"obstacles\[0\].center", "space dimension"),
    ('shape = "ellipse"', 'shape = "ellipsoid"', r"obstacles\[0\].shape", "p = 3"),
    ('shape = "ellipse"', 'shape = "blob"', r"obstacles\[0\].shape", "unknown shape"),
    ('model = "single_integrator"', 'model = "hovercraft"', "vehicle.model", "unknown model"),
    ('type = "reach_point"', 'type = "hover"', "mission.type", "unknown mission"),
    ('target = [10.0, 0.0]', '', "mission.target", "required"),
    ('weights = [0.02]', 'weights = [0.02, 0.02]', "mission.weights", "takes 1"),
    ('weights = [0.02]', 'weights = [-0.02]', "mission.weights", "> 0"),
    ('offset = -5.0', 'offset = -5.0\nscale = 0.0', r"obstacles\[1\].scale", "> 0"),
    ('normal = [0.0, -1.0]', 'normal = [0.0, -2.0]', r"obstacles\[1\].normal", "unit vector"),
    ('model = "single_integrator"', 'model = "single_integrator"\nv0 = [0.0, 0.0]', "vehicle.v0", "only for"),
    ('horizon = 5', 'horizon = 1000000', "horizon", "at most"),
    ('u_max = [2.0, 2.0]', 'u_max = [2.0, 2.0]\nv_max = [1.0, 1.0]', "vehicle.v_max", "speed state"),
    ('[mission]', '[missions]', "missions", "unknown key"),
    ('dt = 1.0', 'dt = 1.0\n[closed_loop]\nsteps = 0', "closed_loop.steps", ">= 1"),
    ('dt = 1.0', 'dt = 1.0\n[closed_loop]\nsteps = 2.5', "closed_loop.steps", "integer"),
    ('dt = 1.0', 'dt = 1.0\n[closed_loop]\nreplan_every = 6', "closed_loop.replan_every", "cannot exceed"),
    ('dt = 1.0', 'dt = 1.0\n[closed_loop]\nkappa = 2', "closed_loop.kappa", "unknown key"),
    ('dt = 1.0', 'dt = 1.0\nclosed_loop = 3', "closed_loop", "table"),
    ('radii = [1.5, 1.0]', 'radii = [1.5, 1.0]\nappear = -1', r"obstacles\[0\].appear", ">= 0"),
    ('radii = [1.5, 1.0]', 'radii = [1.5, 1.0]\nappear = 1.5', r"obstacles\[0\].appear", "integer"),
    ('target = [10.0, 0.0]', 'target = [10.0, 0.0]\ntrajectory_start = 1.0', "mission.trajectory_start", "only for follow_trajectory"),
]


@pytest.mark.parametrize("old,new,key,words", BAD, ids=[f"{b[2]}-{i}" for i, b in enumerate(BAD)])
def test_bad_input_names_key_and_file(tmp_path, old, new, key, words):
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError, match=rf"key '{key}'.*{words}") as info:
        load_scenario(path)
    assert str(path) in str(info.value)
    assert "\n" not in str(info.value)


def test_missing_required_table(tmp_path):
    text = GOOD.split("[mission]")[0]
    with pytest.raises(ScenarioError, match="key 'mission': is required"):
        load_scenario(write(tmp_path, text))


def test_toml_syntax_error_names_file(tmp_path):
    path = write(tmp_path, GOOD + "\nthis is not toml")
    with pytest.raises(ScenarioError, match="not valid TOML") as info:
        load_scenario(path)
    assert str(path) in str(info.value)


def test_missing_file_is_a_scenario_error(tmp_path):
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "absent.toml")


def test_double_integrator_defaults_v0_to_rest(tmp_path):
    text = GOOD.replace('"single_integrator"', '"double_integrator"')
    s = load_scenario(write(tmp_path, text))
    assert s.vehicle.v0 == (0.0, 0.0) and s.state_dim == 4
    assert math.isclose(s.initial_state[0], 0.0)


def test_closed_loop_keys_load(tmp_path):
    text = GOOD.replace("dt = 1.0", "dt = 1.0\n[closed_loop]\nsteps = 12\nreplan_every = 2", 1)
    text = text.replace("radii = [1.5, 1.0]", "radii = [1.5, 1.0]\nappear = 3", 1)
    s = load_scenario(write(tmp_path, text))
    assert (s.closed_loop.steps, s.closed_loop.replan_every) == (12, 2)
    assert s.obstacles[0].appear == 3 and s.obstacles[1].appear == 0
    assert load_scenario(write(tmp_path, GOOD)).closed_loop.steps == 5  # default: the horizon


def test_trajectory_start_defaults_to_x0(tmp_path):
    text = GOOD.replace('type = "reach_point"', 'type = "follow_trajectory"').replace(
        "weights = [0.02]", "weights = [0.02, 0.02]").replace("target = [10.0, 0.0]", "")
    text = text.replace("x0 = [0.0, 0.0]", "x0 = [4.0, 0.0]")
    assert load_scenario(write(tmp_path, text)).mission.trajectory_start == 4.0
    shifted = text.replace("desired_speed = 2.0", "desired_speed = 2.0\ntrajectory_start = -1.5")
    assert load_scenario(write(tmp_path, shifted)).mission.trajectory_start == -1.5


DOUBLE = GOOD.replace('model = "single_integrator"', 'model = "double_integrator"')


@pytest.mark.parametrize("extra,key,words", [
    ("v_min = [-1.0, 2.0]\nv_max = [1.0, 1.0]", "vehicle.v_min", "v_min"),
    ("v_max = [1.0, 1.0, 1.0]", "vehicle.v_max", "space dimension"),
    ("v_max = [1.0, inf]", "vehicle.v_max", "finite"),
    ("v_max = [1.0, 1.0]\nspeed_penalty = 0.0", "vehicle.speed_penalty", "> 0"),
])
def test_bad_speed_limits_name_key_and_file(tmp_path, extra, key, words):
    path = write(tmp_path, DOUBLE.replace("u_max = [2.0, 2.0]", "u_max = [2.0, 2.0]\n" + extra, 1))
    with pytest.raises(ScenarioError, match=rf"key '{key}'.*{words}"):
        load_scenario(path)


def test_speed_limits_load_with_open_sides(tmp_path):
    s = load_scenario(write(tmp_path, DOUBLE.replace("u_max = [2.0, 2.0]", "u_max = [2.0, 2.0]\nv_max = [1.5, 0.5]", 1)))
    lower, upper = s.vehicle.speed_limits()
    assert list(upper) == [1.5, 0.5] and all(lower == -math.inf) and s.vehicle.speed_penalty == 10.0
