"""Issue 15: where the time of one paper-solver `solve` goes, on the scenarios of its targets.

Per scenario (default: fig1, table1-complex-1…5, those of the new/old target):

- ``solve`` and ``entry`` take turns call by call (`benchmarks.timing.alternate`: rotating order,
  the collector off): one whole `paper_solver.solve` call with the default options, and the
  compiled entry point it calls (`algorithm.solve_fast_packed`) with the packed scenario and
  arrays made beforehand (the compiled solve and numba's dispatch of its arguments). Only these
  two alternate: every further timer in the rotation changed both (more code between two calls
  of one, colder caches: on table1-complex-1 solve 28 -> 38 us with an evaluation loop added).
- then, each in a block of its own (caches warm; estimates, as one process's code runs faster or
  slower than another's: the same evaluation took 1.09 to 2.07 us on fig1 in five processes): ``pack``
  (`problem_data.pack`, the largest part of the Python side), ``dispatch`` (a compiled function
  that does nothing, called with the entry point's arguments: numba's dispatch alone) and
  ``evaluation`` (one fused evaluation of J, costates and gradient at the solution, the median
  over a compiled loop of `EVALUATIONS_PER_CALL`). The loop inlines `kernels.fused_evaluation`
  as the fast search's trials do; a call of `kernels.evaluate` instead (the problem data's 31
  fields passed by value) cost twice as much (fig1 2.0 against 1.15 us, table1-complex-1 1.27
  against 0.52 us) and made the evaluations look like the larger part of a solve, which they
  are not.

From them: the Python side (``solve - entry + dispatch``: packing, dispatch, the arrays, the
`SolveResult`), the evaluations (``nfev x evaluation``) and the rest of the compiled iteration
(directions, projections, the search's logic), in microseconds and as shares of the solve;
`benchmarks.report` sets the shares beside the line-search benchmark's new/old of the same run.

The kernels of this module are compiled in a child process first and loaded from numba's cache
here (code compiled in the timing process ran up to 2x slower). Run:
``.venv/bin/python -m benchmarks.bench_time_split [--repeats N] [--out DIR] [names]``; writes
DIR/time_split.csv (default reports/benchmark).
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

from ocp import load_bundled
from paper_solver import algorithm as alg
from paper_solver import solve
from paper_solver.kernels import fused_evaluation
from paper_solver.problem_data import borrow, pack, tag_of, unpack
from paper_solver.solver import _DEFAULT_OPTIONS, _NO_HISTORIES

from .csvio import write_rows
from .timing import alternate, in_blocks

SCENARIOS = ["fig1"] + [f"table1-complex-{n}" for n in range(1, 6)]
EVALUATIONS_PER_CALL = 100


@njit(cache=True, nogil=True)
def _nothing(tag, packed, u, x, work, cold_start, method, eps, max_iter, restart_b, restart_every, memory_pairs,
             ls_max_evals, ls_c1, ls_eta, ls_guess, ls_cubic, initial_step, deadline, history_J, history_pg,
             history_u):
    """The fast entry point's arguments, taken and dropped: numba's dispatch of them alone."""
    return 0


@njit(cache=True, nogil=True)
def _evaluations(tag, packed, u, x, g, lam, count):
    """`count` fused evaluations (J, costates, gradient) at u; their sum."""
    d = unpack(tag, packed)
    # borrowed, as the iteration's own arrays are: no reference counts in the loop
    u, x = borrow(u, 0, u.shape), borrow(x, 0, x.shape)
    g, lam = borrow(g, 0, g.shape), borrow(lam, 0, lam.shape)
    total = 0.0
    for _ in range(count):
        total += fused_evaluation(d, u, x, g, lam, True)   # inlined, as in the fast search's trials
    return total


def split(solve_s: float, pack_s: float, entry_s: float, dispatch_s: float, evaluation_s: float, nfev: int) -> dict:
    """The parts of one solve from the timers' medians (seconds): Python side, evaluations, rest
    of the compiled iteration, in microseconds and as shares of the solve."""
    python = solve_s - entry_s + dispatch_s
    evaluations = nfev * evaluation_s
    rest = entry_s - dispatch_s - evaluations
    parts = {"python": python, "pack": pack_s, "dispatch": dispatch_s, "evaluations": evaluations,
             "rest_compiled": rest}
    row = {f"{k}_us": v * 1e6 for k, v in parts.items()}
    row.update({f"{k}_share": v / solve_s for k, v in parts.items()})
    return row


def measure(name: str, repeats: int) -> dict:
    scenario = load_bundled(name)
    result = solve(scenario)
    options = _DEFAULT_OPTIONS
    packed, tag = pack(scenario), tag_of(scenario)
    K, m, n = scenario.horizon, len(packed[4]), len(packed[3])
    head, tail = options._kernel_options
    u, x = np.empty((K, m)), np.empty((K + 1, n))
    work = np.empty(alg.workspace_size(K, m, n, options._pairs))
    args = (tag, packed, u, x, work, True, *head, options.restart_period(m * K), *tail, np.inf, *_NO_HISTORIES)
    at = np.ascontiguousarray(result.u)
    g, lam, x_eval = np.empty((K, m)), np.empty((K + 1, n)), np.empty((K + 1, n))

    def timed(f):
        def run():
            t0 = time.perf_counter()
            f()
            return time.perf_counter() - t0
        return run

    times = alternate({"solve": timed(lambda: solve(scenario)), "entry": timed(lambda: alg.solve_fast_packed(*args))},
                      repeats)
    times.update(in_blocks({"pack": timed(lambda: pack(scenario)), "dispatch": timed(lambda: _nothing(*args)),
                            "evaluation": timed(lambda: _evaluations(tag, packed, at, x_eval, g, lam,
                                                                    EVALUATIONS_PER_CALL))}, repeats))
    med = {k: float(np.median(v)) for k, v in times.items()}
    med["evaluation"] /= EVALUATIONS_PER_CALL
    nit, nfev = alg.solve_fast_packed(*args)[1:3]   # the entry point timed runs solve()'s iteration
    if (nit, nfev) != (result.nit, result.nfev):
        raise RuntimeError(f"{name}: the entry point took {nit} iterations and {nfev} evaluations, "
                           f"solve() {result.nit} and {result.nfev}")
    row = {"scenario": name, "status": result.status, "nit": result.nit, "nfev": result.nfev, "repeats": repeats,
           "solve_us": med["solve"] * 1e6, "entry_us": med["entry"] * 1e6,
           "evaluation_us": med["evaluation"] * 1e6, "solve_p95_us": float(np.percentile(times["solve"], 95)) * 1e6}
    row.update(split(med["solve"], med["pack"], med["entry"], med["dispatch"], med["evaluation"], result.nfev))
    return row


def run(out_dir: Path, repeats: int, names=SCENARIOS) -> list[dict]:
    subprocess.run([sys.executable, "-m", "benchmarks.bench_time_split", "--compile-only", *names], check=True)
    rows = []
    for name in names:
        row = measure(name, repeats)
        rows.append(row)
        print(f"{name:17s} solve {row['solve_us']:7.1f} us: Python {row['python_us']:5.1f} (pack "
              f"{row['pack_us']:4.1f}, dispatch {row['dispatch_us']:4.1f}), evaluations {row['evaluations_us']:6.1f} "
              f"({row['nfev']} x {row['evaluation_us']:.2f}), rest {row['rest_compiled_us']:6.1f}", flush=True)
    write_rows(Path(out_dir) / "time_split.csv", rows)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=1000)
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("names", nargs="*", default=SCENARIOS)
    parser.add_argument("--compile-only", action="store_true", help="compile (and cache) the kernels, time nothing")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error(f"--repeats must be >= 1, got {args.repeats}")
    if args.compile_only:
        for name in args.names:
            measure(name, 1)
        return
    run(args.out, args.repeats, args.names)


if __name__ == "__main__":
    main()
