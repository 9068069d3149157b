"""The fault catalogue run (issue 8): audit every planted fault of `faults` and the correct
solver on the fault scenarios, and tabulate which check caught what (fault × check)."""
from __future__ import annotations

import pandas as pd

from . import check_registry
from .faults import CORRECT, FAULTS, fault_scenarios
from .report import render_markdown
from .runner import Task, provenance
from .tables import normalize

PLUGIN = "verification.faults:{}"
POLICY = "gap_policy"   # judged on the audited solver's whole run, not per scenario


def catalogue_tasks(config) -> list[Task]:
    """One task per (solver, scenario): the correct solver first, then every fault."""
    prov = provenance()
    names = [CORRECT] + [f.name for f in FAULTS]
    scenarios = fault_scenarios()
    return [Task(i * len(scenarios) + j, "faults", s, PLUGIN.format(name), config, "faults", prov)
            for i, name in enumerate(names) for j, s in enumerate(scenarios)]


def catch_table(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per audited solver: on how many fault scenarios each check flagged it, the check
    that must catch it, and the verdict (``caught`` / ``MISSED`` / ``clean`` / ``FALSE ALARM``)."""
    from .policy import POLICY_CHECK
    f = normalize(frame)
    policy = f[f["check"] == POLICY_CHECK].groupby("solver")["passed"].all()
    f = f[f["check"] != POLICY_CHECK]
    plugin = f["solver"].str.startswith(PLUGIN.format(""))
    audited_of = f[plugin].drop_duplicates("index").set_index("index")["solver"]   # task -> plugin
    f = f[f["index"].isin(audited_of.index)].copy()
    f["audited"] = f["index"].map(audited_of)
    f = f[plugin.loc[f.index] | (f["solver"] == "both")]   # the audited solver's rows and the joint ones
    expected = {f_.name: (f_.expected_check, f_.description) for f_ in FAULTS}
    expected[CORRECT] = ("", "the paper solver behind the plugin interface")
    rows, counted = [], check_registry.counted()   # the checks that are columns of the table
    for name, (check, description) in expected.items():
        mine = f[f["audited"] == PLUGIN.format(name)]
        if mine.empty:
            continue
        per_check = mine.groupby(["check", "scenario"])["passed"].all()
        n = mine["scenario"].nunique()
        row = {"solver": name, "fault": description, "must_catch": check or "nothing"}
        for c in counted:
            failed = int((~per_check.loc[c]).sum()) if c in per_check.index.get_level_values(0) else 0
            row[c] = f"{failed}/{n}"
        row[POLICY] = "pass" if policy.get(PLUGIN.format(name), True) else "FAIL"
        flagged = {c for c in counted if not row[c].startswith("0/")} | ({POLICY} if row[POLICY] == "FAIL" else set())
        if name == CORRECT:
            row["verdict"] = "clean" if not flagged else "FALSE ALARM: " + ", ".join(sorted(flagged))
        else:
            row["verdict"] = "caught" if check in flagged else "MISSED"
        rows.append(row)
    order = [CORRECT] + [f_.name for f_ in FAULTS]
    table = pd.DataFrame(rows)
    return table.set_index("solver").reindex([o for o in order if o in set(table["solver"])]).reset_index()


def all_caught(table: pd.DataFrame) -> bool:
    return bool(len(table)) and bool(table["verdict"].isin(["caught", "clean"]).all())


def catalogue_markdown(table: pd.DataFrame, scenarios: list[str]) -> str:
    verdict = "every fault caught by the check that must catch it, the correct solver by none" \
        if all_caught(table) else "NOT every fault is caught (see the verdict column)"
    return render_markdown([
        ("h1", "Fault catalogue: planted faults against the checks"),
        ("p", f"Each row is a solver audited as a plugin (verification.faults:NAME) on the fault scenarios "
              f"{', '.join(scenarios)}. A cell is the number of scenarios on which that check failed "
              f"for it; gap_policy is the verdict of the gap policy over its whole run (SPEC §4.1). "
              f"Result: {verdict}."),
        ("table", table)])
