"""The planted faults of `verification.faults`: each caught by the check that must catch it,
the correct solver by none."""
import numpy as np
import pandas as pd
import pytest

from nlp_reference.symbolic import single_shooting
from verification.cli import main
from verification.faults import FAULTS, _costate_gradient, fault_scenarios

MODEL_FAULTS = [dict(transpose_fx=True), dict(drop_heading=True)]


def test_every_planted_fault_is_caught_by_its_check(tmp_path, fast_config_file):
    # one timed repeat (the first solve and one perturbed copy): enough for the timing faults,
    # whose every new input is late; `make verify` runs the catalogue with the default five
    assert main(["faults", "--out", str(tmp_path), "--jobs", "2", "--config", fast_config_file]) == 0
    table = pd.read_csv(tmp_path / "fault_catalogue.csv", keep_default_na=False).set_index("solver")
    assert table.loc["correct", "verdict"] == "clean"
    # audit 24 F6: the descent the gradient faults are planted in converges everywhere without them
    assert table.loc["descent_correct", "verdict"] == "clean" and table.loc["descent_correct", "kkt_paper"] == "0/7"
    # the model faults change the gradient on the unicycle only (f_x symmetric, no heading elsewhere)
    assert table.loc["jacobian_transposed", "kkt_paper"] == "1/7" and table.loc["heading_dropped", "kkt_paper"] == "1/7"
    for fault in FAULTS:
        row = table.loc[fault.name]
        assert row["verdict"] == "caught" and row["must_catch"] == fault.expected_check
        assert not row[fault.expected_check].startswith("0/")
    assert "every fault caught" in (tmp_path / "fault_catalogue.md").read_text()
    # the closed-loop fault runs as a controller on the closed-loop scenario only, the correct
    # solver on every scenario: each check's cell counts the scenarios it ran on
    assert table.loc["replays_plan", "kkt_paper"] == "-" and table.loc["replays_plan", "closed_loop_safety"] == "0/1"
    assert table.loc["correct", "closed_loop_plans"] == "0/1" and table.loc["correct", "kkt_paper"].endswith("/7")
    # a fault whose answers are its control's (a no-op fault) is MISSED, not "caught" where the control
    # itself fails a check (audit 24 F6): the rows of descent_correct relabelled as jacobian_transposed
    from verification.catalogue import catch_table
    from verification.tables import normalize
    frame = normalize(pd.read_csv(tmp_path / "fault_catalogue_rows.csv"))
    plugin = "verification.faults:{}"
    fault = frame["solver"] == plugin.format("jacobian_transposed")
    control = frame[frame["solver"] == plugin.format("descent_correct")].copy()
    control["index"] = control["index"] + 100_000             # tasks of its own
    control.loc[control["solver"] != "both", "solver"] = plugin.format("jacobian_transposed")
    edited = pd.concat([frame[~frame["index"].isin(set(frame[fault]["index"]))], control], ignore_index=True)
    noop = catch_table(edited).set_index("solver")
    assert noop.loc["jacobian_transposed", "verdict"] == "MISSED" and noop.loc["jacobian_transposed", "kkt_paper"] == "0/7"
    # and where the control fails a check too (the old steepest descent's max_iter), the no-op fault's
    # same failure there is not a catch
    pg = (edited["scenario"] == "fig2a") & (edited["check"] == "kkt_paper") & (edited["quantity"] == "pg_inf")
    pg &= edited["solver"].isin([plugin.format("descent_correct"), plugin.format("jacobian_transposed")])
    assert pg.sum() == 2
    edited.loc[pg, "value"] = 10 * edited.loc[pg, "tolerance"]
    edited.loc[pg, "passed"] = False
    noop = catch_table(edited).set_index("solver")
    assert noop.loc["jacobian_transposed", "verdict"] == "MISSED" and noop.loc["jacobian_transposed", "kkt_paper"] == "0/7"
    assert noop.loc["descent_correct", "verdict"].startswith("FALSE ALARM")


@pytest.mark.parametrize("fault", MODEL_FAULTS, ids=["jacobian_transposed", "heading_dropped"])
def test_model_faults_are_wrong_on_the_unicycle_and_harmless_without_a_heading(fault):
    unicycle = next(s for s in fault_scenarios() if s.vehicle.model == "unicycle")
    linear = next(s for s in fault_scenarios() if s.name == "fault-at-bounds")
    for s, wrong in ((unicycle, True), (linear, False)):
        u = np.random.default_rng(0).uniform(s.u_lower, s.u_upper)
        exact = single_shooting(s).gradient(u)
        np.testing.assert_allclose(_costate_gradient(s, u, 1.0), exact, atol=1e-10)    # the unfaulted recursion
        error = np.max(np.abs(_costate_gradient(s, u, 1.0, **fault) - exact))
        assert (error > 1e-3) if wrong else (error < 1e-10)

