"""The nonlinear vehicle models of SPEC §1.1b: loading, bad input, and the three codings of each
model (NumPy, compiled, CasADi) against each other."""
import math

import numpy as np
import pytest

from ocp import ScenarioError, evaluate_cost, scenario_from_dict
from ocp.models import MODELS
from ocp.random_scenarios import NONLINEAR_MODEL_NAMES, random_scenario

RTOL = 1e-12


def _doc(model="unicycle", **vehicle):
    v = {"model": model, "x0": [0.0, 0.0], "u_min": [0.0, -1.0], "u_max": [2.0, 1.0]}
    v.update(vehicle)
    return {"name": "t", "horizon": 5, "dt": 1.0, "vehicle": v,
            "mission": {"type": "move_along_axis", "desired_speed": 2.0, "weights": [0.02, 0.02]}}


def test_heading_and_speed_state_enter_x0():
    s = scenario_from_dict(_doc(heading0=0.4))
    np.testing.assert_array_equal(s.initial_state, [0.0, 0.0, 0.4])
    assert (s.state_dim, s.control_dim) == (3, 2)
    s = scenario_from_dict(_doc("unicycle_acc", heading0=-0.3, speed0=1.5))
    np.testing.assert_array_equal(s.initial_state, [0.0, 0.0, -0.3, 1.5])
    s = scenario_from_dict(_doc("bicycle", wheelbase=2.5))
    assert s.vehicle.heading0 == 0.0 and s.model.params(s.vehicle) == (2.5,)
    assert not s.is_convex   # a nonlinear model is never convex (SPEC §1.1b)


@pytest.mark.parametrize("model, vehicle, key, match", [
    ("single_integrator", {"heading0": 0.1}, "vehicle.heading0", "only for models with a heading"),
    ("double_integrator", {"u_min": [-1.0, -1.0], "speed0": 1.0}, "vehicle.speed0", "only for"),
    ("unicycle", {"v0": [0.0, 0.0]}, "vehicle.v0", "only for"),
    ("unicycle", {"wheelbase": 2.0}, "vehicle.wheelbase", "only for"),
    ("bicycle", {"wheelbase": 0.0}, "vehicle.wheelbase", "must be > 0"),
    ("bicycle", {"wheelbase": -1.0}, "vehicle.wheelbase", "must be > 0"),
    ("bicycle", {}, "vehicle.wheelbase", "is required"),
    ("bicycle", {"wheelbase": 2.0, "u_max": [2.0, math.pi / 2]}, "vehicle.u_max", "< π/2"),
    ("bicycle", {"wheelbase": 2.0, "u_min": [0.0, -2.0]}, "vehicle.u_min", "< π/2"),
    ("unicycle", {"x0": [0.0, 0.0, 0.0], "u_min": [0.0, -1.0], "u_max": [2.0, 1.0]}, "vehicle.x0", "p in"),
    ("unicycle", {"u_max": [2.0, 1.0, 1.0]}, "vehicle.u_max", "control dimension"),
    ("unicycle", {"v_max": [1.0]}, "vehicle.v_max", "speed state"),
    ("unicycle_acc", {"v_max": [1.0, 1.0]}, "vehicle.v_max", "speed states"),
])
def test_bad_model_input_names_key_and_file(tmp_path, model, vehicle, key, match):
    from ocp import load_scenario
    path = _write(tmp_path, _doc(model, **vehicle))
    with pytest.raises(ScenarioError, match=match) as err:
        load_scenario(path)
    text = str(err.value)
    assert err.value.key == key and path in text and "\n" not in text   # one line naming key and file


def _write(tmp_path, doc) -> str:
    lines = [f'name = "{doc["name"]}"', f'horizon = {doc["horizon"]}', f'dt = {doc["dt"]}', "[vehicle]"]
    for k, v in doc["vehicle"].items():
        lines.append(f"{k} = {v!r}".replace("'", '"'))
    lines.append("[mission]")
    for k, v in doc["mission"].items():
        lines.append(f"{k} = {v!r}".replace("'", '"'))
    path = tmp_path / "bad.toml"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.mark.parametrize("model", NONLINEAR_MODEL_NAMES)
@pytest.mark.parametrize("mission", ["move_along_axis", "follow_trajectory", "reach_point"])
def test_evaluator_equals_casadi_cost(model, mission):
    """The NumPy coding (evaluator) against the CasADi coding (reference) of the same model."""
    from nlp_reference import single_shooting
    s = random_scenario(11, model=model, mission=mission, n_obstacles=2, walls=True, horizon=7)
    rng = np.random.default_rng(5)
    shooting = single_shooting(s)
    for _ in range(3):
        u = rng.uniform(s.u_lower, s.u_upper)
        np.testing.assert_allclose(evaluate_cost(s, u), shooting.cost(u), rtol=RTOL)
        from ocp import simulate
        np.testing.assert_allclose(simulate(s, u), shooting.states(u), rtol=RTOL, atol=1e-12)


def test_unicycle_step_by_hand():
    m = MODELS["unicycle"]
    x = m.step(np.array([1.0, 2.0, math.pi / 2]), np.array([2.0, 0.5]), 0.5, ())
    np.testing.assert_allclose(x, [1.0, 3.0, math.pi / 2 + 0.25], atol=1e-15)
    b = MODELS["bicycle"]
    x = b.step(np.array([0.0, 0.0, 0.0]), np.array([2.0, math.pi / 4]), 1.0, (4.0,))
    np.testing.assert_allclose(x, [2.0, 0.0, 0.5], atol=1e-15)
    a = MODELS["unicycle_acc"]
    x = a.step(np.array([0.0, 0.0, 0.0, 1.0]), np.array([0.5, 0.2]), 2.0, ())
    np.testing.assert_allclose(x, [2.0, 0.0, 0.4, 2.0], atol=1e-15)
