"""A second reference: FATROP (CasADi's structure-exploiting interior-point OCP solver) on the
stage-ordered multiple-shooting NLP of `nlp_reference.formulation`.

FATROP exploits the stage structure (a Riccati recursion instead of a sparse factorisation), so
it solves the same NLP as IPOPT in a fraction of the time; two interior-point codes reaching the
same point from the same start verify the reference itself (check ``reference_agreement``). The
result has the same fields as `solve_ipopt`'s, multipliers included, so every check reads it.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ocp import Scenario, SolveResult
from ocp import results as R

from .cache import StructureCache
from .formulation import stagewise
from .guess import desired_motion
from .parameters import parameter_values
from .symbolic import SingleShooting


@dataclass(frozen=True)
class FatropOptions:
    """Settings of the FATROP reference.

    Attributes
    ----------
    tol : float
        FATROP's ``tol`` (default 1e-10, as the IPOPT reference).
    max_iter : int
        Iteration limit (default 3000).
    max_wall_time : float
        Wall-time limit in s, checked after the solve: FATROP has no limit of its own, so a solve
        over it is reported ``time_limit`` (default inf).
    """

    tol: float = 1e-10
    max_iter: int = 3000
    max_wall_time: float = math.inf

    def __post_init__(self):
        if not (isinstance(self.tol, (int, float)) and math.isfinite(self.tol) and self.tol > 0):
            raise ValueError(f"FatropOptions.tol must be finite and > 0, got {self.tol!r}")
        if isinstance(self.max_iter, bool) or not isinstance(self.max_iter, int) or self.max_iter < 1:
            raise ValueError(f"FatropOptions.max_iter must be an integer >= 1, got {self.max_iter!r}")
        if not (isinstance(self.max_wall_time, (int, float)) and self.max_wall_time > 0):
            raise ValueError(f"FatropOptions.max_wall_time must be > 0, got {self.max_wall_time!r}")


_SOLVERS: StructureCache = StructureCache()  # LRU, `nlp_reference.cache`


def _solver(structure: tuple, options: FatropOptions) -> tuple[ca.Function, float]:
    """The built FATROP solver of a structure and the time this call spent building it."""
    key = (structure, options.tol, options.max_iter)
    if key in _SOLVERS:
        return _SOLVERS[key][0], 0.0
    t0 = time.perf_counter()
    nlp = stagewise(structure)
    opts = {"structure_detection": "auto", "equality": [True] * int(nlp.nlp["g"].shape[0]), "expand": True,
            "print_time": False, "fatrop": {"print_level": 0, "tol": options.tol, "max_iter": options.max_iter}}
    solver = ca.nlpsol("ocp_fatrop", "fatrop", nlp.nlp, opts)
    built = time.perf_counter() - t0
    _SOLVERS[key] = (solver, built)
    return solver, built


def solve_fatrop(scenario: Scenario, *, options: FatropOptions | None = None, warm_start=None) -> SolveResult:
    """Solve the OCP of `scenario` with FATROP (module docstring).

    Parameters
    ----------
    warm_start : None, array_like (K, m), or SolveResult
        None: the desired motion (`nlp_reference.guess`); an array u: u and the states simulated
        from it; a `SolveResult`: its u and x (primal only).

    Returns
    -------
    SolveResult
        ``solver="fatrop"``, fields as `solve_ipopt`'s: ``extra`` holds ``return_status``,
        ``lam_g`` (K, n), ``lam_x`` (K, m) in CasADi's sign convention, and
        ``bound_relaxation``, how far FATROP's own u left the box before it was projected back, and
        ``dynamics_residual_inf``, how far its own states were from following its own controls.
    """
    options = FatropOptions() if options is None else options
    if not isinstance(options, FatropOptions):
        raise TypeError(f"options must be a FatropOptions, got {type(options).__name__}")
    params = parameter_values(scenario)
    K, m, n = scenario.horizon, scenario.control_dim, scenario.state_dim
    nlp = stagewise(scenario.structure)
    solver, setup = _solver(scenario.structure, options)
    shooting = SingleShooting(scenario, params)
    if isinstance(warm_start, SolveResult) and np.shape(warm_start.x) == (K + 1, n) \
            and np.all(np.isfinite(warm_start.x)) and np.all(np.isfinite(warm_start.u)):
        u0, x0 = np.asarray(warm_start.u, dtype=float), np.asarray(warm_start.x, dtype=float)
    elif warm_start is not None:
        u0 = np.asarray(warm_start.u if isinstance(warm_start, SolveResult) else warm_start, dtype=float)
        if not R.finite_controls(u0, scenario):
            raise ValueError(f"warm_start: finite controls of shape ({K}, {m}) expected, got {u0.shape}")
        x0 = shooting.states(u0)
    else:
        u0, x0 = desired_motion(scenario, params)
    lbx, ubx = nlp.bounds(scenario)
    t0 = time.perf_counter()
    J0, g0 = shooting.cost(u0), shooting.gradient(u0)
    if not (math.isfinite(J0) and np.all(np.isfinite(g0))):
        # FATROP does not stop on a NaN it meets (seen: it loops without end where exp overflows),
        # and it has no wall-time limit: a start it cannot evaluate is not handed to it
        return SolveResult(solver="fatrop", status=R.NUMERICAL_ERROR, u=u0, x=x0, cost=J0,
                           solve_time_s=time.perf_counter() - t0, setup_time_s=setup,
                           message="the cost or its gradient is not finite at the start (exp overflow?)")
    try:
        sol = solver(x0=nlp.pack(u0, x0), p=params, lbx=lbx, ubx=ubx, lbg=0.0, ubg=0.0)
        stats = solver.stats()
    except Exception as exc:  # a broken solve is a result (STYLE 2)
        return R.failed_result("fatrop", scenario, f"{type(exc).__name__} during the FATROP solve: {exc}",
                               solve_time_s=time.perf_counter() - t0, setup_time_s=setup)
    seconds = time.perf_counter() - t0
    u, x = nlp.unpack(sol["x"])
    # FATROP relaxes the bounds by ~1e-8 and CasADi's interface offers no option against it: the
    # answer is projected onto the box and its states simulated from the projected controls.
    relaxed = float(max(0.0, np.max(u - scenario.u_upper, initial=0.0), np.max(scenario.u_lower - u, initial=0.0)))
    finite = bool(np.all(np.isfinite(u)))
    # FATROP's own iterate: how far its states are from following its controls (before projection)
    residual = float(np.max(np.abs(x[1:] - shooting.states(u)[1:]), initial=0.0)) if finite else math.nan
    if finite:
        u = np.clip(u, scenario.u_lower, scenario.u_upper)
        x = shooting.states(u)
    lam_x = np.asarray(sol["lam_x"]).reshape(-1)
    lam_g = np.asarray(sol["lam_g"]).reshape(-1)
    success = bool(stats.get("success", False))
    if success and seconds > options.max_wall_time:
        status, message = R.TIME_LIMIT, f"solved in {seconds:.3g} s, over the limit of {options.max_wall_time:g} s"
    elif success:
        status, message = R.CONVERGED, str(stats.get("unified_return_status", "SOLVER_RET_SUCCESS"))
    else:
        status = R.MAX_ITER if stats.get("iter_count", 0) >= options.max_iter else R.NUMERICAL_ERROR
        message = f"FATROP return status {stats.get('return_status')!r}"
    return SolveResult(
        solver="fatrop", status=status, u=u, x=x, cost=shooting.cost(u) if finite else math.nan,
        nit=int(stats.get("iter_count", 0)), nfev=int(stats.get("n_call_nlp_f", 0)),
        njev=int(stats.get("n_call_nlp_grad_f", 0)), solve_time_s=seconds, setup_time_s=setup, message=message,
        projected_gradient_inf=float(np.max(np.abs(shooting.projected_gradient(u)), initial=0.0)) if finite else math.nan,
        lam_dyn=lam_g[n:].reshape(K, n).copy(), lam_u=lam_x[nlp.u_index].copy(),
        extra={"return_status": stats.get("return_status"), "bound_relaxation": relaxed,
               "lam_x_states": lam_x[nlp.x_index[1:]].copy(), "dynamics_residual_inf": residual})
