"""The one flat row format every measurement becomes (STYLE habit 7), and its CSV/Parquet files.

Tables, plots, the gate and JUnit XML are all built from these rows, never from logs. One row is
one quantity of one check for one solver on one scenario; a check passes when all its rows pass.

A row's verdict follows from its numbers by one rule (`row_passes`): a row with tolerance +inf is
informational and passes, any other passes iff ``value <= tolerance`` (NaN fails). Rows read
back from a file or the store get ``passed`` recomputed by that rule, so an edited or stale
``passed`` column cannot turn a failure into a pass.
"""
from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np
import pandas as pd

from solvers.text import plain_text

# Column order of results.csv. Timing columns are the only ones that differ between two runs of
# the same suite on the same code (see TIMING_COLUMNS).
COLUMNS = [
    "suite", "family", "scenario", "index", "model", "mission", "p", "K", "n_obstacles",
    "solver", "role", "check", "quantity", "value", "tolerance", "passed", "status", "detail",
    "cost", "nit", "solve_time_s", "setup_time_s",
    "git_rev", "versions", "machine",
]
TIMING_COLUMNS = ["solve_time_s", "setup_time_s"]
# what a row's solver is in its run: the solver audited, the reference (and the second NLP solver
# that checks it), both of them (agreement), the best-known optimum, or the whole suite (policy)
ROLES = ["audited", "reference", "both", "best_known", "suite"]
# value of timing-check rows is a time as well
TIMING_CHECKS = ["timing", "closed_loop_timing"]
# the checks' names, in the order of tables: `check_registry.names()`
AGREEMENT_CLASSES = ["agree", "distinct_local_minima", "audited_failed", "reference_failed", "both_failed"]


def row_passes(value, tolerance):
    """The verdict of a row (or of arrays of them, elementwise) from its value and tolerance.

    Parameters
    ----------
    value, tolerance : float or array_like
        The measured quantity and its named tolerance.

    Returns
    -------
    bool or ndarray of bool
        True where ``tolerance == +inf`` (an informational row) or ``value <= tolerance``;
        a NaN value or tolerance fails.
    """
    value = np.asarray(value, dtype=float)
    tolerance = np.asarray(tolerance, dtype=float)
    with np.errstate(invalid="ignore"):
        out = (tolerance == np.inf) | (value <= tolerance)
    return bool(out) if out.ndim == 0 else out


def recompute_passed(frame: pd.DataFrame) -> pd.DataFrame:
    """`frame` with its ``passed`` column replaced by `row_passes` of value and tolerance."""
    frame = frame.copy()
    frame["passed"] = row_passes(frame["value"].to_numpy(), frame["tolerance"].to_numpy())
    return frame


def rule_violations(rows) -> list[str]:
    """The rows whose ``passed`` differs from `row_passes`, one line each (empty: all agree).

    For the runner to assert at creation that every emitted row follows the rule.
    """
    out = []
    for row in rows.to_dict("records") if isinstance(rows, pd.DataFrame) else rows:
        expected = row_passes(row["value"], row["tolerance"])
        if bool(row["passed"]) != expected:
            out.append(f"{row.get('check')}[{row.get('solver')}] {row.get('quantity')} on {row.get('scenario')}: "
                       f"passed={bool(row['passed'])} but value {row['value']!r} vs tolerance {row['tolerance']!r} "
                       f"{'passes' if expected else 'fails'}")
    return out


def assert_rows_follow_rule(rows) -> None:
    """Raise ValueError naming the first offending row (and how many) when a row's ``passed``
    differs from `row_passes` of its value and tolerance."""
    bad = rule_violations(rows)
    if bad:
        raise ValueError(f"{len(bad)} rows break the verdict rule (passed iff value <= tolerance, "
                         f"or tolerance = inf); the first: {bad[0]}")


def _shown(text):
    return plain_text(text) if isinstance(text, str) else text


def make_row(scenario_info: dict, *, solver: str, check: str, quantity: str, value: float,
             tolerance: float, passed: bool, status: str = "", detail: str = "", cost: float = math.nan,
             nit: int = -1, solve_time_s: float = math.nan, setup_time_s: float = math.nan, role: str = "") -> dict:
    """One row; `scenario_info` carries the scenario and provenance columns; `role` is one of
    `ROLES` (empty where a row is made outside a run). Status and detail quote what solvers said,
    and every report shows them: `plain_text`."""
    row = dict(scenario_info)
    row.update(solver=solver, role=role, check=check, quantity=quantity, value=float(value),
               tolerance=float(tolerance), passed=bool(passed), status=_shown(status), detail=_shown(detail),
               cost=float(cost), nit=int(nit), solve_time_s=float(solve_time_s),
               setup_time_s=float(setup_time_s))
    return row


def to_frame(rows: list[dict]) -> pd.DataFrame:
    """Rows as a DataFrame with the standard column order."""
    frame = pd.DataFrame(rows, columns=COLUMNS)
    return frame.astype({"passed": bool})


def write_rows(frame: pd.DataFrame, out_dir: Path) -> list[Path]:
    """results.csv (and results.parquet when a Parquet engine is installed) in `out_dir`."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [out_dir / "results.csv"]
    frame.to_csv(written[0], index=False)
    try:
        frame.to_parquet(out_dir / "results.parquet", index=False)
        written.append(out_dir / "results.parquet")
    except ImportError:
        pass  # Parquet is optional: pyarrow/fastparquet are not dependencies
    return written


def read_rows(path: Path, data: bytes | None = None) -> pd.DataFrame:
    """Rows saved by `write_rows` (a results.csv/.parquet file or the folder holding it); with
    `data`, the bytes of that file as already read (the store checks them before parsing)."""
    path = Path(path)
    if data is None:
        if path.is_dir():   # its results.csv, else its results.parquet
            path = path / "results.csv" if (path / "results.csv").is_file() or not (path / "results.parquet").is_file() \
                else path / "results.parquet"
        if not path.is_file():
            raise FileNotFoundError(f"no saved rows at {path}")
    source = path if data is None else io.BytesIO(data)
    if data is None and path.suffix != ".parquet":
        _check_header(path)
    try:
        if path.suffix == ".parquet":
            frame = pd.read_parquet(source)
        else:  # text columns stay text even when every cell is empty
            frame = pd.read_csv(source, keep_default_na=False, na_values=[""],
                                dtype={"status": str, "detail": str, "check": str, "solver": str, "role": str})
    except (ValueError, OSError, pd.errors.ParserError) as exc:   # a cell that is not of its column's type
        raise ValueError(f"{path}: not a readable results file: {exc}") from None
    if "role" not in frame.columns:   # a results file from before roles were recorded
        frame["role"] = ""
    missing = [c for c in COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(f"{path}: not a results file, columns missing: {missing}")
    if frame.empty:
        raise ValueError(f"{path}: holds no rows: no verdict can be made of nothing")
    for column in ("value", "tolerance"):
        try:
            frame[column] = pd.to_numeric(frame[column]).astype(float)
        except (ValueError, TypeError) as exc:
            raise ValueError(f"{path}: column {column!r} is not numeric: {exc}") from None
    frame["detail"] = frame["detail"].fillna("").astype(str)
    frame["status"] = frame["status"].fillna("").astype(str)
    frame["role"] = frame["role"].fillna("").astype(str)
    return recompute_passed(frame[COLUMNS])  # the verdict is the numbers', never the file's word


def _check_header(path: Path, limit: int = 1 << 16) -> None:
    """The first line of a CSV file names the columns of a results file: checked before the whole
    file is parsed (audit 14, F4: 400 MB of junk as a baseline's results.csv took 13 s and 3 GB
    before its one-line error)."""
    import csv
    with open(path, "rb") as handle:
        head = handle.read(limit)
    line = head.split(b"\n", 1)[0]
    if len(line) == len(head) == limit:
        raise ValueError(f"{path}: not a results file: no line break in its first {limit} bytes")
    try:
        names = next(csv.reader([line.decode("utf-8-sig").rstrip("\r")]), [])
    except (UnicodeDecodeError, csv.Error):
        names = []
    missing = [c for c in COLUMNS if c != "role" and c not in names]
    if missing:
        raise ValueError(f"{path}: not a results file, columns missing: {missing}")


# Quantities that are >= 0 by what they measure (norms, errors, residuals, times, counts, shares):
# a negative one passes any tolerance, and no check writes it.
UNSIGNED = ("pg_inf", "bound_violation", "converged_status", "cost_error", "state_error", "u_error", "finite_u",
            "stationarity", "complementarity", "multiplier_sign", "dynamics_residual", "state_gap",
            "first_solve_s", "median_s", "p95_s", "late_repeats", "unverified_repeats", "step_max_s",
            "step_median_s", "step_p95_s", "collisions", "fallbacks", "optimality_gap_share",
            "closed_loop_gap_share", "inconclusive_share", "setup_failed")

# The quantities of the rows of a task that could not be evaluated (`task.failed_rows`).
UNEVALUATED = ("evaluation_error", "plugin_load")


def structure_problems(frame: pd.DataFrame) -> list[str]:
    """What makes `frame` unlike any run's rows (empty when nothing): the cheap tests of an edited
    results file that `passed`, recomputed from value and tolerance, cannot see.

    - every role one of `ROLES`;
    - no negative value of a quantity that cannot be negative (`UNSIGNED`; -inf or -1e308
      would pass any tolerance), and no negative tolerance (every value would fail it);
    - one row per (scenario, solver, role, check, quantity), identical copies aside;
    - each registered check only in the roles it runs for (`check_registry`): kkt_paper is the
      audited solver's, kkt_ipopt the reference's, and so on;
    - judged gap rows come with their gap_policy row (the policy judges them together);
    - a solver with rows of both roles (a reference audited against itself) has, for the checks
      both roles run, each reference row's audited twin: a relabelled row has none.
    """
    from .check_registry import REGISTRY
    from .policy import POLICY_CHECK, policy_judged
    problems = []
    # rows a task that could not be evaluated gets (a worker killed, a plugin that would not
    # load, a check that raised) had no role before these were given one
    roleless_ok = (frame["role"] == "") & frame["quantity"].isin(UNEVALUATED)
    bad = frame[~frame["role"].isin(ROLES) & ~roleless_ok]
    if len(bad):
        problems.append(f"column role is missing or not one of {', '.join(ROLES)} on {len(bad)} rows "
                        f"(e.g. {', '.join(map(repr, sorted(set(bad['role']))[:3]))})")
    low = frame[frame["quantity"].isin(UNSIGNED) & (frame["value"].astype(float) < 0)]
    if len(low):
        problems.append(f"a negative value on {len(low)} rows of quantities that cannot be negative (e.g. "
                        f"{low['check'].iloc[0]}/{low['quantity'].iloc[0]} = {low['value'].iloc[0]:.3g} on "
                        f"{low['scenario'].iloc[0]}; a norm, error, time, count or share is >= 0)")
    negative = frame[frame["tolerance"].astype(float) < 0]
    if len(negative):   # no run writes one; every value would fail it (a baseline of failures hides them all)
        problems.append(f"a negative tolerance on {len(negative)} rows (e.g. {negative['check'].iloc[0]}/"
                        f"{negative['quantity'].iloc[0]} = {negative['tolerance'].iloc[0]:.3g} on "
                        f"{negative['scenario'].iloc[0]}; a run's tolerances are >= 0)")
    key = ["scenario", "solver", "role", "check", "quantity"]
    distinct = frame.drop_duplicates(subset=key + ["value", "tolerance"])
    twice = distinct[distinct.duplicated(subset=key, keep=False)]
    if len(twice):
        first = twice.iloc[0]
        problems.append(f"{len(twice)} rows share (scenario, solver, role, check, quantity) with other values "
                        f"(e.g. {first['check']}/{first['quantity']} of {first['solver']} on {first['scenario']})")
    roles_of = {c.name: set(c.roles) for c in REGISTRY}
    misplaced = frame[[check in roles_of and role in ROLES and role not in roles_of[check]
                       for check, role in zip(frame["check"], frame["role"])]]
    if len(misplaced):
        first = misplaced.iloc[0]
        problems.append(f"{len(misplaced)} rows of a check in a role it does not run for (e.g. {first['check']} "
                        f"as {first['role']!r}; it runs for {', '.join(sorted(roles_of[first['check']]))})")
    judged = frame[policy_judged(frame) & np.isfinite(frame["tolerance"].astype(float))]
    judged_by = set(zip(frame.loc[frame["check"] == POLICY_CHECK, "solver"],
                        frame.loc[frame["check"] == POLICY_CHECK, "quantity"]))
    unjudged = sorted({(solver, f"{check}_share") for solver, check in zip(judged["solver"], judged["check"])}
                      - judged_by)
    if unjudged:   # a run writes one gap_policy row per solver and gap check it judges
        problems.append(f"the gap rows of {unjudged[0][0]} have no gap_policy row {unjudged[0][1]}")
    both = {c.name for c in REGISTRY if {"audited", "reference"} <= set(c.roles)}
    audited = set(zip(*[frame.loc[frame["role"] == "audited", k] for k in key[:2] + key[3:]]))
    reference = frame[(frame["role"] == "reference") & frame["check"].isin(both)
                      & frame["solver"].isin(set(frame.loc[frame["role"] == "audited", "solver"]))]
    orphans = [r for r in zip(*[reference[k] for k in key[:2] + key[3:]]) if r not in audited]
    if orphans:
        problems.append(f"{len(orphans)} reference rows of the audited solver {orphans[0][1]} have no audited twin "
                        f"(e.g. {orphans[0][2]} on {orphans[0][0]})")
    return problems


def rows_differing(frame: pd.DataFrame, other: pd.DataFrame) -> str:
    """'' when `frame` and `other` hold the same rows (scenario, solver, role, check, quantity,
    and value and tolerance to the last digits a CSV keeps), else how they differ, in a few words."""
    key = ["scenario", "solver", "role", "check", "quantity"]
    a, b = frame.drop_duplicates(key).set_index(key), other.drop_duplicates(key).set_index(key)
    only = a.index.symmetric_difference(b.index)
    if len(only):
        first = only[0]
        return f"{len(only)} rows that only one of them has (e.g. {first[3]}/{first[4]} of {first[1]} on {first[0]})"
    b = b.reindex(a.index)
    close = np.ones(len(a), dtype=bool)
    for column in ("value", "tolerance"):
        x, y = a[column].astype(float).to_numpy(), b[column].astype(float).to_numpy()
        close &= np.isclose(x, y, rtol=1e-12, atol=0.0, equal_nan=True) | (x == y)
    if close.all():
        return ""
    first = a.index[~close][0]
    return (f"{int((~close).sum())} rows of other values or tolerances (e.g. {first[3]}/{first[4]} of {first[1]} "
            f"on {first[0]}: {float(a.loc[first, 'value']):.6g} tolerance {float(a.loc[first, 'tolerance']):.6g} "
            f"against {float(b.loc[first, 'value']):.6g} tolerance {float(b.loc[first, 'tolerance']):.6g})")
