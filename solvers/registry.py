"""The solver registry: the names the CLI, the suites and the closed loop accept, and the
plugin point of SPEC §7.

A built-in name (``paper``, ``paper_faithful``, ``ipopt``, ``fatrop``, ``clarabel``, ``lbfgsb``) or ``MODULE:ATTR``
for a solver to audit (`solvers.plugins`).
Every entry is a callable ``(scenario, warm_start=None, *, fresh_state=False, setup_on=None) -> SolveResult``.
A plugin's own report is never trusted: states and cost are recomputed from its ``u`` by the
independent evaluator. A plugin's module is imported only in its own child process
(`isolation`), never here: `get_solver` checks a ``MODULE:ATTR`` name by having the child
import it and report.

Every solve has a wall-time limit: the paper solver's own (it returns its best iterate, status
``time_limit``), IPOPT's ``max_wall_time``; a plugin runs in its own process (`isolation`), which
is stopped when over the limit. FATROP, Clarabel (convex QPs only) and L-BFGS-B have none of their
own: a solve that took longer is reported ``time_limit`` (`within_limit`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import partial
from types import SimpleNamespace
from typing import Callable

import numpy as np

from ocp import SolveResult, evaluate_cost, simulate
from ocp import results as st

from .plugins import SolverSpecError, parse_plugin_spec, plugin_result


# the built-ins keep no state between solves and report their setup apart, so fresh_state and
# setup_on are accepted and have nothing to do
def _paper(limit_s: float, faithful: bool = False):
    """The paper solver with its defaults, or (`faithful`) the paper's algorithm as written
    (`paper_solver.FAITHFUL`: Fletcher-Reeves (22)-(24) and the Sec. III-D search)."""
    from paper_solver import FAITHFUL, PaperSolverOptions, solve
    options = replace(FAITHFUL if faithful else PaperSolverOptions(), time_limit_s=limit_s)
    # the paper solver starts from controls: a SolveResult given as the start gives its u
    return lambda scenario, warm_start=None, *, fresh_state=False, setup_on=None: solve(
        scenario, options=options, warm_start=getattr(warm_start, "u", warm_start))


def _ipopt(limit_s: float):
    from nlp_reference import IpoptOptions, solve_ipopt
    options = IpoptOptions(max_wall_time=limit_s)
    return lambda scenario, warm_start=None, *, fresh_state=False, setup_on=None: solve_ipopt(
        scenario, options=options, warm_start=warm_start)


def _fatrop(limit_s: float):
    from nlp_reference import FatropOptions, solve_fatrop
    options = FatropOptions(max_wall_time=limit_s)
    return lambda scenario, warm_start=None, *, fresh_state=False, setup_on=None: solve_fatrop(
        scenario, options=options, warm_start=warm_start)


def _clarabel(limit_s: float):
    """Clarabel on the convex QP; no wall-time limit of its own: over `limit_s` its result is
    reported ``time_limit``."""
    from nlp_reference import solve_convex
    return lambda scenario, warm_start=None, *, fresh_state=False, setup_on=None: within_limit(
        solve_convex(scenario), limit_s)


def within_limit(result: SolveResult, limit_s: float) -> SolveResult:
    """`result`, with status ``time_limit`` when its solve took longer than `limit_s`: the late
    answer of a solver that does not stop itself at the limit is not an answer in time."""
    if result.solve_time_s > limit_s and result.status != st.ERROR:
        result.status = st.TIME_LIMIT
        result.message = f"solved in {result.solve_time_s:.3g} s, over the limit of {limit_s:g} s; {result.message}"
    return result


_LBFGSB_STATUS = {0: st.CONVERGED, 1: st.MAX_ITER, 2: st.LINE_SEARCH_FAILED}


def _lbfgsb(limit_s: float):
    """scipy's L-BFGS-B on the single-shooting cost and AD gradient (`nlp_reference`), the box as
    bounds, from the desired motion (Sec. III-B) or a warm start; projected-gradient tolerance
    1e-5 as the paper solver's stop test. No wall-time limit of its own: over `limit_s` its result
    is reported ``time_limit``."""
    import time

    from scipy.optimize import minimize

    from nlp_reference import single_shooting
    from nlp_reference.guess import desired_motion
    from nlp_reference.parameters import parameter_values

    def run(scenario, warm_start=None, *, fresh_state=False, setup_on=None):
        shooting = single_shooting(scenario)
        if warm_start is None:
            u0 = desired_motion(scenario, parameter_values(scenario))[0]
        else:
            u0 = np.asarray(getattr(warm_start, "u", warm_start), dtype=float)
        bounds = list(zip(scenario.u_lower.reshape(-1), scenario.u_upper.reshape(-1)))

        def fun(w):
            return shooting.cost(w), shooting.gradient(w).reshape(-1)

        t0 = time.perf_counter()
        r = minimize(fun, np.clip(u0, scenario.u_lower, scenario.u_upper).reshape(-1), jac=True,
                     method="L-BFGS-B", bounds=bounds, options={"gtol": 1e-5, "ftol": 1e-15, "maxiter": 20000})
        seconds = time.perf_counter() - t0
        u = r.x.reshape(scenario.horizon, scenario.control_dim)
        status = _LBFGSB_STATUS.get(int(r.status), st.ERROR)
        return within_limit(SolveResult(solver="lbfgsb", status=status, u=u, x=simulate(scenario, u),
                                        cost=evaluate_cost(scenario, u), nit=int(r.nit), nfev=int(r.nfev),
                                        njev=int(r.njev), solve_time_s=seconds, message=str(r.message)), limit_s)

    return run


@dataclass(frozen=True)
class SolverEntry:
    """A registry entry: a name, a factory taking the wall-time limit, and what it can do.

    Attributes
    ----------
    warm_start : bool
        Takes ``warm_start`` (a u, or a SolveResult) and starts there.
    multipliers : bool
        Returns the multipliers of the multiple-shooting NLP (`SolveResult.lam_dyn`, `lam_u`),
        so the KKT check of SPEC §4 ``kkt_ipopt`` applies; a solver without them is judged by
        ``kkt_paper`` (the projected gradient of any u).
    convex_only : bool
        Solves only the convex QPs (no obstacles, Missions 1-2, integrators).
    native_time_limit : bool
        Stops itself at the limit; otherwise an over-limit solve is reported ``time_limit``.
    primal_dual_start : bool
        Takes a primal-dual warm start (`verification.agreement.primal_dual_start`: the
        multipliers a KKT point at u would have) and, started so at a local minimum, stays there:
        what the agreement's cross start needs. FATROP, started at a minimum from the primal
        point alone, was seen to leave it (fig1: for a 0.4 % lower one).
    """

    name: str
    factory: Callable[[float], Callable]
    warm_start: bool
    multipliers: bool
    convex_only: bool = False
    native_time_limit: bool = True
    primal_dual_start: bool = False


REGISTRY = {e.name: e for e in (
    SolverEntry("paper", _paper, warm_start=True, multipliers=False),
    SolverEntry("paper_faithful", partial(_paper, faithful=True), warm_start=True, multipliers=False),
    SolverEntry("ipopt", _ipopt, warm_start=True, multipliers=True, primal_dual_start=True),
    SolverEntry("fatrop", _fatrop, warm_start=True, multipliers=True, native_time_limit=False),
    SolverEntry("clarabel", _clarabel, warm_start=False, multipliers=False, convex_only=True,
                native_time_limit=False),
    SolverEntry("lbfgsb", _lbfgsb, warm_start=True, multipliers=False, native_time_limit=False),
)}
BUILTIN = tuple(REGISTRY)
REFERENCES = ("ipopt", "fatrop")   # the solvers that can be a run's reference: multipliers, any OCP
PLUGIN = SolverEntry("plugin", None, warm_start=False, multipliers=False, native_time_limit=True)


def capabilities(spec: str) -> SolverEntry:
    """The registry entry of a built-in name; a ``MODULE:ATTR`` plugin takes no warm start and
    returns no multipliers (it runs in its own process, stopped at the limit)."""
    return REGISTRY.get(spec, PLUGIN)


def get_solver(spec: str, time_limit_s: float = math.inf) -> Callable[..., SolveResult]:
    """A callable ``(scenario, warm_start=None, *, fresh_state=False, setup_on=None) ->
    SolveResult`` for a solver name, each solve limited to `time_limit_s` of wall time (module
    docstring).

    For a plugin, the name is checked by starting its process, which imports the module and
    reports: an import that fails, exits, hangs past ``import_time_s`` or crashes is a
    SolverSpecError naming the plugin and the reason. ``fresh_state=True`` runs that solve in a
    newly started plugin process (nothing memoised by earlier solves survives); with
    ``setup_on`` (another scenario of the same structure), a plugin function's ``setup``
    attribute is called on it there first, untimed, its seconds the result's ``setup_time_s``
    (`IsolatedPlugin.call`). The built-ins keep no state and report their setup apart: for
    them neither changes anything.
    """
    from .isolation import PluginFailure, isolated
    if not time_limit_s > 0:
        raise SolverSpecError(f"time limit {time_limit_s!r} s: must be > 0")
    if spec in REGISTRY:
        return REGISTRY[spec].factory(time_limit_s)
    parse_plugin_spec(spec, BUILTIN)
    runner = isolated(spec)
    try:
        runner.start()  # no-op while its process runs
    except PluginFailure as exc:
        raise SolverSpecError(str(exc)) from None

    def run_plugin(scenario, warm_start=None, *, fresh_state: bool = False, setup_on=None):
        try:
            fields, seconds = runner.call(scenario, time_limit_s, fresh=fresh_state, setup_on=setup_on)
        except PluginFailure as exc:  # raised, hung, died or garbled: a failed result, not a crashed suite
            result = plugin_result(spec, scenario, None, math.nan)
            result.status = st.TIME_LIMIT if exc.kind == "time_limit" else st.ERROR
            result.message = str(exc)
            return result
        # a field that was not numeric in the plugin's process arrives as a string: keep it
        # failing (u: not numeric; cost, x: NaN, so the consistency check flags them)
        garbage = {"u": object(), "cost": math.nan, "x": np.full(1, math.nan)}
        for name, placeholder in garbage.items():
            if isinstance(fields.get(name), str):
                fields[name] = placeholder
        result = within_limit(plugin_result(spec, scenario, SimpleNamespace(**fields), seconds), time_limit_s)
        result.setup_time_s = runner.setup_seconds
        return result

    return run_plugin
