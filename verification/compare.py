"""The comparison report of `ocp-verify compare` (issue 14): N solvers, each audited on one suite
against the same reference, side by side.

Every table is a function of the runs' rows (one frame per audited solver):
- `family_table`: per family and solver, the share of checks passed, the median and largest
  optimality gap to the best-known optimum (inf for a scenario without a verified answer), the
  median solve time and its ratio to the fastest solver of the family;
- `agreement_matrix`: for every pair of solvers, on how many scenarios both answers are verified
  (``kkt_paper`` and ``second_order`` pass) and reach the same optimum (costs within
  ``agree_cost_rtol``), out of the scenarios both verified;
- `worst_cases`: per solver, the scenarios with the largest gap;
and a Dolan–Moré performance profile over the N solvers (`plots.plot_performance_profile`).
"""
from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pandas as pd

from .policy import SUITE
from .report import render_html, render_markdown
from .tables import FAMILY_ORDER, _sorted, normalize, roles
from .tolerances import Tolerances

KEY = ["family", "scenario"]


def _audited_rows(frames: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Each run's per-scenario rows of its audited solver (the reference's are the same in every run)."""
    parts = []
    for f in frames.values():
        f = normalize(f)
        parts.append(f[(f["role"] == "audited") & (f["family"] != SUITE)])
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def _gaps(mine: pd.DataFrame) -> pd.Series:
    """Per scenario of the solver's rows that has an optimality gap (the open-loop ones), the gap
    to the best-known optimum; +inf where the solver has no verified answer (its ``kkt_paper``
    failed: it raised, timed out or is not stationary), as the performance profile counts an
    unsolved scenario. Left out, such scenarios made a solver that failed 12 of 14 show the best
    gaps of a comparison (audit 23). NaN stays where a verified answer has no best known to
    compare with (the reference failed too): the statistics leave it out."""
    gap = mine[(mine["check"] == "optimality_gap") & (mine["quantity"] == "gap")].groupby("scenario")["value"].first()
    verified = mine[mine["check"] == "kkt_paper"].groupby("scenario")["passed"].all().reindex(gap.index)
    return gap.astype(float).mask(~verified.fillna(False).astype(bool), np.inf)


def family_table(frames: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Columns ``family, solver, checks_passed, scenarios, with_gap, median_gap, max_gap, median_ms,
    ratio_to_fastest``; `scenarios` counts those with a gap row (open loop), `with_gap` those of
    them with a finite gap; a scenario without a verified answer counts as an infinite gap
    (`_gaps`), as the performance profile counts it. Closed-loop families have no gap (NaN)."""
    rows = _audited_rows(frames)
    records = []
    for (family, solver), mine in rows.groupby(["family", "solver"], sort=False):
        units = mine.groupby(["scenario", "check"])["passed"].all()
        gaps = _gaps(mine)
        times = mine[(mine["check"] == "timing") & (mine["quantity"] == "median_s")]["value"]
        records.append({"family": family, "solver": solver, "checks_passed": float(units.mean()),
                        "scenarios": len(gaps), "with_gap": int(np.isfinite(gaps).sum()),
                        "median_gap": float(gaps.dropna().median()) if gaps.notna().any() else np.nan,
                        "max_gap": float(gaps.max()) if gaps.notna().any() else np.nan,
                        "median_ms": float(times.median() * 1e3) if len(times) else np.nan})
    table = pd.DataFrame(records, columns=["family", "solver", "checks_passed", "scenarios", "with_gap", "median_gap",
                                           "max_gap", "median_ms"])
    fastest = table.groupby("family")["median_ms"].transform("min")
    table["ratio_to_fastest"] = table["median_ms"] / fastest
    return _sorted(table, family=FAMILY_ORDER)


def _verified_costs(frames: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Per solver and scenario: the judged cost and whether the answer is verified."""
    rows = _audited_rows(frames)
    kkt = rows[rows["check"] == "kkt_paper"]
    verified = rows[rows["check"].isin(["kkt_paper", "second_order"])].groupby(KEY + ["solver"])["passed"].all()
    cost = kkt.groupby(KEY + ["solver"])["cost"].first()
    return pd.DataFrame({"cost": cost, "verified": verified}).reset_index()


def agreement_matrix(frames: dict[str, pd.DataFrame], rtol: float = Tolerances().agree_cost_rtol) -> pd.DataFrame:
    """Columns ``solver_a, solver_b, same_optimum, both_verified, share``: one row per pair."""
    costs = _verified_costs(frames)
    solvers = list(frames)
    records = []
    for a, b in itertools.combinations(solvers, 2):
        pa = costs[costs["solver"] == a].set_index(KEY)
        pb = costs[costs["solver"] == b].set_index(KEY)
        both = pa.add_suffix("_a").join(pb.add_suffix("_b"), how="inner")
        both = both[both["verified_a"].astype(bool) & both["verified_b"].astype(bool)]
        scale = np.maximum(1.0, np.abs(both["cost_b"]))
        same = int((np.abs(both["cost_a"] - both["cost_b"]) <= rtol * scale).sum())
        records.append({"solver_a": a, "solver_b": b, "same_optimum": same, "both_verified": len(both),
                        "share": same / len(both) if len(both) else np.nan})
    return pd.DataFrame(records, columns=["solver_a", "solver_b", "same_optimum", "both_verified", "share"])


def worst_cases(frames: dict[str, pd.DataFrame], n: int = 3) -> pd.DataFrame:
    """Per solver, the `n` scenarios with the largest optimality gap (those without a verified
    answer first, gap inf), and their failing checks."""
    rows = _audited_rows(frames)
    records = []
    for solver, mine in rows.groupby("solver", sort=False):
        family = mine.groupby("scenario")["family"].first()
        gaps = _gaps(mine).dropna().sort_values(ascending=False, kind="stable")[:n]   # no answer (inf) first
        for scenario, gap in gaps.items():
            failing = mine[(mine["scenario"] == scenario) & ~mine["passed"].astype(bool)]["check"].unique()
            records.append({"solver": solver, "family": family[scenario], "scenario": scenario, "gap": gap,
                            "failing_checks": ", ".join(sorted(failing))})
    return pd.DataFrame(records, columns=["solver", "family", "scenario", "gap", "failing_checks"])


def _verdict(frame: pd.DataFrame, missing: int) -> str:
    from .policy import gate_failures
    failing = int(gate_failures(frame).sum())
    if missing:   # chunks never run: nothing is known of their scenarios
        return f"INCOMPLETE ({missing} chunks not run; {failing} failing rows in the rest)"
    return f"{'FAIL' if failing else 'PASS'} ({failing} failing rows)"


def write_comparison(frames: dict[str, pd.DataFrame], out: Path, missing: dict[str, int] | None = None,
                     settings=()) -> list[Path]:
    """``compare.md``, ``compare.html``, ``compare.csv`` (the family table) and the profile plot
    ``compare_plots/performance_profile.png`` in `out`; `missing`: per solver, the chunks of its
    sweep that were not run (its verdict is then INCOMPLETE, not PASS); `settings`: the judging
    settings of the config that are not the defaults, said below the verdicts."""
    from .plots import plot_performance_profile
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    families = family_table(frames)
    everything = pd.concat([normalize(f) for f in frames.values()], ignore_index=True)
    profile = plot_performance_profile(everything, out / "compare_plots" / "performance_profile.png",
                                       solvers=tuple(frames))
    verdicts = [f"{solver}: {_verdict(f, (missing or {}).get(solver, 0))}" for solver, f in frames.items()]
    if settings:
        verdicts.append("Judged with settings of the run's --config that are not the defaults: "
                        + ", ".join(settings) + ". These verdicts are the verdicts under them.")
    reference = roles(next(iter(frames.values())))[1]
    blocks = [("h1", "Comparison of " + ", ".join(frames))] + [("p", v) for v in verdicts] + [
        ("p", f"Each solver audited on the same suite against the same reference ({reference}); "
              "every run's own report is in its folder."),
        ("h2", "Per family"),
        ("p", "checks_passed: share of (scenario, check) pairs of the solver that pass; gap to the best-known "
              "optimum over every open-loop scenario, inf where the solver has no verified answer (with_gap of "
              "the scenarios have a finite one); median_ms: median of the per-scenario median solve times, a "
              "plugin's including the round trip to its own process; ratio_to_fastest within the family."),
        ("table", families),
        ("h2", "Agreement matrix"),
        ("p", "Pairs of solvers: scenarios where both answers are verified (kkt_paper and second_order pass) and "
              "their costs agree (same optimum)."), ("table", agreement_matrix(frames)),
        ("h2", "Worst cases per solver"), ("table", worst_cases(frames)),
        ("h2", "Performance profile (Dolan–Moré)"), ("img", "performance_profile",
                                                      profile.relative_to(out).as_posix())]
    written = [out / "compare.md", out / "compare.html", out / "compare.csv"]
    written[0].write_text(render_markdown(blocks), encoding="utf-8")
    written[1].write_text(render_html(blocks, "Solver comparison"), encoding="utf-8")
    families.to_csv(written[2], index=False)
    return written + [profile]
