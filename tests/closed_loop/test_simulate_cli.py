"""`ocp-verify simulate`: files written, exit codes, one-line errors."""
import json

import pandas as pd
import pytest

from verification.cli import main


def test_simulate_writes_trajectory_metrics_and_figure(tmp_path, capsys):
    code = main(["simulate", "fig3", "--solver", "paper", "--solver", "ipopt", "--steps", "20", "--out", str(tmp_path)])
    assert code == 0
    for solver in ("paper", "ipopt"):
        frame = pd.read_csv(tmp_path / f"fig3-{solver}-trajectory.csv")
        assert len(frame) == 21 and {"x1", "x2", "u1", "obs0_gamma", "status"} <= set(frame.columns)
        m = json.loads((tmp_path / f"fig3-{solver}-metrics.json").read_text())
        assert m["steps"] == 20 and m["collision"] is False and m["solves"] == 20
    assert (tmp_path / "fig3-closed-loop.png").stat().st_size > 10_000
    assert "collision no" in capsys.readouterr().out


def test_simulate_exits_1_on_a_collision(tmp_path):
    code = main(["simulate", "fig1", "--solver", "tests.closed_loop.plugins:straight_ahead", "--out", str(tmp_path)])
    assert code == 1
    m = json.loads((tmp_path / "fig1-tests.closed_loop.plugins_straight_ahead-metrics.json").read_text())
    assert m["collision"] and m["collision_steps"]


def test_simulate_with_budget_and_random_motion(tmp_path):
    code = main(["simulate", "fig2a", "--budget-ms", "0.001", "--random-motion", "3", "--steps", "10",
                 "--out", str(tmp_path)])
    m = json.loads((tmp_path / "fig2a-paper-metrics.json").read_text())
    assert m["budget_s"] == pytest.approx(1e-6) and m["budget_hits"] >= 1 and m["fallbacks"] == 0
    assert code in (0, 1) and m["collision"] == (code == 1)


@pytest.mark.parametrize("args,words", [
    (["--budget-ms", "0"], "--budget-ms"),
    (["--budget-ms", "nan"], "--budget-ms"),
    (["--steps", "0"], "--steps"),
    (["--replan-every", "99"], "--replan-every 99"),
    (["--solver", "nosuchmodule:fn"], "nosuchmodule"),
])
def test_simulate_bad_arguments_are_one_line_errors(tmp_path, capsys, args, words):
    assert main(["simulate", "fig1", "--out", str(tmp_path)] + args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert words in err[-1] and err[-1].startswith("ocp-verify: error:")


def test_simulate_bad_scenario_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("horizon = 0\n")
    assert main(["simulate", str(bad), "--out", str(tmp_path)]) == 2
    assert str(bad) in capsys.readouterr().err


def test_the_closest_approach_says_none_when_no_obstacle_was_in_range():
    from verification.cli import _min_gamma
    assert _min_gamma(float("nan")) == "none (no obstacle)" and _min_gamma(0.25) == "0.250"


def test_a_solver_name_too_long_for_the_run_files_is_a_usage_error_before_the_run(tmp_path, capsys):
    from verification.cli import main
    assert main(["simulate", "fig3", "--solver", "m" * 260 + ":solve", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "would exceed 255 bytes" in err[0] and not (tmp_path / "o").exists()
