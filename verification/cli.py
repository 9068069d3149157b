"""`ocp-verify`: the command line. Exit codes: 0 success, 1 a solve or check failed or regressed,
2 bad usage or bad input (a one-line message naming the file and the key, never a traceback),
3 internal error (the traceback in OUT/ocp-verify-error.log, one line on stderr), 130 Ctrl-C."""
from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import shlex
import sys
from pathlib import Path

from ocp import ScenarioError, bundled_path, bundled_scenarios, load_scenario
from ocp.safe_read import read_json
from solvers import BUILTIN, SolverSpecError, get_solver
from solvers.text import plain_text

from .executors import DEFAULT_CHUNK_SIZE, EXECUTORS
from .errors import StoreTampered
from .sweep import judging_settings, print_missing, run_config, say_settings, suite_frame, write_outputs
from .validate import BadArgument, OneLineParser, UsageError, check_arguments

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3
ERROR_LOG = "ocp-verify-error.log"   # in OUT: the traceback of an internal error
EXIT_INTERRUPTED = 130  # Ctrl-C: the shell's convention (128 + SIGINT)
EXIT_BROKEN_PIPE = 141  # the reader of stdout left (`| head`): 128 + SIGPIPE, as a shell reports a writer it stopped


def resolve_scenario(arg: str):
    """A scenario file path, or the name of a bundled scenario."""
    path = Path(arg)
    if not path.exists() and arg in bundled_scenarios():
        path = bundled_path(arg)
    elif not path.exists() and not path.is_symlink():
        raise UsageError(f"{arg}: cannot read: no such file, nor a bundled scenario; bundled: "
                         f"{', '.join(bundled_scenarios())}")
    return load_scenario(path)


def cmd_scenarios(args) -> int:
    for name in bundled_scenarios():
        s = load_scenario(bundled_path(name))
        print(f"{name:18s} {s.vehicle.model:18s} {s.mission.type:18s} K={s.horizon:<4d} N={len(s.obstacles)}")
    return EXIT_OK


def cmd_solve(args) -> int:
    scenario = resolve_scenario(args.file)
    config = run_config(args)
    try:  # a plugin is imported, and its name checked, in its own process only
        solver = get_solver(args.solver, time_limit_s=config.solve_time_limit_s)  # [limits] solve_time_s, default 60 s
    except SolverSpecError as exc:
        raise UsageError(str(exc)) from None
    if args.solver == "clarabel" and not scenario.is_convex:
        raise UsageError(f"{args.file}: scenario {scenario.name!r} is not a convex QP (obstacles or reach_point); "
                         "the clarabel reference takes only obstacle-free Missions 1-2")
    result = solver(scenario)
    unverified = _unverified_plugin_answer(args.solver, scenario, result, config) if result.success else ""
    say_settings(args, config)   # audit 13: `solve --config` with pg_inf 1e300 said nothing
    if args.json:
        print(json.dumps({**result.to_json_dict(), **({"unverified": unverified} if unverified else {})}))
    else:
        print(f"scenario   {scenario.name}\nsolver     {result.solver}\nstatus     {result.status}\n"
              f"cost       {result.cost:.12g}\niterations {result.nit}\n"
              f"||gamma||  {result.projected_gradient_inf:.3e}\nsolve time {result.solve_time_s * 1e3:.3f} ms")
        if not result.success and result.message:   # why, in one line
            print(f"message    {plain_text(' '.join(result.message.split()))[:300]}")
        if unverified:
            print(f"unverified {unverified}")
    return EXIT_OK if result.success and not unverified else EXIT_FAILED


def _unverified_plugin_answer(spec: str, scenario, result, config) -> str:
    """Why a plugin's converged answer is not a first-order point of the scenario (the audit's
    `kkt_paper`: the box, and its projected gradient by the verifier's AD), or '' when it is. A
    plugin's own status is its word, never the verdict (SPEC §7): audit 12 had `solve` exit 0
    on u = 0 labelled converged, ||gamma|| 3.8. The built-in solvers' answers are the suite's to
    judge (this command answers in about a second, without the AD for them)."""
    if spec in BUILTIN:
        return ""
    from . import checks
    outcome = checks.kkt_paper(scenario, spec, result.u, result.status, config.tolerances)
    failed = [m for m in outcome.measurements if not m.passed]
    return "; ".join(f"{m.quantity} {m.value:.3g} > {m.tolerance:g}" for m in failed)


def _min_gamma(value: float) -> str:
    """The closest approach gamma (3), or why there is none: no obstacle was ever in range."""
    return "none (no obstacle)" if math.isnan(value) else f"{value:.3f}"


def cmd_simulate(args) -> int:
    import math
    from closed_loop import RandomMotion, get_controller, run_closed_loop
    from closed_loop.output import run_stem, write_run
    from closed_loop.metrics import metrics
    scenario = resolve_scenario(args.file)
    for spec in args.solver or ["paper"]:
        try:
            run_stem(scenario.name, spec)   # before any run
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    limit_s = run_config(args).solve_time_limit_s  # [limits] solve_time_s of --config caps every solve
    for name, value in (("--steps", args.steps), ("--replan-every", args.replan_every)):
        if value is not None and value < 1:
            raise UsageError(f"{name} must be >= 1, got {value}")
    if args.replan_every is not None and args.replan_every > scenario.horizon:
        raise UsageError(f"--replan-every {args.replan_every} exceeds the horizon K = {scenario.horizon} of {args.file}")
    if args.budget_ms is not None and not (args.budget_ms > 0 and math.isfinite(args.budget_ms)):
        raise UsageError(f"--budget-ms must be a finite number > 0, got {args.budget_ms}")
    budget = args.budget_ms / 1e3 if args.budget_ms is not None else math.inf
    random_motion = RandomMotion(args.random_motion) if args.random_motion is not None else None
    runs, collided = [], False
    for spec in args.solver or ["paper"]:
        try:
            controller = get_controller(spec, budget, hard_limit_s=limit_s)
        except SolverSpecError as exc:
            raise UsageError(str(exc)) from None
        print(f"ocp-verify: closed loop {scenario.name} with {spec}", file=sys.stderr, flush=True)
        run = run_closed_loop(scenario, controller, solver_name=spec, steps=args.steps,
                              replan_every=args.replan_every, budget_s=budget,
                              random_motion=random_motion, progress=True)
        m = metrics(run)
        collided |= m["collision"] or bool(m["crossings"])
        crossed = [f"{c['from_k']}..{c['to_k']}" for c in m["crossings"]]
        said = " ".join((["YES at k=" + str(m["collision_steps"])] if m["collision"] else [])
                        + (["YES between samples k=" + ", ".join(crossed)] if crossed else [])) or "no"
        print(f"{spec:10s} steps {m['steps']}  collision {said}"
              f"  min gamma {_min_gamma(m['min_gamma'])}  closed-loop J {m['closed_loop_cost']:.6g}"
              f"  solve median {m['solve_time_median_s'] * 1e3:.3f} ms p95 {m['solve_time_p95_s'] * 1e3:.3f} ms"
              f" max {m['solve_time_max_s'] * 1e3:.3f} ms  budget hits {m['budget_hits']}  fallbacks {m['fallbacks']}")
        runs.append(run)
    written = write_run(runs, Path(args.out))
    print(f"wrote {len(written)} files in {args.out}/")
    return EXIT_FAILED if collided else EXIT_OK


def _print_summary(frame, seconds: float) -> None:
    from .policy import gate_failures
    failing = frame.assign(passed=~gate_failures(frame))
    checks = failing.groupby(["scenario", "solver", "check"], sort=False)["passed"].all()
    is_class = frame["check"].isin(["agreement", "closed_loop_agreement"]) & (frame["quantity"] == "class")
    classes = frame[is_class]["detail"].str.split(":").str[0].value_counts()
    print(f"{len(frame['scenario'].unique())} scenarios, {len(checks)} checks: {int(checks.sum())} passed, "
          f"{int((~checks).sum())} failed, in {seconds:.1f} s")
    print("agreement: " + ", ".join(f"{k} {v}" for k, v in classes.items()))
    for (scenario, solver, check), ok in checks.items():
        if not ok:
            print(f"  FAILED {check}[{solver}] on {scenario}")


def cmd_run(args) -> int:
    with contextlib.ExitStack() as held:
        frame, trajectories, seconds, missing, deaths = suite_frame(args, "paper", held)
        write_outputs(frame, trajectories, Path(args.out), plots=not args.no_plots, missing=missing, deaths=deaths,
                      settings=judging_settings(args))
    _print_summary(frame, seconds)
    print_missing(missing, args.out)
    print(f"reports in {args.out}/")
    return EXIT_OK


def _gate(args, audited: str) -> int:
    from .gating import gate   # verdict, expected failures, baseline mode and exit code
    return gate(args, audited)


def cmd_gate(args) -> int:
    return _gate(args, "paper")


def cmd_audit(args) -> int:
    from solvers.isolation import stop_all
    run_config(args)
    try:  # a bad name is a usage error before any work starts; its process imports it, not this one
        get_solver(args.solver)
    except SolverSpecError as exc:
        raise UsageError(str(exc)) from None
    if args.executor != "local" or args.jobs != 1:
        stop_all()  # its workers start their own plugin processes; this one would sit idle
    return _gate(args, args.solver)


def cmd_compare(args) -> int:
    """N solvers on one suite, each audited against the same reference, and a comparison report."""
    from .api import slug
    from .sweep import sweep
    from .compare import write_comparison
    from solvers.isolation import stop_all
    solvers = list(dict.fromkeys(args.solver))
    if len(solvers) < 2:
        raise UsageError(f"compare needs at least two --solver, got {solvers}")
    run_config(args)
    folders = {}
    for spec in solvers:   # each solver's run goes to OUT/<slug>: two in one folder would overwrite
        folders.setdefault(slug(spec), []).append(spec)
    shared = [specs for specs in folders.values() if len(specs) > 1]
    if shared:
        raise UsageError(f"--solver {' and '.join(shared[0])} would both write to the folder {args.out}/"
                         f"{slug(shared[0][0])}; name one of them otherwise")
    for spec in solvers:
        try:
            get_solver(spec)
        except SolverSpecError as exc:
            raise UsageError(str(exc)) from None
    stop_all()
    out = Path(args.out)
    frames, passed, not_run, errors = {}, True, {}, 0
    from .policy import evaluation_errors, gate_failures
    for spec in solvers:
        run = argparse.Namespace(**vars(args))
        run.out, run.junit = str(out / slug(spec)), None
        print(f"ocp-verify: compare: {spec}", file=sys.stderr, flush=True)
        frame, seconds, missing = sweep(run, spec)
        ok = not gate_failures(frame).any() and not missing
        errors += int(evaluation_errors(frame).sum())
        passed &= ok
        print(f"{spec:28s} {'PASS' if ok else 'INCOMPLETE' if missing else 'FAIL'}  ({seconds:.1f} s of sweep)")
        frames[spec], not_run[spec] = frame, int(missing)
    settings = judging_settings(args)
    written = write_comparison(frames, out, not_run, settings)
    print(f"comparison in {written[0]}")
    if settings:   # each PASS above is one under them (audit 13)
        print(f"compare: judged under --config {args.config}, not the defaults: {', '.join(settings)}")
    if errors:   # as the gate's: a scenario the verifier could not evaluate makes no verdict (3 wins over 1)
        print(f"ocp-verify: internal error: evaluating {errors} scenarios raised (evaluation_error rows); the "
              "comparison cannot be trusted", file=sys.stderr)
        return EXIT_INTERNAL
    return EXIT_OK if passed else EXIT_FAILED


def cmd_faults(args) -> int:
    from .catalogue import all_caught, catalogue_markdown, catalogue_scenarios, catalogue_tasks, catch_table
    from .policy import with_policy
    from .rows import to_frame
    from .executors import run_tasks
    if args.jobs < 1:
        raise UsageError(f"--jobs must be >= 1, got {args.jobs}")
    config = run_config(args)
    tasks = catalogue_tasks(config)
    print(f"ocp-verify: fault catalogue, {len(tasks)} audits, {args.jobs} jobs", file=sys.stderr, flush=True)
    rows, _ = run_tasks(tasks, jobs=args.jobs)
    frame = with_policy(to_frame(rows), config.gap_policy)
    table = catch_table(frame)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "fault_catalogue.csv", index=False)
    frame.to_csv(out / "fault_catalogue_rows.csv", index=False)   # the rows the table counts
    (out / "fault_catalogue.md").write_text(catalogue_markdown(table, [s.name for s in catalogue_scenarios()]))
    for row in table.itertuples(index=False):
        print(f"{row.solver:20s} must be caught by {row.must_catch:13s} {row.verdict}")
    print(f"catch table in {out}/fault_catalogue.md")
    return EXIT_OK if all_caught(table) else EXIT_FAILED


MAX_TRAJECTORIES_BYTES = 1 << 30   # a run's trajectories.json: 0.07 MB for suite full


def _check_expected_problems(expected, store, path) -> None:
    """`report`'s twin of the gate's check (`sweep.suite_frame`): an expected failure measured on
    another problem than the run's scenario of its name is a usage error; without the run's store
    the scenarios cannot be built again, and a warning says the fingerprints went unchecked."""
    if not any(e.fingerprint for e in expected):
        return
    from .expected import measured_elsewhere
    scenarios = store.fingerprints() if store is not None else None
    if scenarios is None:
        print(f"ocp-verify: warning: without the run's store, or with a suite this version cannot make, whether the "
              f"entries of {path} were measured on this run's problems (their fingerprints) cannot be checked",
              file=sys.stderr)
        return
    refused = measured_elsewhere(expected, scenarios, path, store.manifest.get("suite"), store.manifest.get("seed"))
    if refused:
        raise UsageError(refused)


def cmd_report(args) -> int:
    from .baseline import run_store, with_stored_policy
    from .policy import COVERAGE_CHECK
    from .report import build_reports
    from .expected import ExpectedFailuresError, load_expected
    from .rows import read_rows, rows_differing, structure_problems
    from .tolerances import non_defaults
    try:   # read first: a bad file is exit 2 before anything is written
        expected = load_expected(args.expected_failures) if args.expected_failures else ()
    except ExpectedFailuresError as exc:
        raise UsageError(str(exc)) from None
    folder = Path(args.dir)
    if (folder / "manifest.json").is_file() and not any((folder / f"results.{x}").is_file() for x in ("csv", "parquet")):
        folder = folder.parent   # a run's store (OUT/store): the run's rows and reports are in OUT
    try:
        frame = read_rows(folder)
    except (FileNotFoundError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    run = folder if folder.is_dir() else folder.parent   # DIR, or the folder of DIR/results.csv
    problems = structure_problems(frame)
    if problems:
        source = folder / "results.csv" if folder.is_dir() else folder
        raise UsageError(f"{source}: not a run's rows: {'; '.join(problems)}")
    store = run_store(run, frame)   # None when the store is another sweep's (or absent)
    if store is None and (run / "store" / "manifest.json").exists():   # audit 14: said, not silent
        print(f"ocp-verify: warning: {run / 'store'} cannot be read or is another sweep's; the reports are rebuilt "
              "from the rows file alone, which nothing vouches for", file=sys.stderr)
    elif store is None:
        print(f"ocp-verify: warning: {run} has no store: the reports are rebuilt from the rows file alone, which "
              "nothing vouches for (its values, tolerances and suite rows as written)", file=sys.stderr)
    if store is None and (frame["role"] == "audited").any() and not (frame["check"] == COVERAGE_CHECK).any():
        raise UsageError(f"{folder}: the audited solver's rows come without their {COVERAGE_CHECK} row (a results file "
                         "of an earlier version, or an edited one); without a store it cannot be made again: "
                         "rebuild the reports from the run's store, or run the gate again")
    settings = non_defaults(store.manifest.get("config")) if store is not None else []
    if store is not None:           # the run's own rows, and its policy rows made again by its policy
        stored = with_stored_policy(store.frame(), store.manifest)
        edited = rows_differing(frame, stored)
        if edited:   # audit 12, F8: an edited results.csv beside the store said PASS
            print(f"ocp-verify: warning: {run / 'results.csv'} differs from the run's store on {edited}; "
                  "the reports are rebuilt from the store", file=sys.stderr)
        frame = stored
    _check_expected_problems(expected, store, args.expected_failures)
    traj_file = run / "trajectories.json"
    try:   # bounded in size and depth (ocp.safe_read)
        trajectories = read_json(traj_file, limit=MAX_TRAJECTORIES_BYTES, what="trajectories file") \
            if traj_file.is_file() else None
    except ScenarioError as exc:
        raise UsageError(str(exc)) from None
    out = Path(args.out) if args.out else run
    missing = len(store.chunks) - len(store.finished()) if store is not None else 0
    if store is not None and set(frame["suite"].astype(str)) != {str(store.manifest.get("suite"))}:
        raise UsageError(f"{store.folder}: its manifest names suite {store.manifest.get('suite')!r}, its rows "
                         f"{', '.join(sorted(set(frame['suite'].astype(str))))}: an edited store")
    absent = store.absent_scenarios() if store is not None else []
    if absent is None:   # not checked, so not judged complete (audit 18, D3)
        print(f"ocp-verify: warning: {store.folder}: its suite {store.manifest.get('suite')!r} is not one this version "
              "makes, so whether every scenario of it was run cannot be checked: the run is judged INCOMPLETE",
              file=sys.stderr)
        missing += 1
    elif absent:   # chunks deleted from the manifest and the parts alike: not a finished run
        print(f"ocp-verify: warning: {store.folder}: {len(absent)} scenarios of suite {store.manifest.get('suite')!r} "
              f"are in no chunk of the store ({', '.join(absent[:5])}{' …' if len(absent) > 5 else ''}): the run "
              "is judged INCOMPLETE", file=sys.stderr)
        missing += len(absent)
    comparison = None
    if args.baseline:   # the gate's comparison made again, so that the word is the --baseline gate's
        from .baseline import BaselineError, compare_runs, judged_otherwise, load_baseline, other_problems, stored_policy
        try:
            if store is None:   # how this run was judged is unknown: nothing to hold the baseline to
                raise BaselineError(f"--baseline {args.baseline}: {run} has no store, so how its run was judged "
                                    "cannot be compared with the baseline's; rebuild from the run's OUT folder")
            policy, reference = stored_policy(store.manifest)   # this run's, made again on the baseline's rows
            baseline = load_baseline(args.baseline)
            theirs = run_store(Path(args.baseline), baseline)
            otherwise = judged_otherwise(theirs.manifest if theirs is not None else None,
                                         store.manifest.get("config") or {}, reference)
            if otherwise:   # as the gate refuses it (audit 17, F5)
                raise BaselineError(f"--baseline {args.baseline}: its run was judged otherwise than this one: "
                                    f"{'; '.join(otherwise)}")
            m = store.manifest   # and its scenarios of a name must be this run's problems (audit 19, D1)
            others = other_problems(theirs.manifest, m.get("suite"), m.get("seed"), m.get("families"))
            if others:
                raise BaselineError(f"--baseline {args.baseline}: {len(others)} of its scenarios have the names of "
                                    f"other problems in this run (e.g. {', '.join(others[:3])}): compare runs of the "
                                    "same seed")
            comparison = compare_runs(baseline, frame, expected=expected, policy=policy, reference=reference)
        except BaselineError as exc:
            raise UsageError(str(exc)) from None
        comparison.baseline_info["folder"] = args.baseline
    elif (run / "regressions.md").is_file():
        print(f"ocp-verify: {run / 'regressions.md'} is there: that gate was judged against a baseline; these "
              "reports judge the checks on their own (give --baseline DIR to judge them as it did)", file=sys.stderr)
    written = build_reports(frame, out, trajectories, plots=not args.no_plots, missing=missing, expected=expected, strict=args.strict_expected,
                            comparison=comparison, settings=settings)
    print(f"rebuilt {len(written)} report files in {out}/")
    return EXIT_OK


def _suite_arguments(p) -> None:
    from .families import FAMILIES, SUITES
    p.add_argument("--suite", default="default", help=f"{' | '.join(SUITES)} (default: default)")
    p.add_argument("--family", action="append", metavar="FAMILY",
                   help=f"run these families only (repeatable), at the suite's size, or at the default suite's "
                        f"(else the full's) for a family the suite does not hold: {', '.join(FAMILIES)}")
    p.add_argument("--out", default="reports", help="output folder (default reports/)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (default: all cores)")
    p.add_argument("--config", help="TOML file overriding tolerances ([tolerances]) and [timing] repeats")
    p.add_argument("--seed", type=int, default=0, help="seed of the random families (default 0)")
    p.add_argument("--no-plots", action="store_true",
                   help="write rows, summaries and JUnit but no PNGs (a faster CI step; "
                        "`ocp-verify report DIR` draws them later from the saved rows)")
    p.add_argument("--reference", default="ipopt", help="the reference solver: ipopt (default) or fatrop")
    p.add_argument("--executor", default="local", help=f"{' | '.join(EXECUTORS)}: a process pool here (default) or a Dask cluster")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="dask: the scheduler of an existing cluster, e.g. tcp://host:8786 "
                        "(default: a LocalCluster of --jobs workers on this machine)")
    p.add_argument("--connect-timeout", type=float, default=10.0, metavar="S",
                   help="dask: seconds to wait for the scheduler (default 10)")
    p.add_argument("--chunk-size", type=int, default=DEFAULT_CHUNK_SIZE,
                   help=f"scenarios per chunk, the unit of work and of the store (default {DEFAULT_CHUNK_SIZE}; "
                        "a resumed sweep keeps its own)")
    p.add_argument("--resume", action="store_true",
                   help="continue the sweep stored in OUT/store: run only its missing chunks")
    p.add_argument("--max-chunks", type=int, metavar="N",
                   help="run at most N of the missing chunks, then stop (a timing sample; --resume continues)")


def _gate_arguments(p) -> None:
    from .gating import gate_arguments
    gate_arguments(p)


def _internal_error(args, exc: BaseException) -> int:
    """A crash of the verifier itself: the traceback to OUT/ocp-verify-error.log (else the temporary
    folder), one line on stderr, exit code 3 (a CI tells it from a failed gate)."""
    import tempfile
    import traceback
    text = "".join(traceback.format_exception(exc))
    log = None
    for folder in (getattr(args, "out", None), tempfile.gettempdir()):
        if not folder:
            continue
        try:
            Path(folder).mkdir(parents=True, exist_ok=True)
            log = Path(folder) / ERROR_LOG
            log.write_text(f"{getattr(args, 'command_line', '')}\n{text}", encoding="utf-8", errors="backslashreplace")
            break
        except OSError:
            log = None
    print(f"ocp-verify: internal error: {type(exc).__name__}: {plain_text(str(exc).splitlines()[0] if str(exc) else '')} "
          f"(traceback in {log or 'no log file: none could be written'})", file=sys.stderr)
    return EXIT_INTERNAL


def build_parser() -> argparse.ArgumentParser:
    from importlib.metadata import PackageNotFoundError, version
    try:
        release = version("ocp-verify")
    except PackageNotFoundError:  # run from a source tree that is not installed
        release = "unknown"
    parser = OneLineParser(prog="ocp-verify", description=__doc__)
    parser.add_argument("--version", action="version", version=f"ocp-verify {release}")
    parser.add_argument("--plugin-path", action="append", metavar="DIR",
                        help="a folder of plugin modules (MODULE:ATTR solvers), searched in the plugin's own "
                             "process only, never by the verifier (unlike PYTHONPATH); repeatable")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("scenarios", help="list the bundled scenarios").set_defaults(func=cmd_scenarios)
    p = sub.add_parser("solve", help="solve one scenario file (or bundled scenario name)")
    p.add_argument("file")
    p.add_argument("--solver", default="paper", help=f"one of {', '.join(BUILTIN)} or MODULE:ATTR")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument("--config", help="TOML file whose [limits] apply (solve_time_s, import_time_s, memory_gib, processes)")
    p.set_defaults(func=cmd_solve)
    p = sub.add_parser("simulate", help="run the rolling horizon controller in closed loop (Sec. IV); exit 1 on a collision "
                                            "(at a sample, or between two)")
    p.add_argument("file", help="scenario file (or bundled scenario name)")
    p.add_argument("--solver", action="append", help="controller: paper (default), ipopt or MODULE:ATTR; repeat to compare")
    p.add_argument("--steps", type=int, help="sample steps to simulate (default: the file's [closed_loop] steps, else K)")
    p.add_argument("--replan-every", type=int, help="kappa: re-plan every this many steps (default: the file's, else 1)")
    p.add_argument("--budget-ms", type=float, help="wall-time budget per solve in ms (default none)")
    p.add_argument("--random-motion", type=int, metavar="SEED", help="add seeded random speed/heading changes of the obstacles")
    p.add_argument("--out", default="closed_loop_out", help="output folder (default closed_loop_out/)")
    p.add_argument("--config", help="TOML file whose [limits] solve_time_s caps every solve (default 60 s)")
    p.set_defaults(func=cmd_simulate)
    p = sub.add_parser("run", help="run a verification suite and write reports")
    _suite_arguments(p)
    p.set_defaults(func=cmd_run)
    p = sub.add_parser("gate", help="run a suite; exit 0 only when every check passes (with --baseline: nothing "
                       "regressed), 1 otherwise, 3 on an internal error")
    _suite_arguments(p)
    _gate_arguments(p)
    p.set_defaults(func=cmd_gate)
    p = sub.add_parser("audit", help="check a solver of your own (MODULE:ATTR) against the reference")
    p.add_argument("--solver", required=True, help="MODULE:ATTR: a callable (scenario) -> object with u, status")
    _suite_arguments(p)
    _gate_arguments(p)
    p.set_defaults(func=cmd_audit)
    p = sub.add_parser("compare", help="several solvers on one suite against the same reference, and a comparison report")
    p.add_argument("--solver", action="append", required=True,
                   help=f"a solver ({', '.join(BUILTIN)} or MODULE:ATTR); repeat, at least twice")
    _suite_arguments(p)
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("faults", help="audit the planted faults; exit 0 only if each is caught by its check")
    p.add_argument("--out", default="reports", help="folder for fault_catalogue.md/.csv (default reports/)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (default: all cores)")
    p.add_argument("--config", help="TOML file overriding tolerances, timing repeats and limits")
    p.set_defaults(func=cmd_faults)
    p = sub.add_parser("report", help="rebuild the reports from saved rows")
    p.add_argument("dir", help="folder holding results.csv (and trajectories.json)")
    p.add_argument("--out", help="write the reports here instead of DIR")
    p.add_argument("--expected-failures", metavar="FILE",
                   help="the gate's expected-failures file, so that the rebuilt verdict is the gate's")
    p.add_argument("--strict-expected", action="store_true", help="as the gate's: an expected failure that passes fails")
    p.add_argument("--baseline", metavar="DIR", help="the gate's baseline, so that the rebuilt verdict is its "
                                                    "(default tolerances)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots (the tables and the verdict only)")
    p.set_defaults(func=cmd_report)
    return parser


def _share_plugin_path(folders) -> None:
    """The ``--plugin-path`` folders, absolute, ahead of any already in the environment: the
    plugin processes of this command (and of the workers it starts) read them from there."""
    if folders:
        from solvers.isolation import PLUGIN_PATH_ENV
        given = [os.path.abspath(folder) for folder in folders]
        os.environ[PLUGIN_PATH_ENV] = os.pathsep.join(given + [d for d in os.environ.get(PLUGIN_PATH_ENV, "").split(
            os.pathsep) if d])


def main(argv=None) -> int:
    from solvers.isolation import protect_process, stop_all
    protect_process()   # the judge's memory: out of reach of the plugins it starts (not dumpable)
    parser = build_parser()
    args = parser.parse_args(argv)
    args.command_line = shlex.join(["ocp-verify", *(sys.argv[1:] if argv is None else argv)])
    try:
        check_arguments(args)  # numbers and --out, before any work (verification.validate)
        _share_plugin_path(args.plugin_path)
        return args.func(args)
    except (ScenarioError, UsageError, BadArgument) as exc:
        print(f"ocp-verify: error: {plain_text(exc)}", file=sys.stderr)   # one line, whatever a plugin wrote
        return EXIT_USAGE
    except KeyboardInterrupt:
        return EXIT_INTERRUPTED
    except BrokenPipeError:   # the reader of stdout left (`| head`): no verdict was lost, none was made
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())   # no second error at exit
        except OSError:
            pass
        return EXIT_BROKEN_PIPE
    except StoreTampered as exc:   # evidence altered during the run: no verdict of it may pass
        print(f"ocp-verify: FAIL: {plain_text(exc)}", file=sys.stderr)
        return EXIT_FAILED
    except Exception as exc:  # a defect of the verifier: exit 3, never 1 like a failed gate
        return _internal_error(args, exc)
    finally:
        stop_all()  # no plugin process (or process group) outlives the command


if __name__ == "__main__":   # run as the package's module, so that its exceptions are the ones caught
    from verification.cli import main as package_main
    sys.exit(package_main())
