"""Issue 15, item 3: the cold start, each figure from fresh processes.

- ``cold_solve``: ``ocp-verify solve NAME`` with an empty numba cache (a private
  ``NUMBA_CACHE_DIR``): the first solve of a fresh install, compile included (median of
  ``--cold-repeats`` runs, each with a new cache).
- ``cached_solve``: the same command again, loading that cache (median of `repeats` runs).
- ``cached_solve_numba_untouched``: the cached solve with ``PAPER_SOLVER_NUMBA_FIXES=0``, numba
  as it comes: before it loads a cached function it readies its whole CPU target for compiling
  (`paper_solver.numba_compile` fix 3 skips that). Its lever, measured in turn with the cached
  solves.
- ``numba_floor``: a process that only imports numba, timed in turn with the cached solves: the
  part of the cached solve that is numba's own, whatever the project does.
- ``compile_MODEL``: with ``--models``, ``paper_solver.compile_kernels(models=[MODEL])`` (every
  part: both line searches, gradient, objective; every space dimension) in a fresh process with
  an empty cache: what ``make install`` pays per model. ``--all`` times all models as ``make
  install`` runs it: ``compile_kernels(jobs=J)``, the specialisations compiled in J processes
  (``--jobs``, default 2); then ``installed_solve``, the first ``ocp-verify solve NAME`` on the
  cache it wrote: the first solve of a fresh ``make install``, which builds the kernels ahead.
- ``cold_gate`` / ``warm_gate``: with ``--gate``, ``ocp-verify gate --suite default --no-plots
  --jobs J`` with an empty cache, then again with the cache it wrote (issue 16, item 7).

Wall times of whole processes (``time.perf_counter`` around ``subprocess.run``), so imports and
the interpreter's start are in, and their CPU time (user + system), which the load of a shared
machine does not inflate (the 1-minute load average is in each row). Run: ``.venv/bin/python -m benchmarks.bench_cold_start
[--scenario fig1] [--repeats 5] [--models] [--all] [--out DIR]``; writes DIR/cold_start.csv
(default reports/benchmark).
"""
from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from .csvio import write_rows

_CLI = [sys.executable, "-m", "verification.cli", "solve"]
# numba's own start: its import, which any process of the project pays
_NUMBA_FLOOR = [sys.executable, "-c", "import numba"]


def _timed(cmd: list[str], cache: str, check: bool = True, **env_vars: str):
    """(wall, CPU) seconds of the command; CPU (user + system of the child) is what load on a
    shared machine does not inflate. With `check` false, (wall, CPU, the finished process)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache, **env_vars)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(cmd, env=env, check=check, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return (wall, cpu) if check else (wall, cpu, done)


def _timed_gate(out: str, jobs: int, cache: str) -> tuple[float, float, int]:
    """A gate timed: (wall, CPU, exit code). A gate that does not pass is a result, not an
    error of the benchmark: its verdict lines go to stderr and its folder is kept for a look."""
    wall, cpu, done = _timed(_gate_cmd(out, jobs), cache, check=False)
    if done.returncode != 0:
        kept = tempfile.mkdtemp(prefix="failed-gate-")
        shutil.copytree(out, kept, dirs_exist_ok=True)
        lines = [line for line in done.stdout.splitlines() if not line.startswith("[")]
        print(f"bench_cold_start: the gate exited {done.returncode} (its folder kept in {kept}):\n  "
              + "\n  ".join(lines[-12:] + done.stderr.splitlines()[-5:]), file=sys.stderr)
    return wall, cpu, done.returncode


def _compile_cmd(models, jobs: int = 1) -> list[str]:
    arg = "None" if models is None else repr(list(models))
    return [sys.executable, "-c", f"import paper_solver; paper_solver.compile_kernels(models={arg}, jobs={jobs})"]


def _gate_cmd(out: str, jobs: int) -> list[str]:
    return [sys.executable, "-m", "verification.cli", "gate", "--suite", "default", "--no-plots", "--jobs", str(jobs),
            "--out", out]


def run(out_dir: Path, scenario: str = "fig1", repeats: int = 5, per_model: bool = False,
        all_models: bool = False, gate: bool = False, jobs: int = 2, cold_repeats: int = 3) -> list[dict]:
    rows = []

    def row(measure, what, wall, cpu, exit_code=0):
        rows.append({"measure": measure, "what": what, "seconds": wall, "cpu_seconds": cpu, "exit_code": exit_code,
                     "load_1min": os.getloadavg()[0], "measured_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime())})

    cold = []
    for _ in range(cold_repeats):
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
            cold.append(_timed(_CLI + [scenario], cache))
            if len(cold) == cold_repeats:   # in turn, so that both see the machine alike
                turns = [(_timed(_CLI + [scenario], cache), _timed(_NUMBA_FLOOR, cache),
                          _timed(_CLI + [scenario], cache, PAPER_SOLVER_NUMBA_FIXES="0")) for _ in range(repeats)]
                cached, floor, untouched = (np.array([t[k] for t in turns]) for k in range(3))
    cold = np.array(cold)
    row("cold_solve", f"ocp-verify solve {scenario}, empty cache (median of {cold_repeats}; max "
        f"{cold[:, 0].max():.2f} s)", float(np.median(cold[:, 0])), float(np.median(cold[:, 1])))
    row("cached_solve", f"ocp-verify solve {scenario}, cache loaded (median of {repeats}; p95 "
        f"{np.percentile(cached[:, 0], 95):.2f} s)", float(np.median(cached[:, 0])), float(np.median(cached[:, 1])))
    row("cached_solve_numba_untouched", f"the same with PAPER_SOLVER_NUMBA_FIXES=0 (median of {repeats}, in turn "
        "with the cached solves)", float(np.median(untouched[:, 0])), float(np.median(untouched[:, 1])))
    row("numba_floor", f"import numba, nothing else (median of {repeats}, in turn with the cached solves)",
        float(np.median(floor[:, 0])), float(np.median(floor[:, 1])))
    if per_model:
        from ocp.models import MODELS
        for model in MODELS:
            with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
                row(f"compile_{model}", f"compile_kernels(models=[{model!r}]), empty cache",
                    *_timed(_compile_cmd([model]), cache))
    if all_models:
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
            row("compile_all", f"compile_kernels(jobs={jobs}) (make install), empty cache",
                *_timed(_compile_cmd(None, jobs), cache))
            row("installed_solve", f"ocp-verify solve {scenario}, the first after that compile (a fresh "
                "`make install`)", *_timed(_CLI + [scenario], cache))
    if gate:
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache, \
                tempfile.TemporaryDirectory(prefix="gate-") as out:
            for measure, state in (("cold_gate", "empty cache"), ("warm_gate", "the cache it wrote")):
                row(measure, f"ocp-verify gate --suite default --no-plots --jobs {jobs}, {state}",
                    *_timed_gate(out, jobs, cache))
    for r in rows:
        print(f"{r['measure']:28s} {r['seconds']:8.2f} s wall {r['cpu_seconds']:8.2f} s CPU "
              f"(load {r['load_1min']:.1f})  {r['what']}" + (f"  EXIT {r['exit_code']}" if r["exit_code"] else ""))
    write_rows(Path(out_dir) / "cold_start.csv", rows)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default="fig1")
    parser.add_argument("--repeats", type=int, default=5, help="cached solves (default 5)")
    parser.add_argument("--cold-repeats", type=int, default=3, help="cold solves, each with a new empty cache (default 3)")
    parser.add_argument("--models", action="store_true", help="also time compile_kernels per model")
    parser.add_argument("--all", action="store_true", help="also time compile_kernels() of every model")
    parser.add_argument("--gate", action="store_true", help="also time a cold and a warm gate on the default suite")
    parser.add_argument("--jobs", type=int, default=2, help="processes for --all and --gate (default 2)")
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    args = parser.parse_args(argv)
    run(args.out, args.scenario, args.repeats, args.models, args.all, args.gate, args.jobs, args.cold_repeats)


if __name__ == "__main__":
    main()
