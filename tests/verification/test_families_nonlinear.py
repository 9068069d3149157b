"""The families of issue 13: `nonlinear` (every model of SPEC §1.1b, Missions 1-3, 1-5 obstacles,
both heading signs) and `closed_loop_unicycle`."""
import collections

from verification.families import FAMILIES, SUITES, suite_scenarios


def test_nonlinear_family_covers_models_missions_obstacles_and_heading_signs():
    assert 30 <= SUITES["default"]["nonlinear"] <= 36 and SUITES["full"]["nonlinear"] >= 30
    scenarios = [s for _f, s in suite_scenarios("default", families=["nonlinear"])]
    assert len(scenarios) == SUITES["default"]["nonlinear"]
    kinds = collections.Counter((s.vehicle.model, s.mission.type) for s in scenarios)
    assert len(kinds) == 9                                  # 3 models x 3 missions
    moving = {sum(not o.is_wall for o in s.obstacles) for s in scenarios}
    assert moving == {1, 2, 3, 4, 5}
    for model in ("unicycle", "unicycle_acc", "bicycle"):
        signs = {s.vehicle.heading0 > 0 for s in scenarios if s.vehicle.model == model}
        assert signs == {True, False}


def test_nonlinear_family_has_polyline_mission2_for_every_model():
    scenarios = [s for _f, s in suite_scenarios("default", families=["nonlinear"])]
    bent = [s for s in scenarios if s.mission.waypoints is not None]
    assert {s.vehicle.model for s in bent} == {"unicycle", "unicycle_acc", "bicycle"}
    assert {len(s.mission.waypoints) for s in bent} >= {3, 4}
    assert any(s.mission.type == "follow_trajectory" and s.mission.waypoints is None for s in scenarios)
    assert all(s.name.startswith("nl-") and "-poly-" in s.name for s in bent)


def test_closed_loop_unicycle_family_is_closed_loop_and_unicycle():
    scenarios = FAMILIES["closed_loop_unicycle"](3, 0)
    assert all(s.vehicle.model == "unicycle" and s.closed_loop.steps == 20 for s in scenarios)
    assert any(o.motion for s in scenarios for o in s.obstacles)
