"""Solvers to audit given as ``MODULE:ATTR`` (SPEC §7): the name's form, and turning what a
plugin returned into a `SolveResult` whose states and cost are recomputed from its ``u``: a
plugin's own report is never trusted. Its module is loaded only in its own process
(`solvers.isolation.load_plugin`).
"""
from __future__ import annotations

import re

import numpy as np

from ocp import Scenario, SolveResult, evaluate_cost, simulate
from ocp import results as st


MAX_NIT = 2**31 - 1   # a plugin's iteration count is informational; beyond this it is not a count


class SolverSpecError(ValueError):
    """A solver name that is neither built in nor an importable ``MODULE:ATTR``."""


_DOTTED = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


def parse_plugin_spec(spec: str, builtin: tuple[str, ...] = ()) -> tuple[str, str]:
    """(module, attribute) of a ``MODULE:ATTR`` name, checked in form only (nothing imported);
    `builtin` are the other names the error message offers."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not _DOTTED.fullmatch(module_name) or not _DOTTED.fullmatch(attr):
        raise SolverSpecError(f"solver {spec!r}: expected one of {list(builtin)} or MODULE:ATTR")
    return module_name, attr


def plugin_result(name: str, scenario: Scenario, returned, elapsed: float) -> SolveResult:
    """Turn what a plugin returned into a SolveResult, recomputing x and J from its u.

    A missing or malformed ``u`` or ``status`` becomes an ``error`` result with the reason.
    """
    K, m = scenario.horizon, scenario.control_dim

    def failed(reason):
        return st.failed_result(name, scenario, reason, solve_time_s=elapsed)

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
    if not st.finite_controls(u, scenario):
        return failed("'u' contains NaN or Inf")
    status = str(status)
    mapped = status if status in st.STATUSES else st.ERROR
    notes = [] if mapped == status else [f"plugin status {status!r} is not in the vocabulary {st.STATUSES}"]
    nit = getattr(returned, "nit", None)
    if nit is None:
        nit = 0
    elif isinstance(nit, bool) or not isinstance(nit, (int, np.integer)) or not 0 <= nit <= MAX_NIT:
        notes.append(f"plugin nit {str(nit)[:60]!r} is not an iteration count in [0, {MAX_NIT}]; recorded as 0")
        nit = 0
    result = SolveResult(solver=name, status=mapped, u=u, x=simulate(scenario, u),
                         cost=evaluate_cost(scenario, u), nit=int(nit), solve_time_s=elapsed,
                         message="; ".join(notes))
    from nlp_reference import single_shooting  # the independent AD gradient, never the plugin's word
    result.projected_gradient_inf = float(np.max(np.abs(single_shooting(scenario).projected_gradient(u))))
    result.extra["reported_cost"] = getattr(returned, "cost", None)
    result.extra["reported_x"] = getattr(returned, "x", None)
    return result


