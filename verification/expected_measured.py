"""An expected-failures file written from a stored run: every check that failed there (and every
inconclusive check of the reference), each with the reason its rows give.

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

from .expected import SUITE_SCENARIO, ExpectedFailure, row_sides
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


def measured(frame: pd.DataFrame) -> list[ExpectedFailure]:
    """One entry per (scenario, check, side) that fails the gate or is inconclusive in `frame`;
    for a check on the whole suite, one per quantity, bounded by the value measured (``at_most``)."""
    bad = gate_failures(frame) | inconclusive(frame)
    if not bad.any():
        return []
    framed = frame.assign(side=row_sides(frame))
    keys = framed[bad][["scenario", "check", "side"]].drop_duplicates()
    groups = framed.groupby(["scenario", "check", "side"], sort=False)
    out = []
    for scenario, check, role in keys.itertuples(index=False):
        rows = groups.get_group((scenario, check, role))
        if scenario != SUITE_SCENARIO:
            out.append(ExpectedFailure(scenario, check, _reason(rows), role))
            continue
        for _, row in rows[bad[rows.index]].iterrows():   # a suite row: its share, bounded
            bound = _bound(float(row["value"]))
            if bound < 1:   # a share of (nearly) every scenario cannot be excused (`load_expected`)
                out.append(ExpectedFailure(scenario, check, _reason(rows.loc[[row.name]]), role, str(row["quantity"]),
                                           bound))
    return out


def unexcusable(frame: pd.DataFrame) -> list[str]:
    """The failing whole-suite rows `measured` writes no entry for: a share whose bound would be 1."""
    rows = frame[(frame["scenario"] == SUITE_SCENARIO) & gate_failures(frame)]
    return [f"{r['check']}[{r['quantity']}] of {r['solver']} = {_number(r['value'])}" for _, r in rows.iterrows()
            if _bound(float(r["value"])) >= 1]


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
        lines.append(f"reason = {json.dumps(e.reason, ensure_ascii=False)}")
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="write an expected-failures TOML from a stored run")
    parser.add_argument("run", help="an OUT folder of ocp-verify run/gate/audit (its results.csv or .parquet)")
    args = parser.parse_args(argv)
    try:
        frame = read_rows(args.run)
    except (OSError, ValueError) as exc:
        print(f"expected_measured: {args.run}: {exc}", file=sys.stderr)
        return 2
    entries = measured(frame)
    for what in unexcusable(frame):
        print(f"expected_measured: not listed: {what}, a share of every scenario, which no entry may excuse",
              file=sys.stderr)
    first = frame.iloc[0] if len(frame) else {}
    header = [f"Expected failures measured on a stored run ({args.run}): {len(entries)} checks.",
              f"suite {first.get('suite', '?')}, revision {first.get('git_rev', '?')}, "
              f"{frame['scenario'].nunique()} scenarios; written by python -m verification.expected_measured."]
    sys.stdout.write(to_toml(entries, header))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
