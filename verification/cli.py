"""`ocp-verify`: the command line. Exit codes: 0 success, 1 a solve or check failed, 2 bad usage
or bad input (a one-line message naming the file and the key, never a traceback)."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ocp import ScenarioError, bundled_path, bundled_scenarios, load_scenario

from .solvers import BUILTIN, SolverSpecError, get_solver

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


class UsageError(Exception):
    """Bad command-line input; printed as one line, exit code 2."""


def resolve_scenario(arg: str):
    """A scenario file path, or the name of a bundled scenario."""
    path = Path(arg)
    if not path.exists() and arg in bundled_scenarios():
        path = bundled_path(arg)
    return load_scenario(path)


def cmd_scenarios(args) -> int:
    for name in bundled_scenarios():
        s = load_scenario(bundled_path(name))
        print(f"{name:18s} {s.vehicle.model:18s} {s.mission.type:18s} K={s.horizon:<4d} N={len(s.obstacles)}")
    return EXIT_OK


def cmd_solve(args) -> int:
    scenario = resolve_scenario(args.file)
    try:
        solver = get_solver(args.solver)
    except SolverSpecError as exc:
        raise UsageError(str(exc)) from None
    result = solver(scenario)
    if args.json:
        print(json.dumps(result.to_json_dict()))
    else:
        print(f"scenario   {scenario.name}\nsolver     {result.solver}\nstatus     {result.status}\n"
              f"cost       {result.cost:.12g}\niterations {result.nit}\n"
              f"||gamma||  {result.projected_gradient_inf:.3e}\nsolve time {result.solve_time_s * 1e3:.3f} ms")
    return EXIT_OK if result.success else EXIT_FAILED


def cmd_run(args) -> int:
    """Solve the bundled paper scenarios and write a table (the verification suite replaces this)."""
    import csv
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    solver = get_solver("paper")
    rows = []
    for name in bundled_scenarios():
        r = solver(load_scenario(bundled_path(name)))
        rows.append({"scenario": name, "solver": r.solver, "status": r.status, "cost": r.cost,
                     "iterations": r.nit, "projected_gradient_inf": r.projected_gradient_inf,
                     "solve_time_s": r.solve_time_s})
        print(f"{name:18s} {r.status:10s} J={r.cost:<14.8g} nit={r.nit:<4d} "
              f"|gamma|={r.projected_gradient_inf:.1e} {r.solve_time_s * 1e3:7.2f} ms", flush=True)
    with open(out / "paper_scenarios.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {out / 'paper_scenarios.csv'}")
    return EXIT_OK if all(r["status"] == "converged" for r in rows) else EXIT_FAILED


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ocp-verify", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("scenarios", help="list the bundled scenarios").set_defaults(func=cmd_scenarios)
    p = sub.add_parser("solve", help="solve one scenario file (or bundled scenario name)")
    p.add_argument("file")
    p.add_argument("--solver", default="paper", help=f"one of {', '.join(BUILTIN)} or MODULE:ATTR")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.set_defaults(func=cmd_solve)
    p = sub.add_parser("run", help="solve the bundled scenarios and write reports")
    p.add_argument("--out", default="reports")
    p.set_defaults(func=cmd_run)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ScenarioError, UsageError) as exc:
        print(f"ocp-verify: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
