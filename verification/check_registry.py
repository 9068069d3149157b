"""The check registry: every check of SPEC §4 with its name, where it applies, the named
tolerances it is judged by and its run function. The runner loops over it; the names of
`rows`, the fault catalogue and JUnit come from it.

A check runs once per role it lists (rows.ROLES: ``audited``, ``reference``, ``both``,
``best_known``) on every scenario where it applies:

- ``OPEN_LOOP``: one OCP, solved by the audited solver and the reference;
- ``CLOSED_LOOP``: the closed-loop families, both solvers as rolling horizon controllers;
- ``SUITE``: judged on the rows of a whole suite (the gap policy, `policy.with_policy`), not
  run per scenario (``run`` is None).

``run(context, role) -> checks.CheckOutcome`` reads what it needs from the context the runner
gives it (`runner.OpenLoopContext`, `runner.ClosedLoopContext`): the scenario, the config, each
role's solve result (made once, when a check first asks), whether a role's answer passed the
checks that verify a minimum so far. ``columns(context, role)`` is what fills the
status/cost/nit/time columns of its rows: by default the role's result.

A new check is one `register` call; `unregister` removes it (tests).
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Callable

from .tolerances import GapPolicy, Tolerances

OPEN_LOOP, CLOSED_LOOP, SUITE = "open_loop", "closed_loop", "suite"
WHERE = (OPEN_LOOP, CLOSED_LOOP, SUITE)
TOLERANCE_NAMES = frozenset(f.name for f in fields(Tolerances)) | frozenset(f.name for f in fields(GapPolicy))


def always(context) -> bool:
    return True


def role_result(context, role: str):
    """The role's solve result (or closed-loop summary) fills the row columns."""
    return context.columns(role)


def no_result(context, role: str):
    """The rows have no solve of their own (status, cost and times left empty)."""
    return None


@dataclass(frozen=True)
class Check:
    """One registered check.

    Attributes
    ----------
    name : str
        The ``check`` column of its rows.
    where : str
        `OPEN_LOOP`, `CLOSED_LOOP` or `SUITE`.
    roles : tuple of str
        It runs once for each of these roles, in this order.
    tolerances : tuple of str
        The fields of `tolerances.Tolerances` / `tolerances.GapPolicy` that judge it.
    run : callable or None
        ``run(context, role) -> CheckOutcome``; None for a `SUITE` check.
    applies : callable
        ``applies(context) -> bool``: whether it runs on this scenario (default: always).
    columns : callable
        ``columns(context, role)``: a SolveResult, a dict of the row columns, or None.
    verifies_minimum : bool
        Its pass is part of "this role's answer is a verified local minimum", which the
        agreement and best-known checks ask (`runner.OpenLoopContext.verified`).
    counted : bool
        A column of the fault catalogue's catch table (`catalogue.catch_table`).
    """

    name: str
    where: str
    roles: tuple[str, ...]
    tolerances: tuple[str, ...]
    run: Callable | None
    applies: Callable = always
    columns: Callable = role_result
    verifies_minimum: bool = False
    counted: bool = False

    def __post_init__(self):
        if self.where not in WHERE:
            raise ValueError(f"check {self.name!r}: where={self.where!r}, expected one of {WHERE}")
        unknown = sorted(set(self.tolerances) - TOLERANCE_NAMES)
        if unknown:
            raise ValueError(f"check {self.name!r}: tolerances {unknown} are not fields of Tolerances or GapPolicy")
        if (self.run is None) != (self.where == SUITE):
            raise ValueError(f"check {self.name!r}: a run function is needed exactly where it is not a suite check")


REGISTRY: list[Check] = []


def register(check: Check) -> Check:
    """Add `check` after the registered ones (ValueError if its name is taken)."""
    if any(c.name == check.name for c in REGISTRY):
        raise ValueError(f"a check named {check.name!r} is already registered")
    REGISTRY.append(check)
    return check


def unregister(name: str) -> None:
    """Remove the check `name` (KeyError if there is none)."""
    for i, c in enumerate(REGISTRY):
        if c.name == name:
            del REGISTRY[i]
            return
    raise KeyError(f"no check named {name!r} is registered")


def checks_where(where: str) -> list[Check]:
    """The registered checks that run `where`, in registration order."""
    return [c for c in REGISTRY if c.where == where]


def names() -> list[str]:
    """Every registered check's name, in registration order (the order of tables)."""
    return [c.name for c in REGISTRY]


def counted() -> list[str]:
    """The checks the fault catalogue counts, in registration order."""
    return [c.name for c in REGISTRY if c.counted]


def get(name: str) -> Check:
    """The registered check `name` (KeyError if there is none)."""
    for c in REGISTRY:
        if c.name == name:
            return c
    raise KeyError(f"no check named {name!r} is registered")


# -- the run functions of the built-in checks ------------------------------------------------
# The check modules are imported when a check runs, so that reading the names stays light.

def _consistency(ctx, role):
    from .checks import consistency
    r = ctx.result(role)   # a plugin's own report is kept apart from the recomputed x and J
    return consistency(ctx.scenario, r.solver, r.u, r.extra.get("reported_cost", r.cost),
                       r.extra.get("reported_x", r.x), ctx.tolerances)


def _kkt_paper(ctx, role):
    from .checks import kkt_paper
    r = ctx.result(role)
    return kkt_paper(ctx.scenario, r.solver, r.u, r.status, ctx.tolerances)


def _kkt_ipopt(ctx, role):
    from .checks import kkt_ipopt
    r = ctx.result(role)
    return kkt_ipopt(ctx.scenario, r.solver, r.u, r.x, r.lam_dyn, r.lam_u, r.status,
                     ctx.tolerances)


def _second_order(ctx, role):
    from .checks import second_order
    r = ctx.result(role)
    return second_order(ctx.scenario, r.solver, r.u, ctx.tolerances)


def cross_starts(names: dict) -> dict:
    """Who the agreement checks warm-start: at the audited answer, the reference when it takes a
    primal-dual start, else the first reference that does; at the reference's answer, the
    audited solver when its registry entry takes a warm start (a plugin does not)."""
    from solvers import REFERENCES, capabilities
    audited, reference = names["audited"], names["reference"]
    if not capabilities(reference).primal_dual_start:
        reference = next(r for r in REFERENCES if capabilities(r).primal_dual_start)
    return dict(reference=reference, audited_restart=audited if capabilities(audited).warm_start else None)


def _agreement(ctx, role):
    from .agreement import agreement
    audited, ref = ctx.result("audited"), ctx.result("reference")
    return agreement(ctx.scenario, audited, ref, ctx.verified("audited"), ctx.verified("reference"),
                     ctx.tolerances, solve=ctx.solve, **cross_starts(ctx.names))


def _reference_agreement(ctx, role):
    from .agreement import reference_agreement
    return reference_agreement(ctx.scenario, ctx.result("reference"), ctx.result("second"), ctx.tolerances)


def _global_convex(ctx, role):
    from .agreement import global_convex
    return global_convex(ctx.scenario, ctx.result(role), ctx.result("convex"), ctx.tolerances)


def _best_known_or_gap(ctx, role):
    return ctx.best_known_outcomes()[role]   # best_known's rows, or the role's optimality_gap


def _timing(ctx, role):
    from .timing import timing
    r = ctx.result(role)
    return timing(ctx.task, r.solver, ctx.solve, r)


def _closed_loop_safety(ctx, role):
    from .closed_loop_checks import safety
    return safety(ctx.run(role), ctx.metrics(role))


def _closed_loop_plans(ctx, role):
    from .closed_loop_checks import plans
    return plans(ctx.run(role), ctx.tolerances)


def _closed_loop_timing(ctx, role):
    from .closed_loop_checks import timing
    return timing(ctx.run(role), ctx.metrics(role), ctx.tolerances, ctx.setup_failures.get(role))


def _closed_loop_agreement(ctx, role):
    from .closed_loop_checks import agreement
    return agreement(ctx.run("audited"), ctx.run("reference"), ctx.metrics("audited"), ctx.metrics("reference"),
                     ctx.tolerances, ctx.solve, **cross_starts(ctx.names))


def _closed_loop_gap(ctx, role):
    from .closed_loop_checks import closed_loop_gap
    return closed_loop_gap(ctx.run("audited"), ctx.metrics("audited"), ctx.metrics("reference"),
                           ctx.config.gap_policy)


def _is_convex(ctx) -> bool:
    return ctx.scenario.is_convex


def _audited_columns(ctx, role):
    return ctx.columns("audited")


def _second_columns(ctx, role):
    return ctx.columns("second")


def _search_time(ctx, role):
    return ctx.best_known_search_time()


ACTIVITY = ("active", "active_product", "active_max")
BOTH = ("audited", "reference")
for _check in (
    Check("consistency", OPEN_LOOP, BOTH, ("cost_rtol", "state_atol"), _consistency, counted=True),
    Check("kkt_paper", OPEN_LOOP, ("audited",), ("pg_inf", "bound") + ACTIVITY, _kkt_paper,
          verifies_minimum=True, counted=True),
    Check("kkt_ipopt", OPEN_LOOP, ("reference",),
          ("stationarity", "feasibility", "bound", "complementarity", "multiplier_sign"), _kkt_ipopt,
          verifies_minimum=True),
    Check("second_order", OPEN_LOOP, BOTH, ("hessian", "weak_multiplier") + ACTIVITY, _second_order,
          verifies_minimum=True, counted=True),
    Check("agreement", OPEN_LOOP, ("both",), ("agree_cost_rtol", "agree_state_atol", "stay_cost_rtol"),
          _agreement, columns=no_result, counted=True),
    Check("reference_agreement", OPEN_LOOP, ("reference",), ("agree_cost_rtol", "agree_state_atol"),
          _reference_agreement, columns=_second_columns),
    Check("global_convex", OPEN_LOOP, BOTH, ("convex_cost_rtol", "convex_u_atol", "active"), _global_convex,
          applies=_is_convex),
    Check("best_known", OPEN_LOOP, ("best_known",), ("max_starts", "search_time_s"), _best_known_or_gap,
          columns=_search_time),
    Check("optimality_gap", OPEN_LOOP, BOTH, ("tolerance",), _best_known_or_gap, columns=no_result),
    Check("timing", OPEN_LOOP, BOTH, ("realtime_factor", "late_share"), _timing, columns=no_result, counted=True),
    Check("closed_loop_safety", CLOSED_LOOP, BOTH, (), _closed_loop_safety, counted=True),
    Check("closed_loop_timing", CLOSED_LOOP, BOTH, ("realtime_factor",), _closed_loop_timing, counted=True),
    Check("closed_loop_plans", CLOSED_LOOP, ("audited",), ("pg_inf", "bound") + ACTIVITY, _closed_loop_plans,
          counted=True),
    Check("closed_loop_agreement", CLOSED_LOOP, ("both",),
          ("agree_state_atol", "closed_loop_cost_rtol", "stay_cost_rtol"), _closed_loop_agreement,
          columns=_audited_columns),
    Check("closed_loop_gap", CLOSED_LOOP, ("audited",), ("closed_loop_tolerance",), _closed_loop_gap,
          columns=_audited_columns),
    Check("gap_policy", SUITE, ("suite",), ("share", "share_margin", "discordance_level"), None),
    Check("reference_coverage", SUITE, ("suite",), ("inconclusive_share",), None),
):
    register(_check)
