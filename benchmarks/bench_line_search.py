"""Issue 15, item 2: the fast line search against the committed solver, lever by lever.

One process holds two solvers: the committed one (``paper_solver`` at a git revision, default
`ISSUE_15_BASELINE`, the release the issue measured, extracted by ``git archive`` into a directory of its own and imported as
``paper_solver_baseline``, with its own numba cache) and this tree's ``paper_solver`` in the
configurations of `LEVERS`, each adding one lever to the previous. Every configuration is
timed against the committed one in a pair of its own: the two alternate call by
call (`benchmarks.timing.alternate`: rotating order, the collector off), so each solver's calls
follow the other's as often as its own, alike for both. One round through all
configurations in a fixed order, as before, timed each configuration after its predecessor in
the list, which for most of them ran the same compiled code: on 2026-12-21 it timed this tree
against an identical copy of itself at 0.56 (table1-complex-1), i.e. it flattered every lever.
Times are wall times of whole ``solve`` calls (packing and result included), medians over the
repeats; new/old is the configuration's median over the committed one's in the same pair. For
the default configuration the pair is timed again in blocks (`benchmarks.timing.in_blocks`:
each solver's calls back to back, caches warm), the regime of a controller that solves sample
after sample: ``new_over_old_blocks``. The kernels are compiled in a child process first and loaded from numba's cache here
(code compiled in the timing process itself ran up to 2x slower on this machine). Machine-independent counts: nit, nfev, njev, the extra cost evaluations per iteration
(nfev - njev) / nit. Each answer is checked against the committed one (cost within 1e-6
relative) and by the verifier's AD projected gradient (||gamma||_inf <= 1e-5).

Without git or the revision, the baseline is this tree's ``line_search="faithful"`` (the
committed search on this tree's kernels), and the rows say so.

Run: ``.venv/bin/python -m benchmarks.bench_line_search [--repeats N] [--baseline REV] [--out DIR]``;
writes DIR/line_search.csv (default reports/benchmark), which `benchmarks.report` turns into the
"Line search (issue 15)" section and its targets.
"""
from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
import tarfile
import io
import time
from pathlib import Path

import numpy as np

from ocp import load_bundled

from .csvio import write_rows
from .timing import alternate, in_blocks

SCENARIOS = ["fig1"] + [f"table1-complex-{n}" for n in range(1, 6)]
ROOT = Path(__file__).resolve().parent.parent
# (name, what the lever adds, options): each adds one lever to the one before.
FR = dict(direction="fletcher_reeves")   # the paper's conjugate gradients (22)-(24)
LEVERS = [
    ("faithful", "this tree, line_search='faithful', Fletcher-Reeves: cheaper evaluations only (far obstacle "
                 "terms skipped)", dict(FR, line_search="faithful")),
    ("fused", "+ every trial one fused J-and-gradient evaluation, the first trial that decreases enough "
              "(Armijo) is the iterate; first trial the previous step; quadratic interpolation",
     dict(FR, ls_guess="previous", ls_eta=float("inf"), ls_interpolation="quadratic")),
    ("curvature", "+ first trial the quadratic estimate -phi'(0)/phi'' with the previous search's curvature",
     dict(FR, ls_guess="curvature", ls_eta=float("inf"), ls_interpolation="quadratic")),
    ("slope", "+ accepted only if also abs(phi'(t)) <= 0.1 abs(phi'(0)) (the slope the fused evaluation gives)",
     dict(FR, ls_guess="curvature", ls_eta=0.1, ls_interpolation="quadratic")),
    ("fast+FR", "+ cubic interpolation on values and slopes: the fast search with Fletcher-Reeves (the "
                "default before the variable metric)", dict(FR)),
    ("fast", "+ the variable-metric direction of Sec. III-C (limited-memory BFGS, 20 pairs), first trial "
             "the quasi-Newton step 1, |phi'(t)| <= 0.9 |phi'(0)|: the default", dict()),
    ("fast+PR", "the fast search with Polak-Ribiere directions (the paper's variant of (24)), for comparison",
     dict(direction="polak_ribiere")),
    ("fast+scaled", "the fast search with direction='scaled' (Sec. III-C's scaled version of (22)-(24): "
                    "Shanno's memoryless BFGS), first trial the quasi-Newton step 1", dict(direction="scaled")),
    ("fast+vm5", "the default with 5 pairs instead of 20, for comparison", dict(vm_memory=5)),
]


DEFAULT_CONFIG = "fast"   # the LEVERS row of the solver's defaults, also timed in blocks


def _timed(solve, scenario) -> float:
    """Wall seconds of one whole `solve` call."""
    t0 = time.perf_counter()
    solve(scenario)
    return time.perf_counter() - t0


# The release issue 15 measured ("the committed one"): the last paper_solver before the fast
# line search (7cfe11a). A baseline that moves with main would compare the solver with itself.
ISSUE_15_BASELINE = "63aee3d"


def _default_baseline() -> str:
    """`ISSUE_15_BASELINE` when this clone has it, else the commit this branch left main at."""
    if subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{ISSUE_15_BASELINE}^{{commit}}"],
                      capture_output=True).returncode == 0:
        return ISSUE_15_BASELINE
    try:
        return subprocess.run(["git", "-C", str(ROOT), "merge-base", "HEAD", "main"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except Exception:
        return "main"


def _baseline(rev: str, cache: Path):
    """The committed ``solve`` at `rev` as module ``paper_solver_baseline``, or None."""
    try:
        sha = subprocess.run(["git", "-C", str(ROOT), "rev-parse", rev], check=True, capture_output=True,
                             text=True).stdout.strip()
        target = cache / sha[:12]
        pkg = target / "paper_solver_baseline"
        if not pkg.exists():
            data = subprocess.run(["git", "-C", str(ROOT), "archive", sha, "paper_solver"], check=True,
                                  capture_output=True).stdout
            target.mkdir(parents=True, exist_ok=True)
            with tarfile.open(fileobj=io.BytesIO(data)) as tar:
                tar.extractall(target)
            (target / "paper_solver").rename(pkg)
        sys.path.insert(0, str(target))
        module = importlib.import_module("paper_solver_baseline")
        return module.solve, f"committed paper_solver at {rev} ({sha[:12]})"
    except Exception as exc:  # no git, no revision: the faithful variant stands in
        print(f"baseline {rev!r} unavailable ({exc}); using line_search='faithful' of this tree")
        return None, None


def _configs(baseline_rev: str | None):
    from paper_solver import PaperSolverOptions, solve
    old_solve, old_name = _baseline(baseline_rev or _default_baseline(), Path("/tmp/ocp-verify-baseline"))
    configs = [("committed", old_name or "this tree, line_search='faithful' (no committed baseline)",
                old_solve or (lambda s: solve(s, options=PaperSolverOptions(line_search="faithful", **FR))))]
    for name, what, options in LEVERS:
        o = PaperSolverOptions(**options)
        configs.append((name, what, lambda s, o=o: solve(s, options=o)))
    return configs


def run(out_dir: Path, repeats: int, baseline_rev: str | None = None, scenarios=SCENARIOS) -> list[dict]:
    from verification.checks import projected_gradient
    from verification.tolerances import Tolerances

    # Compile in a child process, then time the code loaded from numba's cache, as a user runs
    # it after `make install`: code compiled in the timing process ran up to 2x slower on this
    # machine, old and new alike (issue 15), which made the ratios depend on which side compiled.
    subprocess.run([sys.executable, "-m", "benchmarks.bench_line_search", "--compile-only",
                    *(["--baseline", baseline_rev] if baseline_rev else []), *scenarios], check=True)
    configs = _configs(baseline_rev)
    tol = Tolerances()
    rows = []
    committed = configs[0][2]
    for scenario_name in scenarios:
        s = load_bundled(scenario_name)
        results = {name: f(s) for name, _, f in configs}      # warm-up (cache loads) and the counts
        times, old_times, blocks = {}, {}, {}
        for name, _, f in configs[1:]:                       # each configuration against the committed one
            runners = {"committed": lambda: _timed(committed, s), name: lambda f=f: _timed(f, s)}
            pair = alternate(runners, repeats)
            times[name], old_times[name] = pair[name], pair["committed"]
            if name == DEFAULT_CONFIG:
                warm = in_blocks(runners, repeats)
                blocks[name] = float(np.median(warm[name])) / float(np.median(warm["committed"]))
        times["committed"] = old_times["committed"] = old_times[DEFAULT_CONFIG]
        old = results["committed"]
        for name, what, _ in configs:
            r = results[name]
            gamma, _g = projected_gradient(s, r.u, tol)
            t, t_old = float(np.median(times[name])), float(np.median(old_times[name]))
            rows.append({"scenario": scenario_name, "config": name, "lever": what, "status": r.status,
                         "nit": r.nit, "nfev": r.nfev, "njev": r.njev,
                         "extra_evals_per_iter": (r.nfev - r.njev) / max(r.nit, 1),
                         "evals_per_iter": r.nfev / max(r.nit, 1),
                         "median_s": t, "p95_s": float(np.percentile(times[name], 95)), "repeats": repeats,
                         "committed_median_s": t_old, "new_over_old": t / t_old,
                         "new_over_old_blocks": blocks.get(name, float("nan")), "cost": r.cost,
                         "cost_rel_diff": (r.cost - old.cost) / max(abs(old.cost), 1e-300),
                         "pg_inf_ad": float(np.max(np.abs(gamma)))})
            print(f"{scenario_name:17s} {name:10s} {r.status:10s} nit {r.nit:4d} nfev {r.nfev:4d} njev {r.njev:4d} "
                  f"extra/it {rows[-1]['extra_evals_per_iter']:.2f} {t * 1e6:8.1f} us  new/old {t / t_old:.3f} "
                  f"dJ {rows[-1]['cost_rel_diff']:+.1e} |gamma|inf {rows[-1]['pg_inf_ad']:.1e}")
    write_rows(Path(out_dir) / "line_search.csv", rows)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=1000)
    parser.add_argument("--baseline", default=None,
                        help="git revision of the committed solver (default: ISSUE_15_BASELINE, the release issue 15 measured)")
    parser.add_argument("--out", type=Path, default=Path("reports/benchmark"))
    parser.add_argument("names", nargs="*", default=SCENARIOS)
    parser.add_argument("--compile-only", action="store_true",
                        help="compile (and cache) every configuration's kernels, time nothing")
    args = parser.parse_args(argv)
    if args.compile_only:
        configs = _configs(args.baseline)
        for name in args.names:
            for _, _, f in configs:
                f(load_bundled(name))
        return
    run(args.out, args.repeats, args.baseline, args.names)


if __name__ == "__main__":
    main()
