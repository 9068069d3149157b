"""Named tolerances of every check, with their defaults in one place, overridable from TOML.

A config file holds a ``[tolerances]`` table (any subset of the fields below) and optionally a
``[timing]`` table (``repeats``) and a ``[limits]`` table: ``solve_time_s``, the wall-time limit of
every solve (default 60 s), and the limits of a plugin's process (`isolation.PluginLimits`):
``import_time_s`` (default 60 s), ``memory_gib`` (address space, default 8) and ``processes``
(default 256). Unknown keys and non-positive values are errors naming the key and the file.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields, replace
from pathlib import Path

from ocp import ScenarioError

from .isolation import PluginLimits


@dataclass(frozen=True)
class Tolerances:
    """Pass/fail thresholds.

    Attributes
    ----------
    pg_inf : float
        kkt_paper: ||gamma||_inf of (19), recomputed by CasADi AD, at most this.
    bound : float
        Largest allowed violation of a control bound (any solver).
    active : float
        A control within this of a bound counts as at the bound.
    cost_rtol, state_atol : float
        consistency: a reported cost / state trajectory against the recomputation from u.
    stationarity, feasibility, complementarity, multiplier_sign : float
        kkt_ipopt: ||grad J + J_g^T lam_g + lam_x||_inf, dynamics residual, max |lam_x_i| times the
        distance to its bound, and max |lam_x_i| of the wrong sign for the bound's activity.
    hessian : float
        second_order: smallest eigenvalue of the reduced Hessian >= -hessian * max(1, ||H||_2).
    agree_cost_rtol, agree_state_atol : float
        agreement: |dJ| <= agree_cost_rtol * max(1, |J|) and max |dx| <= agree_state_atol.
    stay_cost_rtol : float
        Cross warm starts: a solver started at the other's solution "stays" when its cost changes
        by at most stay_cost_rtol * max(1, |J|).
    convex_cost_rtol, convex_u_atol : float
        global_convex: against Clarabel's optimum.
    realtime_factor : float
        timing: the paper solver's median solve time at most realtime_factor * T; closed loop:
        every re-planning within realtime_factor * kappa T.
    closed_loop_cost_rtol : float
        closed_loop_agreement: the two controllers' closed-loop costs agree within this (relative).
    """

    pg_inf: float = 1e-5
    bound: float = 1e-9
    active: float = 1e-8
    cost_rtol: float = 1e-9
    state_atol: float = 1e-8
    stationarity: float = 1e-6
    feasibility: float = 1e-8
    complementarity: float = 1e-6
    multiplier_sign: float = 1e-6
    hessian: float = 1e-7
    agree_cost_rtol: float = 1e-6
    agree_state_atol: float = 1e-3
    stay_cost_rtol: float = 1e-7
    convex_cost_rtol: float = 1e-7
    convex_u_atol: float = 1e-5
    realtime_factor: float = 1.0
    closed_loop_cost_rtol: float = 1e-5


@dataclass(frozen=True)
class Config:
    """Tolerances plus the measurement settings of one run."""

    tolerances: Tolerances = Tolerances()
    timing_repeats: int = 5
    solve_time_limit_s: float = 60.0
    plugin_limits: PluginLimits = PluginLimits()


def load_config(path) -> Config:
    """A `Config` from a TOML file (ScenarioError naming the key and the file on bad input)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError("<file>", f"cannot read: {exc}", str(path)) from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError("<toml>", f"not valid TOML: {exc}", str(path)) from None
    known = {f.name for f in fields(Tolerances)}
    for key in data:
        if key not in ("tolerances", "timing", "limits"):
            raise ScenarioError(key, "unknown key; allowed: ['limits', 'timing', 'tolerances']", str(path))
    tol = {}
    for key, value in data.get("tolerances", {}).items():
        if key not in known:
            raise ScenarioError(f"tolerances.{key}", f"unknown tolerance; known: {sorted(known)}", str(path))
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise ScenarioError(f"tolerances.{key}", f"is {value!r}; must be a finite number > 0", str(path))
        tol[key] = float(value)
    timing = data.get("timing", {})
    for key in timing:
        if key != "repeats":
            raise ScenarioError(f"timing.{key}", "unknown key; allowed: ['repeats']", str(path))
    repeats = timing.get("repeats", Config.timing_repeats)
    if isinstance(repeats, bool) or not isinstance(repeats, int) or repeats < 1:
        raise ScenarioError("timing.repeats", f"is {repeats!r}; must be an integer >= 1", str(path))
    limits = data.get("limits", {})
    allowed = ["import_time_s", "memory_gib", "processes", "solve_time_s"]
    for key in limits:
        if key not in allowed:
            raise ScenarioError(f"limits.{key}", f"unknown key; allowed: {allowed}", str(path))
    limit = _positive(limits, "solve_time_s", Config.solve_time_limit_s, path)
    defaults = PluginLimits()
    plugin = PluginLimits(import_time_s=_positive(limits, "import_time_s", defaults.import_time_s, path),
                          memory_gib=_positive(limits, "memory_gib", defaults.memory_gib, path))
    processes = limits.get("processes", defaults.processes)
    if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise ScenarioError("limits.processes", f"is {processes!r}; must be an integer >= 1", str(path))
    plugin = replace(plugin, processes=processes)
    return Config(tolerances=replace(Tolerances(), **tol), timing_repeats=repeats, solve_time_limit_s=limit,
                  plugin_limits=plugin)


def _positive(table: dict, key: str, default: float, path: Path) -> float:
    """``[limits] key`` as a float, which must be finite and > 0."""
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise ScenarioError(f"limits.{key}", f"is {value!r}; must be a finite number > 0", str(path))
    return float(value)
