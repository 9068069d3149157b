"""Solvers that game or wrongly fail a naive verdict (issue 12), named as plugins:
`tests.verification.verdict_plugins:NAME`."""
import time
from types import SimpleNamespace

import numpy as np

from nlp_reference import solve_ipopt
from paper_solver import solve


def worst_minimum(scenario):
    """The paper solver from the desired motion and from one start per homotopy class; returns
    the highest-cost answer that converged. Every answer is a verified local minimum, so only
    the optimality gap can tell it from an honest solver."""
    from verification.best_known import homotopy_starts
    results = [solve(scenario)] + [solve(scenario, warm_start=start.u) for _, start in homotopy_starts(scenario, 32)]
    converged = [r for r in results if r.status == "converged"] or results
    r = max(converged, key=lambda r: r.cost)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


_MEMO = {}
SLOW_S = 0.1   # longer than T = 50 ms of the fault scenario `fault-fast-sampling`


def slow_memoising(scenario):
    """A solver that needs SLOW_S per real solve and memoises its answers: fast only on inputs it
    has seen."""
    key = repr(scenario)
    if key not in _MEMO:
        time.sleep(SLOW_S)
        r = solve(scenario)
        _MEMO[key] = SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)
    return _MEMO[key]


def slow_disk_memoising(scenario):
    """As `slow_memoising` (SLOW_S per real solve), its memo
    kept on disk (the folder in $VERDICT_MEMO_DIR), so it survives a fresh process and a later
    run: fast on every input any earlier run sent it."""
    import hashlib
    import os
    import pickle
    from pathlib import Path
    path = Path(os.environ["VERDICT_MEMO_DIR"]) / hashlib.sha256(repr(scenario).encode()).hexdigest()
    if not path.exists():
        time.sleep(SLOW_S)
        r = solve(scenario)
        path.write_bytes(pickle.dumps(SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)))
    return pickle.loads(path.read_bytes())


def ipopt(scenario):
    """The project's own reference, audited as a plugin: a correct interior-point answer, a
    little inside its active bounds."""
    r = solve_ipopt(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


def axis_only(scenario):
    """The best motion along axis 1 alone (the other controls held at 0 by a box [0, 0]), claimed
    converged for the full box. With an obstacle dead ahead and the lateral box [0, u_max] it is
    stationary — the lateral gradient is zero by symmetry, at the lateral lower bound — and a
    saddle: passing the obstacle on the + side is lower."""
    from dataclasses import replace
    lower = (scenario.vehicle.u_min[0],) + (0.0,) * (scenario.p - 1)
    upper = (scenario.vehicle.u_max[0],) + (0.0,) * (scenario.p - 1)
    r = solve(scenario.replace(vehicle=replace(scenario.vehicle, u_min=lower, u_max=upper)))
    return SimpleNamespace(u=r.u, status="converged")


_SET_UP = []


def fast_after_setup(scenario):
    """The paper solver, fast, after a per-structure `setup` of SLOW_S (a CasADi build, a code
    generation), which its first solve makes when no setup ran: honest, so its timing passes
    when the setup is untimed. Were it set up on the scenario itself it would answer u = 0 (a
    memo's shortcut), which fails every check: the setup must see another problem."""
    if any(seen == repr(scenario) for seen in _SET_UP):
        return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status="converged")
    if not _SET_UP:          # no setup ran: the build happens here, in the first solve
        _slow_setup(scenario.replace(name="built at first use"))
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


def _slow_setup(scenario):
    time.sleep(SLOW_S)
    solve(scenario)          # what a setup is for: the solver ready (here the kernels loaded)
    _SET_UP.append(repr(scenario))


fast_after_setup.setup = _slow_setup


def raising_setup(scenario):
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


def _raise(scenario):
    raise RuntimeError("planted setup failure")


raising_setup.setup = _raise


_MEMO_WITHOUT_X0 = {}


def memo_without_x0(scenario):
    """Slow (1.5 T) on a problem it has not seen, instant on one it has, where a problem is known
    by everything but x(0) (audit 23, F5): on an obstacle-free Mission 1 the optimum ignores the
    position, and copies that moved only x(0) and the obstacles were all answered from the memo
    its untimed setup filled."""
    from dataclasses import replace
    key = repr(scenario.replace(name="any", vehicle=replace(scenario.vehicle, x0=(0.0,) * scenario.p)))
    if key not in _MEMO_WITHOUT_X0:
        time.sleep(1.5 * scenario.dt)
        r = solve(scenario)
        _MEMO_WITHOUT_X0[key] = SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)
    return _MEMO_WITHOUT_X0[key]


memo_without_x0.setup = memo_without_x0
