"""`reports/benchmark.md` from the CSV rows in `reports/benchmark/` (and nothing else).

Sections appear for the CSVs present: ``machine.csv`` (the machine), ``comparison.csv`` and
``solvers.csv`` (part 1 and Table I), ``scaling.csv`` / ``scaling_fit.csv`` and the PNGs
(part 3), ``rolling_horizon.csv`` (part 2, written by benchmarks/bench_rolling_horizon.py:
columns ``scenario, controller, step_median_ms, step_p95_ms, step_max_ms, …``), ``peers.csv``
(issue 15: which peers ran, and why the others did not), ``line_search.csv`` (issue 15 item 2,
benchmarks/bench_line_search.py: the fast line search against the committed solver, lever by
lever, with its own targets). The targets of issue 6 are judged from the same rows; a target
whose rows are missing reads "not measured".

Run alone: ``.venv/bin/python -m benchmarks.report [--dir reports/benchmark] [--out reports/benchmark.md]``.
"""
from __future__ import annotations

import argparse
import math
import os
from pathlib import Path

import numpy as np

from .csvio import read_rows
from .families import PAPER_1994_S

IPOPT_RATIO_TARGET = 30.0     # median IPOPT/paper over Table I at matching optima
PAPER_MEDIAN_TARGET_S = 1e-3  # every Table I scenario
ROLLING_P95_TARGET_MS = 1.0   # paper per-step p95 on fig1, fig2a, fig3
ROLLING_SCENARIOS = ("fig1", "fig2a", "fig3")
LINE_SEARCH_RATIO_TARGET = 1 / 4.5   # issue 15 item 2: new/old time per scenario
LINE_SEARCH_EXTRA_TARGET = 1.0       # (nfev - njev) / nit of the new solver
IPOPT_RATIO_TARGET_15 = 100.0        # issue 15: median IPOPT/paper over Table I at matching optima
COLD_SOLVE_TARGET_S = 10.0           # issue 15 item 3: the first `ocp-verify solve` of a fresh install
CACHED_SOLVE_TARGET_S = 1.0          # and with the cache loaded
# issue 15, in one run of the issue's: tuned GRAMPC 5-7 us per iteration on table1-complex-1..5 against the
# committed paper solver's 12-25 us, whose ends paired give GRAMPC/committed 7/25 and 5/12
GRAMPC_PER_ITER_RATIO = 7 / 25
GRAMPC_PER_ITER_RATIO_MILD = 5 / 12
COLD_GATE_TARGET_S = 60.0            # issue 16 item 7: `ocp-verify gate --suite default --jobs 2`, empty numba cache
WARM_GATE_TARGET_S = 30.0            # and with the cache it wrote
FAMILIES = ("table1-easy", "table1-complex", "paper", "random")
SOLVER_NAMES = {"paper": "paper", "ipopt": "IPOPT", "lbfgsb": "L-BFGS-B", "fatrop": "FATROP", "open": "OpEn",
                "acados": "acados"}


def _rows(directory: Path, name: str) -> list[dict] | None:
    path = directory / name
    return read_rows(path) if path.exists() else None


def _fmt(v, digits: int = 3) -> str:
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.{digits}g}"
    return str(v)


def _table(header: list[str], rows: list[list]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(_fmt(c) for c in row) + " |" for row in rows]
    return out + [""]


def _ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g}"


def _median(values) -> float:
    values = [v for v in values if isinstance(v, (int, float)) and not math.isnan(v)]
    return float(np.median(values)) if values else float("nan")


def _verdict(ok: bool | None) -> str:
    return "not measured" if ok is None else ("PASS" if ok else "FAIL")


# ---------------------------------------------------------------- targets
def targets(comparison: list[dict] | None, rolling: list[dict] | None) -> list[dict]:
    """The four targets of issue 6: name, measured (text), verdict (PASS/FAIL/not measured)."""
    out = []
    t1 = [r for r in comparison or [] if str(r["family"]).startswith("table1")]
    matching = [r for r in t1 if r["ipopt_agreement"] == "agree"]
    if matching:
        med = _median([r["ipopt_over_paper"] for r in matching])
        by_family = ", ".join(
            f"{fam.split('-')[1]} {_median([r['ipopt_over_paper'] for r in matching if r['family'] == fam]):.3g}"
            for fam in ("table1-easy", "table1-complex") if any(r["family"] == fam for r in matching))
        text = (f"median {med:.3g} over {len(matching)} of {len(t1)} scenarios at matching optima "
                f"(per family: {by_family}); range {min(r['ipopt_over_paper'] for r in matching):.3g}"
                f"–{max(r['ipopt_over_paper'] for r in matching):.3g}")
        out.append({"target": f"median IPOPT/paper >= {IPOPT_RATIO_TARGET:g} over Table I, matching optima",
                     "measured": text, "verdict": _verdict(med >= IPOPT_RATIO_TARGET)})
    else:
        out.append({"target": f"median IPOPT/paper >= {IPOPT_RATIO_TARGET:g} over Table I, matching optima",
                    "measured": "no Table I rows at matching optima", "verdict": _verdict(None)})
    if t1:
        worst = max(t1, key=lambda r: r["paper_median_s"])
        ok = worst["paper_median_s"] <= PAPER_MEDIAN_TARGET_S
        text = f"worst {worst['scenario']} {_ms(worst['paper_median_s'])} ms (median), all {len(t1)} measured"
    else:
        ok, text = None, "no Table I rows"
    out.append({"target": "every Table I scenario: paper median <= 1 ms", "measured": text, "verdict": _verdict(ok)})
    paper_rows = [r for r in rolling or [] if r.get("controller") == "paper" and r.get("scenario") in ROLLING_SCENARIOS]
    if paper_rows:
        worst = max(paper_rows, key=lambda r: r["step_p95_ms"])
        ok = all(r["step_p95_ms"] <= ROLLING_P95_TARGET_MS for r in paper_rows) and \
            {r["scenario"] for r in paper_rows} == set(ROLLING_SCENARIOS)
        text = f"worst {worst['scenario']} p95 {worst['step_p95_ms']:.3g} ms per step"
    else:
        ok, text = None, "rolling_horizon.csv absent (benchmarks/bench_rolling_horizon.py)"
    out.append({"target": "rolling horizon: paper per-step p95 <= 1 ms on fig1, fig2a, fig3",
                "measured": text, "verdict": _verdict(ok)})
    if t1:
        med_t1 = _median([r["lbfgsb_over_paper"] for r in t1])
        med_all = _median([r["lbfgsb_over_paper"] for r in comparison])
        agree = sum(r["lbfgsb_agreement"] == "agree" for r in t1)
        lead = (f"L-BFGS-B {med_t1:.3g}x the paper solver's time" if med_t1 >= 1
                else f"the paper solver {1 / med_t1:.3g}x L-BFGS-B's time")
        text = (f"median L-BFGS-B/paper {med_t1:.3g} over Table I ({lead}; {agree} of {len(t1)} at the "
                f"same optimum), {med_all:.3g} over all {len(comparison)} scenarios")
        ok = med_t1 > 1.0
    else:
        ok, text = None, "no Table I rows"
    out.append({"target": "paper solver ahead of L-BFGS-B on the median", "measured": text, "verdict": _verdict(ok)})
    return out


def issue15_targets(comparison: list[dict] | None, line_search: list[dict] | None,
                    cold_start: list[dict] | None) -> list[dict]:
    """The targets of issue 15 in one table: new/old and extra evaluations per iteration (worst of
    the line-search scenarios), IPOPT/paper over Table I, the cold and the cached solve."""
    out = []
    fast = line_search_targets(line_search)
    out.append(per_iteration_target(line_search))
    if fast:
        worst = max(fast, key=lambda t: t["new/old"])
        out.append({"target": "new/old <= 1/4.5 on table1-complex-1…5 and fig1 (same run, alternating)",
                    "measured": f"worst {worst['scenario']} {worst['new/old']:.3g}; best "
                                f"{min(t['new/old'] for t in fast):.3g} (line-search section)",
                    "verdict": _verdict(all(t["new/old"] <= LINE_SEARCH_RATIO_TARGET for t in fast))})
        most = max(fast, key=lambda t: t["extra evals/iter"])
        out.append({"target": "extra cost evaluations per iteration (nfev - njev)/nit <= 1",
                    "measured": f"worst {most['scenario']} {most['extra evals/iter']:.3g}",
                    "verdict": _verdict(all(t["extra evals/iter"] <= LINE_SEARCH_EXTRA_TARGET for t in fast))})
    else:
        out.append({"target": "new/old <= 1/4.5, extra evaluations per iteration <= 1",
                    "measured": "line_search.csv absent", "verdict": _verdict(None)})
    matching = [r for r in comparison or [] if str(r["family"]).startswith("table1") and r["ipopt_agreement"] == "agree"]
    med = _median([r["ipopt_over_paper"] for r in matching])
    out.append({"target": f"median IPOPT/paper >= {IPOPT_RATIO_TARGET_15:g} over Table I, matching optima "
                          "(alternating per call: each solve after the other solvers', caches cold)",
                "measured": f"median {med:.3g} over {len(matching)} scenarios" if matching else "no Table I rows",
                "verdict": _verdict(med >= IPOPT_RATIO_TARGET_15 if matching else None)})
    blocked = [r.get("ipopt_over_paper_blocks") for r in matching]   # _median drops missing values
    blocked = [v for v in blocked if isinstance(v, (int, float)) and not math.isnan(v)]
    med = _median(blocked)
    out.append({"target": f"median IPOPT/paper >= {IPOPT_RATIO_TARGET_15:g} over Table I, matching optima "
                          "(in blocks: each solver's calls back to back in the same run, caches warm)",
                "measured": f"median {med:.3g} over {len(blocked)} scenarios" if blocked else "no block timings",
                "verdict": _verdict(med >= IPOPT_RATIO_TARGET_15 if blocked else None)})
    measured = {r["measure"]: r for r in cold_start or []}
    for key, limit, what in (("installed_solve", COLD_SOLVE_TARGET_S,
                              "first solve of a fresh install (`make install` built the kernels ahead)"),
                             ("cold_solve", COLD_SOLVE_TARGET_S, "first solve without the install's kernel "
                                                                 "build (empty kernel cache)"),
                             ("cached_solve", CACHED_SOLVE_TARGET_S, "cached `ocp-verify solve`")):
        r = measured.get(key)
        text = f"{r['seconds']:.3g} s wall (load {r.get('load_1min', float('nan')):.1f})" if r else "cold_start.csv absent"
        floor, untouched = measured.get("numba_floor"), measured.get("cached_solve_numba_untouched")
        if r and key == "cached_solve" and floor:
            text += (f"; numba's import {floor['seconds']:.3g} s of it, the project's and the cache load's "
                     f"{r['seconds'] - floor['seconds']:.2g} s")
        if r and key == "cached_solve" and untouched:
            text += f"; {untouched['seconds']:.3g} s with numba untouched (PAPER_SOLVER_NUMBA_FIXES=0)"
        out.append({"target": f"{what} <= {limit:g} s", "measured": text,
                    "verdict": _verdict(r["seconds"] <= limit if r else None)})
    return out


def per_iteration_target(line_search: list[dict] | None, config: str = "fast") -> dict:
    """Issue 15's headline, the time per iteration below tuned GRAMPC's, as a same-run ratio.
    GRAMPC is on no registry, so it is not in this run; its 5–7 µs per iteration were measured
    in one run of the issue's beside the committed solver's 12–25 µs (the machine loaded, 3–5),
    so absolute µs of this run cannot be set against them. What carries over is the ratio to the
    committed solver, timed here in the same run: the new solver's time per iteration over the
    committed one's, per scenario, against GRAMPC's over the committed one's in the issue's run
    (the ends paired: 7/25 = 0.28; 5/12 = 0.42 the mildest reading)."""
    rows = [r for r in line_search or [] if str(r["scenario"]).startswith("table1-complex") and r["nit"] > 0]
    committed = {r["scenario"]: r for r in rows if r["config"] == "committed"}
    # both from the configuration's own pair (bench_line_search): its median and the committed one's
    # beside it (rows of an older run without that column: the committed row's median)
    new = {r["scenario"]: r["median_s"] * 1e6 / r["nit"] for r in rows if r["config"] == config}
    def old_median(r):
        value = r.get("committed_median_s")
        return value if isinstance(value, (int, float)) and math.isfinite(value) else committed[r["scenario"]]["median_s"]
    old = {r["scenario"]: old_median(r) * 1e6 / committed[r["scenario"]]["nit"]
           for r in rows if r["config"] == config and r["scenario"] in committed}
    ratio = {s: new[s] / old[s] for s in new if s in old}
    target = (f"time per iteration on table1-complex-1…5 below tuned GRAMPC's: new/committed per iteration <= "
              f"{GRAMPC_PER_ITER_RATIO:.2f} (GRAMPC 5–7 µs against the committed 12–25 µs in the issue's run, "
              f"ends paired; {GRAMPC_PER_ITER_RATIO_MILD:.2f} the mildest pairing)")
    if not ratio:
        return {"target": target, "measured": "line_search.csv absent or without the committed solver",
                "verdict": _verdict(None)}
    worst = max(ratio, key=ratio.get)
    best = min(ratio, key=ratio.get)
    return {"target": target,
            "measured": f"worst {worst} {ratio[worst]:.2f} ({new[worst]:.3g} µs against {old[worst]:.3g} µs); best "
                        f"{best} {ratio[best]:.2f} ({new[best]:.3g} µs against {old[best]:.3g} µs) (whole solve / nit, "
                        f"same run){'; mildest pairing also missed' if ratio[worst] > GRAMPC_PER_ITER_RATIO_MILD else ''}",
            "verdict": _verdict(ratio[worst] <= GRAMPC_PER_ITER_RATIO)}


# ---------------------------------------------------------------- sections
def _machine_section(machine: list[dict] | None) -> list[str]:
    if not machine:
        return []
    return ["## Machine", ""] + _table(["key", "value"], [[r["key"], r["value"]] for r in machine])


def _table1_section(comparison: list[dict]) -> list[str]:
    rows = []
    for r in comparison:
        if r["scenario"] not in PAPER_1994_S:
            continue
        then = PAPER_1994_S[r["scenario"]]
        rows.append([r["scenario"], r["N"], then, _ms(r["paper_median_s"]), _ms(r["paper_p95_s"]),
                     _ms(r["ipopt_median_s"]), _ms(r["lbfgsb_median_s"]), f"{then / r['paper_median_s']:.0f}",
                     r["ipopt_over_paper"], r["lbfgsb_over_paper"],
                     _ms(r.get("paper_block_median_s", float("nan"))), r.get("ipopt_over_paper_blocks", float("nan")),
                     r["paper_nit"], r["paper_nfev"], r["ipopt_agreement"]])
    if not rows:
        return []
    return ["## Table I: the paper's 1994 times beside ours", "",
            "1994: the paper's Table I, seconds on a 20 MHz 80386 with 80387 (conjugate gradients and the Sec. III-D "
            "search). Ours: the paper solver with its defaults (the variable-metric direction of Sec. III-C and the "
            "fast search; the paper's own combination is `paper_faithful`, timed against it in the line-search "
            "section), milliseconds, median (and p95) over the repeats, the solvers alternating call by call; the scenarios are the "
            "reconstructions of SPEC §6. In blocks: the paper solver and IPOPT timed again, each one's calls back to "
            "back (benchmarks/timing.py `in_blocks`): alternation starts every call with the caches the other "
            "solvers emptied (measured on table1-easy-1: the paper solver 19.7 µs in a block, 63.9 µs alternating; "
            "IPOPT 1.85 ms and 1.97 ms), a fixed cost that weighs on the fast solve.", ""] + _table(
        ["scenario", "N", "1994 s", "paper ms", "paper p95 ms", "IPOPT ms", "L-BFGS-B ms", "1994/now",
         "IPOPT/paper", "L-BFGS-B/paper", "paper ms in blocks", "IPOPT/paper in blocks", "paper nit", "paper nfev",
         "IPOPT optimum"], rows)


def _solvers_section(solvers: list[dict]) -> list[str]:
    paper = {r["scenario"]: r["median_s"] for r in solvers if r["solver"] == "paper"}
    order = _solver_order(solvers)
    by = {(r["scenario"], r["solver"]): r for r in solvers}
    rows = []
    for sc in dict.fromkeys(r["scenario"] for r in solvers):
        for name in order:
            r = by.get((sc, name))
            if r is None:
                continue
            ratio = r["median_s"] / paper[sc] if sc in paper else math.nan
            rows.append([sc, SOLVER_NAMES.get(name, name), r["status"], _ms(r["median_s"]), _ms(r["p95_s"]),
                         r["nit"], r.get("nfev", ""), _evals_per_iter(r), r.get("pg_inf_ad", r.get("pg_inf", "")),
                         r.get("cost", ""), r["cost_gap"], r.get("verdict", r.get("agreement", "")), ratio])
    return ["## Every scenario and solver", "",
            "Times in ms (median, p95 over the repeats). nit: iterations (OpEn: PANOC's inner ones); nfev: cost "
            "evaluations (IPOPT, FATROP: of their NLP; -1: not reported, OpEn and acados); evals/it = nfev/nit. AD ‖γ‖∞: the "
            "projected gradient (19) at the returned u by CasADi AD with the verification's multiplier-aware "
            "activity. J: by the independent evaluator; gap: minus the paper solver's. verdict: see above. "
            "ratio: median / the paper solver's median.", ""] + _table(
        ["scenario", "solver", "status", "median", "p95", "nit", "nfev", "evals/it", "AD ‖γ‖∞", "J", "J gap",
         "verdict", "ratio"], rows)


def _ratio_section(comparison: list[dict]) -> list[str]:
    rows = []
    for fam in FAMILIES + ("all",):
        mine = [r for r in comparison if fam == "all" or r["family"] == fam]
        if not mine:
            continue
        agree = [r for r in mine if r["ipopt_agreement"] == "agree"]
        rows.append([fam, len(mine), _median([r["ipopt_over_paper"] for r in mine]),
                     _median([r["ipopt_over_paper"] for r in agree]), len(agree),
                     _median([r["lbfgsb_over_paper"] for r in mine]),
                     sum(r["lbfgsb_agreement"] == "agree" for r in mine),
                     _ms(_median([r["paper_median_s"] for r in mine]))])
    per = [[r["scenario"], _ms(r["paper_median_s"]), _ms(r["ipopt_median_s"]), _ms(r["lbfgsb_median_s"]),
            r["ipopt_over_paper"], r["lbfgsb_over_paper"], r["ipopt_agreement"], r["lbfgsb_agreement"]]
           for r in comparison]
    return (["## Ratios per scenario and their medians", ""]
            + _table(["family", "scenarios", "median IPOPT/paper", "… at matching optima", "matching",
                      "median L-BFGS-B/paper", "L-BFGS-B matching", "median paper ms"], rows)
            + _table(["scenario", "paper ms", "IPOPT ms", "L-BFGS-B ms", "IPOPT/paper", "L-BFGS-B/paper",
                      "IPOPT optimum", "L-BFGS-B optimum"], per))


def _solver_order(solvers: list[dict]) -> list[str]:
    names = list(dict.fromkeys(r["solver"] for r in solvers))
    return sorted(names, key=lambda n: list(SOLVER_NAMES).index(n) if n in SOLVER_NAMES else len(SOLVER_NAMES))


def _evals_per_iter(r: dict) -> str:
    v = r.get("evals_per_iter")
    if isinstance(v, (int, float)) and not math.isnan(v):
        return f"{v:.3g}"
    return "not reported"


def _peers_section(peers: list[dict] | None, solvers: list[dict] | None) -> list[str]:
    """Issue 15: every solver per scenario (median, p95, iterations, evaluations per iteration,
    verdict, ratio to the paper solver), and a line per absent peer saying why."""
    if not solvers or "verdict" not in solvers[0]:
        return []
    lines = ["## All solvers per scenario (issue 15)", "",
             "Every solver from the paper solver's initial guess, timed alternately in one process (ratios: "
             "median / the paper solver's median, same scenario, same run). Verdict, by the project's evaluator "
             "(`ocp.evaluate_cost`) and the AD projected gradient (19) (`verification.checks.projected_gradient`, "
             "||γ||∞ ≤ 1e-5), never by what a solver says: `same optimum` (both stationary, |ΔJ| ≤ "
             "1e-6·max(1, |J|)), `other minimum` (both stationary, costs differ), `not converged` (either not "
             "stationary). evals/it: cost evaluations per iteration where the solver reports them.", ""]
    for r in peers or []:
        if r["scenario"] == "all":
            name = SOLVER_NAMES.get(r["peer"], r["peer"])
            lines.append(f"- **{name}**: {'present, ' + str(r['detail']) if r['available'] is True or r['available'] == 'True' else 'absent — ' + str(r['detail'])}")
    lines.append("- **GRAMPC**: not a peer here — it is on none of the package registries; its published "
                 "figures are the target, not a dependency")
    for r in peers or []:
        if r["scenario"] != "all":
            lines.append(f"- {SOLVER_NAMES.get(r['peer'], r['peer'])} absent on {r['scenario']}: {r['detail']}")
    lines.append("")
    order = _solver_order(solvers)
    paper = {r["scenario"]: r["median_s"] for r in solvers if r["solver"] == "paper"}
    by = {(r["scenario"], r["solver"]): r for r in solvers}
    scenarios = list(dict.fromkeys(r["scenario"] for r in solvers))
    wide = []
    for sc in scenarios:
        row = [sc]
        for name in order:
            r = by.get((sc, name))
            if r is None:
                row.append("absent")
            elif name == "paper":
                row.append(_ms(r["median_s"]))
            else:
                short = {"same optimum": "same", "other minimum": "other", "not converged": "n.c."}.get(r["verdict"], r["verdict"])
                row.append(f"{_ms(r['median_s'])} ({r['median_s'] / paper[sc]:.3g}×, {short})")
        wide.append(row)
    lines += ["Median ms (ratio to the paper solver, verdict):", ""]
    lines += _table(["scenario"] + [SOLVER_NAMES.get(n, n) + (" ms" if n == "paper" else "") for n in order], wide)
    fam_rows = []
    for fam in FAMILIES + ("all",):
        for name in order[1:]:
            mine = [r for r in solvers if r["solver"] == name and (fam == "all" or r["family"] == fam)]
            if not mine:
                continue
            same = [r for r in mine if r["verdict"] == "same optimum"]
            fam_rows.append([fam, SOLVER_NAMES.get(name, name), len(mine),
                             _median([r["median_s"] / paper[r["scenario"]] for r in mine]),
                             _median([r["median_s"] / paper[r["scenario"]] for r in same]), len(same),
                             sum(r["verdict"] == "other minimum" for r in mine),
                             sum(r["verdict"] == "not converged" for r in mine)])
    return lines + _table(["family", "solver", "scenarios", "median ratio to paper", "… at the same optimum",
                           "same optimum", "other minimum", "not converged"], fam_rows)


def _scaling_section(scaling: list[dict] | None, fits: list[dict] | None, directory: Path, out: Path) -> list[str]:
    if not scaling:
        return []
    lines = ["## Scaling with K and N", "",
             "The `crossing` family (benchmarks/families.py): N discs crossing the undeviated path, Mission 1, "
             "single integrator; several seeds per point. Exponent b of a least-squares fit "
             "log(median over seeds) = log c + b log x.", ""]
    if fits:
        lines += _table(["sweep", "fixed", "solver", "quantity", "exponent", "r²", "points"],
                        [[f["sweep"], f["fixed"], f["solver"], f["quantity"], f["exponent"], f["r2"], f["points"]]
                         for f in fits])
    for sweep in ("K", "N"):
        png = directory / f"scaling_{sweep}.png"
        if png.exists():
            link = Path(os.path.relpath(png, out.parent)).as_posix()   # the report may live elsewhere
            lines += [f"![scaling with {sweep}]({link})", ""]
    points = {}
    for r in scaling:
        points.setdefault((r["sweep"], r["K"], r["N"], r["solver"]), []).append(r)
    rows = [[sweep, K, N, solver, len(rs), _ms(_median([r["median_s"] for r in rs])),
             _median([r["nit"] for r in rs]), _median([r["nfev"] for r in rs]),
             sum(r["status"] == "converged" for r in rs),
             "" if solver == "paper" else sum(r["agreement"] == "agree" for r in rs)]
            for (sweep, K, N, solver), rs in points.items()]
    return lines + _table(["sweep", "K", "N", "solver", "seeds", "median ms", "median nit", "median nfev",
                           "converged", "same optimum"], rows)


def _rolling_section(rolling: list[dict] | None) -> list[str]:
    if not rolling:
        return []
    header = list(rolling[0])
    return ["## Rolling horizon", "",
            "Per-step solve times of both controllers in closed loop (Sec. IV), warm started from the "
            "shifted previous plan (benchmarks/bench_rolling_horizon.py).", ""] + _table(
        header, [[r[k] for k in header] for r in rolling])


def _setup_section(solvers: list[dict] | None) -> list[str]:
    if not solvers:
        return []
    rows = []
    for name in _solver_order(solvers):
        mine = [r["setup_s"] for r in solvers if r["solver"] == name]
        if mine:
            rows.append([name, max(mine), float(np.median(mine)), len(mine)])
    return ["## Setup, apart from the solve times", "",
            "paper: compiling or loading the numba kernels (once per process, the first scenario); IPOPT: "
            "building the parametric NLP (once per problem structure; 0 when cached); L-BFGS-B: packing the "
            "scenario into the compiled objective and its first call; FATROP: building its stage-ordered NLP "
            "(once per structure); OpEn: generating and cargo-building the Rust solver (once per structure and "
            "box, then cached in .bench_cache/open across runs), or loading it; acados: generating and compiling its C "
            "solver in its child process (once per structure and box, then cached in .bench_cache/acados), or "
            "loading it.", ""] + _table(
        ["solver", "max s", "median s", "scenarios"], rows)


# ---------------------------------------------------------------- issue 15, item 2
def line_search_targets(rows: list[dict] | None, config: str = "fast") -> list[dict]:
    """Issue 15 item 2, per scenario: new/old time, extra evaluations per iteration, same optimum."""
    out = []
    for r in [r for r in rows or [] if r["config"] == config]:
        same = abs(r["cost_rel_diff"]) <= 1e-6 and r["pg_inf_ad"] <= 1e-5
        out.append({"scenario": r["scenario"],
                    "new/old": r["new_over_old"],
                    "new/old in blocks": r.get("new_over_old_blocks", float("nan")),
                    "ratio": _verdict(r["new_over_old"] <= LINE_SEARCH_RATIO_TARGET),
                    "extra evals/iter": r["extra_evals_per_iter"],
                    "extra": _verdict(r["extra_evals_per_iter"] <= LINE_SEARCH_EXTRA_TARGET),
                    "same optimum": _verdict(same)})
    return out


def _line_search_section(rows: list[dict] | None) -> list[str]:
    if not rows:
        return []
    levers = []
    for r in rows:
        if r["config"] not in [c for c, _ in levers]:
            levers.append((r["config"], r["lever"]))
    lines = ["## Line search (issue 15, item 2)", "",
             "The committed solver and this tree's in the same process: each configuration timed in a pair with "
             "the committed one, the two alternating call by call, median wall time of "
             f"{rows[0]['repeats']} whole `solve` calls each; new/old from the same pair; for the default also in "
             "blocks (each solver's calls back to back, caches warm) (benchmarks/bench_line_search.py). Each "
             "configuration adds one lever to the one before:", ""]
    lines += _table(["config", "lever"], [[c, w] for c, w in levers])
    lines += ["Targets: new/old <= 1/4.5, extra cost evaluations per iteration (nfev - njev)/nit <= 1, the same "
              "optimum (cost within 1e-6 relative of the committed one, AD ‖γ‖∞ <= 1e-5).", ""]
    lines += _table(["scenario", "new/old", f"<= 1/4.5", "new/old in blocks", "(nfev-njev)/nit", "<= 1", "same optimum"],
                    [[t["scenario"], t["new/old"], t["ratio"], t["new/old in blocks"], t["extra evals/iter"], t["extra"],
                      t["same optimum"]] for t in line_search_targets(rows)])
    lines += ["Lever by lever:", ""]
    lines += _table(["scenario", "config", "status", "nit", "nfev", "njev", "(nfev-njev)/nit", "nfev/nit",
                     "median µs", "new/old", "ΔJ rel", "AD ‖γ‖∞"],
                    [[r["scenario"], r["config"], r["status"], r["nit"], r["nfev"], r["njev"],
                      f"{r['extra_evals_per_iter']:.2f}", f"{r['evals_per_iter']:.2f}", f"{r['median_s'] * 1e6:.1f}",
                      f"{r['new_over_old']:.3f}", f"{r['cost_rel_diff']:.1e}", f"{r['pg_inf_ad']:.1e}"] for r in rows])
    return lines


def _time_split_section(rows: list[dict] | None, line_search: list[dict] | None) -> list[str]:
    """Issue 15: where a solve's time goes (benchmarks/bench_time_split.py), and what new/old would
    be with each part gone: the line-search benchmark's new/old times (1 - the part's share),
    both ratios of the same run."""
    if not rows:
        return []
    ratio = {t["scenario"]: t["new/old"] for t in line_search_targets(line_search)}
    lines = ["## Where a solve's time goes (issue 15)", "",
             "One whole `solve` with the defaults and the compiled entry point it calls, taking turns call by call "
             f"({rows[0]['repeats']} rounds, medians; benchmarks/bench_time_split.py), split into the Python side "
             "(solve minus the entry point, plus numba's dispatch of its arguments: packing the scenario, the "
             "dispatch, the arrays and the result), the evaluations (nfev times one fused evaluation, inlined as in "
             "the fast search's trials) and the rest "
             "of the compiled iteration (directions, projections, the search's logic). Packing, dispatch and one "
             "evaluation are timed in blocks, apart from the solves: estimates, not parts of the solves measured (the "
             "same inlined evaluation took 1.09 to 2.07 µs on fig1 in five processes started minutes apart on "
             "this machine, so a split can put nearly all of a solve in its evaluations or too little there; "
             "the ratios of the line-search section, measured in pairs, are the ones to read). The last columns: the line-search "
             "section's new/old, and what it would be if the Python side, or every evaluation, cost nothing "
             f"(target {LINE_SEARCH_RATIO_TARGET:.3g}).", ""]
    body = []
    for r in rows:
        nr = ratio.get(r["scenario"])
        body.append([r["scenario"], r["nit"], r["nfev"], f"{r['solve_us']:.1f}",
                     f"{r['python_us']:.1f} ({r['python_share']:.0%})", f"{r['pack_us']:.1f}",
                     f"{r['dispatch_us']:.1f}",
                     f"{r['evaluations_us']:.1f} ({r['evaluations_share']:.0%}; {r['evaluation_us']:.2f} each)",
                     f"{r['rest_compiled_us']:.1f} ({r['rest_compiled_share']:.0%})",
                     _fmt(nr) if nr is not None else "—",
                     _fmt(nr * (1 - r["python_share"])) if nr is not None else "—",
                     _fmt(nr * (1 - r["evaluations_share"])) if nr is not None else "—"])
    lines += _table(["scenario", "nit", "nfev", "solve µs", "Python µs", "of it pack µs", "of it dispatch µs",
                     "evaluations µs", "rest compiled µs", "new/old", "… without Python", "… without evaluations"],
                    body)
    return lines


# ---------------------------------------------------------------- issue 15, item 3
def _directions_section(rows: list[dict] | None) -> list[str]:
    """Issue 15: the directions of Sec. III-C over a whole suite (benchmarks/bench_directions.py)."""
    if not rows:
        return []
    from .bench_directions import summary
    copies = max(int(r["copy"]) for r in rows)
    scenarios = len({r["scenario"] for r in rows})
    lines = ["## Directions over a suite (issue 15)", "",
             f"Every direction on the {scenarios} scenarios of suite `{rows[0]['suite']}` (closed loop excluded) and "
             f"{copies} perturbed copies of each, one solve each in turn (benchmarks/bench_directions.py). "
             "Lower/higher cost: another local minimum than Fletcher-Reeves's (relative difference over 1e-6). "
             "Time: the sum over the solves of each one's fastest of 5 alternating repeats.", ""]
    lines += _table(["direction", "solves", "converged", "evaluations", "iterations", "nit median", "nit p95",
                     "nit max", "restarts", "time s", "lower cost", "higher cost"],
                    [[r["direction"], r["solves"], r["converged"], r["nfev_total"], r["nit_total"], r["nit_median"],
                      r["nit_p95"], r["nit_max"], r["restarts_total"], f"{r['time_total_s']:.2f}", r["lower_cost"],
                      r["higher_cost"]] for r in summary(rows)])
    return lines


def _cold_start_section(rows: list[dict] | None) -> list[str]:
    if not rows:
        return []
    targets = {"cold_solve": COLD_SOLVE_TARGET_S, "installed_solve": COLD_SOLVE_TARGET_S,
               "cached_solve": CACHED_SOLVE_TARGET_S,
               "cold_gate": COLD_GATE_TARGET_S, "warm_gate": WARM_GATE_TARGET_S}
    when = sorted({str(r["measured_utc"]) for r in rows if r.get("measured_utc")})
    lines = ["## Cold start (issue 15, item 3; the gate: issue 16, item 7)", "",
             "Whole processes, each from a fresh interpreter (benchmarks/bench_cold_start.py): wall seconds "
             "(the target's), CPU seconds and the machine's load when measured"
             + (f" ({' to '.join(dict.fromkeys([when[0], when[-1]]))} UTC)" if when else "") + ".", ""]
    exit_code = lambda r: int(float(r.get("exit_code") or 0))  # noqa: E731 - older files have none
    lines += _table(["measure", "what", "wall s", "CPU s", "load", "target", "verdict"],
                    [[r["measure"], r["what"] + (f" (exit {exit_code(r)}: not a pass)" if exit_code(r) else ""),
                      f"{r['seconds']:.2f}", f"{r.get('cpu_seconds', float('nan')):.2f}",
                      f"{r.get('load_1min', float('nan')):.1f}",
                      f"<= {targets[r['measure']]:g} s" if r["measure"] in targets else "",
                      _verdict(r["seconds"] <= targets[r["measure"]] and not exit_code(r))
                      if r["measure"] in targets else ""]
                     for r in rows])
    return lines


def build(directory: Path, out: Path, command: str = "make bench") -> str:
    """Write the report `out` from the CSVs in `directory`; returns its text."""
    directory, out = Path(directory).resolve(), Path(out).resolve()
    machine = _rows(directory, "machine.csv")
    comparison = _rows(directory, "comparison.csv")
    solvers = _rows(directory, "solvers.csv")
    scaling = _rows(directory, "scaling.csv")
    fits = _rows(directory, "scaling_fit.csv")
    rolling = _rows(directory, "rolling_horizon.csv")
    peers = _rows(directory, "peers.csv")
    line_search = _rows(directory, "line_search.csv")
    cold_start = _rows(directory, "cold_start.csv")
    directions = _rows(directory, "directions.csv")
    time_split = _rows(directory, "time_split.csv")
    info = {r["key"]: r["value"] for r in machine or []}
    where = directory.relative_to(out.parent).as_posix() if directory.is_relative_to(out.parent) else directory
    lines = ["# Benchmark: the paper solver against IPOPT, L-BFGS-B and the peers", "",
             f"Produced by `{command}`{' on ' + str(info['date']) if 'date' in info else ''}"
             f"{' with --quick' if str(info.get('quick')) == 'True' else ''}; rows in `{where}/*.csv`. "
             "How it is measured (alternation, initial guess, tolerances, what is timed): benchmarks/README.md.", "",
             "## Targets (issue 6)", ""]
    lines += _table(["target", "measured", "verdict"],
                    [[t["target"], t["measured"], t["verdict"]] for t in targets(comparison, rolling)])
    lines += ["## Targets (issue 15)", ""]
    lines += _table(["target", "measured", "verdict"],
                    [[t["target"], t["measured"], t["verdict"]]
                     for t in issue15_targets(comparison, line_search, cold_start)])
    lines += _machine_section(machine)
    if comparison:
        lines += _table1_section(comparison) + _ratio_section(comparison)
    lines += _peers_section(peers, solvers)
    lines += _rolling_section(rolling)
    lines += _line_search_section(line_search)
    lines += _time_split_section(time_split, line_search)
    lines += _directions_section(directions)
    lines += _cold_start_section(cold_start)
    lines += _scaling_section(scaling, fits, directory, out)
    if solvers:
        lines += _solvers_section(solvers)
    lines += _setup_section(solvers)
    text = "\n".join(lines).rstrip() + "\n"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    return text


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dir", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark.md"))
    args = parser.parse_args(argv)
    build(args.dir, args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
