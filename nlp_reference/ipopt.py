"""The reference solver of SPEC §3: CasADi multiple shooting + IPOPT.

The NLP is the stage-ordered multiple-shooting formulation shared with FATROP and the KKT check
(`nlp_reference.formulation`): w = [x(0), u(0), x(1), …, u(K-1), x(K)], equality constraints
x(0) - x0 = 0 and g_k = x(k+1) - f(x(k), u(k)) = 0 (2) for k = 0…K-1, the control box as
bounds on w (the states are free), and the cost J of SPEC §1.2. One `nlpsol` is built per
(problem structure, options, cold/warm) with every number of the scenario as a parameter and
cached at module level; a call then only assembles the parameter vector, the bounds and the
initial point.

Multipliers follow CasADi's convention: the Lagrangian is L = J + lam_gᵀ g + lam_xᵀ w, so at a
KKT point ∇J + J_gᵀ lam_g + lam_x = 0, with lam_x > 0 at an active upper bound and < 0 at an
active lower one. For these dynamics lam_g[k] = -λ(k+1), the paper's costate (17)-(18), and the
u-part of lam_x is -g(k), minus the gradient (16), wherever the bound is active.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ocp import Scenario, SolveResult
from ocp import results as R

from .cache import STRUCTURE_CACHE_SIZE, StructureCache
from .formulation import StagewiseNlp, stagewise
from .guess import _guess_function, desired_motion
from .options import IpoptOptions
from .parameters import parameter_values
from .symbolic import BuildTimeLimit, SingleShooting, _shooting_functions, build_deadline

# IPOPT's return_status (as CasADi reports it) -> the project's status vocabulary.
IPOPT_STATUS = {
    "Solve_Succeeded": R.CONVERGED,
    "Solved_To_Acceptable_Level": R.INACCURATE,
    "Maximum_Iterations_Exceeded": R.MAX_ITER,
    "Maximum_WallTime_Exceeded": R.TIME_LIMIT,
    "Maximum_CpuTime_Exceeded": R.TIME_LIMIT,
    "Infeasible_Problem_Detected": R.INFEASIBLE,
    "Restoration_Failed": R.NUMERICAL_ERROR,
    "Error_In_Step_Computation": R.NUMERICAL_ERROR,
    "Invalid_Number_Detected": R.NUMERICAL_ERROR,
    "Not_Enough_Degrees_Of_Freedom": R.NUMERICAL_ERROR,
    "Search_Direction_Becomes_Too_Small": R.NUMERICAL_ERROR,  # not a verified optimum
    "Diverging_Iterates": R.NUMERICAL_ERROR,
    "Feasible_Point_Found": R.ERROR,          # only for square problems; not ours
    "User_Requested_Stop": R.ERROR,
    "Invalid_Problem_Definition": R.ERROR,
    "Invalid_Option": R.ERROR,
    "Unrecoverable_Exception": R.ERROR,
    "NonIpopt_Exception_Thrown": R.ERROR,
    "Insufficient_Memory": R.ERROR,
    "Internal_Error": R.ERROR,
}


def map_status(return_status: str) -> str:
    """The project's status for IPOPT's `return_status`; unknown strings map to ``error``."""
    return IPOPT_STATUS.get(return_status, R.ERROR)


@dataclass(frozen=True)
class _Nlp:
    """One built IPOPT solver for one (structure, options, warm) key, on `formulation`."""

    formulation: StagewiseNlp
    solver: ca.Function
    build_time_s: float


_NLP_CACHE: StructureCache = StructureCache(2 * STRUCTURE_CACHE_SIZE)  # LRU; a structure has a cold and a warm NLP


def clear_cache() -> None:
    """Forget every cached NLP (the next solve of each structure rebuilds it)."""
    _NLP_CACHE.clear()


def cache_size() -> int:
    """How many built IPOPT solvers the cache holds."""
    return len(_NLP_CACHE)


def _build(structure: tuple, options: IpoptOptions, warm: bool) -> _Nlp:
    t0 = time.perf_counter()
    formulation = stagewise(structure)   # (2) as constraints x(k+1) - f(x(k), u(k)) = 0
    try:
        solver = ca.nlpsol("ocp_ipopt", "ipopt", formulation.nlp, options.nlpsol_options(warm))
    except RuntimeError as exc:
        text = str(exc)
        if "No such IPOPT option" in text or "type mismatch" in text:
            reason = text.strip().splitlines()[-1].split(": ", 1)[-1]  # CasADi's last line says which
            raise ValueError(f"IpoptOptions.extra: IPOPT rejects an option of {dict(options.extra)}: {reason}") from None
        raise
    # The helpers a solve uses, so their one-off build counts as setup, not solve time.
    _shooting_functions(structure)
    _guess_function(structure)
    return _Nlp(formulation, solver, time.perf_counter() - t0)


def _get_nlp(structure: tuple, options: IpoptOptions, warm: bool) -> tuple[_Nlp, float]:
    """The cached NLP for the key, and the time this call spent building it (0 if cached)."""
    key = (structure, options, warm)
    if key in _NLP_CACHE:
        return _NLP_CACHE[key], 0.0
    with build_deadline(options.max_wall_time):
        nlp = _build(structure, options, warm)
    _NLP_CACHE[key] = nlp
    return nlp, nlp.build_time_s


_WARM_KEYS = ("w", "lam_x_full", "lam_g_full")


def _is_primal_dual(warm_start) -> bool:
    """Whether `warm_start` carries IPOPT's primal and multipliers (a warm-start solver is used)."""
    return (isinstance(warm_start, SolveResult) and warm_start.solver == "ipopt"
            and all(k in warm_start.extra for k in _WARM_KEYS))


def _initial_point(scenario: Scenario, params: np.ndarray, warm_start, formulation: StagewiseNlp):
    """(w0, lam_x0, lam_g0) from `warm_start`; the multipliers are None for a primal start.
    x(0) of w0 is the scenario's initial state."""
    K, m, n = scenario.horizon, scenario.control_dim, scenario.state_dim

    def primal(u, x):
        return formulation.pack(u, np.vstack([scenario.initial_state, x[1:]])), None, None

    if isinstance(warm_start, SolveResult):
        ex = warm_start.extra
        if _is_primal_dual(warm_start):
            w, lx, lg = (np.asarray(ex[k], dtype=float).reshape(-1) for k in _WARM_KEYS)
            expected = (formulation.size, formulation.size, (K + 1) * n)
            if (w.size, lx.size, lg.size) != expected:
                raise ValueError(f"warm_start: an IPOPT result of sizes (w, lam_x, lam_g) = "
                                 f"{(w.size, lx.size, lg.size)}, expected {expected} for scenario {scenario.name!r}")
            return w, lx, lg
        x = np.asarray(warm_start.x, dtype=float) if warm_start.x is not None else None
        u = np.asarray(warm_start.u, dtype=float)
        if x is not None and x.shape == (K + 1, n) and u.shape == (K, m) and np.all(np.isfinite(x)) \
                and np.all(np.isfinite(u)):   # another solver's (u, x): a primal start, states as given
            return primal(u, x)
        warm_start = u  # its controls only, the states simulated from them
    if warm_start is None:
        u, x = desired_motion(scenario, params)
    else:
        u = np.asarray(warm_start, dtype=float)
        if u.shape != (K, m):
            raise ValueError(f"warm_start has shape {u.shape}; expected (K, m) = ({K}, {m}) for scenario {scenario.name!r}")
        if not np.all(np.isfinite(u)):
            raise ValueError("warm_start contains non-finite numbers")
        x = SingleShooting(scenario, params).states(u)
    return primal(u, x)


def solve_ipopt(scenario: Scenario, *, options: IpoptOptions | None = None, warm_start=None) -> SolveResult:
    """Solve the OCP of `scenario` by multiple shooting with IPOPT (SPEC §3).

    Parameters
    ----------
    scenario : ocp.Scenario
    options : IpoptOptions or None
        Default ``IpoptOptions()``.
    warm_start : None, array_like of shape (K, m), or SolveResult
        None: start from the desired motion (`nlp_reference.guess`). An array u: start from u
        and the states simulated from it. A `SolveResult` of `solve_ipopt` (of a scenario of the
        same structure): start from its primal w and multipliers with IPOPT's
        ``warm_start_init_point``; a `SolveResult` of another solver: from its u and its x
        when x has the shape (K+1, n) (multiple shooting accepts states that do not follow the
        dynamics), else from its u and the states simulated from it.

    Returns
    -------
    SolveResult
        ``solver="ipopt"``; ``u`` (K, m) and ``x`` (K+1, n) are IPOPT's primal (``x[0] = x(0)``);
        ``cost`` is J(u) by the single-shooting function; ``nit`` IPOPT's iterations; ``nfev``,
        ``njev`` its cost and cost-gradient evaluations; ``solve_time_s`` the solver call only;
        ``setup_time_s`` the NLP build when this call built it, else 0;
        ``projected_gradient_inf`` ‖(19)‖∞ by the AD gradient of J(u). ``extra``:
        ``return_status`` (IPOPT's string), ``lam_g`` (K, n) (row k: constraint
        x(k+1) - f(x(k), u(k)) = 0), ``lam_x`` (K, m) (the u bounds), ``lam_x_states`` (K, n)
        (zero: the states are unbounded), ``lam_x_full``, ``lam_g_full``, ``w`` (flat, in the
        stage-wise layout of `nlp_reference.formulation`, for a warm start), ``nlp_objective`` (IPOPT's J(x, u)) and ``dynamics_residual_inf``. Failures,
        including exceptions inside CasADi during the solve, are results with a failure status.

    Raises
    ------
    TypeError
        `options` is not an `IpoptOptions`.
    ValueError
        A warm start of the wrong shape, or an IPOPT option IPOPT does not know.
    """
    if options is None:
        options = IpoptOptions()
    elif not isinstance(options, IpoptOptions):
        raise TypeError(f"options must be an IpoptOptions, got {type(options).__name__}")
    return _solve(scenario, parameter_values(scenario), options, warm_start)


def _solve(scenario: Scenario, params: np.ndarray, options: IpoptOptions, warm_start) -> SolveResult:
    """`solve_ipopt` with the parameter vector given (tests pass corrupted ones)."""
    t_build = time.perf_counter()
    try:
        nlp, setup_time = _get_nlp(scenario.structure, options, warm=_is_primal_dual(warm_start))
    except BuildTimeLimit:
        seconds = time.perf_counter() - t_build
        return R.failed_result("ipopt", scenario, f"building the NLP (K = {scenario.horizon}, "
                               f"{len(scenario.obstacles)} obstacles) exceeded the time limit of "
                               f"{options.max_wall_time:g} s after {seconds:.3g} s", status=R.TIME_LIMIT,
                               solve_time_s=0.0, setup_time_s=seconds)
    w0, lam_x0, lam_g0 = _initial_point(scenario, params, warm_start, nlp.formulation)
    lbx, ubx = nlp.formulation.bounds(scenario)
    args = {"x0": w0, "p": params, "lbx": lbx, "ubx": ubx, "lbg": 0.0, "ubg": 0.0}
    if lam_x0 is not None:
        args.update(lam_x0=lam_x0, lam_g0=lam_g0)
    t0 = time.perf_counter()
    try:
        sol = nlp.solver(**args)
        stats = nlp.solver.stats()
        failure = None
    except Exception as exc:  # a broken solve is a result, never an exception (STYLE 2)
        sol, stats, failure = None, {}, exc
    solve_time = time.perf_counter() - t0
    if failure is not None:
        return _failed_result(scenario, w0, nlp.formulation, failure, solve_time, setup_time)
    return _result(scenario, params, nlp.formulation, sol, stats, solve_time, setup_time)


def _result(scenario, params, formulation: StagewiseNlp, sol, stats, solve_time, setup_time) -> SolveResult:
    K, m, n = scenario.horizon, scenario.control_dim, scenario.state_dim
    w = np.asarray(sol["x"]).reshape(-1)
    lam_x = np.asarray(sol["lam_x"]).reshape(-1)
    lam_g = np.asarray(sol["lam_g"]).reshape(-1)
    u, x = formulation.unpack(w)
    x_free = x[1:]
    x[0] = scenario.initial_state   # fixed by the constraint x(0) - x0 = 0
    lam_x_states, lam_x_u = lam_x[formulation.x_index[1:]], lam_x[formulation.u_index]
    return_status = str(stats.get("return_status", "unknown"))
    shooting = SingleShooting(scenario, params)
    residual = x_free - shooting.states(u)[1:] if np.all(np.isfinite(u)) else np.full_like(x_free, np.nan)
    return SolveResult(
        solver="ipopt",
        status=map_status(return_status),
        u=u,
        x=x,
        cost=shooting.cost(u),
        nit=int(stats.get("iter_count", 0)),
        nfev=int(stats.get("n_call_nlp_f", 0)),
        njev=int(stats.get("n_call_nlp_grad_f", 0)),
        solve_time_s=solve_time,
        setup_time_s=setup_time,
        message=return_status,
        projected_gradient_inf=float(np.max(np.abs(shooting.projected_gradient(u)), initial=0.0)),
        lam_dyn=lam_g[n:].reshape(K, n).copy(),   # row k: x(k+1) - f(x(k), u(k)) = 0 (lam_g[:n]: x(0))
        lam_u=lam_x_u.copy(),
        extra={
            "return_status": return_status,
            "lam_x_states": lam_x_states.copy(),
            "lam_x_full": lam_x,
            "lam_g_full": lam_g,
            "w": w,
            "nlp_objective": float(sol["f"]),
            "dynamics_residual_inf": float(np.max(np.abs(residual), initial=0.0)),
        },
    )


def _failed_result(scenario, w0, formulation: StagewiseNlp, exc, solve_time, setup_time) -> SolveResult:
    """An exception inside CasADi/IPOPT: status ``error``, the initial point as the iterate."""
    u, x = formulation.unpack(w0)
    return SolveResult(
        solver="ipopt", status=R.ERROR, u=u, x=x,
        cost=float("nan"), solve_time_s=solve_time, setup_time_s=setup_time,
        message=f"{type(exc).__name__} during the IPOPT solve: {exc}",
        extra={"return_status": "exception", "exception": repr(exc)},
    )
