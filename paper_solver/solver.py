"""`solve`: the paper's gradient algorithm (Sec. III) on one `Scenario`, as a `SolveResult`."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ocp import Scenario, SolveResult
from ocp import results as st

from . import algorithm as alg
from .kernels import desired_motion, project_gradient, simulate, cost_and_gradient
from .problem_data import pack

_DIRECTIONS = {"fletcher_reeves": alg.FLETCHER_REEVES, "polak_ribiere": alg.POLAK_RIBIERE,
               "steepest_descent": alg.STEEPEST_DESCENT}
_EXIT_STATUS = {alg.EXIT_CONVERGED: st.CONVERGED, alg.EXIT_MAX_ITER: st.MAX_ITER,
                alg.EXIT_TIME_LIMIT: st.TIME_LIMIT, alg.EXIT_LINE_SEARCH_FAILED: st.LINE_SEARCH_FAILED,
                alg.EXIT_NUMERICAL: st.NUMERICAL_ERROR}


@dataclass(frozen=True)
class PaperSolverOptions:
    """Options of the paper solver; an unknown option is a TypeError, a bad value a ValueError.

    Attributes
    ----------
    direction : str
        ``"fletcher_reeves"`` (default, (22)-(24)), ``"polak_ribiere"`` or ``"steepest_descent"``.
    eps : float
        Stop test of Step 6: ``<gamma, gamma> < eps`` with the scalar product (20). Default 1e-10,
        i.e. ||gamma||_2 < 1e-5, so "converged" implies ||gamma||_inf < 1e-5.
    max_iter : int
        Iteration limit (default 2000); the iterate reached is returned with status ``max_iter``.
    time_limit_s : float
        Wall-time limit (default inf); the best feasible iterate is returned with status
        ``time_limit`` (the anytime property of Sec. III-E).
    restart_b : float
        B of the sufficient-negativity test ``<p, gamma> <= -B ||p|| ||gamma||`` (default 0.1).
    restart_every : int or None
        Periodic restart every this many iterations; default m·K (controls per horizon).
    ls_max_evals : int
        Cost evaluations allowed per line search (default 40).
    ls_ftol : float
        Line-search stop test: stop when an interpolation improves the best value by less than
        ls_ftol times the decrease reached along the line (default 1e-4).
    initial_step : float
        First trial step of the first line search, as the largest control change max|alpha p|
        (default 0.1, in control units); later line searches start from the previous step.
    record_history : bool
        Keep J, ||gamma||_inf and u of every iterate in ``result.extra["history"]``.
    """

    direction: str = "fletcher_reeves"
    eps: float = 1e-10
    max_iter: int = 2000
    time_limit_s: float = math.inf
    restart_b: float = 0.1
    restart_every: int | None = None
    ls_max_evals: int = 40
    ls_ftol: float = 1e-4
    initial_step: float = 0.1
    record_history: bool = False

    def __post_init__(self):
        if self.direction not in _DIRECTIONS:
            raise ValueError(f"direction = {self.direction!r}; expected one of {sorted(_DIRECTIONS)}")
        positive = {"eps": self.eps, "time_limit_s": self.time_limit_s, "initial_step": self.initial_step,
                    "ls_ftol": self.ls_ftol}
        for name, value in positive.items():
            if not (value > 0):
                raise ValueError(f"{name} = {value!r}; must be > 0")
        if not 0 < self.restart_b < 1:
            raise ValueError(f"restart_b = {self.restart_b!r}; must be in (0, 1)")
        if int(self.max_iter) != self.max_iter or self.max_iter < 0:
            raise ValueError(f"max_iter = {self.max_iter!r}; must be an integer >= 0")
        if self.ls_max_evals < 3:
            raise ValueError(f"ls_max_evals = {self.ls_max_evals!r}; must be >= 3")
        if self.restart_every is not None and self.restart_every < 1:
            raise ValueError(f"restart_every = {self.restart_every!r}; must be >= 1 or None")


_compile_time_s: float | None = None


def compile_kernels() -> float:
    """Compile (or load from the on-disk cache) every kernel once; returns the seconds it took
    in this process (0 after the first call)."""
    global _compile_time_s
    if _compile_time_s is not None:
        return 0.0
    from ocp import Mission, Obstacle, Vehicle
    t0 = time.perf_counter()
    tiny = Scenario("compile", 2, 1.0, Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.0, 1.0)),
                    Mission("reach_point", 1.0, (0.1,), target=(3.0, 0.0)),
                    (Obstacle("disc", (1.0, 0.5), (0.0, 0.0), (0.5, 0.5)),))
    _run(tiny, PaperSolverOptions(max_iter=2), None)
    _compile_time_s = time.perf_counter() - t0
    return _compile_time_s


def _initial_controls(scenario: Scenario, data, warm_start) -> np.ndarray:
    K, m = scenario.horizon, scenario.control_dim
    u = np.empty((K, m))
    if warm_start is None:
        desired_motion(data, u)                   # Step 1: the desired motion (Sec. III-B)
        return u
    w = np.asarray(warm_start, dtype=float)
    if w.shape != (K, m):
        raise ValueError(f"warm_start has shape {w.shape}; expected (K, m) = ({K}, {m})")
    if not np.all(np.isfinite(w)):
        raise ValueError("warm_start contains non-finite values")
    np.clip(w, data.lower, data.upper, out=u)     # an infeasible warm start is projected onto the box
    return u


def _run(scenario: Scenario, options: PaperSolverOptions, warm_start) -> SolveResult:
    t0 = time.perf_counter()
    deadline = time.monotonic() + options.time_limit_s  # the clock the compiled loop reads
    data = pack(scenario)
    u = _initial_controls(scenario, data, warm_start)
    K, m = u.shape
    restart_every = options.restart_every or m * K
    hist_J = np.empty(options.max_iter + 1)
    hist_pg = np.empty(options.max_iter + 1)
    hist_u = np.empty((options.max_iter + 1 if options.record_history else 0, K, m))
    code, nit, nfev, njev, restarts, J, gg, ginf = alg.iterate(
        data, u, _DIRECTIONS[options.direction], options.eps, options.max_iter, options.restart_b,
        restart_every, options.ls_max_evals, options.ls_ftol, options.initial_step, deadline, hist_J, hist_pg,
        hist_u)
    x = np.empty((K + 1, scenario.state_dim))
    simulate(data, u, x)
    elapsed = time.perf_counter() - t0
    extra = {"pg_inner": gg, "restarts": restarts}
    if options.record_history:
        extra["history"] = {"cost": hist_J[: nit + 1].copy(), "projected_gradient_inf": hist_pg[: nit + 1].copy(),
                            "u": hist_u[: nit + 1].copy()}
    return SolveResult(solver="paper", status=_EXIT_STATUS[code], u=u, x=x, cost=J, nit=nit, nfev=nfev,
                       njev=njev, solve_time_s=elapsed, message=f"exit after {nit} iterations",
                       projected_gradient_inf=ginf, extra=extra)


def solve(scenario: Scenario, *, options: PaperSolverOptions | None = None, warm_start=None) -> SolveResult:
    """Solve the OCP of `scenario` by the gradient algorithm of Sec. III.

    Parameters
    ----------
    scenario : Scenario
    options : PaperSolverOptions, optional
    warm_start : array_like, shape (K, m), optional
        Initial controls (projected onto the box); default the desired motion (Sec. III-B).

    Returns
    -------
    SolveResult
        ``solver="paper"``; ``setup_time_s`` is the kernel compile/cache-load time when this call
        was the first of the process, else 0. ``extra`` has ``pg_inner`` (<gamma,gamma>),
        ``restarts`` and, on request, ``history``.
    """
    options = options or PaperSolverOptions()
    setup = compile_kernels()
    result = _run(scenario, options, warm_start)
    result.setup_time_s = setup
    return result


def initial_controls(scenario: Scenario) -> np.ndarray:
    """The default initial guess of Step 1 (Sec. III-B): the desired motion ignoring obstacles,
    projected onto the box; shape (K, m). `solve` starts from it when given no warm start."""
    compile_kernels()
    data = pack(scenario)
    return _initial_controls(scenario, data, None)


def gradient(scenario: Scenario, u) -> tuple[float, np.ndarray, np.ndarray]:
    """J(u), the gradient (16) and the projected gradient (19) by the compiled costate kernels.

    Returns
    -------
    cost : float
    g, gamma : ndarray, shape (K, m)
    """
    data = pack(scenario)
    u = np.ascontiguousarray(u, dtype=float)
    K, m = scenario.horizon, scenario.control_dim
    if u.shape != (K, m):
        raise ValueError(f"u has shape {u.shape}; expected ({K}, {m})")
    x = np.empty((K + 1, scenario.state_dim))
    lam = np.zeros((K + 1, scenario.state_dim))
    g = np.empty((K, m))
    gamma = np.empty((K, m))
    simulate(data, u, x)
    J = cost_and_gradient(data, u, x, g, lam)
    project_gradient(g, u, data.lower, data.upper, gamma)
    return J, g, gamma
