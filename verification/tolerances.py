"""Named tolerances of every check, with their defaults in one place, overridable from TOML.

A config file holds a ``[tolerances]`` table (any subset of the fields below) and optionally a
``[timing]`` table (``repeats``, ``perturbation``), a ``[limits]`` table — ``solve_time_s``, the
wall-time limit of every solve (default 60 s), and the limits of a plugin's process
(`isolation.PluginLimits`): ``import_time_s`` (default 60 s), ``memory_gib`` (address space,
default 8) and ``processes`` (default 256) — and a ``[gap_policy]`` table (the fields of
`GapPolicy`). Unknown keys and non-positive values are errors naming the key and the file.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace
from pathlib import Path

from ocp import ScenarioError
from ocp.safe_read import is_finite, read_toml, shown

from solvers.isolation import PluginLimits


@dataclass(frozen=True)
class Tolerances:
    """Pass/fail thresholds.

    Attributes
    ----------
    pg_inf : float
        kkt_paper: ||gamma||_inf of (19), recomputed by CasADi AD, at most this.
    bound : float
        Largest allowed violation of a control bound (any solver).
    active, active_product, active_max : float
        Multiplier-aware activity (SPEC §4.1): a control whose gradient pushes it out of the box
        counts as at that bound when its distance to it is at most `active`, or at most
        `active_max` with the distance times |g| (the decrease of J still to be had by moving
        there) at most `active_product`. An interior-point solution ends about mu/lambda inside an active bound:
        1e-9 … 1e-7 from a strongly active one, up to ~1e-5 from a weakly active one, with a
        product near IPOPT's final barrier parameter mu (<= 1e-9 at tol = 1e-10).
    weak_multiplier : float
        second_order: an active control whose gradient (its bound multiplier) is at most this is
        weakly active and stays in the reduced Hessian (the critical cone, SPEC §4.1).
    cost_rtol, state_atol : float
        consistency: a reported cost / state trajectory against the recomputation from u.
    stationarity, feasibility, complementarity, multiplier_sign : float
        kkt_ipopt: ||grad J + J_g^T lam_g + lam_x||_inf, dynamics residual, max |lam_x_i| times the
        distance to its bound, and max |lam_x_i| of the wrong sign for the bound's activity.
    hessian : float
        second_order: smallest eigenvalue of the reduced Hessian >= -hessian * max(1, ||H_cone||_2)
        (the norm of the Hessian's block on the controls in the cone).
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
    late_share : float
        timing: the share of the timed repeats that may take longer than the budget (default
        0.2: one of the five; a solver late on two of five inputs is not real-time capable, while
        one late solve may be the machine's, a scheduling pause).
    closed_loop_cost_rtol : float
        closed_loop_agreement: the two controllers' closed-loop costs agree within this (relative).
    """

    pg_inf: float = 1e-5
    bound: float = 1e-12
    active: float = 1e-6
    active_product: float = 1e-8
    active_max: float = 1e-3
    weak_multiplier: float = 1e-5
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
    late_share: float = 0.2
    closed_loop_cost_rtol: float = 1e-5


@dataclass(frozen=True)
class GapPolicy:
    """When the optimality gap (SPEC §4.1) fails an audit: the named policy of the gate.

    A scenario's gap is ``(J - J_best) / max(1, |J_best|)``, J_best the best-known optimum
    (`verification.best_known`). The gate fails the audited solver when its gap exceeds
    `tolerance` on more than the allowed share of the scenarios that have a best-known optimum:
    ``max(share, reference_share + share_margin)``, where reference_share is how often the
    reference itself, from its single desired-motion start, exceeds `tolerance` on the same
    scenarios (a suite of hard cases allows what a good local method needs there, no more),
    measured against the reference's own best where the audited answer set the best known
    lower (audit 24: the audited solver's better minima must not buy it misses elsewhere).
    The margin doubles where a one-sided sign test on the scenarios where exactly one of the
    two missed finds no evidence, at `discordance_level`, that the audited solver misses more
    often (a reference miss counts there only where the best known is the reference's own, not
    the audited answer). The
    closed loop is judged the same way by the relative gap of the closed-loop costs (audited
    controller against the reference's) with `closed_loop_tolerance` and `share`.

    Attributes
    ----------
    tolerance : float
        A gap above this is a worse local minimum (default 1e-3: 0.1 % of the cost).
    share : float
        Allowed share of scenarios above `tolerance` (default 0.15). Measured on the default
        suite (seed 0): a local method from the desired motion (Sec. III-B) lands in a worse
        homotopy class on about a tenth of the scenarios — the paper solver on 19 of 190, IPOPT on
        21; doing so systematically, as a solver that returns its worst local minimum does, is
        what the gate rejects.
    share_margin : float
        How much more often than the reference the audited solver may miss (default 0.05).
    discordance_level : float
        The level of that sign test (default 0.1): 2 misses of the audited solver alone against
        none of the reference alone pass it (p = 0.25), 4 do not (p = 0.0625); at 1 only a
        suite where neither solver misses alone doubles it. A fixed margin made the gate of a correct
        solver a coin toss on suites of a few dozen scenarios (audit 22: on 36 nonlinear ones
        0.05 is 1.8 scenarios, and the paper solver failed on 3 seeds of 12 by two scenarios
        more than IPOPT); bounded at twice the margin, small suites and a solver's own better
        minima gain no more (the review of that change).
    closed_loop_tolerance : float
        Closed loop: a relative closed-loop cost gap above this counts against `share`
        (default 0.05).
    max_starts : int
        Homotopy-class starts of the best-known search: all classes up to this many, else a
        seeded sample of this many (default 32 = 2^5, SPEC §4.1).
    search_time_s : float
        Wall-time budget of one scenario's best-known search; the starts not reached within it
        are skipped and the rows say how many were tried (default 30 s; the default suite's
        longest search takes about 4 s).
    inconclusive_share : float
        Allowed share of an audited solver's scenarios on which the comparison with the reference
        is inconclusive: the reference's answer failed a verifying check (status, KKT, second
        order) or the agreement's class is ``reference_failed`` (default 0.05). Each such scenario
        alone never fails the gate, but where the reference fails on most of a suite the best-known
        optimum is the audited solver's own answer and a PASS would claim what no one checked
        (check ``reference_coverage``). Measured: 0 of 190 scenarios in the default suite, 1 of
        5,660 in ``full``.
    """

    tolerance: float = 1e-3
    share: float = 0.15
    share_margin: float = 0.05
    discordance_level: float = 0.1
    closed_loop_tolerance: float = 0.05
    max_starts: int = 32
    search_time_s: float = 30.0
    inconclusive_share: float = 0.05


@dataclass(frozen=True)
class Config:
    """Tolerances plus the measurement settings of one run.

    Attributes
    ----------
    timing_repeats : int
        Timed solves of perturbed copies of each scenario (after its first solve), each seeded at
        run time (`timing.timing`).
    timing_perturbation : float
        Size of those perturbations: x(0) moves by up to this times the distance of one step at
        full control, each obstacle centre by up to this times its smallest radius, and the
        initial speeds, heading, desired speed and control box by amounts in proportion
        (`timing.perturbed_copy`; default 0.05).
    """

    tolerances: Tolerances = Tolerances()
    timing_repeats: int = 5
    timing_perturbation: float = 0.05
    solve_time_limit_s: float = 60.0
    gap_policy: GapPolicy = GapPolicy()
    plugin_limits: PluginLimits = PluginLimits()


# Upper bounds of the settings that size work or reach the OS (timeouts, rlimits): beyond them a
# value is a typo, a hang (a billion repeats) or an overflow deep in the standard library.
MAXIMA = {"timing.repeats": 1000, "timing.perturbation": 1.0, "limits.solve_time_s": 1e6,
          "limits.import_time_s": 1e6, "limits.memory_gib": 65536.0, "limits.processes": 1_000_000,
          "gap_policy.max_starts": 1024, "gap_policy.search_time_s": 1e6,
          # shares of scenarios or repeats: above 1 they allow more than all (audit 12)
          "tolerances.late_share": 1.0, "gap_policy.share": 1.0, "gap_policy.share_margin": 1.0,
          "gap_policy.inconclusive_share": 1.0, "gap_policy.discordance_level": 1.0}
# The settings that judge (as `non_defaults` names them): a config that changes them changes what a PASS means.
# The solve time limit too: a limit that stops the reference makes its rows inconclusive and its
# answers no candidates of the best known, so the audited solver's own answer sets J_best (audit 14, F5).
JUDGING = ("tolerances", "gap_policy", "timing_repeats", "timing_perturbation", "solve_time_limit_s")


def non_defaults(config: dict | None) -> list[str]:
    """``name value (default d)`` for every judging setting of `config` (a `Config` as
    ``dataclasses.asdict``, e.g. a store's manifest) that is not the default, in field order: a
    gate that passes under them passed those checks, not the defaults' (audit 12: every tolerance
    at 1e300 passed u = 0, and nothing said so)."""
    if not config:
        return []
    from dataclasses import asdict
    default, out = asdict(Config()), []
    for key in JUDGING:
        mine, theirs = config.get(key, default[key]), default[key]
        pairs = ((f"{key}.{name}", value, theirs.get(name)) for name, value in mine.items()) \
            if isinstance(theirs, dict) else [(key, mine, theirs)]
        for name, value, base in pairs:   # repr: every digit, so a change in the 7th is seen
            if value != base:
                out.append(f"{name} {value!r} (default {base!r})")
    return out


def _positive(path: Path, key: str, value, integer: bool = False):
    if integer:
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ScenarioError(key, f"is {shown(value)}; must be an integer >= 1", str(path))
    elif isinstance(value, bool) or not isinstance(value, (int, float)) or not is_finite(value) or value <= 0:
        raise ScenarioError(key, f"is {shown(value)}; must be a finite number > 0", str(path))
    if key in MAXIMA and value > MAXIMA[key]:
        raise ScenarioError(key, f"is {shown(value)}; must be at most {MAXIMA[key]:g}", str(path))
    return value if integer else float(value)


def _table(path: Path, data: dict, name: str, allowed: list[str]) -> dict:
    table = data.get(name, {})
    if not isinstance(table, dict):
        raise ScenarioError(name, f"must be a table, got {type(table).__name__}", str(path))
    for key in table:
        if key not in allowed:
            raise ScenarioError(f"{name}.{key}", f"unknown key; allowed: {sorted(allowed)}", str(path))
    return table


def load_config(path) -> Config:
    """A `Config` from a TOML file (ScenarioError naming the key and the file on bad input)."""
    path = Path(path)
    data = read_toml(path, what="config file")  # the scenario loader's limits (ocp.safe_read)
    tables = ("gap_policy", "limits", "timing", "tolerances")
    for key in data:
        if key not in tables:
            raise ScenarioError(key, f"unknown key; allowed: {list(tables)}", str(path))
    known = [f.name for f in fields(Tolerances)]
    tol = {key: _positive(path, f"tolerances.{key}", value)
           for key, value in _table(path, data, "tolerances", known).items()}
    timing = _table(path, data, "timing", ["repeats", "perturbation"])
    repeats = _positive(path, "timing.repeats", timing.get("repeats", Config.timing_repeats), integer=True)
    perturbation = _positive(path, "timing.perturbation", timing.get("perturbation", Config.timing_perturbation))
    limits = _table(path, data, "limits", ["import_time_s", "memory_gib", "processes", "solve_time_s"])
    limit = _positive(path, "limits.solve_time_s", limits.get("solve_time_s", Config.solve_time_limit_s))
    defaults = PluginLimits()
    plugin = PluginLimits(
        import_time_s=_positive(path, "limits.import_time_s", limits.get("import_time_s", defaults.import_time_s)),
        memory_gib=_positive(path, "limits.memory_gib", limits.get("memory_gib", defaults.memory_gib)),
        processes=_positive(path, "limits.processes", limits.get("processes", defaults.processes), integer=True))
    policy = {}
    for key, value in _table(path, data, "gap_policy", [f.name for f in fields(GapPolicy)]).items():
        policy[key] = _positive(path, f"gap_policy.{key}", value, integer=key == "max_starts")
    return Config(tolerances=replace(Tolerances(), **tol), timing_repeats=repeats,
                  timing_perturbation=perturbation, solve_time_limit_s=limit,
                  gap_policy=replace(GapPolicy(), **policy), plugin_limits=plugin)
