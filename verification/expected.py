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

An entry excuses what was measured, nothing else. On a scenario it names (audit 24):

- ``quantity``: the failing row it excuses (one entry per failing quantity of a check);
- ``status``: the status the side's solver reported on that scenario when it failed (the
  ``status`` of its rows): the same failure for the same cause. A solver that reports
  ``converged`` and leaves the box is not excused by an entry measured on ``numerical_error``;
- ``fingerprint``: the scenario's (`store.fingerprint`): a run whose scenario of that name is
  another problem (another ``--seed`` of a random family, an edited scenario file) refuses the
  file before it sweeps (`other_problems`), as ``--baseline`` does;
- ``at_most`` (optional): the largest value it excuses, e.g. 1 collision, not 5;
- ``agreement_class``, on the ``class`` row of ``agreement`` and ``closed_loop_agreement`` (whose
  value is 1 for every failing class): the class it excuses, e.g. ``reference_failed`` and not
  ``audited_failed``.

A check on the whole suite (scenario ``"(suite)"``: ``gap_policy``, ``reference_coverage``) is one
share that may grow without bound, so its entry must say how far it excuses it: ``at_most``, the
largest value (the share measured, below 1), and ``quantity``, the share it names
(`_suite_quantities`); each at most once. A row over ``at_most``, of another quantity or of
another status is not excused: an entry measured on one suite (3 of 11 scenarios without a
verified reference answer) must not hide 14 of 14 on another (audit 17).
`verification.expected_measured` writes such a file from a run.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ocp import ScenarioError
from ocp.safe_read import is_finite, read_toml, shown

from .check_registry import names as check_names

KEYS = {"scenario", "check", "reason", "role", "quantity", "at_most", "status", "fingerprint", "agreement_class"}
CLASS_CHECKS = ("agreement", "closed_loop_agreement")   # their `class` row: value 1 for every failing class
SCENARIO_KEYS = ("quantity", "status", "fingerprint")   # what an entry on one scenario must name (audit 24)
SUITE_SCENARIO = "(suite)"   # the scenario of the rows about a whole suite (`policy.SUITE`)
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
    quantity: str | None = None     # only the rows of this quantity (None: every row of the check)
    at_most: float | None = None    # only rows whose value is at most this (a suite check's share)
    status: str | None = None       # only where the side's solver reported this status (None: any)
    fingerprint: str | None = None  # the scenario measured (`store.fingerprint`; None: not checked)
    agreement_class: str | None = None  # the class of an agreement's `class` row (None: any)

    @property
    def label(self) -> str:
        """``check on scenario``, the check tagged ``[reference]`` when it is the reference's
        (and ``[quantity]``, ``<= at_most`` where the entry has them)."""
        tags = (f"[{self.quantity}]" if self.quantity else "") + ("[reference]" if self.role == "reference" else "")
        bound = [f"<= {self.at_most:g}"] if self.at_most is not None else []
        bound += [f"status {self.status}"] if self.status is not None else []
        bound += [f"class {self.agreement_class}"] if self.agreement_class is not None else []
        return f"{self.check}{tags} on {self.scenario}" + (f" ({', '.join(bound)})" if bound else "")

    def names(self, frame: pd.DataFrame, sides: pd.Series) -> pd.Series:
        """The rows of `frame` (with their `row_sides`) of this entry's scenario, check, side and,
        where it has one, quantity: what it speaks of, within its bound or not."""
        mask = (frame["scenario"] == self.scenario) & (frame["check"] == self.check) & (sides == self.role)
        return mask & (frame["quantity"] == self.quantity) if self.quantity is not None else mask

    def covers(self, frame: pd.DataFrame, sides: pd.Series, statuses: pd.Series | None = None) -> pd.Series:
        """The rows of `names` within its bound and, where it names one, of its status (the
        `side_statuses` of the rows): the rows it excuses."""
        mask = self.names(frame, sides)
        if self.at_most is not None:
            mask &= frame["value"].astype(float) <= self.at_most   # NaN is over any bound
        if self.status is not None:
            statuses = side_statuses(frame, sides) if statuses is None else statuses
            mask &= statuses == self.status
        if self.agreement_class is not None:   # the class is the detail's first word (`agreement`)
            mask &= frame["detail"].fillna("").astype(str).str.split(":").str[0].str.strip() == self.agreement_class
        return mask


def side(role: str) -> str:
    """The side of a row's role: ``reference`` for the reference's rows, else ``audited`` (the
    audited solver's own rows, the agreement of both, the suite's gap policy)."""
    return "reference" if role == "reference" else "audited"


def row_sides(frame: pd.DataFrame) -> pd.Series:
    """`side` of every row of `frame` (an empty frame gives an empty Series)."""
    return frame["role"].fillna("").map(side) if not frame.empty else pd.Series(dtype=str)


def side_statuses(frame: pd.DataFrame, sides: pd.Series) -> pd.Series:
    """For every row, the status its side's solvers reported on its scenario: the non-empty
    ``status`` of the rows of that scenario and side, several joined by ", " in sorted order
    (the reference's two NLP solvers may differ), "" when none has one."""
    if frame.empty:
        return pd.Series(dtype=str)
    status = frame["status"].fillna("").astype(str)
    keyed = pd.DataFrame({"scenario": frame["scenario"], "side": sides, "status": status})
    given = keyed[keyed["status"] != ""].drop_duplicates()
    known = given.groupby(["scenario", "side"])["status"].agg(lambda s: ", ".join(sorted(s))).to_dict()
    return pd.Series([known.get(k, "") for k in zip(keyed["scenario"], keyed["side"])], index=frame.index, dtype=str)


def other_problems(expected, scenarios) -> list[str]:
    """The entries (as text) whose scenario is, in this run, another problem than the one they
    were measured on: `scenarios` maps this run's scenario names to their fingerprints."""
    return [f"{e.label}: measured on fingerprint {e.fingerprint}, this run's {e.scenario} is {scenarios[e.scenario]}"
            for e in expected if e.fingerprint is not None and e.scenario in scenarios
            and scenarios[e.scenario] != e.fingerprint]


def measured_elsewhere(expected, scenarios, path, suite, seed) -> str | None:
    """The usage error of `gate` and `report` when entries of the file `path` were measured on
    other problems than this run's scenarios of their names (`other_problems`; `scenarios`:
    name -> fingerprint of the run of `suite` and `seed`), None when none was: by name they would
    excuse failures of a problem nobody measured (audit 24)."""
    elsewhere = other_problems(expected, scenarios)
    if not elsewhere:
        return None
    return (f"--expected-failures {path}: {len(elsewhere)} entries were measured on other problems than this run's "
            f"scenarios of their names (suite {suite}, seed {seed}): {'; '.join(elsewhere[:3])}. Measure the file "
            "on this suite and seed (python -m verification.expected_measured RUN_DIR)")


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
    out, seen = [], {}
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
        quantity, at_most = entry.get("quantity"), entry.get("at_most")
        for key in ("quantity", "status", "fingerprint", "agreement_class"):
            if entry.get(key) is not None and (not isinstance(entry[key], str) or not entry[key].strip()):
                raise ExpectedFailuresError(f"{where}: key {key!r} must be a non-empty string, got "
                                            f"{shown(entry[key], 40)}")
        on_suite = entry["check"] in suite_checks()
        if on_suite and at_most is not None and not 0 <= _share(at_most) < 1:
            raise ExpectedFailuresError(f"{where}: key 'at_most' must be a share, a number >= 0 and below 1 (1 "
                                        f"would excuse every scenario), got {shown(at_most, 40)}")
        if not on_suite and at_most is not None and math.isnan(_share(at_most)):
            raise ExpectedFailuresError(f"{where}: key 'at_most' must be a finite number, got {shown(at_most, 40)}")
        if on_suite != (entry["scenario"] == SUITE_SCENARIO):
            raise ExpectedFailuresError(
                f"{where}: check {entry['check']!r} is judged on "
                + ("the whole suite: scenario must be '(suite)'" if on_suite else
                   f"each scenario, never on {SUITE_SCENARIO!r}") + f", got {entry['scenario']!r}")
        if not on_suite:   # what it excuses, and where it was measured (audit 24)
            lacking = [key for key in SCENARIO_KEYS if entry.get(key) is None]
            if lacking:
                raise ExpectedFailuresError(
                    f"{where}: an entry on one scenario needs {', '.join(repr(k) for k in lacking)}: the failing "
                    "row's quantity, the status its solver reported and the scenario's fingerprint, so that it "
                    "excuses that failure of that problem and no other (python -m verification.expected_measured "
                    "RUN_DIR writes them)")
            names_class = entry["check"] in CLASS_CHECKS and entry["quantity"] == "class"
            if names_class != (entry.get("agreement_class") is not None):
                raise ExpectedFailuresError(
                    f"{where}: " + ("the class row of an agreement is 1 for every failing class: the entry needs "
                                    "'agreement_class', the class it excuses (e.g. 'reference_failed')" if names_class
                                    else "key 'agreement_class' names the class of an agreement's 'class' row only"))
        elif entry.get("status") is not None or entry.get("fingerprint") is not None:
            raise ExpectedFailuresError(f"{where}: keys 'status' and 'fingerprint' name one scenario's solve; "
                                        f"{entry['check']!r} is judged on the whole suite")
        if on_suite and role != "audited":   # the suite's rows are the audited solver's side (`side`)
            raise ExpectedFailuresError(f"{where}: {entry['check']!r} on the whole suite judges the audited solver; "
                                        f"role {role!r} would name rows that do not exist")
        if on_suite and at_most is None:
            raise ExpectedFailuresError(
                f"{where}: an entry for {entry['check']!r} on the whole suite needs 'at_most', the largest value "
                "(the share measured) it excuses: without it, it would hide that share at any value")
        shares = _suite_quantities().get(entry["check"], ())
        if on_suite and quantity not in shares:   # one entry, one share (audit 18, D6)
            raise ExpectedFailuresError(
                f"{where}: an entry for {entry['check']!r} on the whole suite needs 'quantity', the share it excuses: "
                f"one of {list(shares)}, got {quantity!r}")
        key = (entry["scenario"], entry["check"], role, quantity)
        if key in seen:   # two bounds for one row would contradict each other (audit 18, D4)
            raise ExpectedFailuresError(f"{where}: the same check as entry {seen[key]} ({entry['check']} on "
                                        f"{entry['scenario']}{', ' + quantity if quantity else ''}, role {role}); "
                                        "list each failure once")
        seen[key] = i + 1
        out.append(ExpectedFailure(entry["scenario"], entry["check"], entry["reason"], role, quantity,
                                   None if at_most is None else _share(at_most), entry.get("status"),
                                   entry.get("fingerprint"), entry.get("agreement_class")))
    return tuple(out)


def _suite_quantities() -> dict[str, tuple[str, ...]]:
    """The quantities of the rows of each check on a whole suite (`policy.policy_rows`, `policy.coverage_rows`)."""
    from .policy import COVERAGE_CHECK, COVERAGE_QUANTITY, POLICY_CHECK, POLICY_JUDGED
    return {POLICY_CHECK: tuple(f"{check}_share" for check, _ in POLICY_JUDGED), COVERAGE_CHECK: (COVERAGE_QUANTITY,)}


def _share(value) -> float:
    """`value` as a float, NaN when it is not a finite real number (a bool, a string, an integer
    too large for a float: audit 18 D5 made one of 400 digits an OverflowError, exit 3)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not is_finite(value):
        return math.nan
    return float(value)


def suite_checks() -> set[str]:
    """The registered checks judged on a whole suite (one row per solver, scenario "(suite)")."""
    from .check_registry import REGISTRY, SUITE
    return {c.name for c in REGISTRY if c.where == SUITE}


def reason_for(expected, scenario: str, check: str, role: str = "audited") -> str | None:
    """The reason of the first expected failure naming this case (its bound and quantity aside:
    `expected_mask` says which rows it covers), None if none does."""
    for e in expected:
        if e.scenario == scenario and e.check == check and e.role == side(role):
            return e.reason
    return None


def expected_mask(frame: pd.DataFrame, expected) -> pd.Series:
    """The rows of `frame` that an expected failure covers (`ExpectedFailure.covers`: its
    scenario, check, side, quantity, status and bound)."""
    mask = pd.Series(False, index=frame.index)
    if not expected or frame.empty:
        return mask
    sides = row_sides(frame)
    statuses = side_statuses(frame, sides)
    by_scenario = frame.groupby("scenario", sort=False).indices   # an entry looks at its scenario's rows only
    for e in expected:
        at = by_scenario.get(e.scenario)
        if at is None:
            continue
        index = frame.index[at]
        rows = frame.loc[index]
        mask[index[e.covers(rows, sides[index], statuses[index]).to_numpy()]] = True
    return mask


def classify(frame: pd.DataFrame, expected) -> dict[str, list[ExpectedFailure]]:
    """Each entry as ``failed`` (it failed, as expected), ``passed`` (an unexpected pass),
    ``exceeded`` (a row it names failed outside what it excuses: over its ``at_most``, or with
    another status of the solver: not excused, the row fails the gate) or ``not_run`` (its
    scenario and check have no rows here: another suite, not reached, or an evaluation error). An
    entry failed when a row it excuses failed: a policy-judged gap row over its tolerance too
    (which fails no gate by itself; listing it is no unexpected pass)."""
    from .policy import evaluation_errors
    evaluated = ~evaluation_errors(frame)   # a scenario that could not be evaluated tells nothing
    bad = ~frame["passed"].astype(bool) & evaluated
    sides = row_sides(frame)
    statuses = side_statuses(frame, sides)
    out = {"failed": [], "passed": [], "exceeded": [], "not_run": []}
    for e in expected:   # judged by the rows it names: its quantity, status and bound
        rows = evaluated & (frame["scenario"] == e.scenario)
        named = e.names(frame[rows], sides[rows])
        covered = e.covers(frame[rows], sides[rows], statuses[rows])
        failed = bad[rows]
        kind = ("exceeded" if (named & failed & ~covered).any() else "failed" if (covered & failed).any()
                else "passed" if named.any() else "not_run")
        out[kind].append(e)
    return out
