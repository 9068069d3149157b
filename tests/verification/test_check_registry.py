"""The check registry (issue 14, item 5): a check is declared once, with its name, where it
applies, its tolerances and its run function; the runner, the row names, the fault catalogue
and JUnit follow the registry."""
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from verification import check_registry
from verification.check_registry import OPEN_LOOP, Check
from verification.checks import CheckOutcome
from verification.families import suite_scenarios
from verification.junit import write_junit
from verification.rows import to_frame
from verification.runner import Task, evaluate, provenance
from verification.tolerances import Config

PAPER = {s.name: s for _, s in suite_scenarios("paper")}


def _largest_control(context, role):
    """A planted check: max |u| against the tolerance 'bound' (1e-12), which any motion fails."""
    r = context.result(role)
    out = CheckOutcome("largest_control", r.solver)
    return out.add("max_abs_u", float(np.max(np.abs(r.u))), context.tolerances.bound)


@pytest.fixture
def registered_check():
    check = check_registry.register(Check("largest_control", OPEN_LOOP, ("audited",), ("bound",), _largest_control))
    try:
        yield check
    finally:
        check_registry.unregister("largest_control")


def test_a_check_registered_in_a_test_appears_in_rows_and_junit(registered_check, tmp_path):
    assert "largest_control" in check_registry.names()
    task = Task(0, "paper", PAPER["fig1"], "paper", Config(timing_repeats=1), "paper", provenance())
    rows, _ = evaluate(task)
    frame = to_frame(rows)
    mine = frame[frame["check"] == "largest_control"]
    assert len(mine) == 1 and mine["role"].iloc[0] == "audited" and mine["solver"].iloc[0] == "paper"
    assert not mine["passed"].iloc[0] and mine["status"].iloc[0] == "converged"   # the audited solve's columns
    assert {"consistency", "kkt_paper", "agreement", "timing"} <= set(frame["check"])   # the others still run
    cases = {c.get("name"): c for c in ET.parse(write_junit(frame, tmp_path / "junit.xml")).getroot().iter("testcase")}
    failure = cases["largest_control[paper]"].find("failure")
    assert failure is not None and failure.get("type") == "check_failed" and "max_abs_u" in failure.get("message")
    properties = {p.get("name"): p.get("value") for p in cases["largest_control[paper]"].iter("property")}
    assert properties == {"role": "audited", "tolerances": "bound"}


def test_an_unregistered_check_is_gone():
    assert "largest_control" not in check_registry.names()
    with pytest.raises(KeyError, match="largest_control"):
        check_registry.unregister("largest_control")


def test_every_check_in_a_runs_rows_is_registered(paper_reference):
    _, frame = paper_reference
    assert set(frame["check"]) <= set(check_registry.names())


def test_a_check_declares_tolerances_that_exist_and_a_unique_name():
    with pytest.raises(ValueError, match="not fields of Tolerances or GapPolicy"):
        Check("bad", OPEN_LOOP, ("audited",), ("no_such_tolerance",), _largest_control)
    with pytest.raises(ValueError, match="where="):
        Check("bad", "sideways", ("audited",), (), _largest_control)
    with pytest.raises(ValueError, match="already registered"):
        check_registry.register(Check("kkt_paper", OPEN_LOOP, ("audited",), (), _largest_control))

