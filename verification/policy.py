"""The gap policy (SPEC §4.1): how the optimality gaps of a whole suite become one verdict.

A single worse local minimum is a finding, not a defect: a local method from the desired motion
may settle for a worse homotopy class now and then. So a scenario's ``gap`` row (checks
``optimality_gap`` and ``closed_loop_gap``) records whether it is within the policy's tolerance,
but the gate judges those rows together: one ``gap_policy`` row per solver and gap check, on the
suite, fails when the share of the solver's judged scenarios over the tolerance exceeds
the allowed share of `GapPolicy` (the named share, or the reference's own share and the margin,
doubled where a sign test finds the audited solver's extra misses chance). Every other row a
gate reads follows the plain pass rule,
except the reference's failures: they make a comparison inconclusive (`inconclusive`), are counted
apart and never fail the audited solver's gate.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .rows import make_row, to_frame
from .tolerances import GapPolicy

# (check, quantity) of the rows the gate judges through the policy instead of one by one
POLICY_JUDGED = (("optimality_gap", "gap"), ("closed_loop_gap", "gap"))
POLICY_CHECK = "gap_policy"
COVERAGE_CHECK = "reference_coverage"
COVERAGE_QUANTITY = "inconclusive_share"
SUITE_CHECKS = (POLICY_CHECK, COVERAGE_CHECK)   # the rows about a whole suite, made from the others
SUITE = "(suite)"   # the scenario and family of a row about the whole suite


def policy_judged(frame: pd.DataFrame) -> pd.Series:
    """Which rows are judged through the policy (a boolean mask of `frame`)."""
    mask = pd.Series(False, index=frame.index)
    for check, quantity in POLICY_JUDGED:
        mask |= (frame["check"] == check) & (frame["quantity"] == quantity)
    return mask


def _share_over(values: pd.Series, tolerance: float) -> float:
    return float((~(values <= tolerance)).mean()) if len(values) else math.nan


# The reference's checks that verify its answer: a scenario where one of them failed (IPOPT stopped
# at max_iter on a saddle, say) is no evidence of how often a good local method misses the best
# known optimum, so it does not raise the audited solver's allowed share.
VERIFYING_CHECKS = ("consistency", "kkt_ipopt", "second_order")


def _of_reference(frame: pd.DataFrame, reference: str) -> pd.Series:
    """Which rows are the reference's: by role, or by the solver's name in rows without roles."""
    return frame["role"] == "reference" if (frame["role"] != "").any() else frame["solver"] == reference


def _unverified_rows(frame: pd.DataFrame, reference: str) -> pd.DataFrame:
    """The reference's failing rows of `VERIFYING_CHECKS`: where its answer is not verified."""
    return frame[_of_reference(frame, reference) & frame["check"].isin(VERIFYING_CHECKS)
                 & ~frame["passed"].astype(bool)]


def _unverified_reference(frame: pd.DataFrame, reference: str) -> set:
    """The scenarios on which the reference's answer failed one of `VERIFYING_CHECKS`."""
    return set(_unverified_rows(frame, reference)["scenario"])


def sign_test_p(extra: int, fewer: int) -> float:
    """P(X >= extra) for X ~ Binomial(extra + fewer, 1/2): the one-sided sign test of the
    scenarios where exactly one of two solvers missed (`extra` the audited solver alone, `fewer`
    the reference alone), under "both are equally good" (each such miss equally likely either's)."""
    n = extra + fewer
    return sum(math.comb(n, k) for k in range(extra, n + 1)) / 2 ** n


def _best_known(frame: pd.DataFrame, indices) -> pd.DataFrame:
    """The best-known rows of the tasks `indices`: one row per task, a column per quantity
    (``J_best``, ``J_reference_best``, ``starts``)."""
    best = frame[(frame["check"] == "best_known") & frame["index"].isin(indices)]
    return best.pivot_table(index="index", columns="quantity", values="value", aggfunc="first")


def _discordant(frame: pd.DataFrame, rows: pd.DataFrame, over: pd.DataFrame, ref: pd.DataFrame,
                tolerance: float) -> tuple[int, int]:
    """(extra, fewer): the audited solver's scenarios over `tolerance` where the reference's
    verified answer is not (or there is none), and the reference's over it where the audited
    solver's is not. A reference miss counts only where the best-known optimum is no lower than
    the reference's own best over its starts: where it is lower, the audited answer set it, and a
    solver's own better minima must not buy it misses elsewhere (review of audit 22). A NaN gap
    of the reference is no miss."""
    mine = set(over["scenario"])
    ref_over = ref[ref["value"] > tolerance]
    by_index = _best_known(frame, ref_over["index"])
    evidence = set()
    if {"J_best", "J_reference_best"} <= set(by_index.columns):
        its_own = by_index["J_best"] >= by_index["J_reference_best"]   # NaN (nothing of its own verified): no
        evidence = set(ref_over["scenario"][ref_over["index"].map(its_own).fillna(False).astype(bool)])
    extra = len(mine - set(ref_over["scenario"]))
    fewer = len((evidence & set(rows["scenario"])) - mine)
    return extra, fewer


def _own_gaps(frame: pd.DataFrame, ref: pd.DataFrame) -> pd.DataFrame:
    """The reference's gap rows `ref` with each gap measured against the reference's own best
    (`J_reference_best`, or its answer of the run where that is lower) wherever the audited
    answer set the best-known optimum below it: the audited solver's own better minima must not
    raise the reference's share of misses, which sets the share the audited solver is allowed
    (audit 24 F5; `_discordant` already keeps them out of the sign test). J of the reference is
    J_best + gap max(1, |J_best|)."""
    by_index = _best_known(frame, ref["index"])
    if ref.empty or not {"J_best", "J_reference_best"} <= set(by_index.columns):
        return ref
    J_best = ref["index"].map(by_index["J_best"]).astype(float)
    J_own = ref["index"].map(by_index["J_reference_best"]).astype(float)
    J_ref = J_best + ref["value"].astype(float) * np.maximum(1.0, J_best.abs())
    own = np.fmin(J_own, J_ref)          # its own search verified nothing (NaN): its answer of the run
    set_by_audited = (J_best < own).to_numpy()             # NaN compares False: left as it is
    if not set_by_audited.any():
        return ref
    ref = ref.copy()
    ref.loc[set_by_audited, "value"] = ((J_ref - own) / np.maximum(1.0, own.abs()))[set_by_audited]
    return ref


def _suite_info(first: pd.Series) -> dict:
    """The scenario and provenance columns of a row about the whole suite, from one of its rows."""
    return dict(suite=first["suite"], family=SUITE, scenario=SUITE, index=-1, model="", mission="", p=0, K=0,
                n_obstacles=0, git_rev=first["git_rev"], versions=first["versions"], machine=first["machine"])


def policy_rows(frame: pd.DataFrame, policy: GapPolicy, reference: str = "ipopt") -> list[dict]:
    """One ``gap_policy`` row per (solver, gap check) with judged gaps (a finite tolerance; the
    reference's gaps and those without a best-known optimum are informational and not judged):
    the share of its scenarios over the tolerance, against the allowed share of `GapPolicy`."""
    out = []
    gaps = frame[policy_judged(frame)]
    judged = gaps[gaps["tolerance"].apply(math.isfinite)]
    if judged.empty:
        return out
    unevaluated = set(frame[evaluation_errors(frame)]["scenario"])   # no gap: left out of every share
    info = _suite_info(judged.iloc[0])
    for (solver, check), rows in judged.groupby(["solver", "check"], sort=True):
        over = rows[~rows["passed"].astype(bool)]
        share = len(over) / len(rows)
        tolerance = float(rows["tolerance"].iloc[0])
        allowed, why = policy.share, f"share {policy.share:g}"
        if check == "optimality_gap":   # the reference from its one start, on the same scenarios
            verified = rows["scenario"][~rows["scenario"].isin(_unverified_reference(frame, reference))]
            ref = gaps[(gaps["check"] == check) & _of_reference(gaps, reference) & gaps["scenario"].isin(verified)
                       & gaps["index"].isin(rows["index"])]   # this solver's tasks only (review of audit 22)
            ref = _own_gaps(frame, ref)
            ref_share = _share_over(ref["value"], tolerance)
            # The margin is a share, and on a suite of a few dozen scenarios the misses are counts
            # with a count's noise (audit 22: on 36 nonlinear scenarios 0.05 was 1.8 of them, and
            # the correct paper solver failed on 3 seeds of 12 with two more than IPOPT). Paired
            # on the same scenarios, a one-sided sign test asks whether the audited solver misses
            # more often than the reference; where it finds no evidence at `discordance_level`
            # the margin doubles, never more.
            extra, fewer = _discordant(frame, rows, over, ref, tolerance)
            p = sign_test_p(extra, fewer)
            chance = p >= policy.discordance_level
            margin = 2 * policy.share_margin if chance else policy.share_margin
            paired = f"{extra} misses of this solver alone against {fewer} of the reference alone"
            if math.isfinite(ref_share) and ref_share + margin > allowed:
                allowed = ref_share + margin
                why = (f"the reference's own share {ref_share:.3g} + twice the margin {policy.share_margin:g}: "
                       f"{paired}, sign test p = {p:.3g} >= {policy.discordance_level:g}" if chance else
                       f"the reference's own share {ref_share:.3g} + margin {policy.share_margin:g} ({paired}, "
                       f"p = {p:.3g})")
            elif math.isfinite(ref_share):
                why += f" ({paired}, p = {p:.3g})"
        names = ", ".join(f"{s} ({v:+.3g})" for s, v in zip(over["scenario"], over["value"]))
        out.append(make_row(info, solver=solver, role="suite", check=POLICY_CHECK, quantity=f"{check}_share", value=share,
                            tolerance=allowed, passed=share <= allowed,
                            detail=f"{len(over)} of {len(rows)} scenarios over the gap tolerance {tolerance:g} "
                                   f"(allowed: {why})" + (f": {names}" if names else "")
                                   + (f"; {len(unevaluated)} scenarios not evaluated (evaluation errors) are in no "
                                      "share: a verdict on the ones judged only" if unevaluated else "")))
    return out


# Agreement classes in which the audited answer was not compared with a verified reference answer.
UNCOMPARED_CLASSES = ("reference_failed", "both_failed")


def coverage_rows(frame: pd.DataFrame, policy: GapPolicy, reference: str = "ipopt") -> list[dict]:
    """One ``reference_coverage`` row per audited solver: the share of its evaluated scenarios on
    which the comparison with the reference is inconclusive (the reference's answer failed one of
    `VERIFYING_CHECKS`, or the agreement's class is one of `UNCOMPARED_CLASSES`), against
    ``GapPolicy.inconclusive_share``. One such scenario never fails the gate (`inconclusive`); a
    suite where the reference fails throughout must, because there the best-known optimum is the
    audited solver's own answer and its gaps are 0 by construction. Rows without roles (results
    from before roles were recorded) get none."""
    audited = frame[frame["role"] == "audited"]
    if audited.empty:
        return []
    tasks = audited.drop_duplicates("index").set_index("index")["solver"]   # a task audits one solver
    tasks = tasks[~tasks.index.isin(set(frame[evaluation_errors(frame)]["index"]))]
    classes = frame[frame["check"].isin(AGREEMENT_CHECKS) & (frame["quantity"] == "class")]
    uncompared = set(classes["index"][classes["detail"].astype(str).str.split(":").str[0].isin(UNCOMPARED_CLASSES)])
    uncompared |= set(_unverified_rows(frame, reference)["index"])
    info = _suite_info(audited.iloc[0])
    names = frame.drop_duplicates("index").set_index("index")["scenario"]
    out = []
    for solver, indices in tasks.groupby(tasks, sort=True):
        bad = [i for i in indices.index if i in uncompared]
        share = len(bad) / len(indices)
        allowed = policy.inconclusive_share
        listed = ", ".join(str(names[i]) for i in bad[:12]) + (" …" if len(bad) > 12 else "")
        out.append(make_row(info, solver=solver, role="suite", check=COVERAGE_CHECK, quantity=COVERAGE_QUANTITY,
                            value=share, tolerance=allowed, passed=share <= allowed,
                            detail=f"{len(bad)} of {len(indices)} scenarios compared with no verified answer of the "
                                   f"reference ({reference}; allowed: share {allowed:g})"
                                   + (f": {listed}" if bad else "")
                                   + ("" if share <= allowed else "; on them the best-known optimum may be the audited "
                                      "solver's own answer, so its gaps there say nothing")))
    return out


def with_policy(frame: pd.DataFrame, policy: GapPolicy, reference: str = "ipopt") -> pd.DataFrame:
    """`frame` with its suite rows (``gap_policy``, ``reference_coverage``) (re)computed from the others."""
    base = frame[~frame["check"].isin(SUITE_CHECKS)]
    extra = policy_rows(base, policy, reference) + coverage_rows(base, policy, reference)
    if not extra:
        return base.reset_index(drop=True)
    return pd.concat([base, to_frame(extra)], ignore_index=True)


# The checks that compare the audited answer with the reference's, open loop and closed loop.
AGREEMENT_CHECKS = ("agreement", "closed_loop_agreement")


def inconclusive(frame: pd.DataFrame) -> pd.Series:
    """The failing rows that are failures of the reference, not of the audited solver: every
    failing row of role ``reference`` (its consistency, ``kkt_ipopt``, second order, timing,
    ``reference_agreement``, convex check) and the failing rows of an ``agreement`` or
    ``closed_loop_agreement`` whose class is ``reference_failed``. They make a scenario's
    comparison inconclusive; they are counted apart and never fail the gate (the audited solver's
    own rows on that scenario still do)."""
    failing = ~frame["passed"].astype(bool)
    if frame.empty:
        return failing
    of_reference = frame["role"].fillna("") == "reference"
    comparing = frame["check"].isin(AGREEMENT_CHECKS)
    classes = frame[comparing & (frame["quantity"] == "class")]
    ref_failed = classes[classes["detail"].astype(str).str.startswith("reference_failed")]
    keys = set(zip(ref_failed["index"], ref_failed["solver"], ref_failed["check"]))
    in_ref_failed = comparing & pd.Series(
        [k in keys for k in zip(frame["index"], frame["solver"], frame["check"])], index=frame.index, dtype=bool)
    return failing & (of_reference | in_ref_failed)


def evaluation_errors(frame: pd.DataFrame) -> pd.Series:
    """The rows recording that evaluating a scenario raised (a defect of the verifier, not a
    verdict on a solver): quantity ``evaluation_error``."""
    return (frame["quantity"] == "evaluation_error") & ~frame["passed"].astype(bool)


def gate_failures(frame: pd.DataFrame) -> pd.Series:
    """The rows that fail the gate: every failing row except the policy-judged gap rows (their
    ``gap_policy`` rows speak for them) and the reference's failures (`inconclusive`)."""
    return ~frame["passed"].astype(bool) & ~policy_judged(frame) & ~inconclusive(frame)
