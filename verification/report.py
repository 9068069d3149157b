"""Report writers of the verification suite (issue 4, item 4): the verdict and the tables of a
run (`verification.tables`) rendered into ``summary.md``, ``summary.html`` (the same content, one
self-contained page) and ``table1.md`` (the paper's Table I beside our timings), with the PNG
figures of `verification.plots` the summary links to.
"""
from __future__ import annotations

import html
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from solvers.text import markdown_cell, markdown_paragraph

from .check_registry import names as check_names
from .tables import (NO_DATA, agreement_counts, closed_loop_table, disagreements, gap_table, normalize,
                     pass_counts, provenance, table1, timing_table, worst_cases)

def verdict_lines(frame: pd.DataFrame, missing: int = 0, expected=(), strict: bool = False,
                  comparison=None) -> list[str]:
    """The verdict first (issue 14), the gate's own (`gating.verdict`, so the word is the exit
    code's: PASS, FAIL, ERROR, INCOMPLETE while `missing` chunks of the sweep were not run): the
    failing checks and where, the expected failures of `expected` (`--expected-failures`) with
    their reasons, the evaluation errors, the gap policy. With the `comparison` of a
    ``--baseline`` gate (`baseline.compare_runs`) the gate counts regressions: the word is
    REGRESSED or PASS by them, and the run's own failing checks follow, those failing in the
    baseline too apart."""
    from .expected import expected_mask
    from .gating import verdict
    from .policy import COVERAGE_CHECK, POLICY_CHECK, inconclusive
    f = normalize(frame)
    v = verdict(f, expected, strict, missing)
    if comparison is not None:
        v.regressions = comparison.regressions
    word = f"INCOMPLETE ({missing} chunks not run)" if v.word == "INCOMPLETE" else v.word   # errors first: ERROR
    listed = lambda cases: ", ".join(f"{c}[{s}] on {n}" for n, s, c in cases[:12]) + (" …" if len(cases) > 12 else "")  # noqa: E731
    failing = f"{len(v.failed)} failing checks" + (f": {listed(v.failed)}" if v.failed else "")
    if strict and v.unexpected_passes:
        failing += f"; {len(v.unexpected_passes)} unexpected passes (--strict-expected)"
    if missing and v.word != "INCOMPLETE":
        failing += f"; {missing} chunks not run"
    if comparison is None:
        lines = [f"**{word}**: {failing}"]
    else:
        regressions = comparison.regressions
        lines = [f"**{word}**: {len(regressions)} regressions against the baseline "
                 f"{comparison.baseline_info.get('folder', '')}".rstrip()
                 + (": " + "; ".join(f"{c.kind} {c.check} on {c.scenario} ({c.before} -> {c.after})"
                                     for c in regressions[:12]) + (" …" if len(regressions) > 12 else "")
                    if regressions else "") + " (all in regressions.md)",
                 f"This run's checks on their own: {failing}; {len(comparison.known_failures)} of them failing in the "
                 "baseline too (not regressions)."]
    if v.expected:
        lines.append(f"Expected failures (listed in --expected-failures, not failing the gate): {len(v.expected)}: "
                     + "; ".join(f"{e.label} ({e.reason})" for e in v.expected))
    if v.exceeded:
        lines.append(f"Listed, but failing outside the entry's bound or status (not excused, failing above): {len(v.exceeded)}: "
                     + "; ".join(e.label for e in v.exceeded))
    if v.not_run:
        lines.append(f"Listed expected failures with no rows in this run (another suite or family, or not reached): "
                     f"{len(v.not_run)}: " + "; ".join(e.label for e in v.not_run[:12])
                     + (" …" if len(v.not_run) > 12 else ""))
    if v.unexpected_passes:
        lines.append(f"Unexpected passes (listed as expected to fail{', failing the gate: --strict-expected' if strict else ''}): "
                     + "; ".join(e.label for e in v.unexpected_passes))
    if v.errors:
        lines.append(f"Evaluation errors (the verifier raised; the verdict cannot be trusted): {len(v.errors)}: "
                     + "; ".join(f"{n}: {str(d).split(' | ')[0]}" for n, d in v.errors[:12]))
    shown = expected_mask(f, expected)   # listed failures are shown above, with their reasons
    inconclusive_rows = f[inconclusive(f) & ~shown].drop_duplicates(["scenario", "solver", "check"])
    if not inconclusive_rows.empty:   # the reference's failures: counted apart, never a FAIL of the audited
        cases = list(inconclusive_rows[["scenario", "solver", "check"]].itertuples(index=False, name=None))
        lines.append(f"Inconclusive (the reference failed, not counted against the audited solver): "
                     f"{len(cases)} checks: {listed(cases)}")
    policy = f[f["check"] == POLICY_CHECK]
    for row, is_listed in zip(policy.itertuples(), shown[policy.index]):
        judged = "pass" if row.passed else "FAIL, an expected failure" if is_listed else "FAIL"
        lines.append(f"Gap policy, {row.solver}, {row.quantity}: {row.value:.3g} of the scenarios over the gap "
                     f"tolerance, allowed {row.tolerance:.3g} ({judged}); {row.detail}")
    coverage = f[f["check"] == COVERAGE_CHECK]
    for row, is_listed in zip(coverage.itertuples(), shown[coverage.index]):
        judged = "pass" if row.passed else "FAIL, an expected failure" if is_listed else "FAIL"
        lines.append(f"Reference coverage, {row.solver}: {row.value:.3g} of the scenarios inconclusive, allowed "
                     f"{row.tolerance:.3g} ({judged}); {row.detail}")
    return lines


def _cell(value) -> str:
    """One table cell as text: floats with 4 significant digits, NaN as a dash."""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (float, np.floating)):
        if math.isnan(value):
            return "—"
        return ("inf" if value > 0 else "-inf") if math.isinf(value) else f"{value:.4g}"
    return str(value)


def _pass_display(counts: pd.DataFrame) -> pd.DataFrame:
    """`pass_counts` as a family × check grid of ``passed/total`` with an ``all`` row."""
    if counts.empty:
        return counts
    totals = counts.groupby("check", sort=False)[["passed", "total"]].sum().reset_index().assign(family="all")
    both = pd.concat([counts, totals], ignore_index=True)
    both["cell"] = both["passed"].astype(str) + "/" + both["total"].astype(str)
    grid = both.pivot(index="family", columns="check", values="cell").fillna("—")
    order = check_names()
    checks = [c for c in order if c in grid.columns] + sorted(set(grid.columns) - set(order))
    families = list(dict.fromkeys(both["family"]))
    grid = grid.reindex(index=families, columns=checks)
    grid.columns.name = None
    return grid.reset_index()


def settings_line(settings) -> str:
    """The verdict's line on the judging settings of a --config that are not the defaults."""
    return ("Judged with settings of the run's --config that are not the defaults: " + ", ".join(settings)
            + ". Its verdict is the verdict under them.")


def _blocks(frame: pd.DataFrame, plot_files: list[str], missing: int = 0, expected=(), strict: bool = False,
            comparison=None, deaths: int = 0, settings=()) -> list[tuple]:
    """The summary as blocks: ("h1"|"h2"|"p", text), ("table", DataFrame), ("img", alt, src)."""
    info = provenance(frame)
    prov = pd.DataFrame({"item": list(info), "value": [str(v) for v in info.values()]})
    worst = worst_cases(frame)
    any_failing = info["failing_rows"] > 0
    verdict = verdict_lines(frame, missing, expected, strict, comparison)
    if deaths:   # a solver may have killed its worker; the rows are the reruns'
        verdict.append(f"A worker process died {deaths} times during this sweep (a solver may have killed it): the "
                       "chunks it lost were run again, alone where a death was to be told apart, and their rows "
                       "are those of the reruns; a scenario whose worker kept dying has evaluation_error rows.")
    if settings:   # what a PASS means depends on them (audit 12: every tolerance at 1e300 passed u = 0)
        verdict.append(settings_line(settings))
    blocks = [("h1", "Verification report")] + [("p", line) for line in verdict] + [
              ("h2", "Pass counts per family and check"),
              ("p", "Cells are passed/total (scenario, solver) pairs; a pair passes a check when all "
                    "its rows pass."), ("table", _pass_display(pass_counts(frame))),
              ("h2", "Agreement classes per family"), ("table", agreement_counts(frame)),
              ("h2", "Optimality gap to the best-known optimum"),
              ("p", "gap = (J − J_best) / max(1, |J_best|), J_best the lowest verified cost of the reference from "
                    "the desired motion and from one start per homotopy class (and Clarabel's optimum where "
                    "convex). over_tolerance counts the scenarios above the gap policy's tolerance; the gate "
                    "judges their share (gap_policy rows)."), ("table", gap_table(frame)),
              ("h2", "Worst cases"),
              ("p", f"The {len(worst)} {'failing rows' if any_failing else 'rows (none fails)'} with "
                    "the largest value/tolerance."), ("table", worst),
              ("h2", "Disagreements"),
              ("p", "Every agreement row whose class is not 'agree'; cost_gap = J_audited − J_reference, "
                    "both by the independent evaluator."), ("table", disagreements(frame)),
              ("h2", "Timing: the audited solver vs the reference"),
              ("p", "Median over each family's scenarios of the per-scenario median solve time (ms)."),
              ("table", timing_table(frame)),
              ("h2", "Table I (paper, 1994) beside this run"), ("p", "Also in table1.md."),
              ("table", _table1_or_empty(frame)),
              ("h2", "Closed loop: the rolling horizon of Sec. IV"),
              ("p", "Each scenario run with the audited solver and with the reference as the controller against the "
                    "same true, unpredictably moving obstacles. min_gamma < 0 is a collision; closed_loop_J is "
                    "the mission cost summed along the driven path at the true obstacle positions; step times "
                    "are per re-planning; class compares the two runs (closed_loop_agreement)."),
              ("table", closed_loop_table(frame)), ("h2", "Plots")]
    blocks += [("img", Path(src).stem, src) for src in plot_files] or [("p", NO_DATA)]
    return blocks + [("h2", "Run provenance"), ("table", prov)]   # the verdict first, where it was made last


def _table1_or_empty(frame: pd.DataFrame) -> pd.DataFrame:
    """`table1` when the run timed any Table I scenario, else an empty table ("no data")."""
    table = table1(frame)
    return table if _measured(table) else table.iloc[:0]


def _measured(table: pd.DataFrame) -> bool:
    return bool(table[["audited_ms", "reference_ms"]].notna().to_numpy().any())


def _markdown_table(table: pd.DataFrame) -> str:
    if table.empty:
        return NO_DATA
    lines = ["| " + " | ".join(markdown_cell(str(c)) for c in table.columns) + " |",
             "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(markdown_cell(_cell(v)) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join(lines)


def render_markdown(blocks: list[tuple]) -> str:
    """Markdown text of `blocks` (see `_blocks`)."""
    render = {"h1": lambda b: "# " + b[1], "h2": lambda b: "## " + b[1], "p": lambda b: markdown_paragraph(b[1]),
              "table": lambda b: _markdown_table(b[1]), "img": lambda b: f"![{b[1]}]({b[2]})"}
    return "\n\n".join(render[block[0]](block) for block in blocks) + "\n"


_CSS = ("body{font-family:sans-serif;max-width:75em;margin:2em auto;color:#222}"
        "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #bbb;padding:2px 8px;"
        "text-align:right}th{background:#eee}td:first-child{text-align:left}img{max-width:100%}"
        ".pass{background:#e3f4e3;color:#155724}.fail{background:#fbe0e0;color:#8a1010;font-weight:bold}")
# cell texts that are a verdict (the fault catalogue's, the gap policy's, the report's own)
_PASS_WORDS = {"pass", "PASS", "caught", "clean"}
_FAIL_WORDS = {"fail", "FAIL", "MISSED"}
_COUNT = re.compile(r"^(\d+)/(\d+)$")


def verdict_class(column: str, text: str) -> str:
    """``"pass"``, ``"fail"`` or ``""``: the colour of a cell in the HTML report. A verdict word
    (pass/FAIL, caught/MISSED/FALSE ALARM, clean); a ``passed/total`` count (all passed or not);
    the ``passed`` column of the worst cases (yes/no)."""
    if text in _PASS_WORDS or (column == "passed" and text == "yes"):
        return "pass"
    if text in _FAIL_WORDS or text.startswith("FALSE ALARM") or (column == "passed" and text == "no"):
        return "fail"
    count = _COUNT.match(text)
    if count:
        return "pass" if count.group(1) == count.group(2) else "fail"
    return ""


def _html_cell(column: str, value) -> str:
    text = _cell(value)
    kind = verdict_class(str(column), text)
    return f'<td class="{kind}">{html.escape(text)}</td>' if kind else f"<td>{html.escape(text)}</td>"


def _html_table(table: pd.DataFrame) -> str:
    if table.empty:
        return f"<p>{NO_DATA}</p>"
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in table.columns)
    body = "".join("<tr>" + "".join(_html_cell(c, v) for c, v in zip(table.columns, row)) + "</tr>"
                   for row in table.itertuples(index=False))
    return f"<table><tr>{head}</tr>{body}</table>"


_VERDICT_LINE = re.compile(r"^\*\*(PASS|FAIL|ERROR|REGRESSED|INCOMPLETE[^*]*)\*\*")


def _html_paragraph(text: str) -> str:
    """A paragraph; a verdict line (``**PASS**…``, ``**FAIL**…``, ERROR, INCOMPLETE) in bold and
    coloured (anything but PASS as a failure: none of them passes a gate)."""
    line = _VERDICT_LINE.match(text)
    if line:
        word = line.group(1)
        return (f'<p class="{"pass" if word == "PASS" else "fail"}"><strong>{html.escape(word)}</strong>'
                f'{html.escape(text[line.end():])}</p>')
    return f"<p>{html.escape(text)}</p>"


def render_html(blocks: list[tuple], title: str = "Verification report") -> str:
    """One self-contained HTML page of `blocks`; images are relative links; verdicts coloured
    (`verdict_class`)."""
    text = lambda b: f"<{b[0]}>{html.escape(b[1])}</{b[0]}>"  # noqa: E731
    render = {"h1": text, "h2": text, "p": lambda b: _html_paragraph(b[1]), "table": lambda b: _html_table(b[1]),
              "img": lambda b: f'<p><img src="{html.escape(b[2])}" alt="{html.escape(b[1])}"></p>'}
    body = "\n".join(render[block[0]](block) for block in blocks)
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<style>{_CSS}</style></head>\n<body>\n{body}\n</body></html>\n")


def summary_markdown(frame: pd.DataFrame, plot_files: list[str] = ()) -> str:
    """The text of summary.md; `plot_files` are PNG paths relative to the report folder."""
    return render_markdown(_blocks(frame, list(plot_files)))


def table1_markdown(frame: pd.DataFrame) -> str:
    """The text of table1.md: the paper's Table I beside our medians, or a "no data" note."""
    table = table1(frame)
    note = ("Our times: median over repeats of the solve time (ms) of the paper solver and of IPOPT on "
            "the reconstructed scenarios (SPEC §6); speedup_vs_1994 = 1994 time / our paper-solver time."
            if _measured(table) else f"{NO_DATA}: this run has no timing rows of the table1-* scenarios.")
    return render_markdown([("h1", "Table I: solve times, paper (20 MHz 80386, s) and this run (ms)"),
                            ("p", note), ("table", table)])


def build_reports(frame: pd.DataFrame, out_dir: Path, trajectories: dict | None = None,
                  plots: bool = True, missing: int = 0, expected=(), strict: bool = False,
                  comparison=None, deaths: int = 0, settings=()) -> list[Path]:
    """Write summary.md, summary.html, table1.md and (unless `plots` is false) the PNG plots of a
    run into `out_dir`.

    Parameters
    ----------
    frame : DataFrame
        The run's rows (`rows.COLUMNS`).
    out_dir : Path
        Report folder; created if missing. Plots go to ``out_dir / "plots"``.
    trajectories : dict, optional
        ``{scenario: {solver: {"x": K+1 state rows}}}`` for the path figures of the paper scenarios.
    missing, expected, strict, comparison : optional
        As the gate's (`gating.verdict`; `comparison` of a ``--baseline`` gate): the verdict
        line is the gate's exit code's.
    deaths : int, optional
        Worker processes that died during the sweep (`executors.LocalExecutor`): said below it.
    settings : list of str, optional
        The judging settings of the run's config that are not the defaults
        (`tolerances.non_defaults`): said below the verdict.

    Returns
    -------
    list of Path
        Every file written: the three tables first, then the plots.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pngs = []
    if plots:
        from .plots import write_plots  # imported here: matplotlib only when plots are drawn
        pngs = write_plots(frame, out_dir / "plots", trajectories)
    relative = [png.relative_to(out_dir).as_posix() for png in pngs]
    blocks = _blocks(frame, relative, missing, expected, strict, comparison, deaths, settings)
    written = [out_dir / "summary.md", out_dir / "summary.html", out_dir / "table1.md"]
    written[0].write_text(render_markdown(blocks), encoding="utf-8")
    written[1].write_text(render_html(blocks), encoding="utf-8")
    written[2].write_text(table1_markdown(frame), encoding="utf-8")
    return written + pngs
