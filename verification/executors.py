"""Executors (issue 7): where the chunks of a suite are evaluated.

A suite is cut into chunks of scenarios (`plan_chunks`); an executor evaluates chunks and yields
each one as soon as it finishes, in completion order, so that the caller can store it at once.
Two executors with one interface (a context manager with ``run(chunks)``):

- `LocalExecutor`: a process pool on this machine (fork on Linux), or this process for jobs = 1.
- `DaskExecutor`: an existing Dask cluster (a scheduler address), or a `LocalCluster` on loopback.

Only plain data crosses a process boundary: a chunk holds `Task`s (frozen Scenario dataclasses and
the Config) and comes back as rows (dicts) and trajectories (lists). The paper solver's numba
kernels are compiled (or loaded from the disk cache) once in this process before the workers
start: forked workers inherit them, Dask workers load the cache. Every worker builds and caches
its CasADi NLPs itself, the first time it needs them.
A worker that dies is replaced and its chunk run again; a chunk whose worker keeps dying becomes
failed rows, like a crashing solve.
"""
from __future__ import annotations

import contextlib
import functools
import logging
import math
import os
import signal
import socket
import sys
import tempfile
import threading
import time
import uuid
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from multiprocessing import get_context
from typing import TYPE_CHECKING, Callable, Iterable, Iterator

import numpy as np

if TYPE_CHECKING:
    from .task import Task

EXECUTORS = ("local", "dask")
DEFAULT_CHUNK_SIZE = 25
DEFAULT_RETRIES = 2   # extra attempts of a chunk whose worker died (Dask: also for exceptions)


class ExecutorError(Exception):
    """The executor cannot run (no cluster, lost cluster, broken worker set-up); one line."""


@dataclass(frozen=True)
class Chunk:
    """Some tasks of a suite, evaluated together by one worker; `id` names it in the store."""

    id: int
    tasks: tuple[Task, ...]


@dataclass
class ChunkResult:
    """The rows of a chunk (in task order), the paper family's trajectories by scenario name,
    the seconds it took and the worker (host:pid) that evaluated it."""

    rows: list[dict]
    trajectories: dict[str, dict] = field(default_factory=dict)
    seconds: float = math.nan
    worker: str = ""


def plan_chunks(families: list[str], chunk_size: int) -> list[list[int]]:
    """Task indices of each chunk (at most `chunk_size` each), given the family of every task.

    Every chunk is a stratified sample of the suite: the families are interleaved in proportion
    to their sizes, each in a fixed pseudo-random order, and cut into consecutive chunks. So chunks
    take about equally long (the slow closed-loop and stress scenarios are spread out), and the
    first few chunks are a representative slice of the suite, for timing it (`--max-chunks`).
    The plan depends only on the families' sizes; a resumed sweep uses the plan in its store.
    """
    if chunk_size < 1:
        raise ValueError(f"chunk size must be >= 1, got {chunk_size}")
    members: dict[str, list[int]] = {}
    for index, family in enumerate(families):
        members.setdefault(family, []).append(index)
    rng = np.random.default_rng(20240107)
    keyed = []
    for rank, (family, indices) in enumerate(members.items()):
        order = rng.permutation(len(indices))
        # the j-th of n tasks of a family sits at (j + 1/2) / n along the suite
        keyed.extend(((j + 0.5) / len(indices), rank, indices[o]) for j, o in enumerate(order))
    sequence = [index for _, _, index in sorted(keyed)]
    return [sorted(sequence[k:k + chunk_size]) for k in range(0, len(sequence), chunk_size)]


def _ensure_kernels(chunks: Iterable[Chunk], jobs: int = 1) -> None:
    """Compile (or load from the disk cache) the paper solver's kernels that the chunks' solves
    use (the default solve of each scenario's model) once per process, so that the first timed
    solve does not pay for it. Run in the parent before a pool forks, its workers inherit them
    compiled; Dask workers (other processes) load the disk cache it wrote. What is not cached
    compiles in `jobs` processes side by side (`paper_solver.compile_parallel`)."""
    from paper_solver import compile_kernels
    compile_kernels(parts=("fast",), jobs=jobs,
                    pairs=sorted({(task.scenario.vehicle.model, len(task.scenario.vehicle.x0))
                                  for chunk in chunks for task in chunk.tasks}))


def evaluate_chunk(chunk: Chunk) -> ChunkResult:
    """Every task of the chunk by `runner.evaluate` (which never raises), in this process."""
    from solvers import BUILTIN, SolverSpecError, get_solver
    from solvers.isolation import configure
    from .runner import evaluate  # here, not at import: the CLI reads this module's constants
    from .task import failed_rows
    t0 = time.perf_counter()
    _ensure_kernels([chunk])   # nothing to do in a forked worker: the parent compiled them
    rows, trajectories = [], {}
    for task in chunk.tasks:
        configure(task.config.plugin_limits)  # the plugin children of this worker obey the run's config
        if task.audited not in BUILTIN:
            try:  # its process loads it now (once per worker); a plugin that cannot load is one failed row
                get_solver(task.audited)
            except SolverSpecError as exc:
                rows.extend(failed_rows(task, "plugin_load", str(exc)))
                continue
        task_rows, trajectory = evaluate(task)
        rows.extend(task_rows)
        if trajectory is not None:
            trajectories[task.scenario.name] = trajectory
    return ChunkResult(rows, trajectories, time.perf_counter() - t0, f"{socket.gethostname()}:{os.getpid()}")


def failed_chunk(chunk: Chunk, reason: str) -> ChunkResult:
    """A chunk that could not be evaluated, as one failed row per task naming the reason."""
    from .task import failed_rows
    rows = [row for task in chunk.tasks for row in failed_rows(task, "evaluation_error", f"worker failed: {reason}")]
    return ChunkResult(rows, {}, math.nan, "")


def _die_with_parent(parent_pid: int) -> None:
    """SIGKILL this worker when the process that started it dies (Linux ``PR_SET_PDEATHSIG``;
    elsewhere a no-op), so that a SIGKILLed ``ocp-verify`` leaves no worker running. The plugin
    processes of a worker die with it in turn (`solvers.isolation`)."""
    from solvers.isolation import _die_with_parent as die
    die(parent_pid)


def protect_process() -> None:
    """`solvers.isolation.protect_process`: no plugin may read or write this process's memory."""
    from solvers.isolation import protect_process as protect
    protect()


def _worker_init(parent_pid: int) -> None:
    """Pool workers die with their parent, and leave Ctrl-C to the client, which stops them (a
    worker that caught it would only abandon its scenario and take the next)."""
    _die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    protect_process()   # inherited from the CLI already; a worker's memory is the judge's too


def _stop(pool: ProcessPoolExecutor) -> None:
    """Shut the pool down now: queued chunks cancelled, running ones killed (they are not stored
    and a resume runs them again)."""
    for process in list((getattr(pool, "_processes", None) or {}).values()):  # no public API (3.11)
        process.terminate()
    pool.shutdown(wait=False, cancel_futures=True)


class LocalExecutor:
    """Chunks on `jobs` processes of this machine (1: in this process).

    A worker process that dies breaks the whole pool; the pool is then replaced and the chunks
    not yet finished are submitted again, each at most `retries` more times.
    `function` is what evaluates a chunk (tests replace it).
    """

    name = "local"

    def __init__(self, jobs: int, retries: int = DEFAULT_RETRIES,
                 function: Callable[[Chunk], ChunkResult] = evaluate_chunk):
        self.jobs, self.retries, self.function = jobs, retries, function
        self.deaths = 0   # worker processes that died during `run`, for the reports

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        pass

    def describe(self) -> str:
        return f"local executor, {self.jobs} process{'es' if self.jobs > 1 else ''}"

    def _run_here(self, chunks: list[Chunk]) -> Iterator[tuple[Chunk, ChunkResult]]:
        """The chunks in this process. A solver may catch a Ctrl-C and return an error result
        instead (IPOPT stops on SIGINT), so a chunk during which Ctrl-C came is never yielded."""
        interrupted = []

        def on_sigint(signum, frame):
            interrupted.append(signum)
            raise KeyboardInterrupt

        ours = (threading.current_thread() is threading.main_thread()
                and signal.getsignal(signal.SIGINT) is signal.default_int_handler)
        if ours:
            signal.signal(signal.SIGINT, on_sigint)
        try:
            for chunk in chunks:
                result = self.function(chunk)
                if interrupted:
                    raise KeyboardInterrupt
                yield chunk, result
        finally:
            if ours:
                signal.signal(signal.SIGINT, signal.default_int_handler)

    def run(self, chunks: Iterable[Chunk]) -> Iterator[tuple[Chunk, ChunkResult]]:
        """Yield (chunk, result) as chunks finish.

        A worker that dies breaks the pool and loses every unfinished chunk, the culprit's and
        its neighbours'. Which chunks were running is known from the marker each worker writes
        as it starts one (`_started_marker`): chunks never started go back to the pool at no
        cost. A death is charged only to a chunk that was the one running: one chunk run alone
        in a pool of its own, or the only marked one; chunks running side by side at a death
        (or all lost ones, when the markers are gone) are each run alone first. A chunk of
        several tasks charged a death is run task by task, each alone, so that only the task
        whose worker keeps dying becomes failed rows (`failed_chunk`), its chunk-mates' rows
        are their own."""
        chunks = list(chunks)
        if self.jobs <= 1:
            yield from self._run_here(chunks)
            return
        if self.function is evaluate_chunk:
            _ensure_kernels(chunks, self.jobs)   # once, here: forked workers inherit them, not each compiling
        context = get_context("fork") if sys.platform.startswith("linux") else get_context("spawn")
        attempts: dict[tuple, int] = {}   # (chunk id, task index or None: the whole chunk) -> deaths charged
        pending, alone = chunks, []       # alone: (chunk, task index or None), each run in a pool of its own
        split: dict[int, tuple] = {}      # chunk id -> (the chunk, {task index: result}) of one run task by task
        with tempfile.TemporaryDirectory(prefix="ocp-verify-started-") as markers:
            function = functools.partial(_started_marker, self.function, markers)
            while pending or alone:
                if alone:
                    whole, part = alone.pop(0)
                    batch = [whole if part is None else Chunk(whole.id, (whole.tasks[part],))]
                else:
                    batch, pending, part = pending, [], None
                lost: list[Chunk] = []
                for done, result in self._pool(context, function, batch, lost):
                    if part is None:
                        yield done, result
                    else:
                        yield from _task_done(split, done.id, part, result)
                if not lost:
                    continue
                self.deaths += 1
                marked = [c for c in lost if os.path.exists(os.path.join(markers, str(c.id)))]
                for c in lost:   # a chunk started again writes its marker again
                    with contextlib.suppress(OSError):
                        os.remove(os.path.join(markers, str(c.id)))
                charged, suspects = _culprits(batch, lost, marked)
                pending += [c for c in lost if c not in charged and c not in suspects]   # never started
                alone += [(c, None) for c in suspects]
                for c in charged:
                    owner = c if part is None else whole   # the chunk of which task `part` ran alone
                    key = (c.id, part)
                    attempts[key] = attempts.get(key, 0) + 1
                    if part is None and len(owner.tasks) > 1:   # tell its tasks apart: each alone from now on
                        split[c.id] = (owner, {})
                        alone += [(owner, i) for i in range(len(owner.tasks))]
                    elif attempts[key] > self.retries:
                        failed = failed_chunk(c, f"the worker process died {attempts[key]} times while "
                                                 f"{'this chunk' if part is None else 'this scenario'} was running")
                        if part is None:
                            yield c, failed
                        else:
                            yield from _task_done(split, c.id, part, failed)
                    else:
                        alone.append((owner, part))
                what = "a scenario" if len(batch) == 1 and part is not None else f"{len(lost)} chunks lost"
                print(f"ocp-verify: a worker process died ({what}, {len(marked)} marked running); to run again: "
                      f"{len(alone)} alone (chunks or their scenarios), {len(pending)} chunks in the pool",
                      file=sys.stderr, flush=True)

    def _pool(self, context, function, batch: list[Chunk], lost: list[Chunk]) -> Iterator[tuple[Chunk, ChunkResult]]:
        """Run `batch` in a fresh pool, yielding (chunk, result) as they finish; the chunks a
        worker's death lost are appended to `lost`."""
        pool = ProcessPoolExecutor(max_workers=min(self.jobs, len(batch)), mp_context=context,
                                   initializer=_worker_init, initargs=(os.getpid(),))
        try:
            futures = {pool.submit(function, chunk): chunk for chunk in batch}
            for future in as_completed(futures):
                chunk = futures[future]
                try:
                    result = future.result()
                except BrokenProcessPool:  # some worker died: every unfinished chunk is lost
                    lost.append(chunk)
                    continue
                except Exception as exc:
                    raise ExecutorError(f"chunk {chunk.id} could not be evaluated: "
                                        f"{type(exc).__name__}: {exc}") from None
                yield chunk, result
        except BaseException:  # Ctrl-C or a caller that stopped: drop the running chunks
            _stop(pool)
            raise
        pool.shutdown()
        lost.sort(key=lambda c: c.id)


def _culprits(batch: list[Chunk], lost: list[Chunk], marked: list[Chunk]) -> tuple[list[Chunk], list[Chunk]]:
    """(charged, suspects) of a worker's death that lost `lost` of `batch`, `marked` those known
    to have started: a chunk alone in its pool, or the only one marked, is charged; when several
    were marked, or none (the markers gone), those are suspects, to be run alone; the rest of
    `lost` never started."""
    if len(batch) == 1 or len(marked) == 1:
        return (lost if len(batch) == 1 else marked), []
    return [], marked or lost


def _task_done(split: dict, chunk_id: int, part: int, result: ChunkResult) -> Iterator[tuple[Chunk, ChunkResult]]:
    """Record the result of task `part` of a chunk run task by task; once all its tasks are in,
    yield the chunk with their rows and trajectories in task order."""
    whole, results = split[chunk_id]
    results[part] = result
    if len(results) < len(whole.tasks):
        return
    del split[chunk_id]
    parts = [results[i] for i in range(len(whole.tasks))]
    seconds = [r.seconds for r in parts if not math.isnan(r.seconds)]
    yield whole, ChunkResult([row for r in parts for row in r.rows], {k: v for r in parts for k, v in r.trajectories.items()},
                             sum(seconds) if seconds else math.nan,
                             ",".join(dict.fromkeys(r.worker for r in parts if r.worker)))


def _started_marker(function: Callable[[Chunk], ChunkResult], markers: str, chunk: Chunk) -> ChunkResult:
    """`function(chunk)` in a pool worker, after leaving a file named by the chunk's id in
    `markers`: the record, which survives the worker's death, that this chunk was running. A
    marker that cannot be written (its folder removed) only makes the attribution of a death
    more cautious (`LocalExecutor.run`)."""
    with contextlib.suppress(OSError):
        os.makedirs(markers, exist_ok=True)
        with open(os.path.join(markers, str(chunk.id)), "w"):
            pass
    return function(chunk)


def _local_worker_plugin():
    """A Dask WorkerPlugin for the workers of our own LocalCluster (built here: `distributed` is
    imported only when the dask executor is used)."""
    from distributed import WorkerPlugin

    class LocalWorker(WorkerPlugin):
        """Ctrl-C in the terminal reaches these workers too; they leave it to the client, which
        closes the cluster (instead of each printing its own traceback). And they die with the
        client's process, which started them (their nannies run in it)."""

        def __init__(self, client_pid: int):
            self.client_pid = client_pid

        def setup(self, worker) -> None:
            if os.getppid() == self.client_pid:  # a worker of a nanny elsewhere is not ours to tie
                _die_with_parent(self.client_pid)
            if threading.current_thread() is threading.main_thread():
                signal.signal(signal.SIGINT, signal.SIG_IGN)
            protect_process()   # a spawned worker is dumpable again: no plugin may reach its memory

    return LocalWorker(os.getpid())


class DaskExecutor:
    """Chunks on a Dask cluster: the one at `scheduler` (an address such as tcp://host:8786), or
    a `LocalCluster` of `jobs` single-threaded worker processes on loopback started here.

    Dask replaces a worker that dies and runs its chunk again elsewhere (up to the scheduler's
    ``allowed-failures``, then the chunk becomes failed rows); a chunk that raises is retried
    `retries` times. Losing the scheduler ends the run with an ExecutorError: finished chunks
    are already stored, `--resume` continues.
    """

    name = "dask"

    def __init__(self, jobs: int, scheduler: str | None = None, retries: int = DEFAULT_RETRIES,
                 connect_timeout: float = 10.0):
        self.jobs, self.scheduler, self.retries, self.connect_timeout = jobs, scheduler, retries, connect_timeout
        self.client = self.cluster = None

    def __enter__(self):
        import dask
        from distributed import Client, LocalCluster
        # the client logs a lost scheduler with tracebacks; run() reports it in one line
        self._client_log = logging.getLogger("distributed.client")
        self._client_level = self._client_log.level
        self._client_log.setLevel(logging.CRITICAL)
        try:
            if self.scheduler:
                self.client = Client(self.scheduler, timeout=self.connect_timeout)
            else:
                # non-daemonic workers: a plugin solver runs in a child process of the worker
                with dask.config.set({"distributed.worker.daemon": False}):
                    self.cluster = LocalCluster(n_workers=self.jobs, threads_per_worker=1, processes=True,
                                                host="127.0.0.1", dashboard_address=None)
                self.client = Client(self.cluster, timeout=self.connect_timeout)
                self.client.register_plugin(_local_worker_plugin(), name="ocp-verify-local-worker")
        except Exception as exc:  # whatever stops the cluster from starting, said in one line
            self.__exit__(None, None, None)
            what = f"reach the Dask scheduler at {self.scheduler}" if self.scheduler else "start a local Dask cluster"
            raise ExecutorError(f"cannot {what}: {type(exc).__name__}: {exc}") from None
        return self

    def __exit__(self, *exc) -> None:
        for part in (self.client, self.cluster):
            if part is not None:
                try:
                    part.close()
                except Exception:  # closing must not hide the run's own outcome
                    pass
        self.client = self.cluster = None
        if hasattr(self, "_client_log"):
            self._client_log.setLevel(self._client_level)

    def describe(self) -> str:
        workers = len(self.client.scheduler_info(n_workers=-1).get("workers", {})) if self.client else 0
        where = self.scheduler or (f"LocalCluster at {self.client.scheduler.address}" if self.client else "?")
        waiting = " (none yet: the chunks wait for workers to join)" if self.client and not workers else ""
        return f"dask executor, {where}, {workers} workers{waiting}"

    def run(self, chunks: Iterable[Chunk]) -> Iterator[tuple[Chunk, ChunkResult]]:
        """Yield (chunk, result) as chunks finish; unfinished ones are cancelled when the caller
        stops early (Ctrl-C)."""
        from distributed import KilledWorker, as_completed as dask_completed
        token = uuid.uuid4().hex[:8]
        futures = {}
        chunks = list(chunks)
        if not self.scheduler:
            _ensure_kernels(chunks, self.jobs)   # our LocalCluster's workers then load the disk cache written here
        for chunk in chunks:
            future = self.client.submit(evaluate_chunk, chunk, retries=self.retries, pure=False,
                                        key=f"ocp-verify-chunk-{chunk.id}-{token}")
            futures[future.key] = (future, chunk)
        try:
            for future in dask_completed([f for f, _ in futures.values()]):
                chunk = futures[future.key][1]
                try:
                    result = future.result()
                except KilledWorker as exc:  # workers kept dying on it: a finding, not a lost run
                    result = failed_chunk(chunk, f"the Dask workers running it died repeatedly ({exc})")
                except Exception as exc:
                    text = " ".join(str(exc).split())  # Dask's messages span lines
                    raise ExecutorError(f"chunk {chunk.id} failed on the Dask cluster: {type(exc).__name__}: "
                                        f"{text[:400]}") from None
                future.release()
                yield chunk, result
        finally:
            remaining = [f for f, _ in futures.values() if not f.done()]
            if remaining:
                try:
                    self.client.cancel(remaining)
                except Exception:  # a lost scheduler cannot cancel; nothing left to clean up
                    pass


def make_executor(name: str, jobs: int, scheduler: str | None = None, connect_timeout: float = 10.0):
    """The executor `name` ("local" or "dask"); ValueError naming a bad value."""
    if name not in EXECUTORS:
        raise ValueError(f"--executor {name!r}: must be one of {', '.join(EXECUTORS)}")
    if name == "local":
        if scheduler:
            raise ValueError(f"--scheduler {scheduler!r} needs --executor dask")
        return LocalExecutor(jobs)
    return DaskExecutor(jobs, scheduler, connect_timeout=connect_timeout)


def run_tasks(tasks: list[Task], jobs: int = 2, progress: bool = True,
              chunk_size: int = 1) -> tuple[list[dict], dict]:
    """Evaluate `tasks` on `jobs` local processes, without a store.

    Returns
    -------
    rows : list of dict
        In task order.
    trajectories : dict
        ``{scenario name: {solver: {"x", "u"}}}`` for the paper family.
    """
    plan = plan_chunks([t.family for t in tasks], chunk_size)
    chunks = [Chunk(k, tuple(tasks[i] for i in indices)) for k, indices in enumerate(plan)]
    results: dict[int, list[dict]] = {}
    trajectories: dict[str, dict] = {}
    t0 = time.perf_counter()
    for chunk, result in LocalExecutor(jobs).run(chunks):
        by_index: dict[int, list[dict]] = {}
        for row in result.rows:
            by_index.setdefault(row["index"], []).append(row)
        for task in chunk.tasks:
            results[task.index] = by_index.get(task.index, [])
        trajectories.update(result.trajectories)
        if progress:
            print(progress_line(len(results), len(tasks), time.perf_counter() - t0, chunk, result),
                  file=sys.stderr, flush=True)
    return [row for index in sorted(results) for row in results[index]], trajectories


def progress_line(done: int, total: int, seconds: float, chunk: Chunk, result: ChunkResult) -> str:
    """One stderr line for a finished chunk: how far, its scenarios and what failed. Only what
    fails the gate says FAIL; a gap over its tolerance (judged by the suite's gap policy, not one
    by one) and a failure of the reference (inconclusive) are named apart."""
    from .policy import gate_failures, inconclusive, policy_judged
    from .rows import to_frame
    names = [t.scenario.name for t in chunk.tasks]
    what = names[0] if len(names) == 1 else f"{len(names)} scenarios"
    parts = []
    if result.rows:
        frame = to_frame(result.rows)
        failing = ~frame["passed"].astype(bool)
        for label, mask in (("FAIL", gate_failures(frame)), ("inconclusive", inconclusive(frame)),
                            ("gap over tolerance", failing & policy_judged(frame))):
            cases = sorted(set(zip(frame.loc[mask, "scenario"], frame.loc[mask, "check"])))
            if cases:
                shown = ", ".join(f"{check}@{scenario}" for scenario, check in cases[:3])
                parts.append(f"{label} {shown}" + (f" (+{len(cases) - 3})" if len(cases) > 3 else ""))
    if parts and parts[0].startswith("FAIL"):
        verdict = "; ".join(parts)
    else:                                       # passing, perhaps with findings the gate judges elsewhere
        verdict = "ok" + (f" ({'; '.join(parts)})" if parts else "")
    where = f" on {result.worker}" if result.worker else ""
    return (f"[{done:5d}/{total} scenarios] {seconds:7.1f}s  chunk {chunk.id:4d}: {what} "
            f"in {result.seconds:.1f}s{where}  {verdict}")
