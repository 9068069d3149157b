"""JUnit XML from rows: one test case per (scenario, solver, check), in the way pytest's junitxml
reports its outcomes, so that a CI's test view tells the kinds apart:

- ``<failure type="check_failed">``: a row of the case fails the gate (`policy.gate_failures`),
  with the failing quantities, values, tolerances and the reason (what a plugin raised, the signal
  it died of, the time limit) in the message;
- ``<error type="evaluation_error">``: evaluating the scenario raised (a defect of the verifier);
- ``<error type="reference_failed">``: only the reference failed (`policy.inconclusive`): the
  comparison is inconclusive, not a failure of the audited solver;
- ``<skipped type="expected_failure">``: a failure listed in ``--expected-failures`` (its reason);
  an expected failure that passes is a ``<failure type="unexpected_pass">`` in strict mode;
- ``<skipped type="not_reached">``: one case per scenario an INCOMPLETE run (``--max-chunks``)
  did not reach;
- with ``--baseline``: ``<skipped type="baseline_failure">`` for a check failing in the baseline
  too (no regression), and one ``<failure type="regression">`` case (classname ``baseline``) per
  regression that is not a new failing check (a worse class, gap, cost or timing), so that the
  failures are the regressions the exit code counts.

The ``<properties>`` of the suite carry the provenance: revision, versions, machine, suite, seed,
families, reference, audited solver and config; those of a case its role and the tolerances its
check declares in the check registry.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd

from solvers.text import plain_text


def _message(rows) -> str:
    return "; ".join(f"{r.quantity}={r.value:.3e} (tolerance {r.tolerance:.1e}){' ' + r.detail if r.detail else ''}"
                     for r in rows)


def _by_case(frame: pd.DataFrame, mask: pd.Series) -> dict[tuple, list]:
    out: dict[tuple, list] = {}
    for row in frame[mask].itertuples():      # only the marked rows are visited
        out.setdefault((row.family, row.scenario, row.solver, row.check), []).append(row)
    return out


def _label(row) -> str:
    """What the baseline comparison knows a failing row by (`baseline._labels`): its check, and
    for the gap policy the share it judges."""
    from .policy import POLICY_CHECK
    return f"{row.check}[{row.quantity}]" if row.check == POLICY_CHECK else row.check


def _case_properties(case, check: str, role: str) -> None:
    """A test case's ``<properties>``: its solver's role and, for a registered check, the named
    tolerances that judge it (`check_registry`), so a CI reader knows which config keys apply."""
    from .check_registry import REGISTRY
    props = ET.SubElement(case, "properties")
    ET.SubElement(props, "property", name="role", value=str(role))
    declared = next((c.tolerances for c in REGISTRY if c.name == check), None)
    if declared is not None:
        ET.SubElement(props, "property", name="tolerances", value=" ".join(declared))


def write_junit(frame: pd.DataFrame, path: Path, suite_name: str = "ocp-verify", *, properties: dict | None = None,
                expected=(), strict: bool = False, not_reached=(), audited: str = "", comparison=None) -> Path:
    """Write `frame`'s checks as JUnit XML to `path`.

    Parameters
    ----------
    properties : dict, optional
        Name -> value of the run's provenance, written as ``<properties>`` of the suite.
    expected : sequence of `expected.ExpectedFailure`
        Failures that are expected: a failing case they name is skipped with their reason.
    strict : bool
        An expected failure that passes is a failure (otherwise it passes, noted in system-out).
    not_reached : sequence of (index, family, scenario)
        Scenarios of an INCOMPLETE run that were not evaluated: one skipped case each.
    audited : str
        The audited solver's name, for the names of the not-reached cases.
    comparison : `baseline.Comparison`, optional
        A ``--baseline`` gate's: its known failures skipped, its other regressions as cases.
    """
    from .expected import expected_mask, reason_for
    from .policy import evaluation_errors, gate_failures, inconclusive
    key = ["family", "scenario", "solver", "check"]
    seconds = frame.groupby(key, sort=False)["solve_time_s"].max()      # one entry per test case
    roles = frame.groupby(key, sort=False)["role"].first()
    errors, inconc = evaluation_errors(frame), inconclusive(frame)
    failing = _by_case(frame, gate_failures(frame) & ~errors)   # a policy-judged gap row fails via gap_policy
    erroring, reference = _by_case(frame, errors), _by_case(frame, inconc)
    listed_failing = _by_case(frame, ~frame["passed"].astype(bool) & ~errors)   # as `expected.classify` counts
    uncovered = _by_case(frame, ~frame["passed"].astype(bool) & ~errors & ~expected_mask(frame, expected))
    known = set(comparison.known_failures) if comparison is not None else set()
    root = ET.Element("testsuites")
    suite = ET.SubElement(root, "testsuite", name=suite_name)
    if properties:
        props = ET.SubElement(suite, "properties")
        for name, value in properties.items():
            ET.SubElement(props, "property", name=str(name), value="" if value is None else str(value))
    counts = dict(tests=0, failures=0, errors=0, skipped=0)

    def outcome(case, tag, kind, message):
        ET.SubElement(case, tag, message=message, type=kind).text = message
        counts[{"failure": "failures", "error": "errors", "skipped": "skipped"}[tag]] += 1

    for k, t in seconds.items():
        family, scenario, solver, check = k
        counts["tests"] += 1
        case = ET.SubElement(suite, "testcase", classname=f"{family}.{scenario}", name=f"{check}[{solver}]",
                             time=f"{0.0 if pd.isna(t) else float(t):.6f}")
        _case_properties(case, check, roles[k])
        reason = reason_for(expected, scenario, check, roles[k])
        bad = listed_failing.get(k)
        if k in erroring:
            outcome(case, "error", "evaluation_error", _message(erroring[k]))
        elif bad and reason is not None and not (k in failing and k in uncovered):   # none over an entry's bound
            outcome(case, "skipped", "expected_failure", f"expected failure: {reason} | {_message(bad)}")
        elif k in failing and all((scenario, _label(r)) in known for r in failing[k]) and roles[k] != "reference":
            outcome(case, "skipped", "baseline_failure", f"failing in the baseline too: {_message(failing[k])}")
        elif k in failing:
            outcome(case, "failure", "check_failed", _message(failing[k]))
        elif k in reference:
            outcome(case, "error", "reference_failed",
                    f"inconclusive, the reference failed: {_message(reference[k])}")
        elif reason is not None and strict:
            outcome(case, "failure", "unexpected_pass", f"expected to fail ({reason}) but passed")
        elif reason is not None:
            ET.SubElement(case, "system-out").text = f"expected to fail ({reason}) but passed"
    for c in comparison.regressions if comparison is not None else ():
        if c.kind == "new_failure":   # its failing check's case above says so
            continue
        counts["tests"] += 1
        case = ET.SubElement(suite, "testcase", classname="baseline", name=f"{c.kind}:{c.check} on {c.scenario}",
                             time="0.000000")
        outcome(case, "failure", "regression", f"regression against the baseline: {c.before} -> {c.after} {c.detail}".strip())
    for index, family, scenario in not_reached:
        counts["tests"] += 1
        case = ET.SubElement(suite, "testcase", classname=f"{family}.{scenario}",
                             name=f"not_reached[{audited}]", time="0.000000")
        outcome(case, "skipped", "not_reached",
                f"INCOMPLETE run: scenario {index} was not evaluated (--max-chunks); continue with --resume")
    for name, value in counts.items():
        suite.set(name, str(value))
    root.set("tests", str(counts["tests"]))
    for name in ("failures", "errors", "skipped"):
        root.set(name, str(counts[name]))
    for element in root.iter():   # XML 1.0 has no NUL, ESC, lone surrogate…: a plugin's words carried them
        element.attrib = {name: plain_text(value) for name, value in element.attrib.items()}
        if element.text:
            element.text = plain_text(element.text)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
    return path
