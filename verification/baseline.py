"""Baseline mode (``ocp-verify gate --baseline DIR``): this run against a stored one (main's last
run, say), failing only on what got worse.

The baseline is a run's output folder (its ``results.csv``/``.parquet``), or its store
(``DIR/store`` or the store folder itself). Checks are matched by (scenario, check, side): the
audited solver's side (role audited, both, suite) of both runs, whatever the audited solver is
called, so a plugin can be compared with the paper solver's run. The reference's failures are
inconclusive (`policy.inconclusive`) and are never regressions.

A regression is

- ``new_failure``: a check that fails the gate now (not an expected failure) and passed in the
  baseline, or is new;
- ``class``: an agreement class worse than in the baseline (agree < distinct_local_minima <
  reference_failed < audited_failed < both_failed);
- ``gap``: the audited solver's optimality gap larger by more than `BaselineTolerances.gap`;
- ``cost``: its cost (by the independent evaluator) higher by more than `cost_rtol`·max(1, |J|);
- ``timing``: the median over the scenarios of the ratio audited/reference of the median solve
  times grew by more than the factor `timing_ratio` (a ratio within one run, so independent of
  the machine; a suite-wide median, so one noisy scenario does not decide).

The same changes for the better are improvements, reported too.
"""
from __future__ import annotations

import math
import os
import stat
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from solvers.text import markdown_cell

CLASS_RANK = {"agree": 0, "distinct_local_minima": 1, "reference_failed": 2, "audited_failed": 3, "both_failed": 4}


class BaselineError(ValueError):
    """The baseline folder holds no readable run."""


@dataclass(frozen=True)
class BaselineTolerances:
    """How much worse than the baseline is still no regression.

    Attributes
    ----------
    gap : float
        Absolute increase of a scenario's relative optimality gap (default 1e-6).
    cost_rtol : float
        Increase of a scenario's cost relative to max(1, |J_baseline|) (default 1e-6).
    timing_ratio : float
        Factor by which the suite's median timing ratio audited/reference may grow (default 2).
    """

    gap: float = 1e-6
    cost_rtol: float = 1e-6
    timing_ratio: float = 2.0


@dataclass(frozen=True)
class Change:
    """One difference from the baseline."""

    kind: str        # new_failure, fixed, class, gap, cost, timing
    scenario: str
    check: str
    before: str
    after: str
    detail: str = ""


@dataclass
class Comparison:
    """What changed from the baseline to this run."""

    regressions: list
    improvements: list
    known_failures: list       # (scenario, check): failing in both runs
    not_in_run: list           # baseline scenarios this run does not have
    new_scenarios: list        # scenarios of this run the baseline does not have
    baseline_info: dict
    run_info: dict
    uncompared: list = field(default_factory=list)   # (gap | cost, scenario): no number in the baseline


def load_baseline(folder) -> pd.DataFrame:
    """The rows of the run stored in `folder` (rows files, else its store).

    Raises
    ------
    BaselineError
        No rows file and no store there (the message says what was looked for).
    """
    from .errors import StoreTampered
    from .rows import read_rows, rows_differing
    from .store import StoreError, read_store
    folder = Path(folder)
    for candidate in (folder / "results.parquet", folder / "results.csv"):
        if candidate.is_file():
            try:
                frame = read_rows(candidate)
            except (ValueError, OSError, ImportError) as exc:
                raise BaselineError(f"--baseline {folder}: {exc}") from None
            frame = _checked(frame, candidate)
            store = run_store(folder, frame)
            if store is None:   # how it was judged would be unknown (audit 18, D1-D2)
                other = any((where / "manifest.json").is_file() for where in (folder / "store", folder))
                raise BaselineError(
                    f"--baseline {folder}: " + (
                        f"its store is not the run of {candidate.name} (their scenarios differ: an edited rows file, "
                        "or a later sweep's store)" if other else f"{candidate.name} comes without its run's store "
                        "(store/manifest.json)")
                    + ": how the baseline was judged (its --config, its reference) cannot be checked, and a baseline "
                    "judged under settings that fail every check would excuse every failure. Give the OUT folder of "
                    "a gate with its store/")
            try:
                stored = with_stored_policy(store.frame(), store.manifest)
            except (StoreError, StoreTampered, ValueError) as exc:   # its parts unreadable or changed
                raise BaselineError(f"--baseline {folder}: its run's store cannot be read back: {exc}") from None
            edited = rows_differing(frame, stored)
            if edited:   # audit 14, F2: a baseline's rows edited beside its store hid u = 0's failures
                print(f"ocp-verify: warning: --baseline {candidate} differs from its run's store on {edited}; "
                      "the baseline is taken from the store", file=sys.stderr)
                return _checked(stored, store.folder)
            return with_stored_policy(frame, store.manifest)
    for store in (folder / "store", folder):
        if (store / "manifest.json").is_file():
            try:
                stored = read_store(store)
            except StoreError as exc:
                raise BaselineError(f"--baseline {folder}: {exc}") from None
            return _checked(with_stored_policy(stored.frame(), stored.manifest), store)   # parts hold no policy rows
    raise BaselineError(f"--baseline {folder}: no results.csv, results.parquet or store/manifest.json there "
                        "(give the OUT folder of a gate/run, or its store)")


def other_problems(manifest: dict | None, suite: str, seed: int, families) -> list[str]:
    """The scenario names the baseline's sweep and this one share that name other problems (a
    random family drawn with another seed, say): they cannot be compared by name.

    Raises
    ------
    BaselineError
        The manifest names a suite, seed or families this version cannot make (an edited one,
        or another version's): the names cannot be checked."""
    from .families import suite_scenarios
    if not manifest:
        return []
    theirs_key = (manifest.get("suite"), manifest.get("seed"), manifest.get("families"))
    if theirs_key == (suite, seed, list(families) if families else None):
        return []
    try:
        theirs = {s.name: s for _, s in suite_scenarios(*theirs_key)}
        ours = {s.name: s for _, s in suite_scenarios(suite, seed, families)}
    except (KeyError, ValueError, TypeError):   # a suite or family this version does not make: unchecked (audit 19)
        raise BaselineError(f"the suite {theirs_key[0]!r}, seed {theirs_key[1]!r}, families {theirs_key[2]!r} of its "
                            f"manifest, or this run's ({suite!r}, {seed!r}, {families!r}), are not ones this version "
                            "makes, so whether its scenarios of a name are this run's cannot be checked") from None
    return sorted(name for name in theirs.keys() & ours.keys() if theirs[name] != ours[name])


def judged_otherwise(manifest: dict | None, config: dict, reference: str) -> list[str]:
    """How the baseline's run (its store's `manifest`) was judged otherwise than this one, with
    `config` (``dataclasses.asdict`` of this run's `Config`) and `reference`: every judging setting
    (`tolerances.JUDGING`) that differs, and the reference. A baseline judged under a time limit
    that failed nearly every check made a solver returning u = 0 "no regression" (audit 17, F5)."""
    from dataclasses import asdict
    from .tolerances import JUDGING, Config
    if manifest is None:
        return ["no store, so its settings are unknown"]
    out = []
    if manifest.get("reference", "ipopt") != reference:
        out.append(f"reference {manifest.get('reference')!r} (this run {reference!r})")
    theirs = manifest.get("config")
    if not isinstance(theirs, dict):
        return out + ["its manifest records no --config settings"]
    default = asdict(Config())   # a setting an older version did not record had its default then
    for key in JUDGING:
        mine, stored = config.get(key), theirs.get(key, default[key])
        if isinstance(mine, dict):
            stored = stored if isinstance(stored, dict) else {}
            out += [f"{key}.{name} {stored.get(name, default[key].get(name))!r} (this run {value!r})"
                    for name, value in mine.items() if stored.get(name, default[key].get(name)) != value]
        elif stored != mine:
            out.append(f"{key} {stored!r} (this run {mine!r})")
    return out


def _checked(frame: pd.DataFrame, source: Path) -> pd.DataFrame:
    """`frame`, if its rows are shaped like a run's (`rows.structure_problems`): the comparisons
    pick the audited solver's rows (gaps, costs, timing ratios) by role, so a row without one, or
    relabelled, would silently leave them out."""
    from .rows import structure_problems
    problems = structure_problems(frame)
    if problems:
        raise BaselineError(f"--baseline {source}: not a run's rows: {'; '.join(problems)} (a file from before "
                            "roles were recorded, or an edited one: give a run of this version)")
    # an answer that passed kkt_paper was finite and feasible, so its cost by the evaluator is a
    # number: a blank there is an edited file, and it would leave the cost comparison out
    kkt = frame[(frame["role"] == "audited") & (frame["check"] == "kkt_paper")]
    verified = kkt.groupby("scenario", sort=False)["passed"].all()
    costs = kkt.groupby("scenario", sort=False)["cost"].first().astype(float)
    blank = sorted(verified[verified & ~np.isfinite(costs)].index)
    if blank:
        raise BaselineError(f"--baseline {source}: column cost is not a number on {len(blank)} scenarios whose "
                            f"kkt_paper passed (e.g. {', '.join(blank[:3])}): such an answer has a cost; "
                            "the file was edited")
    return frame


def run_store(folder, frame: pd.DataFrame):
    """The store in `folder`/store (or `folder` itself) if it is the one of the run whose rows are
    `frame`, else None.
    The rows' scenarios must be those of the store's finished chunks: a sweep started later in
    the same folder (and interrupted) has a manifest of its own while results.csv is still the
    old run's, and its policy or its missing chunks would judge another run."""
    from .policy import SUITE
    from .store import StoreError, read_store
    for where in (Path(folder) / "store", Path(folder)):   # an OUT folder, or the store itself
        if not (where / "manifest.json").is_file():
            continue
        try:
            store = read_store(where)
            finished = store.finished()
            names = {s[2] for c in store.manifest["chunks"] if c["id"] in finished for s in c["scenarios"]}
        except (StoreError, KeyError, TypeError, IndexError):   # a manifest not of this format
            return None
        return store if names == set(frame["scenario"]) - {SUITE} else None
    return None


def stored_policy(manifest: dict):
    """(GapPolicy, reference) of the run whose store's manifest this is (the defaults for what
    it does not name)."""
    from .tolerances import GapPolicy
    stored = (manifest.get("config") or {}).get("gap_policy") or {}
    policy = GapPolicy(**{k: v for k, v in stored.items() if k in GapPolicy.__dataclass_fields__})
    return policy, manifest.get("reference") or "ipopt"


def with_stored_policy(frame: pd.DataFrame, manifest: dict) -> pd.DataFrame:
    """A run's rows with their gap-policy rows computed again, with the policy and reference its
    store's manifest names (the defaults without one)."""
    from .policy import with_policy
    return with_policy(frame, *stored_policy(manifest))


def _audited_side(frame: pd.DataFrame) -> pd.DataFrame:
    return frame[frame["role"].fillna("") != "reference"]


def judged_by_this_run(baseline: pd.DataFrame, run: pd.DataFrame, policy=None, reference: str = "ipopt") -> pd.DataFrame:
    """The baseline's rows with this run's tolerance wherever this run has the same row
    (scenario, role, check, quantity), their ``passed`` recomputed, and, given this run's
    `policy`, their gap-policy rows made again from the re-judged gap rows: a failure in the
    baseline is then one by today's rules. So a tightened tolerance makes no regression of its
    own, and a baseline whose tolerances were edited (audit 12: all -1, every check "failed
    before", so no failure of the new run counted) or were stricter (audit 13: a gap tolerance of
    1e-12 kept its gap policy failing, and this run's failure was "failing in both") is judged as
    the run is."""
    from .policy import with_policy
    from .rows import recompute_passed
    key = ["scenario", "role", "check", "quantity"]
    today = run.drop_duplicates(key).set_index(key)["tolerance"].astype(float)
    now = today.reindex(pd.MultiIndex.from_frame(baseline[key])).to_numpy()
    out = baseline.copy()
    out["tolerance"] = np.where(np.isnan(now), baseline["tolerance"].astype(float), now)
    out = recompute_passed(out)
    return with_policy(out, policy, reference) if policy is not None else out


def _labels(frame: pd.DataFrame) -> pd.Series:
    """What a failure is known by: its check, and for the suite's gap policy the share it judges
    (``gap_policy[closed_loop_gap_share]``): a baseline failing one share must not make another's
    failure "failing in both"."""
    from .policy import POLICY_CHECK
    policy = frame["check"] == POLICY_CHECK
    return frame["check"].where(~policy, frame["check"] + "[" + frame["quantity"].astype(str) + "]")


def _failing_checks(frame: pd.DataFrame, expected) -> set:
    from .expected import expected_mask
    from .policy import gate_failures
    bad = frame[gate_failures(frame) & ~expected_mask(frame, expected)]
    return set(zip(bad["scenario"], _labels(bad)))


def _classes(frame: pd.DataFrame) -> dict:
    rows = frame[(frame["check"] == "agreement") & (frame["quantity"] == "class")]
    return dict(zip(rows["scenario"], rows["detail"].astype(str).str.split(":").str[0]))


def _gaps(frame: pd.DataFrame) -> dict:
    rows = frame[(frame["check"] == "optimality_gap") & (frame["quantity"] == "gap") & (frame["role"] == "audited")]
    return dict(zip(rows["scenario"], rows["value"].astype(float)))


def _costs(frame: pd.DataFrame) -> dict:
    rows = frame[(frame["role"] == "audited") & frame["check"].isin(["kkt_paper", "consistency"])]
    return rows.groupby("scenario", sort=False)["cost"].first().astype(float).to_dict()


def timing_ratio(frame: pd.DataFrame, scenarios=None) -> float:
    """The median over scenarios of audited/reference median solve time (NaN without timings)."""
    rows = frame[(frame["check"] == "timing") & (frame["quantity"] == "median_s")]
    if scenarios is not None:
        rows = rows[rows["scenario"].isin(scenarios)]
    table = rows.pivot_table(index="scenario", columns="role", values="value", aggfunc="first")
    if "audited" not in table or "reference" not in table:
        return math.nan
    ratio = (table["audited"] / table["reference"]).replace([np.inf, -np.inf], np.nan).dropna()
    return float(ratio.median()) if len(ratio) else math.nan


def _info(frame: pd.DataFrame) -> dict:
    audited = frame[frame["role"] == "audited"]["solver"]
    first = lambda column: str(frame[column].iloc[0]) if len(frame) else "?"  # noqa: E731
    return dict(revision=first("git_rev"), suite=first("suite"), scenarios=int(frame["scenario"].nunique()),
                audited=str(audited.iloc[0]) if len(audited) else "?")


def _fmt(value: float) -> str:
    return "nan" if not math.isfinite(value) else f"{value:.6g}"


def compare_runs(baseline: pd.DataFrame, run: pd.DataFrame, tolerances: BaselineTolerances = BaselineTolerances(),
                 expected=(), policy=None, reference: str = "ipopt") -> Comparison:
    """What got worse and what got better from `baseline` to `run` (module docstring); `policy`
    (this run's `GapPolicy`, with its `reference`) makes the baseline's gap-policy rows again."""
    baseline = judged_by_this_run(baseline, run, policy, reference)
    base, now = _audited_side(baseline), _audited_side(run)
    shared = set(base["scenario"]) & set(now["scenario"])
    regressions, improvements, uncompared = [], [], []
    failing_before, failing_now = _failing_checks(baseline, expected), _failing_checks(run, expected)
    present_before = set(zip(base["scenario"], _labels(base)))
    for scenario, check in sorted(failing_now - failing_before):
        before = "passed" if (scenario, check) in present_before else "not in the baseline"
        detail = "; ".join(_failure_lines(run, scenario, check))
        regressions.append(Change("new_failure", scenario, check, before, "failed", detail))
    for scenario, check in sorted((failing_before - failing_now) & set(zip(now["scenario"], _labels(now)))):
        improvements.append(Change("fixed", scenario, check, "failed", "passed"))
    classes_before, classes_now = _classes(base), _classes(now)
    for scenario in sorted(shared & set(classes_before) & set(classes_now)):
        a, b = classes_before[scenario], classes_now[scenario]
        ra, rb = CLASS_RANK.get(a, len(CLASS_RANK)), CLASS_RANK.get(b, len(CLASS_RANK))
        if ra != rb:
            (regressions if rb > ra else improvements).append(Change("class", scenario, "agreement", a, b))
    for kind, check, values_before, values_now, worse in (
            ("gap", "optimality_gap", _gaps(base), _gaps(now), lambda a, b: b - a > tolerances.gap),
            ("cost", "cost", _costs(base), _costs(now),
             lambda a, b: (b - a) / max(1.0, abs(a)) > tolerances.cost_rtol)):
        for scenario in sorted(shared & set(values_before) & set(values_now)):
            a, b = values_before[scenario], values_now[scenario]
            if not math.isfinite(a) and math.isfinite(b):
                uncompared.append((kind, scenario))
            if math.isfinite(a) and not math.isfinite(b):
                regressions.append(Change(kind, scenario, check, _fmt(a), _fmt(b), "no finite value now"))
            elif math.isfinite(a) and math.isfinite(b):
                if worse(a, b):
                    regressions.append(Change(kind, scenario, check, _fmt(a), _fmt(b), f"{b - a:+.3g}"))
                elif worse(b, a):
                    improvements.append(Change(kind, scenario, check, _fmt(a), _fmt(b), f"{b - a:+.3g}"))
    ratio_before, ratio_now = timing_ratio(baseline, shared), timing_ratio(run, shared)
    if math.isfinite(ratio_before) and math.isfinite(ratio_now) and ratio_before > 0:
        factor = ratio_now / ratio_before
        what = (f"median over {len(shared)} scenarios of the audited/reference median solve time "
                f"(x{factor:.3g}; threshold x{tolerances.timing_ratio:g})")
        if factor > tolerances.timing_ratio:
            regressions.append(Change("timing", "(suite)", "timing", _fmt(ratio_before), _fmt(ratio_now), what))
        elif factor < 1 / tolerances.timing_ratio:
            improvements.append(Change("timing", "(suite)", "timing", _fmt(ratio_before), _fmt(ratio_now), what))
    return Comparison(regressions, improvements, sorted(failing_before & failing_now),
                      sorted(set(base["scenario"]) - set(now["scenario"])),
                      sorted(set(now["scenario"]) - set(base["scenario"])), _info(baseline), _info(run), uncompared)


def _failure_lines(frame: pd.DataFrame, scenario: str, check: str) -> list[str]:
    from .policy import gate_failures
    rows = frame[gate_failures(frame) & (frame["scenario"] == scenario) & (_labels(frame) == check)]
    return [f"{r.quantity}={r.value:.3g} (tolerance {r.tolerance:.3g}){' ' + r.detail if r.detail else ''}"[:300]
            for r in rows.itertuples()]


def _table(changes: list) -> list[str]:
    lines = ["| kind | scenario | check | baseline | this run | detail |", "|---|---|---|---|---|---|"]
    for c in changes:
        cells = (c.kind, c.scenario, c.check, c.before, c.after, c.detail)
        lines.append("| " + " | ".join(markdown_cell(str(cell)) for cell in cells) + " |")
    return lines


def markdown(comparison: Comparison, baseline_dir, tolerances: BaselineTolerances) -> str:
    """regressions.md: the verdict, the regressions, the improvements, what was not compared."""
    c, b, r = comparison, comparison.baseline_info, comparison.run_info
    verdict = (f"**FAIL: {len(c.regressions)} regression{'s' if len(c.regressions) != 1 else ''}**" if c.regressions
               else "**PASS: no regressions**")
    lines = ["# ocp-verify gate: this run against the baseline", "",
             f"{verdict}, {len(c.improvements)} improvement{'s' if len(c.improvements) != 1 else ''}.", "",
             f"- baseline: `{baseline_dir}` (revision {b['revision']}, suite {b['suite']}, seed {b.get('seed', '?')}, "
             f"audited {b['audited']}, {b['scenarios']} scenarios)",
             f"- this run: revision {r['revision']}, suite {r['suite']}, seed {r.get('seed', '?')}, audited {r['audited']}, "
             f"{r['scenarios']} scenarios",
             f"- tolerances: gap +{tolerances.gap:g}, cost +{tolerances.cost_rtol:g}·max(1, |J|), "
             f"timing ratio audited/reference x{tolerances.timing_ratio:g}", ""]
    if b.get("seed", "?") == "?":
        lines[-1:-1] = ["- note: the baseline folder has no store/manifest.json, so whether its scenarios of a name "
                        "are this run's (the same seed) was not checked"]
    if b["suite"] != r["suite"]:
        lines[-1:-1] = [f"- note: the baseline is of suite {b['suite']}, this run of {r['suite']}: "
                        "only the scenarios of both are compared"]
    lines += [f"## Regressions ({len(c.regressions)})", ""]
    lines += (_table(c.regressions) if c.regressions else ["None."]) + [""]
    lines += [f"## Improvements ({len(c.improvements)})", ""]
    lines += (_table(c.improvements) if c.improvements else ["None."]) + [""]
    lines += [f"## Failing in both runs ({len(c.known_failures)}): not regressions", ""]
    lines += [f"- {check} on {scenario}" for scenario, check in c.known_failures] or ["None."]
    lines += ["", "## Not compared", "",
              f"- {len(c.not_in_run)} baseline scenarios not in this run"
              + (f": {', '.join(c.not_in_run[:20])}{' …' if len(c.not_in_run) > 20 else ''}" if c.not_in_run else ""),
              f"- {len(c.new_scenarios)} scenarios not in the baseline (their failures count as new)"]
    for kind in ("gap", "cost"):
        names = [scenario for k, scenario in c.uncompared if k == kind]
        if names:
            lines.append(f"- {len(names)} scenarios whose {kind} in the baseline is not a number (its solve or its "
                         f"best-known optimum failed there), so this run's {kind} was not compared: "
                         f"{', '.join(names[:20])}{' …' if len(names) > 20 else ''}")
    lines.append("")
    return "\n".join(lines)


def write_markdown(text: str, out: Path, environ) -> list[Path]:
    """OUT/regressions.md, and the same appended to $GITHUB_STEP_SUMMARY when it is set."""
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "regressions.md"]
    written[0].write_text(text, encoding="utf-8")
    summary = environ.get("GITHUB_STEP_SUMMARY")
    if summary:
        problem = append_to_step_summary(summary, text + "\n")
        if problem:   # the CI's page of notes, not the verdict: a warning, never exit 3 nor a hang
            print(f"ocp-verify: warning: GITHUB_STEP_SUMMARY {summary}: {problem}; not written", file=sys.stderr)
        else:
            written.append(Path(summary))
    return written


def append_to_step_summary(path: str, text: str) -> str:
    """Append `text` to the regular file `path` (created if absent); '' when done, else why not.
    Opened without blocking and checked to be a regular file after the open: a FIFO or a device
    named there is refused, never waited on."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0), 0o644)
    except OSError as exc:
        return f"cannot open: {exc.strerror or exc}"
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return "not a regular file"
        data = text.encode("utf-8")
        while data:
            data = data[os.write(fd, data):]
        return ""
    except OSError as exc:
        return f"cannot write: {exc.strerror or exc}"
    finally:
        os.close(fd)
