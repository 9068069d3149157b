"""The fault catalogue run (issue 8): audit every planted fault of `faults` and the correct
solver on the fault scenarios, and tabulate which check caught what (fault × check)."""
from __future__ import annotations

import pandas as pd

from ocp import Scenario

from . import check_registry
from .faults import (CLOSED_LOOP, CONTROLS, CORRECT, DESCENT, FAULTS, OPEN_LOOP, UNJUDGED,
                     closed_loop_fault_scenarios, fault_scenarios)
from .families import CLOSED_LOOP_FAULTS
from .report import render_markdown
from .runner import Task, provenance
from .tables import normalize

PLUGIN = "verification.faults:{}"
POLICY = "gap_policy"   # judged on the audited solver's whole run, not per scenario
NOT_RUN = "-"           # a cell of a check that did not run for the solver (the other loop's)


def catalogue_scenarios() -> list[Scenario]:
    """Every scenario of the catalogue: the open-loop ones, then the closed-loop ones."""
    return fault_scenarios() + closed_loop_fault_scenarios()


def catalogue_tasks(config) -> list[Task]:
    """One task per (solver, scenario): the correct solver first, on every scenario, then every
    fault on the scenarios of its loop (open or closed)."""
    prov = provenance()
    by_loop = {OPEN_LOOP: [(s, "faults") for s in fault_scenarios()],
               CLOSED_LOOP: [(s, CLOSED_LOOP_FAULTS) for s in closed_loop_fault_scenarios()]}
    audits = ([(CORRECT, by_loop[OPEN_LOOP] + by_loop[CLOSED_LOOP]), (DESCENT, by_loop[OPEN_LOOP])]
              + [(f.name, by_loop[f.loop]) for f in FAULTS])
    pairs = [(name, s, family) for name, scenarios in audits for s, family in scenarios]
    return [Task(i, family, s, PLUGIN.format(name), config, "faults", prov)
            for i, (name, s, family) in enumerate(pairs)]


def catch_table(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per audited solver: on how many fault scenarios each check flagged it, the check
    that must catch it, and the verdict (``caught`` / ``MISSED`` / ``clean`` / ``FALSE ALARM``).
    A fault's failure of a check counts only on the scenarios where its control (`Fault.base`,
    the same algorithm without the fault) passes that check: a fault planted in a solver that
    fails there anyway shows nothing (audit 24 F6)."""
    from .policy import POLICY_CHECK
    f = normalize(frame)
    policy = f[f["check"] == POLICY_CHECK].groupby("solver")["passed"].all()
    f = f[f["check"] != POLICY_CHECK]
    plugin = f["solver"].str.startswith(PLUGIN.format(""))
    audited_of = f[plugin].drop_duplicates("index").set_index("index")["solver"]   # task -> plugin
    f = f[f["index"].isin(audited_of.index)].copy()
    f["audited"] = f["index"].map(audited_of)
    f = f[plugin.loc[f.index] | (f["solver"] == "both")]   # the audited solver's rows and the joint ones
    expected = {name: ("", description, None) for name, description in CONTROLS.items()}
    expected.update({f_.name: (f_.expected_check, f_.description, f_.base) for f_ in FAULTS})
    passes = {name: f[f["audited"] == PLUGIN.format(name)].groupby(["check", "scenario"])["passed"].all()
              for name in CONTROLS}
    rows, counted = [], check_registry.counted()   # the checks that are columns of the table
    for name, (check, description, base) in expected.items():
        mine = f[f["audited"] == PLUGIN.format(name)]
        if mine.empty:
            continue
        per_check = mine.groupby(["check", "scenario"])["passed"].all()
        ran = set(per_check.index.get_level_values(0))
        row = {"solver": name, "fault": description, "must_catch": check or "nothing"}
        flagged = set()
        for c in counted:   # failed on / run on: an open-loop check never runs in closed loop, nor the converse
            if c not in ran:
                row[c] = NOT_RUN
                continue
            failing = ~per_check.loc[c]
            if base is not None:   # only where the fault-free control passes the check
                control = passes[base]
                clean = [bool(control.get((c, scenario), False)) for scenario in failing.index]
                failing = failing & pd.Series(clean, index=failing.index)
            failed = int(failing.sum())
            row[c] = f"{failed}/{len(per_check.loc[c])}"
            if failed and c not in UNJUDGED.get(name, ()):
                flagged.add(c)
        row[POLICY] = "pass" if policy.get(PLUGIN.format(name), True) else "FAIL"
        flagged |= {POLICY} if row[POLICY] == "FAIL" else set()
        if name in CONTROLS:
            row["verdict"] = "clean" if not flagged else "FALSE ALARM: " + ", ".join(sorted(flagged))
        else:
            row["verdict"] = "caught" if check in flagged else "MISSED"
        rows.append(row)
    order = list(CONTROLS) + [f_.name for f_ in FAULTS]
    table = pd.DataFrame(rows)
    return table.set_index("solver").reindex([o for o in order if o in set(table["solver"])]).reset_index()


def all_caught(table: pd.DataFrame) -> bool:
    return bool(len(table)) and bool(table["verdict"].isin(["caught", "clean"]).all())


def catalogue_markdown(table: pd.DataFrame, scenarios: list[str]) -> str:
    verdict = "every fault caught by the check that must catch it, the fault-free controls by none" \
        if all_caught(table) else "NOT every fault is caught (see the verdict column)"
    return render_markdown([
        ("h1", "Fault catalogue: planted faults against the checks"),
        ("p", f"Each row is a solver audited as a plugin (verification.faults:NAME) on the fault scenarios "
              f"{', '.join(scenarios)}. A cell is the number of scenarios on which that check failed "
              f"for it over those on which it ran ({NOT_RUN}: none; the closed-loop faults run as rolling "
              f"horizon controllers on the closed-loop scenarios only); gap_policy is the verdict of the gap policy over its whole run (SPEC §4.1). "
              f"A fault's cell counts only the scenarios where its control ({' or '.join(CONTROLS)}: the same "
              f"algorithm without the fault) passes that check. "
              f"Result: {verdict}."),
        ("table", table)])
