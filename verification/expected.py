"""Expected failures (``ocp-verify gate --expected-failures FILE``): checks known to fail on a
suite, each with its reason, so that a gate can pass on a suite with honest failures and still
fail on any other.

The file is TOML, one table per expected failure::

    [[expected]]
    scenario = "hard-wall-overflow"
    check = "kkt_paper"
    reason = "exp overflows in the wall penalty: numerical_error"
    # role = "reference"   # optional: the reference's check (default: the audited solver's)

A failing check named there does not fail the gate (JUnit: skipped, with the reason). An expected
failure that passes is reported as an unexpected pass; with ``--strict-expected`` it fails the
gate, so that a fixed failure is taken off the list. The files for the bundled suites are in
``verification/expected_failures/`` (`bundled`).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ocp import ScenarioError
from ocp.safe_read import read_toml

from .check_registry import names as check_names

KEYS = {"scenario", "check", "reason", "role"}
SIDES = ("audited", "reference")


class ExpectedFailuresError(ValueError):
    """A malformed expected-failures file; the message names the file, the entry and the key."""


@dataclass(frozen=True)
class ExpectedFailure:
    """One expected failure: `check` of the `role` side on `scenario`, failing for `reason`."""

    scenario: str
    check: str
    reason: str
    role: str = "audited"

    @property
    def label(self) -> str:
        """``check on scenario``, the check tagged ``[reference]`` when it is the reference's."""
        return f"{self.check}{'[reference]' if self.role == 'reference' else ''} on {self.scenario}"


def side(role: str) -> str:
    """The side of a row's role: ``reference`` for the reference's rows, else ``audited`` (the
    audited solver's own rows, the agreement of both, the suite's gap policy)."""
    return "reference" if role == "reference" else "audited"


def row_sides(frame: pd.DataFrame) -> pd.Series:
    """`side` of every row of `frame` (an empty frame gives an empty Series)."""
    return frame["role"].fillna("").map(side) if not frame.empty else pd.Series(dtype=str)


def bundled(suite: str) -> Path:
    """The expected-failures file shipped for `suite` (it may not exist)."""
    return Path(__file__).resolve().parent / "expected_failures" / f"{suite}.toml"


def load_expected(path) -> tuple[ExpectedFailure, ...]:
    """The entries of an expected-failures file.

    Raises
    ------
    ExpectedFailuresError
        The file is missing or not TOML, or an entry lacks a key, has an unknown one, or names
        an unknown check or role.
    """
    path = Path(path)
    try:   # a regular file of at most 1 MB, its nesting bounded: never a hang or a deep recursion
        data = read_toml(path, what="expected-failures file")
    except ScenarioError as exc:
        raise ExpectedFailuresError(str(exc)) from None
    unknown = set(data) - {"expected"}
    if unknown:
        raise ExpectedFailuresError(f"{path}: unknown top-level key {sorted(unknown)[0]!r}; expected [[expected]] tables")
    entries = data.get("expected", [])
    if not isinstance(entries, list):
        raise ExpectedFailuresError(f"{path}: 'expected' must be an array of tables ([[expected]])")
    out = []
    for i, entry in enumerate(entries):
        where = f"{path}: [[expected]] entry {i + 1}"
        if not isinstance(entry, dict):
            raise ExpectedFailuresError(f"{where}: expected a table, got {entry!r}")
        extra = set(entry) - KEYS
        if extra:
            raise ExpectedFailuresError(f"{where}: unknown key {sorted(extra)[0]!r}; expected {sorted(KEYS)}")
        for key in ("scenario", "check", "reason"):
            if not isinstance(entry.get(key), str) or not entry[key].strip():
                raise ExpectedFailuresError(f"{where}: key {key!r} must be a non-empty string, got {entry.get(key)!r}")
        if entry["check"] not in check_names():
            raise ExpectedFailuresError(f"{where}: check {entry['check']!r} is not one of {check_names()}")
        role = entry.get("role", "audited")
        if role not in SIDES:
            raise ExpectedFailuresError(f"{where}: role {role!r} is not one of {list(SIDES)}")
        out.append(ExpectedFailure(entry["scenario"], entry["check"], entry["reason"], role))
    return tuple(out)


def reason_for(expected, scenario: str, check: str, role: str = "audited") -> str | None:
    """The reason of the expected failure naming this case, None if none does."""
    for e in expected:
        if e.scenario == scenario and e.check == check and e.role == side(role):
            return e.reason
    return None


def expected_mask(frame: pd.DataFrame, expected) -> pd.Series:
    """The rows of `frame` that belong to a check named by an expected failure."""
    keys = {(e.scenario, e.check, e.role) for e in expected}
    if not keys or frame.empty:
        return pd.Series(False, index=frame.index)
    sides = row_sides(frame)
    return pd.Series([k in keys for k in zip(frame["scenario"], frame["check"], sides)], index=frame.index, dtype=bool)


def classify(frame: pd.DataFrame, expected) -> dict[str, list[ExpectedFailure]]:
    """Each entry as ``failed`` (it failed, as expected), ``passed`` (an unexpected pass) or
    ``not_run`` (its scenario and check have no rows here: another suite, not reached, or an
    evaluation error). An
    entry failed when any row of its check failed: a policy-judged gap row over its tolerance
    too (which fails no gate by itself; listing it is no unexpected pass)."""
    from .policy import evaluation_errors
    evaluated = ~evaluation_errors(frame)   # a scenario that could not be evaluated tells nothing
    bad = ~frame["passed"].astype(bool) & evaluated
    sides = row_sides(frame)
    present = set(zip(frame[evaluated]["scenario"], frame[evaluated]["check"], sides[evaluated]))
    failing = set(zip(frame[bad]["scenario"], frame[bad]["check"], sides[bad]))
    out = {"failed": [], "passed": [], "not_run": []}
    for e in expected:
        key = (e.scenario, e.check, e.role)
        out["failed" if key in failing else "passed" if key in present else "not_run"].append(e)
    return out
