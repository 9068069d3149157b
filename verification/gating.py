"""The verdict of ``ocp-verify gate``/``audit`` and its exit code (SPEC §8), for a CI to rely on.

A run's checks fall into kinds that are counted apart (`Verdict`):

- failed: a check of the audited solver (or the agreement, or the suite's gap policy) fails;
- expected: such a failure is listed in ``--expected-failures`` (its reason is shown);
- unexpected passes: a listed failure that passes (``--strict-expected`` makes it fail the gate);
- exceeded: a listed whole-suite check that failed beyond the entry's ``at_most`` (its row is a
  failure, above); not run: listed checks with no rows in this run (another suite, say), named so
  that a file meant for another suite is not taken for a cover;
- inconclusive: only the reference failed (`policy.inconclusive`); never a failure of the audited
  solver, never exit 1 on its own;
- errors: evaluating a scenario raised (a defect of the verifier): exit 3, as its verdict cannot
  be trusted;
- not reached: scenarios of an INCOMPLETE run (``--max-chunks``), which passes nothing.

With ``--baseline DIR`` the gate fails only on regressions against that stored run
(`baseline.compare_runs`) and writes OUT/regressions.md (and $GITHUB_STEP_SUMMARY).

Exit codes: 0 pass; 1 checks failed, regressed, or the run is incomplete; 2 usage or input error;
3 internal error (an evaluation error in the rows, or the verifier crashed); 130 interrupted.
"""
from __future__ import annotations

import os
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from solvers.text import plain_text

if TYPE_CHECKING:   # annotations only: importing pandas costs `ocp-verify solve` 0.3 s
    import pandas as pd

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3
SHOWN = 30   # regressions and improvements printed; regressions.md has them all


@dataclass
class Verdict:
    """The counted outcome of one gate (module docstring)."""

    failed: list = field(default_factory=list)        # (scenario, solver, check)
    expected: list = field(default_factory=list)      # ExpectedFailure that failed
    unexpected_passes: list = field(default_factory=list)
    exceeded: list = field(default_factory=list)      # ExpectedFailure of a suite check over its at_most
    not_run: list = field(default_factory=list)       # ExpectedFailure with no rows in this run
    inconclusive: list = field(default_factory=list)  # (scenario, solver, check) of the reference
    errors: list = field(default_factory=list)        # (scenario, detail)
    missing_chunks: int = 0
    regressions: list | None = None                  # baseline mode only
    strict: bool = False

    @property
    def exit_code(self) -> int:
        if self.errors:
            return EXIT_INTERNAL
        if self.missing_chunks:
            return EXIT_FAILED
        if self.strict and self.unexpected_passes:
            return EXIT_FAILED
        if self.regressions is not None:
            return EXIT_FAILED if self.regressions else EXIT_OK
        return EXIT_FAILED if self.failed else EXIT_OK

    @property
    def word(self) -> str:
        return {EXIT_OK: "PASS", EXIT_INTERNAL: "ERROR"}.get(
            self.exit_code, "INCOMPLETE" if self.missing_chunks else "REGRESSED" if self.regressions else "FAIL")


def _cases(frame: pd.DataFrame, mask: pd.Series) -> list[tuple]:
    return list(dict.fromkeys(zip(frame[mask]["scenario"], frame[mask]["solver"], frame[mask]["check"])))


def verdict(frame: pd.DataFrame, expected=(), strict: bool = False, missing_chunks: int = 0) -> Verdict:
    """Count `frame`'s checks by kind (module docstring)."""
    from .expected import classify, expected_mask
    from .policy import evaluation_errors, gate_failures, inconclusive
    listed = expected_mask(frame, expected)
    errors = evaluation_errors(frame)
    kinds = classify(frame, expected)
    return Verdict(failed=_cases(frame, gate_failures(frame) & ~listed & ~errors), expected=kinds["failed"],
                   unexpected_passes=kinds["passed"], exceeded=kinds["exceeded"], not_run=kinds["not_run"],
                   inconclusive=_cases(frame, inconclusive(frame) & ~listed),
                   errors=list(zip(frame[errors]["scenario"], frame[errors]["detail"])),
                   missing_chunks=missing_chunks, strict=strict)


def print_verdict(v: Verdict, frame: pd.DataFrame, seconds: float, out=None) -> None:
    """The summary a CI log shows: counts by kind, then one line per check that is not a pass
    (on `out`, default the sys.stdout of the call: not the one of the import, which a caller
    that redirects output may have closed since)."""
    out = sys.stdout if out is None else out
    is_class = frame["check"].isin(["agreement", "closed_loop_agreement"]) & (frame["quantity"] == "class")
    classes = frame[is_class]["detail"].str.split(":").str[0].value_counts()
    checks = frame.groupby(["scenario", "solver", "check"], sort=False).ngroups
    print(f"{frame['scenario'].nunique()} scenarios, {checks} checks in {seconds:.1f} s: {len(v.failed)} failed, "
          f"{len(v.expected)} expected failures, {len(v.unexpected_passes)} unexpected passes, "
          f"{len(v.inconclusive)} inconclusive (the reference failed), {len(v.errors)} evaluation errors", file=out)
    print("agreement: " + ", ".join(f"{k} {n}" for k, n in classes.items()), file=out)
    for scenario, solver, check in v.failed:
        print(f"  FAILED {check}[{solver}] on {scenario}", file=out)
    for e in v.expected:
        print(plain_text(f"  expected failure {e.label}: {e.reason}"), file=out)
    for e in v.unexpected_passes:
        print(plain_text(f"  UNEXPECTED PASS {e.label} (listed as expected to fail: {e.reason})"), file=out)
    for e in v.exceeded:
        print(plain_text(f"  EXCEEDED expected failure {e.label}: it failed outside what the entry excuses (a value "
                         "over its at_most, another status of the solver or another agreement class), so it is not "
                         "excused (FAILED above)"), file=out)
    if v.not_run:
        print(f"  {len(v.not_run)} listed expected failures have no rows in this run (not excused, not checked): "
              + ", ".join(e.label for e in v.not_run[:8]) + (" …" if len(v.not_run) > 8 else ""), file=out)
    for scenario, solver, check in v.inconclusive:
        print(f"  inconclusive {check}[{solver}] on {scenario}: the reference failed", file=out)
    for scenario, detail in v.errors:
        print(plain_text(f"  ERROR evaluating {scenario}: {detail.split(' | ')[0]}"), file=out)


def gate(args, audited: str) -> int:
    """``gate``/``audit``: the sweep, the verdict (with expected failures, against a baseline when
    given), the summary, regressions.md; returns the exit code."""
    from .baseline import (BaselineError, BaselineTolerances, compare_runs, judged_otherwise, load_baseline, markdown,
                           other_problems, run_store, write_markdown)
    from .sweep import judging_settings, loaded_config, print_missing, reference_of, sweep
    from .validate import UsageError
    from .expected import ExpectedFailuresError, load_expected
    tolerances = BaselineTolerances(gap=args.gap_tolerance, cost_rtol=args.cost_tolerance,
                                    timing_ratio=args.timing_threshold)
    for flag, value in (("--gap-tolerance", tolerances.gap), ("--cost-tolerance", tolerances.cost_rtol)):
        if not value >= 0:
            raise UsageError(f"{flag} must be >= 0, got {value}")
    if not tolerances.timing_ratio >= 1:
        raise UsageError(f"--timing-threshold must be a factor >= 1, got {tolerances.timing_ratio}")
    try:   # both read before the sweep: a bad file is exit 2 at once, not after an hour
        expected = load_expected(args.expected_failures) if args.expected_failures else ()
        baseline = load_baseline(args.baseline) if args.baseline else None
    except (ExpectedFailuresError, BaselineError) as exc:
        raise UsageError(str(exc)) from None
    store = run_store(args.baseline, baseline) if args.baseline else None   # the baseline's own store only
    manifest = store.manifest if store is not None else None
    try:
        others = other_problems(manifest, args.suite, args.seed, args.family)
    except BaselineError as exc:
        raise UsageError(f"--baseline {args.baseline}: {exc}") from None
    if others:   # compared by name, they would be regressions or hidden failures of another problem
        raise UsageError(f"--baseline {args.baseline}: {len(others)} of its scenarios have the names of other problems "
                         f"in this run (its suite {manifest.get('suite')} seed {manifest.get('seed')}, this run's suite "
                         f"{args.suite} seed {args.seed}; e.g. {', '.join(others[:3])}): compare runs of the same seed")
    junit = Path(args.junit) if args.junit else Path(args.out) / "junit.xml"
    config = loaded_config(args)   # this run's gap policy, the Config its sweep judges with
    if baseline is not None:
        otherwise = judged_otherwise(manifest, asdict(config), reference_of(args))
        if otherwise:   # a regression is a change between two runs judged alike
            raise UsageError(f"--baseline {args.baseline}: its run was judged otherwise than this one: "
                             f"{'; '.join(otherwise)}. Compare runs of the same reference and judging settings "
                             "(make the baseline again with this --config and --reference)")

    def judged(frame):   # the comparison the reports and the exit code both rest on
        comparison = compare_runs(baseline, frame, tolerances, expected, policy=config.gap_policy,
                                  reference=reference_of(args))
        comparison.baseline_info.update(seed=manifest.get("seed", "?") if manifest else "?", folder=str(args.baseline))
        comparison.run_info["seed"] = args.seed
        return comparison

    frame, seconds, missing = sweep(args, audited, expected=expected, strict=args.strict_expected,
                                    judge=judged if baseline is not None else None)
    v = verdict(frame, expected, args.strict_expected, missing)
    print_verdict(v, frame, seconds)
    print_missing(missing, args.out)
    if baseline is not None:
        comparison = judged(frame)
        v.regressions = comparison.regressions
        written = write_markdown(markdown(comparison, args.baseline, tolerances), Path(args.out), os.environ)
        print(f"baseline {args.baseline}: {len(comparison.regressions)} regressions, "
              f"{len(comparison.improvements)} improvements, {len(comparison.known_failures)} failing in both "
              f"(in {written[0]})")
        if comparison.uncompared:
            print(f"  not compared: {len(comparison.uncompared)} gaps or costs that are not a number in the baseline "
                  f"({', '.join(f'{k} on {s}' for k, s in comparison.uncompared[:5])}"
                  f"{' …' if len(comparison.uncompared) > 5 else ''})")
        for c in comparison.regressions[:SHOWN]:
            print(plain_text(f"  REGRESSION {c.kind} {c.check} on {c.scenario}: {c.before} -> {c.after} {c.detail}"[:300]))
        for c in comparison.improvements[:SHOWN]:
            print(f"  improved {c.kind} {c.check} on {c.scenario}: {c.before} -> {c.after}")
        if max(len(comparison.regressions), len(comparison.improvements)) > SHOWN:
            print(f"  (the first {SHOWN} of each shown; all in {written[0]})")
    if v.errors:
        print(f"ocp-verify: internal error: evaluating {len(v.errors)} scenarios raised (the <error> cases "
              f"of {junit}); the verdict cannot be trusted", file=sys.stderr)
    settings = judging_settings(args)
    under = f" under --config {args.config}, not the defaults: {', '.join(settings)}" if settings else ""
    print(f"gate: {v.word} (JUnit XML in {junit}){under}")
    return v.exit_code


def gate_arguments(p) -> None:
    """The options of ``gate`` and ``audit`` beyond the suite's."""
    p.add_argument("--junit", help="JUnit XML file (default OUT/junit.xml)")
    p.add_argument("--baseline", metavar="DIR",
                   help="a stored run (its OUT folder or store) to compare with: fail only on regressions; "
                        "writes OUT/regressions.md (and $GITHUB_STEP_SUMMARY)")
    p.add_argument("--expected-failures", metavar="FILE",
                   help="TOML of [[expected]] scenario, check, reason: failures that do not fail the gate "
                        "(verification/expected_failures/SUITE.toml are shipped)")
    p.add_argument("--strict-expected", action="store_true",
                   help="an expected failure that passes fails the gate (take it off the list)")
    p.add_argument("--gap-tolerance", type=float, default=1e-6, metavar="G",
                   help="baseline: allowed increase of a scenario's optimality gap (default 1e-6)")
    p.add_argument("--cost-tolerance", type=float, default=1e-6, metavar="R",
                   help="baseline: allowed relative increase of a scenario's cost (default 1e-6)")
    p.add_argument("--timing-threshold", type=float, default=2.0, metavar="F",
                   help="baseline: allowed growth factor of the median timing ratio audited/reference (default 2)")
