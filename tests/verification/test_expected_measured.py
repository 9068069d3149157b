"""Expected failures written from a stored run (`verification.expected_measured`): the entries are
exactly the failing rows, bound to their quantity, status, scenario and value, and read back by
`load_expected`."""
import pytest

from verification.expected import classify, load_expected
from verification.expected_measured import main, measured, suite_fingerprints, to_toml


@pytest.fixture(scope="module")
def fingerprints(paper_reference):
    return suite_fingerprints(paper_reference[0])


def _planted(frame):
    """The paper suite's rows with one failing kkt_paper (pg_inf 100 x its tolerance) on fig3."""
    f = frame.copy()
    row = (f["scenario"] == "fig3") & (f["check"] == "kkt_paper") & (f["quantity"] == "pg_inf")
    assert row.sum() == 1
    f.loc[row, "value"] = 100 * f.loc[row, "tolerance"]
    f.loc[row, "passed"] = False
    return f


def test_a_clean_run_gives_no_entries(paper_reference, fingerprints):
    assert measured(paper_reference[1], fingerprints) == []


def test_the_planted_failure_is_the_one_entry_and_reads_back(paper_reference, fingerprints, tmp_path):
    frame = _planted(paper_reference[1])
    entries = measured(frame, fingerprints)
    assert [(e.scenario, e.check, e.role, e.quantity, e.status) for e in entries] == [
        ("fig3", "kkt_paper", "audited", "pg_inf", "converged")]
    assert 0.001 <= entries[0].at_most <= 0.001001         # the value measured, rounded up to 4 digits
    assert entries[0].fingerprint == fingerprints["fig3"] and len(entries[0].fingerprint) >= 12
    assert "pg_inf = 0.001 (tolerance 1e-05)" in entries[0].reason
    path = tmp_path / "expected.toml"
    path.write_text(to_toml(entries, ["a header", 'with "quotes" and \\ backslashes']))
    assert load_expected(path) == tuple(entries)
    assert {k: len(v) for k, v in classify(frame, load_expected(path)).items()} == {"failed": 1, "passed": 0, "exceeded": 0,
                                                                                "not_run": 0}


def test_an_entry_excuses_its_measured_failure_only(paper_reference, fingerprints):
    """Audit 24 F1: the entry of fig3's pg_inf excuses neither a larger value, nor another status of
    the solver, nor another failing quantity of the same check."""
    from verification.expected import expected_mask
    frame = _planted(paper_reference[1])
    entries = measured(frame, fingerprints)
    at = (frame["scenario"] == "fig3") & (frame["check"] == "kkt_paper")
    assert expected_mask(frame, entries)[at & (frame["quantity"] == "pg_inf")].all()
    larger = frame.copy()
    larger.loc[at & (larger["quantity"] == "pg_inf"), "value"] *= 10
    assert not expected_mask(larger, entries)[at].any()
    assert [e.check for e in classify(larger, entries)["exceeded"]] == ["kkt_paper"]
    relabelled = frame.copy()
    relabelled.loc[relabelled["scenario"] == "fig3", "status"] = "numerical_error"
    assert not expected_mask(relabelled, entries)[at].any()
    assert [e.check for e in classify(relabelled, entries)["exceeded"]] == ["kkt_paper"]
    other = frame.copy()
    bound = at & (other["quantity"] == "bound_violation")
    assert bound.sum() == 1
    other.loc[bound, ["value", "passed"]] = [97.9, False]
    assert not expected_mask(other, entries)[bound].any()
    assert expected_mask(other, entries)[at & (other["quantity"] == "pg_inf")].all()


def test_the_command_writes_toml_and_refuses_a_folder_without_rows(paper_reference, tmp_path, capsys):
    assert main([str(paper_reference[0])]) == 0
    assert capsys.readouterr().out.startswith("# Expected failures measured on a stored run")
    assert main([str(tmp_path)]) == 2
    assert str(tmp_path) in capsys.readouterr().err


def test_a_suite_row_is_written_with_its_quantity_and_a_bound_of_the_share_measured(paper_reference, fingerprints,
                                                                                   tmp_path):
    frame = paper_reference[1].copy()
    row = frame["check"] == "reference_coverage"
    frame.loc[row, ["value", "passed"]] = [3 / 14, False]
    entries = measured(frame, fingerprints)
    assert [(e.scenario, e.check, e.quantity, e.at_most) for e in entries] == [
        ("(suite)", "reference_coverage", "inconclusive_share", 0.2143)]
    path = tmp_path / "expected.toml"
    path.write_text(to_toml(entries, ["suite"]))
    assert load_expected(path) == tuple(entries)
    assert [e.check for e in classify(frame, entries)["failed"]] == ["reference_coverage"]
    frame.loc[row, "value"] = 5 / 14                   # more than measured: not excused
    assert [e.check for e in classify(frame, entries)["exceeded"]] == ["reference_coverage"]


def test_a_share_of_every_scenario_is_not_written_and_said(paper_reference, fingerprints, tmp_path):
    from verification.expected_measured import unexcusable
    frame = paper_reference[1].copy()
    row = frame["check"] == "reference_coverage"
    frame.loc[row, ["value", "passed"]] = [1.0, False]
    assert measured(frame, fingerprints) == []
    assert unexcusable(frame, fingerprints) == [
        "reference_coverage[inconclusive_share] of paper on (suite) = 1, a share of every scenario, which no entry may excuse"]


def test_a_late_solve_is_excused_within_room_for_the_load_and_no_more(paper_reference, fingerprints):
    """Review of audit 24, R2: a timing entry without a bound excused a 59 s solve by an entry
    measured at 3 s. A time's at_most is max(2 value, value + budget)."""
    frame = paper_reference[1].copy()
    row = (frame["scenario"] == "fig3") & (frame["check"] == "timing") & (frame["role"] == "audited") \
        & (frame["quantity"] == "first_solve_s")
    assert row.sum() == 1
    budget = float(frame.loc[row, "tolerance"].iloc[0])
    frame.loc[row, ["value", "passed"]] = [3 * budget, False]
    entries = measured(frame, fingerprints)
    assert [(e.quantity, e.at_most) for e in entries] == [("first_solve_s", 6 * budget)]
    assert [e.check for e in classify(frame, entries)["failed"]] == ["timing"]
    frame.loc[row, "value"] = 59.0 * budget
    assert [e.check for e in classify(frame, entries)["exceeded"]] == ["timing"]


def test_an_agreement_entry_excuses_its_class_only(paper_reference, fingerprints, tmp_path):
    """Review of audit 24, R3: the class row is 1 for every failing class, so an entry measured on
    reference_failed excused audited_failed too. It names its class."""
    frame = paper_reference[1].copy()
    row = (frame["scenario"] == "fig3") & (frame["check"] == "agreement") & (frame["quantity"] == "class")
    assert row.sum() == 1
    frame.loc[row, ["value", "passed", "detail"]] = [1.0, False, "reference_failed"]
    entries = measured(frame, fingerprints)
    assert [(e.check, e.agreement_class) for e in entries] == [("agreement", "reference_failed")]
    path = tmp_path / "class.toml"
    path.write_text(to_toml(entries, ["class"]))
    assert load_expected(path) == tuple(entries)
    assert [e.check for e in classify(frame, entries)["failed"]] == ["agreement"]
    frame.loc[row, "detail"] = "audited_failed"
    assert [e.check for e in classify(frame, entries)["exceeded"]] == ["agreement"]
    path.write_text(to_toml(entries, ["class"]).replace('agreement_class = "reference_failed"\n', ""))
    with pytest.raises(ValueError, match="needs 'agreement_class'"):
        load_expected(path)
