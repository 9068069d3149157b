"""The tables of a run (issue 4, item 4): pure functions of the flat rows (`verification.rows`,
STYLE habit 7), each returning a DataFrame, so that rebuilding them from a saved ``results.csv``
gives the same tables. `verification.report` renders them, `verification.plots` draws from them.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from .check_registry import names as check_names
from .rows import AGREEMENT_CLASSES, COLUMNS

# Display order of the suite's families; families not listed follow, sorted by name.
FAMILY_ORDER = ["paper", "convex", "random_m1", "random_m2", "random_m3", "double_integrator", "3d", "stress",
                "closed_loop_paper", "closed_loop_random"]
SCENARIO_KEY = ["family", "scenario"]
# Table I of the paper: solve times in s on a 20 MHz 80386, for N = 1..5 obstacles (SPEC §6).
PAPER_1994_S = {"easy": (0.04, 0.05, 0.05, 0.06, 0.07), "complex": (1.1, 1.22, 1.97, 2.71, 3.26)}
TABLE1_NAME = re.compile(r"^table1-(easy|complex)-(\d+)$")
NO_DATA = "no data"
_STRING_COLUMNS = ["suite", "family", "scenario", "model", "mission", "solver", "role", "check", "quantity",
                   "status", "detail", "git_rev", "versions", "machine"]
_FLOAT_COLUMNS = ["value", "tolerance", "cost", "solve_time_s", "setup_time_s"]


def normalize(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows with every column of `rows.COLUMNS` and one dtype per column.

    A frame made in memory and the same frame read back from CSV differ in how empty strings and
    missing columns appear; every table starts from this form so both give equal tables.

    Parameters
    ----------
    frame : DataFrame
        Rows with (a subset of) the columns of `rows.COLUMNS`.

    Returns
    -------
    DataFrame
        A copy with all of `rows.COLUMNS` (missing ones empty), strings without NaN, floats as
        float64 and ``passed`` as bool, in the original row order with a fresh index.
    """
    f = frame.copy().reset_index(drop=True)
    for col in COLUMNS:
        if col not in f.columns:
            f[col] = "" if col in _STRING_COLUMNS else np.nan
    for col in _STRING_COLUMNS:
        f[col] = f[col].fillna("").astype(str)
    for col in _FLOAT_COLUMNS:
        f[col] = pd.to_numeric(f[col], errors="coerce").astype(float)
    f["n_obstacles"] = pd.to_numeric(f["n_obstacles"], errors="coerce")
    f["passed"] = f["passed"].fillna(False).astype(bool)
    return f[COLUMNS + [c for c in f.columns if c not in COLUMNS]]


def _rank(values: pd.Series, known: list[str]) -> pd.Series:
    """Sort key: the position in `known`, unknown values after them by name."""
    extra = sorted(set(values) - set(known))
    position = {v: i for i, v in enumerate(list(known) + extra)}
    return values.map(position)


def _sorted(table: pd.DataFrame, **known: list[str]) -> pd.DataFrame:
    """`table` sorted by the columns named in `known` (in that order), each by `_rank`."""
    keys = [f"_rank_{col}" for col in known]
    ranked = table.assign(**{f"_rank_{col}": _rank(table[col], order) for col, order in known.items()})
    return ranked.sort_values(keys, kind="mergesort").drop(columns=keys).reset_index(drop=True)


def provenance(frame: pd.DataFrame) -> dict[str, object]:
    """Run provenance: git_rev, versions and machine from the first row, and the run's size.

    Returns
    -------
    dict
        Keys ``git_rev, versions, machine, suites, scenarios, rows, failing_rows``; the first three
        are `NO_DATA` when there are no rows.
    """
    f = normalize(frame)
    first = f.iloc[0] if len(f) else None
    info = {key: (first[key] if first is not None and first[key] else NO_DATA)
            for key in ("git_rev", "versions", "machine")}
    info["suites"] = ", ".join(sorted(set(f["suite"]) - {""})) or NO_DATA
    info["scenarios"] = int(len(f.drop_duplicates(SCENARIO_KEY)))
    info["rows"] = int(len(f))
    info["failing_rows"] = int((~f["passed"]).sum())
    return info


def pass_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """Passed and total (scenario, solver) pairs per family and check.

    A (scenario, solver) passes a check when all its rows of that check pass.

    Returns
    -------
    DataFrame
        Columns ``family, check, passed, total`` (ints), families in `FAMILY_ORDER`, checks in
        `check_registry.names()` order.
    """
    f = normalize(frame)
    if f.empty:
        return pd.DataFrame({"family": [], "check": [], "passed": [], "total": []}).astype(
            {"passed": int, "total": int})
    units = f.groupby(["family", "check", "scenario", "solver"], sort=False)["passed"].all().reset_index()
    counts = units.groupby(["family", "check"], sort=False)["passed"].agg(["sum", "size"]).reset_index()
    counts = counts.rename(columns={"sum": "passed", "size": "total"}).astype({"passed": int, "total": int})
    return _sorted(counts, family=FAMILY_ORDER, check=check_names())


def agreement_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """How many scenarios of each family fall in each agreement class (SPEC §4).

    Returns
    -------
    DataFrame
        Columns ``family``, one per class of `rows.AGREEMENT_CLASSES` (then any other class found)
        and ``total``; one row per family with agreement rows.
    """
    f = normalize(frame)
    classes = f[(f["check"] == "agreement") & (f["quantity"] == "class")]
    columns = AGREEMENT_CLASSES + sorted(set(classes["detail"]) - set(AGREEMENT_CLASSES))
    if classes.empty:
        return pd.DataFrame({c: [] for c in ["family"] + columns + ["total"]}).astype(
            {c: int for c in columns + ["total"]})
    counts = classes.groupby(["family", "detail"]).size().unstack(fill_value=0)
    counts = counts.reindex(columns=columns, fill_value=0).astype(int)
    counts["total"] = counts.sum(axis=1)
    counts.columns.name = None
    return _sorted(counts.reset_index(), family=FAMILY_ORDER)


def gap_table(frame: pd.DataFrame) -> pd.DataFrame:
    """The optimality gap (SPEC §4.1) per family and solver: scenarios with a best-known optimum,
    the median and largest gap, and how many exceed the gap policy's tolerance.

    Returns
    -------
    DataFrame
        Columns ``family, solver, scenarios, median_gap, max_gap, over_tolerance``; a last row per
        solver over all families (family ``all``).
    """
    f = normalize(frame)
    gaps = f[(f["check"] == "optimality_gap") & (f["quantity"] == "gap") & f["value"].notna()]
    columns = ["family", "solver", "scenarios", "median_gap", "max_gap", "over_tolerance"]
    if gaps.empty:
        return pd.DataFrame({c: [] for c in columns})
    tolerance = gaps.loc[np.isfinite(gaps["tolerance"]), "tolerance"]
    tol = float(tolerance.iloc[0]) if len(tolerance) else 1e-3

    def summarise(group):
        return pd.Series({"scenarios": len(group), "median_gap": float(group["value"].median()),
                          "max_gap": float(group["value"].max()), "over_tolerance": int((group["value"] > tol).sum())})

    per_family = gaps.groupby(["family", "solver"], sort=False).apply(summarise, include_groups=False).reset_index()
    overall = gaps.groupby("solver", sort=False).apply(summarise, include_groups=False).reset_index()
    overall.insert(0, "family", "all")
    table = pd.concat([_sorted(per_family, family=FAMILY_ORDER), overall], ignore_index=True)
    return table.astype({"scenarios": int, "over_tolerance": int})[columns]


TWO_SIDED = ("cost_gap", "cross_reference_from_audited", "cross_audited_from_reference")


def _ratio(value: pd.Series, tolerance: pd.Series, quantity: pd.Series | None = None) -> pd.Series:
    """value / tolerance (|value| for two-sided quantities); a zero tolerance gives inf (0 for a
    zero value), NaN stays NaN."""
    magnitude = value.abs() if quantity is None else value.where(~quantity.isin(TWO_SIDED), value.abs())
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = magnitude / tolerance
    zero_tol = tolerance == 0
    ratio[zero_tol] = np.where(magnitude[zero_tol] > 0, np.inf, 0.0)
    return ratio


def worst_cases(frame: pd.DataFrame, n: int = 10) -> pd.DataFrame:
    """The `n` rows with the largest value/tolerance (closest to failing, or failing worst) among
    failing rows (all rows if none fail).

    Rows whose ratio is undefined (NaN value or tolerance) come last, in row order.

    Returns
    -------
    DataFrame
        Columns ``family, scenario, solver, check, quantity, value, tolerance, ratio, passed,
        status, detail``.
    """
    f = normalize(frame)
    failing = f[~f["passed"]]
    # passing agreement rows are listed under Disagreements: their cost gaps are findings, not margins
    pool = failing if len(failing) else f[f["check"] != "agreement"]
    pool = pool.assign(ratio=_ratio(pool["value"], pool["tolerance"], pool["quantity"]))
    pool = pool.sort_values("ratio", ascending=False, na_position="last", kind="mergesort")
    columns = ["family", "scenario", "solver", "check", "quantity", "value", "tolerance", "ratio",
               "passed", "status", "detail"]
    return pool.head(n)[columns].reset_index(drop=True)


def disagreements(frame: pd.DataFrame) -> pd.DataFrame:
    """Every agreement row whose class is not ``agree``, with its cost gap J_audited − J_reference.

    Returns
    -------
    DataFrame
        Columns ``family, scenario, class, cost_gap, lower`` where ``lower`` names the solver with
        the lower cost (the audited's or the reference's name, ``equal``, or empty without a gap).
    """
    f = normalize(frame)
    agreement = f[f["check"] == "agreement"]
    classes = agreement[(agreement["quantity"] == "class") & (agreement["detail"] != "agree")]
    gaps = agreement[agreement["quantity"] == "cost_gap"].drop_duplicates(SCENARIO_KEY + ["solver"])
    table = classes[SCENARIO_KEY + ["solver", "detail"]].merge(
        gaps[SCENARIO_KEY + ["solver", "value"]], on=SCENARIO_KEY + ["solver"], how="left")
    table = table.rename(columns={"detail": "class", "value": "cost_gap"}).drop(columns="solver")
    gap = table["cost_gap"].astype(float)
    audited, reference = roles(frame)
    table["lower"] = np.select([gap < 0, gap > 0, gap == 0], [audited, reference, "equal"], default="")
    return _sorted(table, family=FAMILY_ORDER)


def closed_loop_table(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per closed-loop run (scenario × controller): collision, clearance, closed-loop J,
    per-step solve time and the agreement class of the two controllers.

    Returns
    -------
    DataFrame
        Columns ``family, scenario, controller, collision, min_gamma, min_distance,
        closed_loop_J, step_median_ms, step_p95_ms, step_max_ms, class``.
    """
    f = normalize(frame)
    safety = f[f["check"] == "closed_loop_safety"]
    columns = ["family", "scenario", "controller", "collision", "min_gamma", "min_distance", "closed_loop_J",
               "step_median_ms", "step_p95_ms", "step_max_ms", "class"]
    if safety.empty:
        return pd.DataFrame({c: [] for c in columns})
    key = SCENARIO_KEY + ["solver"]
    values = f[f["check"].isin(["closed_loop_safety", "closed_loop_timing"])].pivot_table(
        index=key, columns="quantity", values="value", aggfunc="first")
    cost = safety.drop_duplicates(key).set_index(key)["cost"]
    cls = f[(f["check"] == "closed_loop_agreement") & (f["quantity"] == "class")]
    cls = cls.drop_duplicates(SCENARIO_KEY).set_index(SCENARIO_KEY)["detail"].str.split(":").str[0]
    table = pd.DataFrame({
        "collision": values["collisions"] > 0, "min_gamma": values["min_gamma"],
        "min_distance": values["min_distance"], "closed_loop_J": cost,
        "step_median_ms": values["step_median_s"] * 1e3, "step_p95_ms": values["step_p95_s"] * 1e3,
        "step_max_ms": values["step_max_s"] * 1e3}).reset_index().rename(columns={"solver": "controller"})
    table["class"] = [cls.get((fam, sc), "") for fam, sc in zip(table["family"], table["scenario"])]
    order = {name: i for i, name in enumerate(dict.fromkeys(safety["scenario"]))}
    reference = roles(frame)[1]
    rank = lambda c: c.map(order) if c.name == "scenario" else (c == reference).astype(int)  # noqa: E731 - audited first
    table = table.sort_values(["scenario", "controller"], key=rank)
    return _sorted(table[columns].reset_index(drop=True), family=FAMILY_ORDER)


def scenario_timing(frame: pd.DataFrame, quantity: str = "median_s") -> pd.DataFrame:
    """One timing value (s) per scenario and solver, from the ``timing`` rows of `quantity`.

    Repeated rows of one (scenario, solver), e.g. from two suites, are reduced by their median.

    Returns
    -------
    DataFrame
        Columns ``family, scenario, K, n_obstacles, solver, seconds``.
    """
    f = normalize(frame)
    rows = f[(f["check"] == "timing") & (f["quantity"] == quantity) & np.isfinite(f["value"])]
    rows = rows.assign(K=pd.to_numeric(rows["K"], errors="coerce"))
    table = rows.groupby(SCENARIO_KEY + ["solver"], sort=False).agg(
        K=("K", "first"), n_obstacles=("n_obstacles", "first"), seconds=("value", "median")).reset_index()
    return table[["family", "scenario", "K", "n_obstacles", "solver", "seconds"]]


def _median_ms(times: pd.DataFrame, solver: str) -> float:
    seconds = times.loc[times["solver"] == solver, "seconds"]
    return float(seconds.median() * 1e3) if len(seconds) else math.nan


def _div(a: float, b: float) -> float:
    """a / b, NaN where b is zero or NaN (a ratio of times that does not exist)."""
    return a / b if b and not math.isnan(b) else math.nan


def roles(frame: pd.DataFrame) -> tuple[str, str]:
    """(audited, reference) solver names of a run, read from its rows: the audited solver is
    judged by ``kkt_paper``, the reference by ``kkt_ipopt`` (its multipliers)."""
    f = normalize(frame)
    audited = f.loc[(f["check"] == "kkt_paper") & (f["role"] != "reference"), "solver"]
    reference = f.loc[(f["check"] == "kkt_ipopt") & (f["role"] != "audited"), "solver"]
    return (audited.iloc[0] if len(audited) else "paper"), (reference.iloc[0] if len(reference) else "ipopt")


def timing_table(frame: pd.DataFrame) -> pd.DataFrame:
    """The audited solver vs the reference per family: median over the family's scenarios of
    each median_s; the solvers' names in the columns ``audited`` and ``reference``.

    Returns
    -------
    DataFrame
        Columns ``family, n_scenarios, audited, reference, audited_ms, reference_ms,
        reference_over_audited``; a last row ``all`` pools every scenario. Empty without timing
        rows of the two solvers.
    """
    audited, reference = roles(frame)
    times = scenario_timing(frame)
    times = times[times["solver"].isin([audited, reference])]
    records = []
    groups = [(family, times[times["family"] == family]) for family in times["family"].unique()]
    for family, group in groups + ([("all", times)] if len(times) else []):
        mine, ref = _median_ms(group, audited), _median_ms(group, reference)
        records.append({"family": family, "n_scenarios": int(len(group.drop_duplicates(SCENARIO_KEY))),
                        "audited": audited, "reference": reference, "audited_ms": mine, "reference_ms": ref,
                        "reference_over_audited": _div(ref, mine)})
    columns = ["family", "n_scenarios", "audited", "reference", "audited_ms", "reference_ms", "reference_over_audited"]
    table = pd.DataFrame(records, columns=columns).astype({"n_scenarios": int})
    return _sorted(table, family=FAMILY_ORDER + ["all"])


def table1(frame: pd.DataFrame) -> pd.DataFrame:
    """The paper's Table I beside our median solve times of the ``table1-*`` scenarios.

    Returns
    -------
    DataFrame
        Ten rows (easy then complex, N = 1..5), columns ``case, N, scenario, paper_1994_s,
        audited_ms, reference_ms, speedup_vs_1994`` (the 1994 time over the audited solver's) and
        ``reference_over_audited``. Our times are NaN where the run has no timing row for them.
    """
    audited, reference = roles(frame)
    times = scenario_timing(frame)
    times = times[times["scenario"].str.match(TABLE1_NAME)]
    records = []
    for case, seconds_1994 in PAPER_1994_S.items():
        for n, t_1994 in enumerate(seconds_1994, start=1):
            name = f"table1-{case}-{n}"
            ours = times[times["scenario"] == name]
            mine, ref = _median_ms(ours, audited), _median_ms(ours, reference)
            records.append({"case": case, "N": n, "scenario": name, "paper_1994_s": t_1994,
                            "audited_ms": mine, "reference_ms": ref,
                            "speedup_vs_1994": _div(t_1994 * 1e3, mine),
                            "reference_over_audited": _div(ref, mine)})
    return pd.DataFrame(records)


# --- rendering: one list of blocks, written as Markdown and as HTML, so both hold the same content
