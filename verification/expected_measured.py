"""An expected-failures file written from a stored run: every failing row of a check there (and
of every inconclusive check of the reference), each entry bound to what was measured (its
quantity, the solver's status, the scenario's fingerprint, the value: `expected`), with the reason
its rows give.

    python -m verification.expected_measured RUN_DIR > verification/expected_failures/SUITE.toml

The reasons are what was measured (the failing quantity, its value and tolerance, the solver's
status), not explanations; the header says which run they come from. Review the list before
shipping it: every entry is a failure the gate will then let through.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

import pandas as pd

from .expected import CLASS_CHECKS, SUITE_SCENARIO, ExpectedFailure, row_sides, side_statuses
from .policy import gate_failures, inconclusive
from .rows import read_rows


def _number(v) -> str:
    v = float(v)
    return f"{v:.3g}" if math.isfinite(v) else str(v)


def _reason(rows: pd.DataFrame) -> str:
    """'measured: quantity = value (tolerance t): detail; …' of a check's failing rows."""
    failing = rows[~rows["passed"].astype(bool)]
    parts = []
    for _, r in (failing if len(failing) else rows).head(2).iterrows():
        part = f"{r['quantity']} = {_number(r['value'])} (tolerance {_number(r['tolerance'])})"
        detail = str(r["detail"] or "").strip()
        parts.append(f"{part}: {detail[:160]}" if detail else part)
    return "measured: " + "; ".join(parts)


def _bound(value: float) -> float:
    """`value` rounded up to 4 significant digits: an ``at_most`` that excuses the share measured, no more."""
    if value <= 0 or not math.isfinite(value):
        return max(value, 0.0) if math.isfinite(value) else 1.0
    scale = 10.0 ** (math.floor(math.log10(value)) - 3)
    return float(f"{math.ceil(value / scale) * scale:.4g}")   # the repr a TOML file shows


def _moves_with_load(quantity: str) -> bool:
    """A time (``first_solve_s``, ``median_s``) or a count of late solves (``late_repeats``): it
    moves with the machine's load."""
    return quantity.endswith("_s") or quantity == "late_repeats"


def _load_bound(quantity: str, value: float, tolerance: float) -> float | None:
    """The ``at_most`` of a scenario's row measured at `value`: the value itself, and for a time the
    value with room for the load, max(2 value, value + its budget), so that a quieter or busier run
    of the same solver is excused and a solver late by more is not (a bound of none excused a 59 s
    solve by an entry measured at 3 s: the review of audit 24). None where nothing bounds it: a NaN or
    infinite value, a count of late repeats (the times beside it are bounded)."""
    if not math.isfinite(value) or quantity == "late_repeats":
        return None
    if quantity.endswith("_s"):
        return max(2.0 * value, value + tolerance) if math.isfinite(tolerance) else 2.0 * value
    return value


def measured(frame: pd.DataFrame, fingerprints: dict[str, str]) -> list[ExpectedFailure]:
    """One entry per (scenario, check, side, quantity) that fails the gate or is inconclusive in
    `frame`. On a scenario: the status its side's solver reported, the scenario's fingerprint
    (`fingerprints`: name -> `store.fingerprint`), ``at_most`` the value measured (`_load_bound`:
    a time with room for the load) and, on an agreement's class row, the class. The reference's
    inconclusive rows that move with the load are left out:
    they never fail the gate, and listed they would be unexpected passes of a quieter run. On the
    whole suite: the share, bounded by the value measured."""
    loaded = frame["quantity"].astype(str).map(_moves_with_load) if len(frame) else frame["quantity"]
    bad = gate_failures(frame) | (inconclusive(frame) & ~loaded)
    if not bad.any():
        return []
    sides = row_sides(frame)
    framed = frame.assign(side=sides, side_status=side_statuses(frame, sides))
    keys = framed[bad][["scenario", "check", "side", "quantity"]].drop_duplicates()
    groups = framed[bad].groupby(["scenario", "check", "side", "quantity"], sort=False)
    out = []
    for scenario, check, role, quantity in keys.itertuples(index=False):
        rows = groups.get_group((scenario, check, role, quantity))
        value = float(rows["value"].astype(float).max())
        if scenario == SUITE_SCENARIO:   # a suite row: its share, bounded
            bound = _bound(value)
            if bound < 1:   # a share of (nearly) every scenario cannot be excused (`load_expected`)
                out.append(ExpectedFailure(scenario, check, _reason(rows), role, str(quantity), bound))
            continue
        status, digest = str(rows["side_status"].iloc[0]), fingerprints.get(scenario)
        if not status or digest is None:   # nothing to bind it to: `unexcusable` names it
            continue
        limit = _load_bound(str(quantity), value, float(rows["tolerance"].astype(float).max()))
        bound = None if limit is None else _bound(limit)
        cls = (str(rows["detail"].iloc[0]).split(":")[0].strip()
               if check in CLASS_CHECKS and quantity == "class" else None)
        out.append(ExpectedFailure(scenario, check, _reason(rows), role, str(quantity), bound, status, digest, cls))
    return out


def unexcusable(frame: pd.DataFrame, fingerprints: dict[str, str]) -> list[str]:
    """The failing rows `measured` writes no entry for: a whole-suite share whose bound would be
    1, a scenario's row whose solver reported no status, or a scenario without a fingerprint."""
    rows = frame[gate_failures(frame)]
    statuses = side_statuses(frame, row_sides(frame))[rows.index]
    out = []
    for (_, r), status in zip(rows.iterrows(), statuses):
        what = f"{r['check']}[{r['quantity']}] of {r['solver']} on {r['scenario']} = {_number(r['value'])}"
        if r["scenario"] == SUITE_SCENARIO:
            if _bound(float(r["value"])) >= 1:
                out.append(f"{what}, a share of every scenario, which no entry may excuse")
        elif not status:
            out.append(f"{what}: its solver reported no status to bind an entry to")
        elif r["scenario"] not in fingerprints:
            out.append(f"{what}: the scenario is not in the run's suite, no fingerprint")
    return out


def suite_fingerprints(run) -> dict[str, str]:
    """The fingerprints of the scenarios of the run in folder `run`: its store's suite, seed and
    families, built again (`store.Store.fingerprints`)."""
    from pathlib import Path
    from .store import StoreError, read_store
    store = read_store(Path(run) / "store")
    fingerprints = store.fingerprints()
    if fingerprints is None:
        raise StoreError(f"{store.folder}: its suite {store.manifest.get('suite')!r} is not one this version makes")
    return fingerprints


def to_toml(entries: list[ExpectedFailure], header: list[str]) -> str:
    """The entries as the TOML `expected.load_expected` reads, after `header` as comments."""
    lines = [f"# {line}".rstrip() for line in header] + [""]
    for e in entries:
        lines.append("[[expected]]")
        lines.append(f"scenario = {json.dumps(e.scenario, ensure_ascii=False)}")
        lines.append(f"check = {json.dumps(e.check, ensure_ascii=False)}")
        if e.role != "audited":
            lines.append(f"role = {json.dumps(e.role)}")
        if e.quantity is not None:
            lines.append(f"quantity = {json.dumps(e.quantity)}")
        if e.at_most is not None:
            lines.append(f"at_most = {e.at_most!r}")
        if e.status is not None:
            lines.append(f"status = {json.dumps(e.status, ensure_ascii=False)}")
        if e.fingerprint is not None:
            lines.append(f"fingerprint = {json.dumps(e.fingerprint)}")
        if e.agreement_class is not None:
            lines.append(f"agreement_class = {json.dumps(e.agreement_class)}")
        lines.append(f"reason = {json.dumps(e.reason, ensure_ascii=False)}")
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="write an expected-failures TOML from a stored run")
    parser.add_argument("run", help="an OUT folder of ocp-verify run/gate/audit (its results.csv or .parquet)")
    args = parser.parse_args(argv)
    from .store import StoreError
    try:
        frame = read_rows(args.run)
        fingerprints = suite_fingerprints(args.run)
    except (OSError, ValueError, KeyError, StoreError) as exc:
        print(f"expected_measured: {args.run}: {exc} (a run folder of ocp-verify run/gate/audit, with its store)",
              file=sys.stderr)
        return 2
    entries = measured(frame, fingerprints)
    for what in unexcusable(frame, fingerprints):
        print(f"expected_measured: not listed: {what}", file=sys.stderr)
    first = frame.iloc[0] if len(frame) else {}
    header = [f"Expected failures measured on a stored run ({args.run}): {len(entries)} failing rows.",
              f"suite {first.get('suite', '?')}, revision {first.get('git_rev', '?')}, "
              f"{frame['scenario'].nunique()} scenarios; written by python -m verification.expected_measured."]
    sys.stdout.write(to_toml(entries, header))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
