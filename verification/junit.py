"""JUnit XML from rows: one test case per (scenario, solver, check), failing when any of its
rows fails the gate (`policy.gate_failures`), with the failing quantities, values and tolerances in
the message."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd


def write_junit(frame: pd.DataFrame, path: Path, suite_name: str = "ocp-verify") -> Path:
    """Write `frame`'s checks as JUnit XML to `path`."""
    key = ["family", "scenario", "solver", "check"]
    seconds = frame.groupby(key, sort=False)["solve_time_s"].max()      # one entry per test case
    failing: dict[tuple, list] = {}
    from .policy import gate_failures   # a policy-judged gap row fails through its gap_policy case
    for row in frame[gate_failures(frame)].itertuples():      # only failing rows are visited
        failing.setdefault((row.family, row.scenario, row.solver, row.check), []).append(row)
    cases = [(*k, failing.get(k, []), t) for k, t in seconds.items()]
    root = ET.Element("testsuites")
    suite = ET.SubElement(root, "testsuite", name=suite_name, tests=str(len(cases)),
                          failures=str(sum(1 for c in cases if len(c[4]))), errors="0")
    for family, scenario, solver, check, failing, seconds in cases:
        case = ET.SubElement(suite, "testcase", classname=f"{family}.{scenario}", name=f"{check}[{solver}]",
                             time=f"{0.0 if pd.isna(seconds) else float(seconds):.6f}")
        if len(failing):
            message = "; ".join(f"{r.quantity}={r.value:.3e} (tolerance {r.tolerance:.1e}){' ' + r.detail if r.detail else ''}"
                                for r in failing)
            ET.SubElement(case, "failure", message=message, type="check_failed").text = message
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
    return path
