"""The solver registry: the names the CLI and the suites accept, and the plugin point of SPEC §7.

A built-in name (``paper``, ``ipopt``, ``clarabel``) or ``MODULE:ATTR`` for a solver to audit.
Every entry is a callable ``(scenario, warm_start=None, *, fresh_state=False) -> SolveResult``.
A plugin's own report is never trusted: states and cost are recomputed from its ``u`` by the
independent evaluator. A plugin's module is imported only in its own child process
(`isolation`), never here: `get_solver` checks a ``MODULE:ATTR`` name by having the child
import it and report.

Every solve has a wall-time limit: the paper solver's own (it returns its best iterate, status
``time_limit``), IPOPT's ``max_wall_time``; a plugin runs in its own process (`isolation`), which
is stopped when over the limit. Clarabel (convex QPs only) runs without one.
"""
from __future__ import annotations

import importlib
import math
import re
from types import SimpleNamespace
from typing import Callable

import numpy as np

from ocp import Scenario, SolveResult, evaluate_cost, simulate
from ocp import results as st

from dataclasses import dataclass


class SolverSpecError(ValueError):
    """A solver name that is neither built in nor an importable ``MODULE:ATTR``."""


# the built-ins keep no state between solves, so fresh_state is accepted and has nothing to do
def _paper(limit_s: float):
    from paper_solver import PaperSolverOptions, solve
    options = PaperSolverOptions(time_limit_s=limit_s)
    # the paper solver starts from controls: a SolveResult given as the start gives its u
    return lambda scenario, warm_start=None, *, fresh_state=False: solve(
        scenario, options=options, warm_start=getattr(warm_start, "u", warm_start))


def _ipopt(limit_s: float):
    from nlp_reference import IpoptOptions, solve_ipopt
    options = IpoptOptions(max_wall_time=limit_s)
    return lambda scenario, warm_start=None, *, fresh_state=False: solve_ipopt(scenario, options=options,
                                                                                warm_start=warm_start)


def _fatrop(limit_s: float):
    from nlp_reference import FatropOptions, solve_fatrop
    options = FatropOptions(max_wall_time=limit_s)
    return lambda scenario, warm_start=None, *, fresh_state=False: solve_fatrop(scenario, options=options,
                                                                                 warm_start=warm_start)


def _clarabel(limit_s: float):
    from nlp_reference import solve_convex
    return lambda scenario, warm_start=None, *, fresh_state=False: solve_convex(scenario)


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

    def run(scenario, warm_start=None, *, fresh_state=False):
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
        status = _LBFGSB_STATUS.get(int(r.status), st.ERROR) if seconds <= limit_s else st.TIME_LIMIT
        return SolveResult(solver="lbfgsb", status=status, u=u, x=simulate(scenario, u), cost=evaluate_cost(scenario, u),
                           nit=int(r.nit), nfev=int(r.nfev), njev=int(r.njev), solve_time_s=seconds,
                           message=str(r.message))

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
    """

    name: str
    factory: Callable[[float], Callable]
    warm_start: bool
    multipliers: bool
    convex_only: bool = False
    native_time_limit: bool = True


REGISTRY = {e.name: e for e in (
    SolverEntry("paper", _paper, warm_start=True, multipliers=False),
    SolverEntry("ipopt", _ipopt, warm_start=True, multipliers=True),
    SolverEntry("fatrop", _fatrop, warm_start=True, multipliers=True, native_time_limit=False),
    SolverEntry("clarabel", _clarabel, warm_start=False, multipliers=False, convex_only=True),
    SolverEntry("lbfgsb", _lbfgsb, warm_start=True, multipliers=False, native_time_limit=False),
)}
BUILTIN = tuple(REGISTRY)
REFERENCES = ("ipopt", "fatrop")   # the solvers that can be a run's reference: multipliers, any OCP
PLUGIN = SolverEntry("plugin", None, warm_start=False, multipliers=False, native_time_limit=True)


def capabilities(spec: str) -> SolverEntry:
    """The registry entry of a built-in name; a ``MODULE:ATTR`` plugin takes no warm start and
    returns no multipliers (it runs in its own process, stopped at the limit)."""
    return REGISTRY.get(spec, PLUGIN)


_DOTTED = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


def parse_plugin_spec(spec: str) -> tuple[str, str]:
    """(module, attribute) of a ``MODULE:ATTR`` name, checked in form only (nothing imported)."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not _DOTTED.fullmatch(module_name) or not _DOTTED.fullmatch(attr):
        raise SolverSpecError(f"solver {spec!r}: expected one of {list(BUILTIN)} or MODULE:ATTR")
    return module_name, attr


def load_plugin(spec: str) -> Callable:
    """The callable named by ``MODULE:ATTR`` (SolverSpecError naming what is wrong).

    Runs only in a plugin's own process (`isolation`); anywhere else it raises RuntimeError, as
    importing the module would run the plugin's code inside the verifier.
    """
    from . import isolation
    if not isolation.IN_PLUGIN_CHILD:
        raise RuntimeError(f"load_plugin({spec!r}) outside a plugin process: use get_solver")
    module_name, attr = parse_plugin_spec(spec)
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # any import failure of user code is a usage error here
        raise SolverSpecError(f"cannot import module {module_name!r}: {type(exc).__name__}: {exc}") from None
    try:
        fn = module
        for part in attr.split("."):
            fn = getattr(fn, part)
    except AttributeError:
        raise SolverSpecError(f"module {module_name!r} has no attribute {attr!r}") from None
    if not callable(fn):
        raise SolverSpecError(f"{attr!r} is not callable")
    return fn


def plugin_result(name: str, scenario: Scenario, returned, elapsed: float) -> SolveResult:
    """Turn what a plugin returned into a SolveResult, recomputing x and J from its u.

    A missing or malformed ``u`` or ``status`` becomes an ``error`` result with the reason.
    """
    K, m = scenario.horizon, scenario.control_dim
    nan_u = np.full((K, m), np.nan)
    nan_x = np.full((K + 1, scenario.state_dim), np.nan)

    def failed(reason):
        return SolveResult(solver=name, status=st.ERROR, u=nan_u, x=nan_x, cost=math.nan,
                           solve_time_s=elapsed, message=reason)

    status = getattr(returned, "status", None)
    u = getattr(returned, "u", None)
    if u is None or status is None:
        return failed("the plugin's result lacks 'u' or 'status'")
    try:
        u = np.asarray(u, dtype=float)
    except (TypeError, ValueError) as exc:
        return failed(f"'u' is not numeric: {exc}")
    if u.shape != (K, m):
        return failed(f"'u' has shape {u.shape}; expected (K, m) = ({K}, {m})")
    if not np.all(np.isfinite(u)):
        return failed("'u' contains NaN or Inf")
    status = str(status)
    mapped = status if status in st.STATUSES else st.ERROR
    message = "" if mapped == status else f"plugin status {status!r} is not in the vocabulary {st.STATUSES}"
    result = SolveResult(solver=name, status=mapped, u=u, x=simulate(scenario, u),
                         cost=evaluate_cost(scenario, u), nit=int(getattr(returned, "nit", 0) or 0),
                         solve_time_s=elapsed, message=message)
    from nlp_reference import single_shooting  # the independent AD gradient, never the plugin's word
    result.projected_gradient_inf = float(np.max(np.abs(single_shooting(scenario).projected_gradient(u))))
    result.extra["reported_cost"] = getattr(returned, "cost", None)
    result.extra["reported_x"] = getattr(returned, "x", None)
    return result


def get_solver(spec: str, time_limit_s: float = math.inf) -> Callable[..., SolveResult]:
    """A callable ``(scenario, warm_start=None, *, fresh_state=False) -> SolveResult`` for a
    solver name, each solve limited to `time_limit_s` of wall time (module docstring).

    For a plugin, the name is checked by starting its process, which imports the module and
    reports: an import that fails, exits, hangs past ``import_time_s`` or crashes is a
    SolverSpecError naming the plugin and the reason. ``fresh_state=True`` runs that solve in a
    newly started plugin process (nothing memoised by earlier solves survives); the built-ins
    keep no state, for them it changes nothing.
    """
    from .isolation import PluginFailure, isolated
    if not time_limit_s > 0:
        raise SolverSpecError(f"time limit {time_limit_s!r} s: must be > 0")
    if spec in REGISTRY:
        return REGISTRY[spec].factory(time_limit_s)
    parse_plugin_spec(spec)
    runner = isolated(spec)
    try:
        runner.start()  # no-op while its process runs
    except PluginFailure as exc:
        raise SolverSpecError(str(exc)) from None

    def run_plugin(scenario, warm_start=None, *, fresh_state: bool = False):
        try:
            fields, seconds = runner.call(scenario, time_limit_s, fresh=fresh_state)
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
        return plugin_result(spec, scenario, SimpleNamespace(**fields), seconds)

    return run_plugin
