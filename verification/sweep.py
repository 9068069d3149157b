"""One audited solver's run of a suite into OUT (``run``, ``gate``, ``audit``, ``compare`` and
`api.run_suite`): the run's config, the chunks into the store (resumable, one sweep per folder
at a time), the rows with their gap policy, the reports and the JUnit XML.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from .validate import UsageError

if TYPE_CHECKING:
    import pandas as pd


def loaded_config(args):
    """The run's Config (--config, else the defaults), read once per command and kept on `args`
    (`loaded_config`): what the sweep judged with is what its reports and JUnit name, even if
    the file changes during the sweep."""
    from .tolerances import Config, load_config
    config = getattr(args, "loaded_config", None)
    if config is None:
        config = load_config(args.config) if getattr(args, "config", None) else Config()
        args.loaded_config = config
    return config


def run_config(args):
    """`loaded_config`; its plugin limits apply from here on."""
    from solvers.isolation import configure
    config = loaded_config(args)
    configure(config.plugin_limits)
    return config


def suite_frame(args, audited: str, held: contextlib.ExitStack, expected=()):
    """Run the suite the arguments name, chunk by chunk into the store in OUT/store; returns
    (rows frame, trajectories, seconds, chunks still missing, worker deaths of this sweep), the
    first two read back from the store. An `expected` failure measured on another problem than
    this run's scenario of its name is a usage error, before anything runs.

    The store's lock is entered on `held`, so that the caller keeps it while it writes the
    reports: one sweep per output folder, from its first chunk to its last report file."""
    from dataclasses import asdict
    from .executors import Chunk, ExecutorError, make_executor, plan_chunks, progress_line
    from .families import suite_scenarios
    from .best_known import BestKnownCache
    from .expected import measured_elsewhere
    from .policy import with_policy
    from .runner import Task, best_known_context, provenance
    from .store import StoreError, fingerprint, locked, open_store
    config = run_config(args)
    try:
        scenarios = suite_scenarios(args.suite, seed=args.seed, families=args.family)
    except KeyError as exc:
        raise UsageError(exc.args[0]) from None
    for flag, value in (("--jobs", args.jobs), ("--chunk-size", args.chunk_size), ("--max-chunks", args.max_chunks)):
        if value is not None and value < 1:
            raise UsageError(f"{flag} must be >= 1, got {value}")
    if not args.connect_timeout > 0:
        raise UsageError(f"--connect-timeout must be > 0 seconds, got {args.connect_timeout}")
    try:
        executor = make_executor(args.executor, args.jobs, args.scheduler, args.connect_timeout)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    prov = provenance()
    reference = reference_of(args)
    cache = BestKnownCache(Path(args.out) / "store" / "best_known.json", best_known_context(config, prov[0], reference),
                           read=bool(args.resume))   # a new sweep trusts nothing the folder holds
    tasks = [Task(i, family, s, audited, config, args.suite, prov, cache.get(fingerprint(s)), reference)
             for i, (family, s) in enumerate(scenarios)]
    identity = dict(suite=args.suite, seed=args.seed, families=args.family, audited=audited, reference=reference,
                    config=asdict(config))
    ids = [(t.index, t.family, t.scenario.name, fingerprint(t.scenario)) for t in tasks]
    refused = measured_elsewhere(expected, {name: digest for _, _, name, digest in ids},
                                 getattr(args, "expected_failures", None), args.suite, args.seed)
    if refused:   # before anything runs
        raise UsageError(refused)
    with contextlib.ExitStack() as stack:
        try:
            stack.enter_context(executor)  # connect first: an unreachable cluster leaves no store behind
            held.enter_context(locked(Path(args.out) / "store", getattr(args, "command_line", None)))
            store, note = open_store(Path(args.out) / "store", identity, ids, plan_chunks([t.family for t in tasks], args.chunk_size),
                                     prov[0], args.resume, args.executor)
        except (ExecutorError, StoreError) as exc:
            raise UsageError(str(exc)) from None
        if note:
            print(f"ocp-verify: {note}", file=sys.stderr, flush=True)
        finished = store.finished()
        pending = [Chunk(k, tuple(tasks[i] for i in indices)) for k, indices in sorted(store.chunks.items())
                   if k not in finished]
        pending = pending[:args.max_chunks] if args.max_chunks else pending
        done = sum(len(store.chunks[k]) for k in finished)
        print(f"ocp-verify: {len(tasks)} scenarios of suite {args.suite!r} in {len(store.chunks)} chunks "
              f"({len(finished)} stored, {len(pending)} to run), audited solver {audited!r}, "
              f"{executor.describe()}", file=sys.stderr, flush=True)
        say_settings(args, config)   # as the sweep starts, and again in summary.md and beside the gate's word
        t0 = time.perf_counter()
        try:
            for chunk, result in executor.run(pending):
                store.write_chunk(chunk.id, result.rows, result.trajectories)
                done += len(chunk.tasks)
                print(progress_line(done, len(tasks), time.perf_counter() - t0, chunk, result),
                      file=sys.stderr, flush=True)
            seconds = time.perf_counter() - t0  # the sweep, not the cluster's shutdown
        except ExecutorError as exc:
            raise UsageError(f"{exc}; the {len(store.finished())} finished chunks are in {store.folder}, "
                             "continue with --resume") from None
        except KeyboardInterrupt:
            print(f"ocp-verify: interrupted; {len(store.finished())} of {len(store.chunks)} chunks are in "
                  f"{store.folder}, continue with --resume", file=sys.stderr, flush=True)
            raise
    missing = len(store.chunks) - len(store.finished())
    frame = store.frame()
    _remember_best_known(cache, frame, tasks)
    deaths = getattr(executor, "deaths", 0)   # Dask retries a lost task itself, unseen here
    return with_policy(frame, config.gap_policy, reference), store.trajectories(), seconds, missing, deaths


def reference_of(args) -> str:
    """The run's reference (--reference): a solver with multipliers of the multiple-shooting NLP."""
    from solvers import REFERENCES
    reference = getattr(args, "reference", None) or "ipopt"
    if reference not in REFERENCES:
        raise UsageError(f"--reference {reference!r}: expected one of {list(REFERENCES)} "
                         "(a solver that returns the NLP's multipliers)")
    return reference


def _remember_best_known(cache, frame, tasks) -> None:
    """Keep the best-known entries the sweep computed (rows of check ``best_known``) in the cache
    beside its store, so the next sweep of these scenarios does not search again."""
    from .store import fingerprint
    rows = frame[frame["check"] == "best_known"]
    added = 0
    for index, group in rows.groupby("index"):
        key = fingerprint(tasks[int(index)].scenario)
        if cache.get(key) is not None:
            continue
        values = dict(zip(group["quantity"], zip(group["value"], group["detail"])))
        if "J_reference_best" not in values:
            continue
        J, source = values["J_reference_best"]
        starts, verified = values.get("starts", (float("nan"), ""))
        cache.put(key, dict(J_best=float(J), source=source, starts=int(starts), verified=int(verified.split()[0]),
                            u_best=None, seconds=float(group["solve_time_s"].iloc[0])))
        added += 1
    if added:
        cache.save()


def say_settings(args, config) -> None:
    """One line on stderr naming the judging settings of --config that are not the defaults
    (`tolerances.non_defaults`): a verdict under them is theirs."""
    from dataclasses import asdict
    from .tolerances import non_defaults
    settings = non_defaults(asdict(config))
    if settings:
        print(f"ocp-verify: --config {args.config} judges with settings that are not the defaults: "
              f"{', '.join(settings)}", file=sys.stderr, flush=True)


def judging_settings(args) -> list[str]:
    """The settings of the run's --config (as `loaded_config` read it) that judge and are not the
    defaults (`tolerances.non_defaults`)."""
    from dataclasses import asdict
    from .tolerances import non_defaults
    return non_defaults(asdict(loaded_config(args))) if getattr(args, "config", None) else []


def write_outputs(frame, trajectories, out: Path, plots: bool = True, missing: int = 0, expected=(),
                  strict: bool = False, comparison=None, deaths: int = 0, settings=()) -> None:
    from .report import build_reports
    from .rows import write_rows
    write_rows(frame, out)
    (out / "trajectories.json").write_text(json.dumps(trajectories))
    build_reports(frame, out, trajectories, plots=plots, missing=missing, expected=expected, strict=strict,
                  comparison=comparison, deaths=deaths, settings=settings)


def print_missing(missing: int, out) -> None:
    if missing:
        print(f"partial: {missing} chunks not run yet (--max-chunks); the reports cover the stored ones; "
              f"continue with --resume --out {out}")


def sweep(args: argparse.Namespace, audited: str, expected=(), strict: bool = False, judge=None):
    """One audited solver's run into ``args.out`` (store, rows, reports, JUnit), lock held
    throughout; returns (frame, seconds, missing chunks).

    `expected` (`expected.ExpectedFailure` entries) and `strict` shape the verdict of the JUnit
    XML and of summary.md, as of the exit code; the rows keep every failure. The JUnit has one
    skipped case per scenario an incomplete run did not reach. `judge` (a ``--baseline`` gate's
    `baseline.compare_runs` of the rows) makes them the regressions' verdict."""
    from .junit import write_junit
    from .store import StoreError, read_store
    with contextlib.ExitStack() as held:
        frame, trajectories, seconds, missing, deaths = suite_frame(args, audited, held, expected)
        comparison = judge(frame) if judge is not None else None
        write_outputs(frame, trajectories, Path(args.out), plots=not args.no_plots, missing=missing,
                      expected=expected, strict=strict, comparison=comparison, deaths=deaths,
                      settings=judging_settings(args))
        try:
            not_reached = read_store(Path(args.out) / "store").not_reached() if missing else []
        except StoreError:
            not_reached = []
        write_junit(frame, Path(args.junit) if args.junit else Path(args.out) / "junit.xml",
                    properties=dict(run_properties(args, audited, frame), worker_deaths=deaths), expected=expected,
                    strict=strict, not_reached=not_reached, audited=audited, comparison=comparison)
    return frame, seconds, missing


def run_properties(args: argparse.Namespace, audited: str, frame: pd.DataFrame) -> dict:
    """The provenance of a run, for JUnit's ``<properties>``: revision, versions, machine, suite,
    seed, families, audited solver, reference and config (file and fingerprint of its values)."""
    from dataclasses import asdict
    from .store import fingerprint
    from .tolerances import non_defaults
    first = lambda column: str(frame[column].iloc[0]) if len(frame) else ""  # noqa: E731
    config_file = getattr(args, "config", None)
    config = loaded_config(args)
    return dict(revision=first("git_rev"), versions=first("versions"), machine=first("machine"),
                suite=args.suite, seed=args.seed, families=",".join(args.family or []) or "(all)",
                audited=audited, reference=getattr(args, "reference", None) or "ipopt",
                config=config_file or "(defaults)", config_fingerprint=fingerprint(asdict(config)),
                non_default_settings=", ".join(non_defaults(asdict(config))) or "(none)")
