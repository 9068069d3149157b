"""The planted faults of `verification.faults`: each caught by the check that must catch it,
the correct solver by none."""
import pandas as pd

from verification.cli import main
from verification.faults import FAULTS


def test_every_planted_fault_is_caught_by_its_check(tmp_path):
    assert main(["faults", "--out", str(tmp_path), "--jobs", "2"]) == 0
    table = pd.read_csv(tmp_path / "fault_catalogue.csv", keep_default_na=False).set_index("solver")
    assert table.loc["correct", "verdict"] == "clean"
    for fault in FAULTS:
        row = table.loc[fault.name]
        assert row["verdict"] == "caught" and row["must_catch"] == fault.expected_check
        assert not row[fault.expected_check].startswith("0/")
    assert "every fault caught" in (tmp_path / "fault_catalogue.md").read_text()
